# Report fig. 12: the contact-pitch (altitude) controller of section 5.2 keeps the contact
# pitch near zero. Starts 0.1 rad off (the centre of mass 5 cm above the contact point) under
# the report's disturbance. Claim: contact pitch returns to and stays near zero.
description: "Fig. 12: contact pitch held near zero by the altitude controller"
duration: 10.0           # s
time_step: 0.001         # s
plant: rigid
integrator: euler
vehicle: report
saturation: false
controller:
  type: contact
  rate: 50               # Hz
  gains:
    altitude_kp: 54.0    # N/m   (the defaults: critically damped at 6 rad/s on eq. 18, docs/model.md)
    altitude_kd: 18.0    # N s/m
setpoints:
  force: 7.27            # N (pitch 0.487 rad)
  contact_yaw: 0.0
  altitude: 0.0          # m: centre of mass level with the contact point (contact pitch 0)
disturbance:
  power_dbw: 20
initial:
  contact_pitch: 0.1     # rad
seed: 12
output:
  rate: 100
