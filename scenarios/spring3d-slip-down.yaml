# Vertical slip on plant spring3d: the report's vehicle holds 7.27 N with a
# controller whose model of it is heavier than it is (1.8 kg for 1.4 kg). The altitude loop then
# leaves the vehicle above the contact point (contact pitch about +0.18 rad). Its arm, free on
# the servo hinge, pushes along itself, so the tip is loaded down the wall at about 0.25 of the
# normal force. The wall's friction falls as a brake releases: mu_s from 0.8 to 0.2 over 20 s,
# mu_k = 0.75 mu_s. The tip slips down when mu_s passes the static bound
# |T cos(theta) - m g| / (T sin(theta)) = 0.246 (at 18.47 s; first_slip_direction = -pi/2), and
# keeps sliding at mu_k < 0.246: 0.35 m down in 0.35 s, until contact pitch passes 1 rad and the
# run ends (DIVERGED): past the cone, this controller cannot hold the wall.
description: "spring3d: the tip slides down the wall when the brake releases under a heavy controller model"
duration: 25.0           # s
time_step: 0.001         # s
plant: spring3d
integrator: euler
vehicle: report
controller:
  type: contact
  rate: 50               # Hz
  model:
    mass: 1.8            # kg: the controller's (wrong) model of the vehicle
setpoints:
  force: 7.27            # N
  contact_yaw: 0         # rad
spring:
  stiffness: 1.0e5       # N/m
  damping: 60            # N s/m
friction:
  static: [[0, 0.8], [20, 0.2]]     # mu_s, dimensionless: the brake releasing
  kinetic: [[0, 0.6], [20, 0.15]]   # mu_k <= mu_s
  stick_velocity: 0.001  # m/s
seed: 1
output:
  rate: 200              # Hz
  plots: true
