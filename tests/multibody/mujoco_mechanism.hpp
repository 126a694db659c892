// tests/multibody/mujoco_mechanism.hpp: an independent MuJoCo (2.2) reference of the wall-push
// mechanism, for checking the project's exact multibody plant against it.
//
// The mechanism (SI units throughout: m, kg, s, rad, N, N m). World frame W: origin at the contact
// point on the wall, x into the wall, z up, gravity (0, 0, -9.81) m/s^2. Generalized coordinates
// q = [Psi, Theta, rho, s] (rad):
//   - a massless rigid arm turns about the contact point, R_arm = Rz(Psi) Ry(Theta) Rx(rho);
//   - the vehicle's centre of mass is at p = R_arm (-r, 0, 0) (Theta > 0: above the contact);
//   - the vehicle hangs on the arm's end through the pitch servo, a hinge about the arm's y axis
//     at the centre of mass: vehicle orientation R = Rz(Psi) Ry(Theta) Rx(rho) Ry(s);
//   - vehicle: mass m, principal inertias (I_roll, I_pitch, I_yaw) about its centre of mass along
//     its body x, y, z.
// Inputs held over one step: thrust T (N) along body z at the centre of mass, torques tau (N m)
// about the body axes (site actuators, so their directions follow the body through RK4's stages),
// and a disturbance of generalized accelerations w (rad/s^2): at every RK4 stage the passive-force
// callback (mjcb_passive, set by the constructor: one mechanism at a time) adds M(q_stage) w, so w
// accelerates each coordinate by exactly w, as the plant's eq. M8 (a qfrc_applied = M(q_0) w held
// over the step would differ by O(h q' dM/dq w) per step, which the closed loop amplifies).
// Integrator: MuJoCo's RK4, step h.
//
// Modelling choices (see the .cpp for details):
//   - Massless arm: MuJoCo 2.2 refuses a zero-mass body with joints ("mass and inertia of moving
//     bodies must be larger than mjMINVAL"), even with a massive child. So the arm has no body at
//     all: the vehicle is one body, origin at its centre of mass, at (-r, 0, 0) at q = 0, with four
//     hinges in this order: Psi about z, Theta about y, rho about x, all three anchored at the
//     contact point ((r, 0, 0) in the body frame), then s about y at the centre of mass. MuJoCo
//     applies the hinges of one body in order in the body's moving frame (xquat = xquat * q_hinge,
//     position corrected for the anchor), so the pose is Rz(Psi) Ry(Theta) Rx(rho) Trans(-r,0,0)
//     Ry(s): p = R_arm (-r, 0, 0), R = R_arm Ry(s). Exact: no small mass or inertia is added.
//   - I_yaw: the project's formulas give I_yaw = I_roll + I_pitch exactly, which MuJoCo's
//     "A + B >= C" check may refuse by rounding, so the model always uses I_yaw - 1e-12 kg m^2
//     (no balanceinertia). Measured effect over 4 s (m = 1.4 kg, I = 0.0259/0.0259/0.0518,
//     h = 1 ms): about 1e-10 rad near the static balance, 5e-9 rad on an uncontrolled tumbling
//     run; far below 1e-6 rad.
//   - wall_force(): on a scratch copy of the data (the integration state is untouched): the
//     given ctrl, qfrc_applied = 0, mj_forward, mj_rnePostConstraint, then mj_objectAcceleration
//     of the vehicle body, whose linear part is a_com - g (MuJoCo's cacc carries -g from the
//     world body, like an accelerometer); the force on the wall is T z_body - m (a_com - g)
//     = T z_body + m g - m a_com.
#pragma once

#include <array>

struct mjModel_;
struct mjData_;

namespace wallpush::test {

/// The mechanism's parameters: mass (kg), arm length r (m), principal inertias (kg m^2), step h (s).
struct MechanismParams {
  double mass, r, I_roll, I_pitch, I_yaw, h;  // kg, m, kg m^2, kg m^2, kg m^2, s
};

/// The MuJoCo model and its data: one RK4 integration of the mechanism, state q, qdot.
class MujocoMechanism {
 public:
  /// Builds the MJCF in code and loads it; throws std::runtime_error with MuJoCo's message on failure.
  explicit MujocoMechanism(const MechanismParams& p);
  /// Frees the model and the data.
  ~MujocoMechanism();
  MujocoMechanism(const MujocoMechanism&) = delete;
  MujocoMechanism& operator=(const MujocoMechanism&) = delete;

  /// Sets q (rad) and qdot (rad/s), zeroes the held disturbance, then mj_forward; time unchanged.
  void set_state(const std::array<double, 4>& q, const std::array<double, 4>& qdot);
  /// One RK4 step of h (s) with thrust (N), body torques (N m) and disturbance w (rad/s^2) held.
  void step(double thrust, const std::array<double, 3>& tau_body, const std::array<double, 4>& w);

  /// Generalized coordinates [Psi, Theta, rho, s], rad.
  std::array<double, 4> q() const;
  /// Generalized velocities [Psi', Theta', rho', s'], rad/s.
  std::array<double, 4> qdot() const;
  /// Simulated time, s (0 at construction, + h per step).
  double time() const;
  /// Vehicle centre of mass position in W, m (= R_arm (-r, 0, 0)).
  std::array<double, 3> com_position() const;
  /// Vehicle orientation (body to W), row-major 3x3 (= Rz(Psi) Ry(Theta) Rx(rho) Ry(s)).
  std::array<double, 9> orientation() const;
  /// Vehicle ZYX Euler angles (roll, pitch, yaw), rad, with R = Rz(yaw) Ry(pitch) Rx(roll).
  std::array<double, 3> zyx_euler() const;
  /// Vehicle angular velocity in its body frame, rad/s.
  std::array<double, 3> body_angular_velocity() const;
  /// Force the vehicle exerts on the wall, N in W, at the current state under thrust (N) and body
  /// torques (N m) without the disturbance: thrust + gravity - m a_com. Leaves the state untouched.
  std::array<double, 3> wall_force(double thrust, const std::array<double, 3>& tau_body) const;

 private:
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;        // the integration state
  mjData_* scratch_ = nullptr;  // for wall_force()
  int vehicle_ = -1;            // body id of the vehicle
  double mass_ = 0.0;           // kg
};

}  // namespace wallpush::test
