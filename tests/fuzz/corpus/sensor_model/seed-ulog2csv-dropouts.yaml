seed: 9
fc:
  format: ulog2csv
  rate: 500
  clock_offset: -10
  command_noise: 0.001
  thrust_scale: 30
  torque_scale: [0.8, 0.8, 0.4]
  jitter: 0.5
  late_fraction: 0.1
  dropouts: {every: 0.3, min: 0.1, max: 0.15}
