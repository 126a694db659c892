# spring-force-ramp.yaml with low friction (mu_s 0.22, mu_k 0.18): where and when does the
# end-effector slip? Section 8 assumes "the friction is sufficiently high". Under the report's
# disturbance the contact needs |lateral/normal| up to about 0.23 (spring-force-ramp's
# force_ratio column), largest at the low forces of the start. Result (seed 1): one slip of
# about 2 cm at t = 7.6 s (3 N on the ramp), then stable; the summary counts slip events, the longest slide
# and the time sliding, ee_position.png shades the slipping intervals. With mu_s <= 0.2 the
# slide runs away (the contact-yaw controller turns the vehicle by pushing against friction) and
# the run diverges in contact yaw: try --set friction.static=0.2 --set friction.kinetic=0.15.
description: "Force ramp 2 -> 15 N on the spring plant, low friction: slip onset"
duration: 40.0           # s
time_step: 0.001         # s
plant: spring2d
vehicle: report
controller:
  type: contact
  rate: 50               # Hz
setpoints:
  force: [[0, 2], [5, 2], [30, 15], [40, 15]]   # N
disturbance:
  power_dbw: 20          # sigma 10 rad/s^2 per 1 ms sample
spring:
  stiffness: 1.0e5       # N/m
  damping: 60            # N s/m
friction:
  static: 0.22
  kinetic: 0.18
seed: 1
output:
  rate: 100              # Hz
