controller:
  type: contact
  lqr: {Q: [1, 0, 1, 0], R: [[1, 0], [0, 5]], force_range: [2, 15]}
  gains: {pitch_kp: 12.9, pitch_kd: 2.0, altitude_kp: 54, altitude_kd: 18}
  model: {mass: 1.5}
initial: {contact_yaw: 0.1, roll_rate: -0.2}
