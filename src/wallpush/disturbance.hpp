// wallpush/disturbance.hpp: the report's disturbance (section 6.1): white Gaussian angular
// acceleration noise added to Psi'', Theta'', phi'' and theta'', one independent sample per
// plant step and axis.
//
// "Power P dBW per sample" (MATLAB wgn): variance sigma^2 = 10^(P/10) (rad/s^2)^2, so 20 dBW is
// sigma = 10 rad/s^2 at the report's 1 ms step. The same noise as a continuous density is
// S = sigma^2 h ((rad/s^2)^2/Hz): give `density` to keep it when the step changes.
// The engine is passed in by the caller (seeded per run), never global.
#pragma once

#include <array>
#include <cmath>
#include <random>

#include "wallpush/types.hpp"

namespace wallpush {

/// Standard deviation per axis and per sample, rad/s^2 (0 = no noise on that axis).
struct DisturbanceSigma {
  double contact_yaw = 0, contact_pitch = 0, roll = 0, pitch = 0;
  bool any() const { return contact_yaw != 0 || contact_pitch != 0 || roll != 0 || pitch != 0; }
};

/// sigma for a power in dBW per sample (MATLAB's wgn convention), rad/s^2.
inline double sigma_from_dbw(double power_dbw) { return std::sqrt(std::pow(10.0, power_dbw / 10.0)); }
/// sigma per sample of step h for a continuous density S ((rad/s^2)^2/Hz): sqrt(S / h).
inline double sigma_from_density(double density, double h) { return std::sqrt(density / h); }

/// Draws one disturbance sample per call from the engine passed in.
class DisturbanceSource {
 public:
  explicit DisturbanceSource(const DisturbanceSigma& s) : s_(s) {}
  template <class Engine>
  AngularDisturbance sample(Engine& rng) {
    if (!s_.any()) return {};
    // Always draw four numbers so the stream does not depend on which axes are active.
    const double a = n_(rng), b = n_(rng), c = n_(rng), d = n_(rng);
    return {s_.contact_yaw * a, s_.contact_pitch * b, s_.roll * c, s_.pitch * d};
  }
  const DisturbanceSigma& sigma() const { return s_; }

 private:
  DisturbanceSigma s_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

}  // namespace wallpush
