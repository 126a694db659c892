# Wall traversal up the wall on plant spring3d: push at
# 7.27 N with the brake on, lower the force to 1.5 N, then step the tip 0.3 m up the wall by
# stick-slip (inchworm): eleven short releases of the brake (0.25 s each, every 0.4 s from
# 2.5 s to 6.75 s; mu_s 0.8 -> 0.08), the brake on in between, push at 7.27 N again and hold.
# Why steps: on the free servo hinge the thrust has no first-order authority over the contact
# pitch of a sliding tip (spring3d/README.md, "Wall traversal"), so the tip cannot
# be servoed up while it slides. With the brake on the contact controller rides the vehicle
# below the tip by the step tilt (W10: offset + gain x remaining height, clamped), so the arm
# pushes the tip up; a release lets it go and the brake stops it. The tilt shrinks with the
# remaining height, so do the steps (about 45 mm at first, 3 mm at the end).
# Claim (tests/spring3d Spring3dTraversal.UpLandsAndHolds): the tip ends 1.5 mm from 0.3 m up,
# moves 0 m after the brake is engaged for good; it lifts off 6 times for 12 ms in all (each
# time just after the brake engages on a moving tip). No disturbance: seed-independent.
description: "spring3d: step the tip 0.3 m up the wall by short brake releases, engage, hold"
duration: 12.0           # s
time_step: 0.001         # s
plant: spring3d
vehicle: report
controller:
  type: wall-slide       # the contact controller inside the wall-traversal law (W1-W10: sliding/)
  rate: 50               # Hz
  # the wall-slide gains: slide mode while mu_s(t) < release_below
  release_below: 0.3
  step_gain: 1.5         # rad/m: W10's step tilt per m of remaining tip height (on: stepping)
  step_offset: 0.06      # rad: W10's tilt at zero remaining height
  max_step_tilt: 0.2     # rad
  step_tolerance: 0.002  # m: no tilt within 2 mm of the target
setpoints:
  force: [[0, 7.27], [1, 7.27], [2, 1.5], [7, 1.5], [8, 7.27]]   # N: press lightly while stepping
  lateral: 0             # m, the tip's target along the wall (y)
  altitude: [[0, 0], [2, 0], [2, 0.3]]   # m, the tip's height target (W10 while stepping)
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
