# Report fig. 10 on the spring plant (section 10.2): the same 0.2 rad contact-yaw step as
# report-step-response.yaml, noise-free, with a stiff arm and realistic friction. Claim: the
# response matches the rigid plant's (tests/sim2d: within 5 % of the step at every sample) and
# the end-effector never slips (|lateral/normal| = tan(0.2) = 0.2 < mu_s).
description: "Fig. 10 step response on the Box2D spring plant"
duration: 6.0            # s
time_step: 0.001         # s
plant: spring2d
integrator: euler        # roll, pitch and contact pitch as in the rigid plant
vehicle: report          # end_effector_mass 0.033 kg (the manipulator arm)
saturation: false
controller:
  type: contact
  rate: 50               # Hz
setpoints:
  force: 7.27            # N -> pitch 0.487 rad (eq. 11)
  contact_yaw: [[0, 0], [1, 0], [1, 0.2]]   # rad
spring:
  stiffness: 1.0e5       # N/m: 73 um at 7.27 N
  damping: 60            # N s/m
friction:
  static: 0.8            # mu_s
  kinetic: 0.6           # mu_k
  stick_velocity: 0.001  # m/s
box2d:
  velocity_iterations: 30
  position_iterations: 10
seed: 1
output:
  rate: 200              # Hz
  plots: true
