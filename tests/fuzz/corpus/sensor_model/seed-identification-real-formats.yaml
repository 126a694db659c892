# Sensor model of a lab log in the real instruments' layouts (wallpush run SCENARIO
# --lab-log FILE.yaml THIS), read back by the mapping the run writes beside it:
#   sensor: the ATI Net F/T demo CSV at 1 kHz, its RDT sequence counting from 0.35 s before the
#           run (its clock is estimated by cross-correlation: estimate_offset);
#   mocap:  a Motive 1.24 take at 120 Hz, Euler YXZ in degrees, positions in mm, the rigid body
#           `vehicle` whose position gives the contact pitch (contact point in Motive's Y-up frame);
#   fc:     PX4's actuator_controls_0 as ulog2csv writes it, 250 Hz, microseconds since boot
#           (the run starts 312.4 s after boot; the offset is known from PX4's time sync), with
#           timing jitter, logger stalls and logging dropouts of 0.3 to 1 s.
# Make the log and fit it (docs/guides/identification.md):
#   wallpush run scenarios/identification-rigid.yaml -o out/real-run --lab-log out/real-log/log.yaml scenarios/identification-real-formats.yaml
#   wallpush log inspect --map out/real-log/log.yaml
#   wallpush fit --map out/real-log/log.yaml --discretisation euler -o out/real-fit --write-vehicle out/real-identified.yaml
seed: 15
estimate_offset: true
sensor: {format: ati_demo, rate: 1000, clock_offset: -0.35, force_noise: 0.05}   # Hz, s, N
mocap:
  format: motive
  rate: 120                       # Hz
  clock_offset: 0.0               # s: the reference clock
  angle_noise: 0.002              # rad, on each Euler angle
  position_noise: 2.0e-4          # m, on each coordinate
  rigid_body: vehicle
  contact_point: [1.0, 1.2, 0.0]  # m, Motive's frame (Y up)
  contact_distance: 0.5           # m, the report vehicle's r
fc:
  format: ulog2csv
  rate: 250                       # Hz
  clock_offset: -312.4            # s: timestamp = time since boot
  command_noise: 0.0              # N, N m
  thrust_scale: 40                # N per unit of control[3]
  torque_scale: [1.0, 1.0, 0.5]   # N m per unit of control[0..2]
  jitter: 0.15                    # share of the period
  late_fraction: 0.02             # steps of 3 to 6 periods
  dropouts: {every: 25, min: 0.3, max: 1.0}   # s
