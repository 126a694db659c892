name: full
mass: 1.4
arm_mass: 0.2
arm_length: 0.335
contact_distance: 0.5
max_motor_thrust: 8.5
yaw_moment_coefficient: 0.016
end_effector_mass: 0.033
inertia: {roll: 0.028, pitch: 0.028, yaw: 0.056, contact_yaw: 0.406, contact_pitch: 0.378}
friction: {static: 0.8, kinetic: 0.6}
