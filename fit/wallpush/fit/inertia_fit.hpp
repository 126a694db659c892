// wallpush/fit/inertia_fit.hpp: the inertias (and optional command scale factors) of the
// report's rigid model from a closed-loop lab log: an instrumental-variable (GMM) fit on
// Ceres, the model evaluated with automatic differentiation.
//
// Model (rigid_model.hpp, the simulator's own equations, evaluated on ceres::Jet):
//   eq. 8 :  I_Psi   Psi''   = -S_theta tau_phi + C_theta S_phi tau_theta + C_theta C_phi tau_psi + S_phi T r
//   eq. 15:  I_phi   phi''   = tau_phi
//   pitch :  I_theta theta'' = tau_theta
//   eq. 18:  I_Theta Theta'' = r C_Theta (C_phi C_theta T - m g)
// with T = s_T T_log, tau_i = s_i tau_i,log (scale factors, 1 when the log is in N and N m).
// Write each as I_a y_a'' = g_a(s), g_a the right-hand side (linear in the scales s: the Jet
// derivatives of rigid_accelerations with unit inertias give g_a = G_a0 + sum_j s_j G_aj exactly).
//
// Discretisation (how the logged angles y_i came from the accelerations a_i = y''(t_i), h the
// log's period; InertiaFitOptions::discretisation, default zoh: a real vehicle's; a log of the
// simulator at its default integrator: euler must say euler):
//   (D0) d2_i = (y_{i+1} - 2 y_i + y_{i-1}) / h^2
//   (D1) euler: d2_i = a_{i-1}                  (explicit Euler, x+ = x + h f(x): the simulator's
//                                                plants at integrator: euler, logged every step)
//   (D2) zoh:   d2_i = (a_{i-1} + a_i) / 2      (a continuous plant with each sample's
//                                                acceleration held over [t_i, t_i+1]: a real
//                                                vehicle; the simulator at integrator: rk4, nearly)
// The right-hand-side filter takes the same weights, so that D2[y] = F[y''] exactly. The wrong
// one is off by half a sample, F[g] against F[g'] h / 2, which the lagged instruments do not
// average out: on the identification scenario without noise or disturbance the zoh filter on an
// Euler log gives roll -1.28 %, pitch -0.34 %, contact yaw -0.17 %, contact pitch -1.18 % (the
// euler filter: all within 0.005 %), and the euler filter on an rk4 log +1.33, +0.34, +0.32,
// +1.17 % (tests/fit/test_inertia_fit.cpp measures both).
//
// Residual of axis a at sample k (F: a raised-cosine smoother of half-width m with the hold
// weights of D1/D2, D2 the second difference smoothed by the same kernel; both non-causal over
// k-m-1..k+m+1):
//   e_a(k) = I_a D2[y_a](k) - F[g_a(s)](k)
// Plain least squares on e (filtering both sides) is biased in closed loop: F[g] contains the
// commands of k..k+m, which react to the disturbance that is also inside D2[y] (tests/fit shows
// the bias). Instruments that are predetermined w.r.t. that window are uncorrelated with it:
//   z_a(k) = [F[g_a(s0)](k - L), F[G_aj](k - L) for each free scale j],  L = 2(m + 1) + 1
// (twice the filters' reach m + 1, plus one, i.e. 2m + 3: F[.](k - L) reads samples up to
// k-m-3, so they end before sample k-m-1). Moment conditions and GMM objective:
//   mbar = sum_k z_a(k) e_a(k)   (stacked over axes),   min  mbar^T S^-1 mbar
// S = sum_b (m_b - mean)(m_b - mean)^T over blocks b of `block` seconds (HAC: e is correlated
// over the filter width): two steps, S from the first step's estimate. The Ceres residual is
// U mbar with U^T U = S^-1, so Ceres' covariance (J^T J)^+ is the GMM covariance
// (D^T S^-1 D)^-1. It is computed rank-revealing (DENSE_SVD with a null-space tolerance).
//
// Force equation (only when thrust_scale is free): per sample,
//   r_k = (F_n,meas - F_n,model) / sigma_F,  F_n,model = rigid_wall_force(...)[x] with the
//   model's accelerations, under a Huber loss (sensor spikes).
//
// Model adequacy (gmm.hpp): Hansen's J test on the moments above augmented, per axis a, by the
// lagged angles of all four axes as instruments, z_a(k) += [F[y_b](k - L)]_b: 20 moments, 4
// inertias, 16 degrees of freedom (with the scales fixed). The estimates are those of the
// moments above; the test only judges them: a model that misses dynamics leaves residuals that
// the past angles predict. The exact model's fit (multibody_fit.hpp) uses the same machinery.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "wallpush/logs/log.hpp"
#include "wallpush/fit/parameters.hpp"
#include "wallpush/vehicle.hpp"

namespace wallpush::fit {

/// One parameter's result.
struct ParamEstimate {
  double value = 0;          ///< estimate (or the fixed value), SI
  double std = 0;            ///< standard deviation (0 when fixed or unknown)
  double lo = 0, hi = 0;     ///< 95 % interval
  double dof = 0;            ///< effective degrees of freedom of std (gmm.hpp T2; 0: the interval is -+ 1.96 std)
  bool fixed = false;        ///< not fitted
  bool estimated = false;    ///< the fit produced it
  bool identifiable = true;  ///< the log determines it
  bool lower_bound = false;  ///< only a lower bound is known (mu_static without slip)
  std::string note;          ///< why not identifiable, or how it was obtained
};

/// Hansen's J test of the fit's model (gmm.hpp): does every moment condition of an augmented
/// instrument set hold?
struct SpecificationTest {
  bool computed = false;      ///< false when there are no overidentifying restrictions
  std::string instruments;    ///< the augmented set, in words
  int moments = 0;            ///< q
  int parameters = 0;         ///< free parameters in the moments (rank), p
  int df = 0;                 ///< q - p
  int blocks = 0;             ///< G, the blocks of the moment covariance
  double statistic = 0;       ///< J (dimensionless)
  double p_value = 1;         ///< the small-sample F tail at J (gmm.hpp)
  double alpha = 0.01;        ///< level
  bool rejected = false;      ///< p_value < alpha: the model does not fit the log
};

/// Rank and conditioning of the fit's Jacobian (free parameters, normalised columns).
struct FitDiagnostics {
  int free_parameters = 0;
  int rank = 0;
  std::vector<double> singular_values;               ///< normalised, largest first
  std::vector<std::string> flat_directions;          ///< "0.71 inertia_roll - 0.71 torque_roll_scale"
  std::vector<std::string> correlated_pairs;         ///< "a ~ b: 0.99"
};

/// How the log's samples came from the plant's accelerations (D1, D2 above).
enum class Discretisation {
  euler,  ///< explicit Euler at the log's period (the simulator's default integrator)
  zoh     ///< a continuous plant, accelerations held over each sample (a real vehicle; rk4 logs)
};

/// d's name on the command line and in fit.json: "euler" or "zoh".
constexpr const char* discretisation_name(Discretisation d) { return d == Discretisation::euler ? "euler" : "zoh"; }

/// Options of the inertia fit.
struct InertiaFitOptions {
  /// D1 or D2, the filter's hold weights: zoh for a real vehicle or the simulator at integrator:
  /// rk4, euler for the simulator's default Euler logs (the wrong one biases roll by 1.3 %).
  Discretisation discretisation = Discretisation::zoh;
  double smoothing = 0.05;         ///< s, half-width m of the smoothing kernel
  double block = 1.0;              ///< s, block length of the moment covariance S
  int decimation = 10;             ///< use every n-th sample for the moments
  double excitation_limit = 0.10;  ///< relative std above which a parameter is not identifiable
  double huber = 1.345;            ///< Huber threshold of the force residual, in sigma_F
  int max_iterations = 50;
  int threads = 2;
  double test_level = 0.01;        ///< alpha of the J test (SpecificationTest)
};

/// Everything the inertia fit returns.
struct InertiaFitResult {
  FitModel model = FitModel::report;                ///< the model fitted
  Discretisation discretisation = Discretisation::zoh;  ///< the filter pair's (D1, D2) the fit used
  std::array<ParamEstimate, kParamCount> params{};  ///< inertias and scales filled
  std::map<std::string, double> residual_rms;       ///< per equation, in rad (angles) or N
  bool converged = false;
  std::string solver_message;
  int iterations = 0;
  std::size_t samples = 0, blocks = 0;
  FitDiagnostics diagnostics;
  SpecificationTest specification;                  ///< the model-adequacy test
  std::vector<std::string> warnings;
};

/// Fits the inertias (and free scales) of the report's model to the log (params.model must be
/// FitModel::report; identify() picks the model's fit).
InertiaFitResult fit_inertias(const logs::Log& log, const VehicleParams& vehicle, const FitParameters& params,
                              const InertiaFitOptions& options = {});

/// The plain equation-error estimate, for comparison (biased in closed loop): the same
/// filtered signals as the fit, least squares per axis without instruments:
///   I_a = sum F[g_a]^2 / sum F[g_a] D2[y_a].   Returns I_phi, I_theta, I_Psi, I_Theta.
std::array<double, 4> fit_equation_error(const logs::Log& log, const VehicleParams& vehicle,
                                         const InertiaFitOptions& options = {});

/// Columns for the acceleration plot: t, then measured (smoothed) and predicted (with the
/// given inertias and scales) accelerations of each axis, rad/s^2 (the report's: contact_yaw,
/// contact_pitch, roll, pitch).
struct AccelerationTrace {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> axes;       ///< the axes, in column order (<axis>_acc_measured, _predicted)
  std::vector<std::string> equations;  ///< each axis's equation, for plot titles ("eq. 8")
};
AccelerationTrace acceleration_trace(const logs::Log& log, const VehicleParams& vehicle,
                                     const std::array<double, kParamCount>& values,
                                     const InertiaFitOptions& options, std::size_t max_rows);

}  // namespace wallpush::fit
