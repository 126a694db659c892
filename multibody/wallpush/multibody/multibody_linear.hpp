// wallpush/multibody/multibody_linear.hpp: the exact multibody dynamics linearised at the
// pushing equilibrium, for the contact-yaw LQR design on the exact model (`controller.lqr.model:
// multibody`, `wallpush design --model multibody`).
//
// Equilibrium at design pitch theta_bar (eqs. 11-13): Psi = Theta = rho = 0, s = theta_bar, all
// rates zero, T = m g / cos(theta_bar), torques zero. Jacobians by automatic differentiation
// (Ceres jets through multibody_derivative, eqs. M1-M8, and euler_zyx, M10-M11):
//   (L1) x' = A8 dx + B8 du,  x = [Psi, Psi', Theta, Theta', rho, rho', s, s'],  u = [T, tau_x, tau_y, tau_z]
// The mechanism is symmetric about the x-z plane, so the lateral part x_l = [Psi, Psi', rho, rho']
// with inputs [tau_x, tau_z] decouples from the longitudinal one at first order. In the
// design's measured coordinates z = [Psi, Psi', phi, phi'] (phi the Euler roll, M10-M11),
//   (L2) z = C x_l,  C = d z / d x_l  (at the equilibrium: phi = rho / cos(theta_bar), phi' = rho' / cos(theta_bar))
//   (L3) A = C A_l C^-1,  B = C B_l        (the eq. 17 form: A 4x4, B 4x2, inputs [tau_phi, tau_psi])
// The whole loop, closed by the torque-form contact law (contact_law.hpp: eq. 19's K on the
// lateral part, eq. 27's pitch PD, the altitude PD with the thrust feed-forward), continuous
// time (no zero-order hold), with setpoints theta_sp = theta_bar, Psi_sp = 0, z_sp = 0:
//   (L4) A_cl = d/dx f(x, law(y(x))),  y(x) = [Psi, Psi', phi, phi', theta, theta' (M10, M11),
//        z, z' (M2, M5)] (multibody_law_inputs, as the plant's measure);  its lateral block [Psi, Psi', rho, rho'] is similar to (L3)'s A - B K,
//        its longitudinal block [Theta, Theta', s, s'] holds the contact-pitch modes.
#pragma once

#include <Eigen/Core>

#include "wallpush/contact_law.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush::multibody {

/// (L1) and the measured-coordinate map of (L2).
struct MultibodyLinearisation {
  Eigen::Matrix<double, 8, 8> A;  ///< d x' / d x
  Eigen::Matrix<double, 8, 4> B;  ///< d x' / d u, u = [T, tau_x, tau_y, tau_z]
  Eigen::Matrix4d C;              ///< (L2): d [Psi, Psi', phi, phi'] / d [Psi, Psi', rho, rho']
};

/// (L1), (L2) at design pitch theta_bar (rad) for the vehicle.
MultibodyLinearisation linearise_multibody(const VehicleParams& v, double theta_bar);

/// (L3): the contact-yaw model of the exact dynamics in the design's coordinates.
void exact_contact_yaw_model(const VehicleParams& v, double theta_bar, Eigen::Matrix4d* A,
                             Eigen::Matrix<double, 4, 2>* B);

/// (L4) at design pitch theta_bar (rad), the law's vehicle model as the plant's.
Eigen::Matrix<double, 8, 8> multibody_closed_loop(const VehicleParams& v, const ContactLaw& law, double theta_bar);

}  // namespace wallpush::multibody
