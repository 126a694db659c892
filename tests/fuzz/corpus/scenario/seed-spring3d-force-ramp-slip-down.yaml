# Vertical slip on a force ramp, plant spring3d: as spring3d-slip-down.yaml
# (the controller's model of the vehicle 1.8 kg for 1.4 kg, which loads the tip down the wall),
# but the wall's friction is fixed (mu_s 0.27, mu_k 0.2) and the push falls from 12 N to 3 N
# over 40 s. The tip slips down when the ratio of vertical to normal force reaches mu_s: the
# static bound |T cos(theta) - m g| / (T sin(theta)) at the onset is 0.2700 = mu_s
# (tests/spring3d Spring3dPlant.AFallingForceSlipsTheTipDownAtTheStaticBound): at 34.68 s, at
# 4.2 N, first_slip_direction = -pi/2. Then it slides 0.33 m, lifts off and the run ends
# (DIVERGED, contact pitch) as in spring3d-slip-down.yaml.
description: "spring3d: a falling push slips the tip down the wall at the static bound"
duration: 40.0           # s
time_step: 0.001         # s
plant: spring3d
vehicle: report
controller:
  type: contact
  rate: 50               # Hz
  model:
    mass: 1.8            # kg: the controller's (wrong) model of the vehicle
setpoints:
  force: [[0, 12], [40, 3]]   # N
  contact_yaw: 0         # rad
friction:
  static: 0.27           # mu_s, dimensionless
  kinetic: 0.2           # mu_k <= mu_s
  stick_velocity: 0.001  # m/s
seed: 1
output:
  rate: 200              # Hz
  plots: true
