# Sweep (wallpush sweep): max-force-actuator-limit.yaml on the exact multibody plant: does the answer to report section 10.1 change on the exact physics? Everything else
# as there (the report's gains, motor limits, 20 s, 40 seeds, the same boundary search).
#
# The original's header: report section 10.1's open question for the report's vehicle: "whether
# the maximum contact force is only limited by actuator constraints, or whether unexpected
# destabilizing effects occur". Force setpoint 10 to 34 N on the rigid plant with the motor
# limits on (8.5 N per motor), without and with the report's disturbance (20 dBW per 1 ms
# sample on all four axes), 40 seeds per point; a boundary search bisects, for each
# disturbance level, for the largest force at which at least 95 % of the runs hold (stable,
# never saturated). Analytic actuator bound (eq. 10): the motors carry the weight up to pitch
# arccos(m g / (4 f_max)) = 1.155 rad, i.e. F = m g tan(1.155) = 31.1 N.
name: max-force-actuator-limit-multibody
description: "Largest force the report's vehicle holds with motor limits on, on the exact plant"
scenario:
  duration: 20.0         # s
  time_step: 0.001       # s
  plant: multibody
  integrator: euler
  vehicle: report
  saturation: true       # motors clipped to [0, 8.5] N
  controller: {type: contact, rate: 50}
  setpoints: {force: 15.0, contact_yaw: 0.0}
  disturbance: {power_dbw: 20}
  output: {rate: 0, plots: false}
seed: 105
seeds: 40
design: grid
axes:
  - key: setpoints.force          # N
    from: 10
    to: 34
    steps: 13
  - key: disturbance.power_dbw    # dBW per sample: none (-100), 10, the report's 20
    values: [-100, 10, 20]
boundary:
  axis: setpoints.force
  metric: p_held
  threshold: 0.95
  tolerance: 0.1                  # N
