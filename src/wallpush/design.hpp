// wallpush/design.hpp: the contact-yaw LQR design of section 4.2 / 5.1.
//
// Operating point (eq. 11-13): theta_bar = (arctan(F_lo/(m g)) + arctan(F_hi/(m g))) / 2,
//   T = m g / cos(theta_bar), phi = 0, tau_theta = 0.
// Linearising eqs. 8 and 15 there (sin phi ~ phi, cos phi ~ 1, the tau_theta term dropped):
//   x = [Psi, Psi', phi, phi'],  u = [tau_phi, tau_psi]
//   A = [0 1 0 0; 0 0 T r/I_Psi 0; 0 0 0 1; 0 0 0 0]                         (eq. 17)
//   B = [0 0; -sin(theta_bar)/I_Psi cos(theta_bar)/I_Psi; 0 0; 1/I_phi 0]     (eq. 17, 21)
// (eq. 20 prints A(1,1) = 1 by mistake; eq. 17 is right, see report-notes.)
// K = lqr(A, B, Q, R) (eq. 24); N = diag(K11, K21) (eq. 25): with Psi a pure integrator
// (first column of A zero) the equilibrium at Psi = Psi_sp has u = 0 and phi = 0, so
// N [Psi_sp, Psi_sp]^T = K [Psi_sp, 0, 0, 0]^T.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "wallpush/lqr.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush {

/// Inputs of the design: the vehicle, the force range and the cost, or given A and B.
struct DesignInputs {
  double force_lo = 2.0;   ///< N (report: 2)
  double force_hi = 15.0;  ///< N (report: 15)
  Eigen::Matrix4d Q = Eigen::Vector4d(1, 0, 1, 0).asDiagonal();  ///< eq. 22
  Eigen::Matrix2d R = Eigen::Vector2d(1, 5).asDiagonal();        ///< eq. 23
  std::optional<Eigen::Matrix4d> A;              ///< given A (e.g. the report's eq. 17), else derived
  std::optional<Eigen::Matrix<double, 4, 2>> B;  ///< given B (eq. 21), else derived
  /// The model A and B are derived from: "report" (eq. 17) or a registered plant's name whose
  /// module linearises itself (design_model_names(), e.g. "multibody": the exact dynamics).
  std::string model = "report";
};

/// Result of the contact-yaw design; `status` from the Riccati solver.
struct ContactYawDesign {
  double theta_bar = 0;  ///< linearisation pitch, rad
  double thrust = 0;     ///< T at theta_bar, N
  Eigen::Matrix4d A;
  Eigen::Matrix<double, 4, 2> B;
  Eigen::Matrix4d Q;
  Eigen::Matrix2d R;
  Eigen::Matrix<double, 2, 4> K;  ///< eq. 24
  Eigen::Matrix2d N;              ///< eq. 25
  Eigen::VectorXcd closed_loop_poles;
  double riccati_residual = 0;
  std::string model_source;  ///< "derived from the vehicle" or "given A and B"
  RiccatiStatus status = RiccatiStatus::bad_input;
  std::string message;  ///< non-empty on failure
  bool ok() const { return status == RiccatiStatus::ok; }
};

/// The linearised (A, B) of eq. 17 for the vehicle at theta_bar.
void contact_yaw_model(const VehicleParams& v, double theta_bar, Eigen::Matrix4d* A,
                       Eigen::Matrix<double, 4, 2>* B);

/// Eq. 12's theta_bar for a force range, rad.
double design_pitch(const VehicleParams& v, double force_lo, double force_hi);

/// Runs the design. Never throws; check ok() (an unknown `model` is status bad_input).
ContactYawDesign design_contact_yaw(const VehicleParams& v, const DesignInputs& in);

}  // namespace wallpush
