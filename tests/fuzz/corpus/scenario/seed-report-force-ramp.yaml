# Report section 7.2 (figs. 17, 18): the force setpoint ramped from 2 N to 15 N and held for
# five minutes, with the motors' limits on and the report's disturbance. Claim: stable
# interaction throughout; the normal force follows the setpoint.
description: "Section 7.2: 2 N to 15 N, held five minutes"
duration: 360.0          # s: 60 s ramp + 300 s hold
time_step: 0.001         # s
plant: rigid
integrator: euler
vehicle: report
saturation: true         # motors clipped to [0, 8.5] N each
controller:
  type: contact
  rate: 50               # Hz
setpoints:
  force: [[0, 2.0], [60, 15.0]]   # N, then held
  contact_yaw: 0.0
disturbance:
  power_dbw: 20
seed: 72
output:
  rate: 50               # Hz
