sensor: {format: ati_demo, rate: 500, clock_offset: -0.2, force_noise: 0.1, outlier_fraction: 0.05, outlier_size: 5}
