# Section 10.1's wall traversal, first step: push at 7.27 N with the brake on (high friction),
# release it (low friction) and press lightly (1.5 N), slide 0.3 m along the wall, engage it,
# push at 7.27 N again and hold. The brake is the friction schedule (the end-effector's
# coefficients in time), planned like the force and lateral setpoints; the wall-slide
# controller (sliding/wallpush/sliding/wall_slide.hpp) reads the same mu_s schedule: brake on, the
# contact controller unchanged; released, roll pushes the vehicle along the wall while the yaw
# torque holds contact yaw (the sliding tip no longer lets roll turn the vehicle). The force is
# lowered while sliding because the sliding arm's yaw torque r N grows with it and the rotors'
# yaw authority is small (about 0.27 N m). Claim (seed 1): the tip ends within 1 cm of 0.3 m
# and does not move after the brake is engaged at 7 s.
description: "Release the brake, slide 0.3 m along the wall, engage, hold"
duration: 12.0           # s
time_step: 0.001         # s
plant: spring2d
vehicle: report
controller:
  type: wall-slide       # the contact controller inside the wall-traversal law (W1-W10: sliding/)
  rate: 50               # Hz
  # the wall-slide gains: slide mode while mu_s(t) < release_below
  release_below: 0.3
  kp: 1.5                # roll setpoint per m of tip error, rad/m
  kd: 1.0                # rad s/m
  max_roll: 0.03         # rad
  yaw_kp: 6.0            # N m/rad, far above r N = 0.75 N m/rad at 1.5 N
  yaw_kd: 0.8            # N m s/rad
setpoints:
  force: [[0, 7.27], [1, 7.27], [2, 1.5], [7, 1.5], [8, 7.27]]   # N: press lightly while sliding
  lateral: [[0, 0], [2, 0], [5, 0.3], [12, 0.3]]   # m, end-effector target along the wall
spring:
  stiffness: 1.0e5       # N/m
  damping: 60            # N s/m
friction:                # the brake: on (0.8/0.6), off from 2 s to 7 s (0.08/0.05), on again
  static: [[0, 0.8], [2, 0.8], [2, 0.08], [7, 0.08], [7, 0.8]]
  kinetic: [[0, 0.6], [2, 0.6], [2, 0.05], [7, 0.05], [7, 0.6]]
  stick_velocity: 0.001  # m/s
seed: 1
output:
  rate: 100              # Hz
