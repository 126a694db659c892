mocap: {format: motive, rate: 100, clock_offset: 0, angle_noise: 0.001, position_noise: 1e-4, rigid_body: drone, contact_point: [0.5, 1.0, -0.2], contact_distance: 0.45}
