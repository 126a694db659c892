# spring-force-ramp.yaml with low friction (mu_s 0.21, mu_k 0.17): where and when does the
# end-effector slip? Section 8 assumes "the friction is sufficiently high". Under the report's
# disturbance the contact needs |lateral/normal| up to about 0.23 (spring-force-ramp's
# force_ratio column), largest at the low forces of the start, so slip here is a rare event of
# the disturbance: seeds 1 to 10 slip in 4 runs (seeds 2, 7, 8, 9), two of them recover after
# a few cm (7, 9), seed 2 diverges in contact yaw and seed 8 slides for 32 s. Result (seed 9):
# one slip of 1.4 cm at t = 4.12 s (2 N, before the ramp), stuck again at 4.46 s, then stable;
# the summary counts slip events, the longest slide and the time sliding, ee_position.png shades
# the slipping intervals. For the probability of slip against force and friction, see the sweep
# slip-limit-force-friction.yaml.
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
  static: 0.21
  kinetic: 0.17
seed: 9
output:
  rate: 100              # Hz
