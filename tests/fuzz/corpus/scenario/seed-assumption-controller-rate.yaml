# Where the report's assumptions break (2): the controller rate. The report's 50 Hz is "a
# reasonable (minimum) rate" (section 6.1). This is report-force-ramp's first minute at 25 Hz:
# the pitch and roll rate feedback (eq. 27's kd = 2.0 N m s/rad, K4) then overshoots within one
# period (kd h / I_theta = 2.0 * 0.04 / 0.028 = 2.9 > 2), the motors saturate at once and the
# vehicle is lost. `--set controller.rate=50` holds.
description: "Controller rate: the force ramp at 25 Hz instead of 50 Hz"
duration: 60.0           # s
time_step: 0.001         # s
plant: rigid
vehicle: report
saturation: true
controller:
  type: contact
  rate: 25               # Hz
setpoints:
  force: [[0, 2.0], [60, 15.0]]   # N
disturbance:
  power_dbw: 20
seed: 6
output:
  rate: 100
