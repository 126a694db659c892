# Wall traversal on plant spring3d (issue 13 point 5, the sideways part): section 10.1's
# traversal with the tip on the wall plane. Push at 7.27 N with the brake on, lower the force
# to 1.5 N, release the brake at 2.5 s (mu_s 0.8 -> 0.08), move the tip 0.3 m along the wall,
# engage the brake at 7 s, push at 7.27 N again and hold. The wall-slide controller
# (src/wallpush/wall_slide.hpp, W1-W9) reads the same mu_s schedule: brake on, the contact
# controller with the vehicle riding at the contact pitch that carries the tip's weight (W9);
# released, roll pushes the vehicle along the wall (setpoints.lateral: the tip's y), the yaw
# torque holds contact yaw and the thrust holds the contact pitch (W8: on the free servo hinge
# a pushed tip on a slippery wall falls away at sqrt(C / (m_e r)), 12 rad/s at 2.4 N).
# Claim (seed 1, tests/spring3d Spring3dTraversal.SidewaysLandsAndHolds): the tip ends 2.3 mm
# from 0.3 m and does not move after the brake is engaged; it rises 5.8 cm while sliding (W7's
# height loop is weak). Up and diagonally: spring3d-wall-traversal-up.yaml, -diagonal.yaml.
description: "spring3d: release the brake, slide the tip 0.3 m along the wall, engage, hold"
duration: 12.0           # s
time_step: 0.001         # s
plant: spring3d
vehicle: report
controller:
  type: contact
  rate: 50               # Hz
setpoints:
  force: [[0, 7.27], [1, 7.27], [2, 1.5], [7, 1.5], [8, 7.27]]   # N: press lightly while sliding
  lateral: [[0, 0], [2.5, 0], [5.5, 0.3], [12, 0.3]]   # m, the tip's target along the wall (y)
  altitude: 0            # m, the tip's height target (wall_slide on spring3d: W7, W9)
spring:
  stiffness: 1.0e5       # N/m
  damping: 60            # N s/m
friction:                # the brake: on (0.8/0.6), off from 2.5 s to 7 s (0.08/0.05), on again
  static: [[0, 0.8], [2.5, 0.8], [2.5, 0.08], [7, 0.08], [7, 0.8]]
  kinetic: [[0, 0.6], [2.5, 0.6], [2.5, 0.05], [7, 0.05], [7, 0.6]]
  stick_velocity: 0.001  # m/s
wall_slide:              # slide mode while mu_s < release_below (src/wallpush/wall_slide.hpp)
  release_below: 0.3
  kp: 1.5                # roll setpoint per m of tip error, rad/m
  kd: 1.0                # rad s/m
  max_roll: 0.03         # rad
  yaw_kp: 6.0            # N m/rad, far above r N = 0.75 N m/rad at 1.5 N
  yaw_kd: 0.8            # N m s/rad
  vertical_kp: 0.135     # rad/m: contact-pitch tilt per m of tip height error (W7)
  vertical_kd: 0.045     # rad s/m
  contact_pitch_kp: 400  # N/rad, above M C / m_e = 109 N/rad at 2.4 N (W8)
  contact_pitch_kd: 20   # N s/rad
seed: 1
output:
  rate: 100              # Hz
  plots: true
