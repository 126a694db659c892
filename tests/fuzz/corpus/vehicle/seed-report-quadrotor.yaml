# The report's quadrotor (section 3) written out as a vehicle file: every key with its unit.
# Equal to the built-in vehicle `report`. Use as `vehicle: report-quadrotor.yaml` in a scenario
# (looked up beside the scenario and in its vehicles/ folder) or `wallpush design --vehicle FILE`.
name: report-quadrotor
description: "Custom quadrotor with a 0.5 m manipulator arm (BSc report, May 2016)"
mass: 1.4                     # kg, total including the manipulator
arm_mass: 0.2                 # kg, one rotor arm with motor and leg
arm_length: 0.335             # m, centre to rotor axis
contact_distance: 0.5         # m, r: centre of mass to contact point
max_motor_thrust: 8.5         # N per motor (8 inch propellers)
yaw_moment_coefficient: 0.016 # m, rotor drag torque per newton of thrust (assumed: not in the report)
end_effector_mass: 0.033      # kg, the manipulator arm (spring plant's end-effector body)
# inertia:                    # kg m^2; omitted entries come from the section 3 formulas
#   roll: 0.028056
#   pitch: 0.028056
#   yaw: 0.056113
#   contact_yaw: 0.40611      # I_psi + m r^2
#   contact_pitch: 0.37806    # I_theta + m r^2
# friction:                   # end-effector on the wall, written by `wallpush fit --write-vehicle`
#   static: 0.8
#   kinetic: 0.6
