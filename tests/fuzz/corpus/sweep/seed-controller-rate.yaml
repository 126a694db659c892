# Sweep (wallpush sweep): where the contact controller loses the vehicle as its update rate
# drops from the report's 50 Hz to 10 Hz (zero-order hold, 1 ms plant step), over the force
# setpoint, under the report's disturbance (20 dBW), motors limited. 20 seeds per point; the
# boundary search bisects the force, for each rate, for the largest force at which fewer than
# 5 % of the runs diverge (rates are not bisected: 1/rate must stay a whole number of steps).
name: controller-rate
description: "Contact controller from 50 Hz down to 10 Hz: where it loses the vehicle"
scenario:
  duration: 20.0         # s
  time_step: 0.001       # s
  plant: rigid
  vehicle: report
  saturation: true
  controller: {type: contact, rate: 50}
  setpoints: {force: 8.0}
  disturbance: {power_dbw: 20}
  output: {rate: 0, plots: false}
seed: 50
seeds: 20
axes:
  - key: controller.rate          # Hz; 1/rate must be a whole number of 1 ms steps
    values: [10, 12.5, 20, 25, 40, 50]
  - key: setpoints.force          # N
    values: [2, 5, 8, 11, 14]
boundary:
  axis: setpoints.force
  metric: p_unstable
  threshold: 0.05
  tolerance: 0.25                 # N
