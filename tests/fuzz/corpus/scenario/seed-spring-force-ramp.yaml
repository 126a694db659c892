# Report section 7.2 on the spring plant: the force setpoint ramped from 2 N to 15 N and held,
# with the report's disturbance (20 dBW per sample, section 6.1) and realistic friction
# (mu_s 0.8, mu_k 0.6). Claim: stable, and the end-effector never slips: the largest
# |lateral/normal| the run needs stays below mu_s (summary: slip_events 0).
description: "Force ramp 2 -> 15 N on the spring plant, realistic friction"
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
  static: 0.8
  kinetic: 0.6
seed: 1
output:
  rate: 100              # Hz
