# Report fig. 11: the contact-yaw controller under the report's disturbance (white Gaussian
# angular-acceleration noise of 20 dBW per 1 ms sample on all four axes, sigma = 10 rad/s^2),
# while the pitch is moved between its extremes 0.145 rad (2 N) and 0.826 rad (14.9 N) by the
# force setpoint (eq. 11). Claim: contact yaw and roll stay bounded around zero at every pitch.
description: "Fig. 11: disturbance rejection for pitch 0.145 to 0.826 rad"
duration: 40.0           # s
time_step: 0.001         # s
plant: rigid
integrator: euler
vehicle: report
saturation: false        # the report's idealised simulation
controller:
  type: contact
  rate: 50               # Hz
setpoints:
  # N: hold 2 N (pitch 0.145), ramp to 14.91 N (pitch 0.826), hold, ramp back.
  force: [[0, 2.0], [8, 2.0], [18, 14.91], [28, 14.91], [36, 2.0]]
  contact_yaw: 0.0       # rad
disturbance:
  power_dbw: 20          # dBW per sample (MATLAB wgn convention), all four axes
seed: 11
output:
  rate: 100              # Hz
