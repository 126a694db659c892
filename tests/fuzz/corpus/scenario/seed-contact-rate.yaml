time_step: 0.0005
integrator: rk4
controller: {type: contact-rate, rate: 50, inner_rate: 500, rate_loop: {roll_rate: 1, yaw_rate: 2, pitch_rate: 2}}
disturbance: {density: 0.01, axes: [roll, pitch]}
output: {rate: 50, plots: false}
seed: 7
divergence_angle: 0.8
