// wallpush/contact_law.hpp: the torque-form contact law (report section 5, fig. 9), written
// once on a generic scalar T and evaluated by ContactController (double) and by the lock-step
// kernel (its lanes). Plain data only (no Eigen), so the kernel's translation unit can use it.
//
//   eq. 19:  [tau_phi, tau_psi]^T = N [Psi_sp, Psi_sp]^T - K [Psi, Psi', phi, phi']^T
//   eq. 11:  theta_sp = arctan(F_sp / (m g))            (given: the caller evaluates it)
//   eq. 27:  tau_theta = kp_theta (theta_sp - theta) - kd_theta theta'
//   sec. 5.2: T = (m g + kp_z (z_sp - z) - kd_z z') / max(C_theta C_phi, 0.1)
// (m g of the controller's own vehicle model; the 0.1 floor, a tilt of 84 deg, keeps the
// feed-forward finite where the vehicle cannot hold its altitude anyway.) Each sum is formed in
// the order written, so every path gives the same bits.
#pragma once

#include "wallpush/fast_math.hpp"
#include "wallpush/types.hpp"

namespace wallpush {

/// The contact law's constants, SI units.
struct ContactLaw {
  double K[2][4];       ///< eq. 19: rows tau_phi, tau_psi; N m/rad, N m s/rad
  double N[2][2];       ///< eq. 25 setpoint scaling, N m/rad
  double pitch_kp;      ///< eq. 27, N m/rad
  double pitch_kd;      ///< eq. 27, N m s/rad
  double altitude_kp;   ///< N/m
  double altitude_kd;   ///< N s/m
  double model_weight;  ///< m g of the controller's vehicle model, N
};

/// Smallest C_theta C_phi of the thrust feed-forward.
inline constexpr double kMinTiltCosine = 0.1;

/// The contact law at one update: measured Psi, Psi', phi, phi', theta, theta' (rad, rad/s),
/// the centre of mass height z and its rate (m, m/s), and the setpoints theta_sp (eq. 11, rad),
/// Psi_sp (rad), z_sp (m).
template <class T>
[[gnu::always_inline]] inline CommandOf<T> contact_law(const ContactLaw& g, const T& psi, const T& dpsi, const T& phi,
                                                       const T& dphi, const T& theta, const T& dtheta, const T& z,
                                                       const T& vz, const T& theta_sp, const T& yaw_sp,
                                                       const T& alt_sp) {
  const T cos_tilt = model_cos(theta) * model_cos(phi);
  const T tilt = cos_tilt < T(kMinTiltCosine) ? T(kMinTiltCosine) : cos_tilt;
  CommandOf<T> c;
  c.thrust = (T(g.model_weight) + T(g.altitude_kp) * (alt_sp - z) - T(g.altitude_kd) * vz) / tilt;
  const T n0 = T(g.N[0][0]) * yaw_sp + T(g.N[0][1]) * yaw_sp, n1 = T(g.N[1][0]) * yaw_sp + T(g.N[1][1]) * yaw_sp;
  c.torque_roll = n0 - (T(g.K[0][0]) * psi + T(g.K[0][1]) * dpsi + T(g.K[0][2]) * phi + T(g.K[0][3]) * dphi);
  c.torque_yaw = n1 - (T(g.K[1][0]) * psi + T(g.K[1][1]) * dpsi + T(g.K[1][2]) * phi + T(g.K[1][3]) * dphi);
  c.torque_pitch = T(g.pitch_kp) * (theta_sp - theta) - T(g.pitch_kd) * dtheta;
  return c;
}

}  // namespace wallpush
