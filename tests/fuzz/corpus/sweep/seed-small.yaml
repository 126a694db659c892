name: small
scenario:
  duration: 1.0
  saturation: true
  disturbance: {power_dbw: 20}
  output: {rate: 0}
seed: 3
seeds: 5
axes:
  - {key: setpoints.force, from: 24, to: 34, steps: 4}
  - {key: controller.rate, values: [50, 25]}
boundary: {axis: setpoints.force, metric: p_saturated, threshold: 0.5, tolerance: 0.5}
