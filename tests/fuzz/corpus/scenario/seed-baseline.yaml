controller: {type: baseline, baseline: {position_kp: 2, yaw_kd: 0.2}}
setpoints: {force: [[0, 2], [1, 2], [1, 5]], lateral: 0.2, altitude: 0.1}
disturbance: {sigma: 0.3}
