# Report fig. 10: a step of the contact-yaw setpoint on the rigid plant, noise-free.
# The pitch setpoint is held at the design value theta_bar = 0.487 rad (eq. 12), i.e. the force
# setpoint m g tan(theta_bar) = 7.27 N. Claim: the setpoint is reached after about two seconds,
# roll is used to turn contact yaw, contact pitch stays near zero.
description: "Fig. 10: contact-yaw step response (rigid plant, no disturbance)"
duration: 6.0            # s
time_step: 0.001         # s (the report's 1 ms)
plant: rigid
integrator: euler        # the report's
vehicle: report
saturation: false        # the report's idealised simulation
controller:
  type: contact
  rate: 50               # Hz, zero-order hold
setpoints:
  force: 7.27            # N -> pitch 0.487 rad (eq. 11)
  contact_yaw: [[0, 0], [1, 0], [1, 0.2]]   # rad: a 0.2 rad step at t = 1 s
seed: 1
output:
  rate: 200              # Hz
  plots: true
