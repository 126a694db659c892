seed: 3
estimate_offset: true
sensor: {format: canonical, rate: 1000, clock_offset: 0.004, force_noise: 0.05, outlier_fraction: 0.01, outlier_size: 20}
mocap: {rate: 250, clock_offset: -0.002, angle_noise: 0.002, rate_noise: 0.01, position_noise: 5e-4, slip_velocity_noise: 0.002}
fc: {rate: 50, clock_offset: 0, command_noise: 0.01}
