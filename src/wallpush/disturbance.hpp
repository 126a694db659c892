// wallpush/disturbance.hpp: the report's disturbance (section 6.1): white Gaussian angular
// acceleration noise added to Psi'', Theta'', phi'' and theta'', one independent sample per
// plant step and axis.
//
// "Power P dBW per sample" (MATLAB wgn): variance sigma^2 = 10^(P/10) (rad/s^2)^2, so 20 dBW is
// sigma = 10 rad/s^2 at the report's 1 ms step. The same noise as a continuous density is
// S = sigma^2 h ((rad/s^2)^2/Hz): give `density` to keep it when the step changes.
// The samples come from the run's NormalStream (noise.hpp), seeded per run, never global: the
// same seed gives the same disturbance on every path (scalar loop, lock-step kernel).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "wallpush/noise.hpp"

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

/// The disturbance of a run: one sample per plant step from the run's seeded noise stream.
class DisturbanceSource {
 public:
  DisturbanceSource(const DisturbanceSigma& s, std::uint64_t seed) : s_(s), stream_(seed) {}
  /// The next step's sample (zero, with no draw, when no axis is disturbed).
  AngularDisturbance sample() {
    if (!s_.any()) return {};
    const auto n = stream_.next4();  // four draws whichever axes are active
    return {s_.contact_yaw * n[0], s_.contact_pitch * n[1], s_.roll * n[2], s_.pitch * n[3]};
  }
  const DisturbanceSigma& sigma() const { return s_; }

 private:
  DisturbanceSigma s_;
  NormalStream stream_;
};

}  // namespace wallpush
