// wallpush/fit/friction_fit.hpp: wall friction from the force sensor and the end-effector's
// slip velocity.
//
//   ratio     rho_k = F_lat,k / F_n,k                     (F_n > min_normal; median of 11 samples
//                                                          against sensor spikes)
//   mu_static = mean over break-away events of the ratio at break-away: the peak of rho in the
//               `breakaway_window` before the slide is detected (|v_slip| rises above
//               slip_threshold after >= 20 stick samples), from a line fitted to rho over the
//               stick samples before the peak (spikes left out)
//   mu_kinetic: Ceres fit over the sliding samples (|v_slip| > slip_threshold), Huber then
//               Cauchy loss (sensor spikes),
//               r_k = (F_lat,k - c mu_k F_n,k tanh(v_k / v_s)) / sigma
//               with the sign of the slip velocity smoothed by tanh (scale v_s) so automatic
//               differentiation has useful derivatives; c = +-1 is the sensor's sign convention
//               (taken from the data: sign of sum F_lat v).
// No slip event: mu_static is only a lower bound (the largest ratio the wall held) and
// mu_kinetic is not identifiable. Without an ee_slip_velocity column neither is identified.
#pragma once

#include <vector>

#include "wallpush/fit/inertia_fit.hpp"
#include "wallpush/fit/log.hpp"
#include "wallpush/fit/parameters.hpp"

namespace wallpush::fit {

struct FrictionFitOptions {
  double slip_threshold = 0.01;     ///< m/s: faster is sliding
  double sign_smoothing = 0.002;    ///< v_s of tanh(v / v_s), m/s
  double min_normal = 0.5;          ///< N: samples with a smaller normal force are left out
  double breakaway_window = 0.05;   ///< s of stick before the onset used for the break-away ratio
  double huber = 1.345;             ///< in sigma
  int threads = 2;
};

struct FrictionFitResult {
  ParamEstimate mu_static, mu_kinetic;
  std::size_t sliding_samples = 0, slip_events = 0;
  double residual_rms = 0;  ///< N, of the kinetic fit
  double sign = 1;          ///< c of the formula block
  /// Samples for the plot: slip velocity (m/s), measured ratio, fitted ratio.
  std::vector<std::array<double, 3>> curve;
  std::vector<std::string> warnings;
};

FrictionFitResult fit_friction(const Log& log, const FitParameters& params, const FrictionFitOptions& options = {});

}  // namespace wallpush::fit
