# Wall traversal diagonally on plant spring3d: the tip
# moves 0.3 m up and to the side at 45 degrees, to (y, z) = (0.3/sqrt2, 0.3/sqrt2) =
# (0.2121, 0.2121) m, in the stick-slip steps of spring3d-wall-traversal-up.yaml (eleven
# releases of 0.25 s every 0.4 s from 2.5 s, the brake on in between). In each release roll
# pushes the vehicle along the wall (W4-W6, as sideways) and the step tilt (W10) pushes the tip
# up. A tip sliding sideways has almost no vertical friction (the cone is isotropic), so the
# vertical tilt here has no offset and a smaller gain than straight up.
# Claim (tests/spring3d Spring3dTraversal.DiagonalLandsAndHolds): the tip ends 6.7 mm from the
# target (y 0.2069, z 0.2164 m), moves 0 m after the brake is engaged for good; it lifts off 18
# times for 53 ms in all, after the brake engages on a moving tip. No disturbance.
description: "spring3d: step the tip 0.3 m diagonally up the wall by short brake releases, engage, hold"
duration: 12.0           # s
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
  max_roll: 0.03         # rad
  yaw_kp: 6.0            # N m/rad, far above r N = 0.75 N m/rad at 1.5 N
  yaw_kd: 0.8            # N m s/rad
  step_gain: 0.5         # rad/m: W10's step tilt per m of remaining tip height (on: stepping)
  step_offset: 0         # rad: sliding sideways, the tip needs no tilt to break away upwards
  max_step_tilt: 0.1     # rad
  step_tolerance: 0.002  # m
setpoints:
  force: [[0, 7.27], [1, 7.27], [2, 1.5], [7, 1.5], [8, 7.27]]   # N: press lightly while stepping
  lateral: [[0, 0], [2, 0], [2, 0.2121]]    # m, the tip's target along the wall (y)
  altitude: [[0, 0], [2, 0], [2, 0.2121]]   # m, the tip's height target (W10 while stepping)
spring:
  stiffness: 1.0e5       # N/m
  damping: 60            # N s/m
friction:                # the brake: on (0.8/0.6), released for 0.25 s every 0.4 s from 2.5 s (0.08/0.05)
  static: [[0, 0.8], [2.5, 0.8], [2.5, 0.08], [2.75, 0.08], [2.75, 0.8], [2.9, 0.8], [2.9, 0.08], [3.15, 0.08], [3.15, 0.8], [3.3, 0.8], [3.3, 0.08], [3.55, 0.08], [3.55, 0.8], [3.7, 0.8], [3.7, 0.08], [3.95, 0.08], [3.95, 0.8], [4.1, 0.8], [4.1, 0.08], [4.35, 0.08], [4.35, 0.8], [4.5, 0.8], [4.5, 0.08], [4.75, 0.08], [4.75, 0.8], [4.9, 0.8], [4.9, 0.08], [5.15, 0.08], [5.15, 0.8], [5.3, 0.8], [5.3, 0.08], [5.55, 0.08], [5.55, 0.8], [5.7, 0.8], [5.7, 0.08], [5.95, 0.08], [5.95, 0.8], [6.1, 0.8], [6.1, 0.08], [6.35, 0.08], [6.35, 0.8], [6.5, 0.8], [6.5, 0.08], [6.75, 0.08], [6.75, 0.8]]
  kinetic: [[0, 0.6], [2.5, 0.6], [2.5, 0.05], [2.75, 0.05], [2.75, 0.6], [2.9, 0.6], [2.9, 0.05], [3.15, 0.05], [3.15, 0.6], [3.3, 0.6], [3.3, 0.05], [3.55, 0.05], [3.55, 0.6], [3.7, 0.6], [3.7, 0.05], [3.95, 0.05], [3.95, 0.6], [4.1, 0.6], [4.1, 0.05], [4.35, 0.05], [4.35, 0.6], [4.5, 0.6], [4.5, 0.05], [4.75, 0.05], [4.75, 0.6], [4.9, 0.6], [4.9, 0.05], [5.15, 0.05], [5.15, 0.6], [5.3, 0.6], [5.3, 0.05], [5.55, 0.05], [5.55, 0.6], [5.7, 0.6], [5.7, 0.05], [5.95, 0.05], [5.95, 0.6], [6.1, 0.6], [6.1, 0.05], [6.35, 0.05], [6.35, 0.6], [6.5, 0.6], [6.5, 0.05], [6.75, 0.05], [6.75, 0.6]]
  stick_velocity: 0.001  # m/s
seed: 1
output:
  rate: 100              # Hz
  plots: true
