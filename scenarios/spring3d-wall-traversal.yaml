# Wall traversal sideways on plant spring3d: the tip
# moves 0.3 m along the wall at constant height, to (y, z) = (0.3, 0) m, in stick-slip steps
# as up and diagonally (spring3d-wall-traversal-up.yaml): eighteen releases of 0.25 s every
# 0.4 s from 2.5 s, the brake on in between. In each release roll pushes the vehicle along the
# wall (W4-W6) while the contact controller rides at the angle that carries the tip's weight,
# tilted by W10 against the tip's height error; with the brake on the tip holds. W10 steps the
# height because a continuous release with W7-W8 lets the tip rise 5.8 cm, and W7 off or of the
# other sign lets it fall (spring3d/README.md).
# Claim (tests/spring3d Spring3dTraversal.SidewaysLandsAndHolds): the tip ends 4.1 mm from the
# target (y 0.2961, z 0.0013 m), moves 0 m after the brake is engaged for good; it lifts off 5
# times for 14 ms in all, after the brake engages on a moving tip. No disturbance.
description: "spring3d: step the tip 0.3 m along the wall by short brake releases, at constant height, engage, hold"
duration: 15.0         # s
time_step: 0.001         # s
plant: spring3d
vehicle: report
controller:
  type: wall-slide       # the contact controller inside the wall-traversal law (W1-W10: sliding/)
  rate: 50               # Hz
  # the wall-slide gains: slide mode while mu_s(t) < release_below
  release_below: 0.3
  kp: 3.0                # roll setpoint per m of lateral tip error, rad/m
  kd: 1.0                # rad s/m
  max_roll: 0.05         # rad: T sin(0.05) = 0.7 N along the wall
  yaw_kp: 6.0            # N m/rad, far above r N = 0.75 N m/rad at 1.5 N
  yaw_kd: 0.8            # N m s/rad
  step_gain: 2.5         # rad/m: W10's step tilt per m of tip height error (holds the height)
  step_offset: 0.01      # rad
  max_step_tilt: 0.1     # rad
  step_tolerance: 0.002  # m
setpoints:
  force: [[0, 7.27], [1, 7.27], [2, 1.5], [9.8, 1.5], [10.8, 7.27]]     # N: press lightly while stepping
  lateral: [[0, 0], [2, 0], [2, 0.3]]      # m, the tip's target along the wall (y)
  altitude: 0            # m, the tip's height target (W10 while stepping)
spring:
  stiffness: 1.0e5       # N/m
  damping: 60            # N s/m
friction:                # the brake: on (0.8/0.6), released for 0.25 s every 0.4 s from 2.5 s to 9.55 s (0.08/0.05)
  static: [[0, 0.8], [2.5, 0.8], [2.5, 0.08], [2.75, 0.08], [2.75, 0.8], [2.9, 0.8], [2.9, 0.08], [3.15, 0.08], [3.15, 0.8], [3.3, 0.8], [3.3, 0.08], [3.55, 0.08], [3.55, 0.8], [3.7, 0.8], [3.7, 0.08], [3.95, 0.08], [3.95, 0.8], [4.1, 0.8], [4.1, 0.08], [4.35, 0.08], [4.35, 0.8], [4.5, 0.8], [4.5, 0.08], [4.75, 0.08], [4.75, 0.8], [4.9, 0.8], [4.9, 0.08], [5.15, 0.08], [5.15, 0.8], [5.3, 0.8], [5.3, 0.08], [5.55, 0.08], [5.55, 0.8], [5.7, 0.8], [5.7, 0.08], [5.95, 0.08], [5.95, 0.8], [6.1, 0.8], [6.1, 0.08], [6.35, 0.08], [6.35, 0.8], [6.5, 0.8], [6.5, 0.08], [6.75, 0.08], [6.75, 0.8], [6.9, 0.8], [6.9, 0.08], [7.15, 0.08], [7.15, 0.8], [7.3, 0.8], [7.3, 0.08], [7.55, 0.08], [7.55, 0.8], [7.7, 0.8], [7.7, 0.08], [7.95, 0.08], [7.95, 0.8], [8.1, 0.8], [8.1, 0.08], [8.35, 0.08], [8.35, 0.8], [8.5, 0.8], [8.5, 0.08], [8.75, 0.08], [8.75, 0.8], [8.9, 0.8], [8.9, 0.08], [9.15, 0.08], [9.15, 0.8], [9.3, 0.8], [9.3, 0.08], [9.55, 0.08], [9.55, 0.8]]
  kinetic: [[0, 0.6], [2.5, 0.6], [2.5, 0.05], [2.75, 0.05], [2.75, 0.6], [2.9, 0.6], [2.9, 0.05], [3.15, 0.05], [3.15, 0.6], [3.3, 0.6], [3.3, 0.05], [3.55, 0.05], [3.55, 0.6], [3.7, 0.6], [3.7, 0.05], [3.95, 0.05], [3.95, 0.6], [4.1, 0.6], [4.1, 0.05], [4.35, 0.05], [4.35, 0.6], [4.5, 0.6], [4.5, 0.05], [4.75, 0.05], [4.75, 0.6], [4.9, 0.6], [4.9, 0.05], [5.15, 0.05], [5.15, 0.6], [5.3, 0.6], [5.3, 0.05], [5.55, 0.05], [5.55, 0.6], [5.7, 0.6], [5.7, 0.05], [5.95, 0.05], [5.95, 0.6], [6.1, 0.6], [6.1, 0.05], [6.35, 0.05], [6.35, 0.6], [6.5, 0.6], [6.5, 0.05], [6.75, 0.05], [6.75, 0.6], [6.9, 0.6], [6.9, 0.05], [7.15, 0.05], [7.15, 0.6], [7.3, 0.6], [7.3, 0.05], [7.55, 0.05], [7.55, 0.6], [7.7, 0.6], [7.7, 0.05], [7.95, 0.05], [7.95, 0.6], [8.1, 0.6], [8.1, 0.05], [8.35, 0.05], [8.35, 0.6], [8.5, 0.6], [8.5, 0.05], [8.75, 0.05], [8.75, 0.6], [8.9, 0.6], [8.9, 0.05], [9.15, 0.05], [9.15, 0.6], [9.3, 0.6], [9.3, 0.05], [9.55, 0.05], [9.55, 0.6]]
  stick_velocity: 0.001  # m/s
seed: 1
output:
  rate: 100              # Hz
  plots: true
