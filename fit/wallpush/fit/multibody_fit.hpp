// wallpush/fit/multibody_fit.hpp: the body's principal inertias I = (I_roll, I_pitch, I_yaw) of
// the exact multibody model (multibody/wallpush/multibody/multibody_model.hpp, eqs. M1-M11) from
// a closed-loop lab log (`wallpush fit --model multibody`): the instrumental-variable GMM of the
// report's model (inertia_fit.hpp, gmm.hpp) on Kane's equations, evaluated on ceres::Jet.
//
// Coordinates: q = [Psi, Theta, rho, s] per sample from the logged contact yaw, contact pitch and
// Euler roll and pitch by the closed-form inverse (C1)-(C3) of multibody_coordinates.hpp.
//
// Kane's equations (M7), M(q, I) q'' = f(q, q', u, I), are linear in I:
//   (K1) M(q, I) = m Jv^T Jv + sum_j I_j b^(j) b^(j)T   (b^(j)_i: body-axis j component of the
//        joint axis a_i, M3; Jv_1 = a_1 x p, Jv_2 = a_2 x p, Jv_3 = Jv_4 = 0, M5)
//   (K2) f(q, q', u, I) = M(q, I) q''(q, q', u, I),  q'' = multibody_accelerations (M7),
// f evaluated on Jet<double, 3> in I: f is linear in I, so its value and derivatives at the
// starting inertias give f = f_0 + sum_j I_j f_j exactly. Per sample i, with the kernel c_j of
// inertia_fit.hpp (half-width m), q^_i = sum_j c_j q_{i+j}, q^'_i = sum_j c_j (q_{i+j+1} -
// q_{i+j-1}) / 2h and the raw second difference a_i = (q_{i+1} - 2 q_i + q_{i-1}) / h^2:
//   (K3) e_i(I) = M(q^_i, I) a_i - (w_- f_{i-1} + w_+ f_i),   f_i = f(q^_i, q^'_i, u_i, I)   (N m)
//   (K4) E(k) = sum_j c_j e_{k+j}(I)   per coordinate: the residual, linear in I.
// (w_-, w_+) the hold weights of the log's discretisation (inertia_fit.hpp D1, D2: (1, 0) for
// explicit Euler; (1/2, 1/2) for a continuous plant, the default). With M constant, (K4) is
// I D2[q] - F[f] of inertia_fit.hpp (D2[q] = F[q''] exactly). The approximation (K3) makes: the slowly varying
// configuration factors M and f are evaluated at the smoothed q^, q^' instead of q, q': off by
// about sigma_w^2 q'' / 2 in angle (sigma_w = 18 ms, the kernel's standard deviation at its 50 ms
// half-width: 1e-3 rad at 6 rad/s^2) and sigma_w^2 q''' / 2 in rate. Their noise is nearly
// uncorrelated with the raw second difference they multiply: E[n^_i (n_{i+1} - 2 n_i + n_{i-1})]
// is sigma^2 (c_1 - 2 c_0 + c_{-1}), 4e-5 of the -2 sigma^2 that raw angles would give (raw
// angles would bias e by about 2 dM/dq sigma^2 / h^2: 8 rad/s^2 times dM/dq for 2 mrad of noise
// at 1 kHz).
// Instruments. (K4)'s innovations, the raw second differences and the disturbance they carry,
// and the commands lie in k-m-1..k+m+1. With L = 2(m + 1) + 1 (inertia_fit.hpp's lag) and
//   f~_i = f(q^_{i-m-1}, q^'_{i-m-1}, u_i; I)   (the configuration m + 1 samples earlier, so
//                                               that f~_i reads raw angles up to i only),
//   (K5) z(k) = [F[f~_b](k - L), F[q_b](k - L)],  b = Psi, Theta, rho, s
// read samples up to k - m - 3 only. (The configuration factors of (K4) reach back to k - 2m - 2,
// but only through M(q^) and f(q^, q^'), smooth in the raw samples they share with z, weighted by
// the kernel's tails.) The moments, every instrument for every coordinate c,
//   (K6) mbar = sum_k z(k) E_c(k)   (32 moments, linear in I),
// and the two-step GMM of inertia_fit.hpp (the block covariance S, Ceres' covariance as the GMM
// covariance). f~ depends on I: the two-step GMM is repeated with the instruments at the last
// estimate until it moves by less than 1e-5 (relative), so the result does not depend on the
// starting inertias. With fewer than 64 blocks (S needs about twice as many blocks as moments)
// the fit drops the lagged coordinates (16 moments), below 32 blocks it keeps each coordinate's
// own F[f~_c](k - L) (4 moments; below 8 blocks nothing is fitted), and says so. The standard
// deviation reported is the larger of Ceres' and the block jackknife's that re-runs the two
// steps without each block (gmm.hpp J1-J2): with 32 moments the two-step covariance is
// optimistic (the weight's noise moves the estimate). Command scales are held at their fixed values (u = s u_log).
// Model adequacy (gmm.hpp): Hansen's J of (K6): 32 moments, 3 inertias, 29 degrees of freedom.
#pragma once

#include <array>

#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/multibody/multibody_model.hpp"

namespace wallpush::fit {

/// (K1), (K2) at one state as affine functions of the principal inertias: M(q, I) qdd and
/// f(q, q', u, I), each piece[0] + sum_j I_j piece[1 + j] (j: roll, pitch, yaw), N m per
/// coordinate [Psi, Theta, rho, s]. x: the multibody state (MultibodyIndex order, rad, rad/s),
/// qdd in rad/s^2, thrust in N, torques in N m; c's inertias are the expansion point (> 0).
struct KaneTerms {
  std::array<std::array<double, 4>, 4> inertial{};  ///< M(q, I) qdd: [piece][coordinate]
  std::array<std::array<double, 4>, 4> applied{};   ///< f(q, q', u, I): [piece][coordinate]
};
KaneTerms kane_terms(const std::array<double, multibody::kMultibodyStateSize>& x, const std::array<double, 4>& qdd,
                     double thrust, double tau_x, double tau_y, double tau_z,
                     const multibody::MultibodyCoefficients<double>& c);

/// Fits the body's principal inertias of the exact model to the log (params.model must be
/// FitModel::multibody; the command scales are held at their values).
InertiaFitResult fit_multibody_inertias(const logs::Log& log, const VehicleParams& vehicle, const FitParameters& params,
                                        const InertiaFitOptions& options = {});

/// The acceleration plot's columns for the exact model: t, then the measured D2[q_c] and the
/// predicted F[q''_c] (multibody_accelerations with the given inertias and scales) of
/// contact_yaw, contact_pitch, arm_roll and servo_angle, rad/s^2.
AccelerationTrace multibody_acceleration_trace(const logs::Log& log, const VehicleParams& vehicle,
                                               const std::array<double, kParamCount>& values,
                                               const InertiaFitOptions& options, std::size_t max_rows);

}  // namespace wallpush::fit
