plant: spring2d
spring: {stiffness: 200000, damping: 50, bending_stiffness: 3}
friction: {static: [[0, 0.8], [2, 0.1]], kinetic: 0.05, stick_velocity: 0.002}
box2d: {velocity_iterations: 20, position_iterations: 5}
controller: {type: wall-slide, release_below: 0.3, kp: 1.5, max_roll: 0.03}
