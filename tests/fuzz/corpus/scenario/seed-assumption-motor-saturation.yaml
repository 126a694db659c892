# Where the report's assumptions break (1): motor saturation. The force setpoint is ramped
# from 15 N to 35 N, past eq. 10's static limit (pitch 1.155 rad, 31 N for the report's
# vehicle), with the motors clipped to 8.5 N each. summary.json gives first_saturation_at and
# diverged_at; with `--set saturation=false` (ideal motors) the same ramp holds, so the motors,
# not the control law, set the limit.
description: "Motor saturation: 15 N to 35 N with the motor limits on"
duration: 60.0           # s
time_step: 0.001         # s
plant: rigid
vehicle: report
saturation: true
controller:
  type: contact
  rate: 50               # Hz
setpoints:
  force: [[0, 15.0], [60, 35.0]]   # N
disturbance:
  power_dbw: 20
seed: 5
output:
  rate: 100
