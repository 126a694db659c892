# Report section 2: the free-flight position and attitude controller pushing on the wall.
# The position setpoint lies F_sp / (m kp) into the wall; the force setpoint ramps from 0.5 N to
# 5 N over 45 s under the report's disturbance, with the motors' limits on. Claim: it turns
# unstable in yaw (the vehicle turns about the contact point) once the force exceeds about 2 N,
# while the contact controller (--set controller.type=contact) holds under the same
# disturbance and seed. summary.json's diverged_at and timeseries.csv's setpoint_force at that
# time give the force at which it was lost.
description: "Section 2: free-flight controller in contact diverges in yaw above about 2 N"
duration: 45.0           # s
time_step: 0.001         # s
plant: rigid
integrator: euler
vehicle: report
saturation: true
controller:
  type: baseline
  rate: 50               # Hz
setpoints:
  force: [[0, 0.5], [45, 5.0]]   # N
  contact_yaw: 0.0
disturbance:
  power_dbw: 20
seed: 2
divergence_angle: 1.0    # rad: contact yaw beyond this = the vehicle has turned off the wall
output:
  rate: 100
