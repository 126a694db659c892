# Sweep (wallpush sweep): the slip limit on the 3-D contact plant: force
# setpoint 2 to 20 N against the static friction coefficient 0.02 to 0.5 (kinetic 0.01, below
# every mu_s), under the report's disturbance (20 dBW), 20 seeds per point. As
# slip-limit-force-friction.yaml (sim2d: seen from above, the tip slips only sideways), but the
# tip slips in any direction of the wall plane: the maps carry the lateral (B4) and vertical (B5)
# static bounds (study/wallpush/study/bounds.hpp) and, on map_p_slip.png, an arrow per point
# along the mean direction of its first slips (points.csv: mean_first_slip_direction and
# first_slips_down / _sideways / _up). The boundary search bisects mu_s, for each force, for the
# smallest mu_s at which the slip probability is 5 % or less. 3600 runs (the map and its reading:
# docs/results.md); tests/study SlipStudy runs it reduced.
name: spring3d-slip-limit
description: "Force setpoint against static friction on spring3d: where and which way the tip first slips"
scenario:
  duration: 10.0         # s
  time_step: 0.001       # s
  plant: spring3d
  vehicle: report
  saturation: true
  controller: {type: contact, rate: 50}
  setpoints: {force: 8.0, contact_yaw: 0.0}   # N, rad
  disturbance: {power_dbw: 20}
  friction: {static: 0.8, kinetic: 0.01}
  output: {rate: 50, plots: false}
seed: 103
seeds: 20
axes:
  - key: setpoints.force          # N
    from: 2
    to: 20
    steps: 10
  - key: friction.static          # mu_s (kinetic stays 0.01, below every mu_s here)
    from: 0.02
    to: 0.5
    steps: 9
boundary:
  axis: friction.static
  metric: p_slip
  threshold: 0.05
  tolerance: 0.005                # mu_s
