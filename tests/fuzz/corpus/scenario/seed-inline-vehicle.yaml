duration: 0.5
vehicle: {mass: 1.6, arm_length: 0.3, inertia: {roll: 0.03, contact_yaw: 0.5}, friction: {static: 0.9, kinetic: 0.5}}
controller: {type: contact, rate: 100, K: [[1, 2, 3, 4], [5, 6, 7, 8]], N: [1, 5]}
