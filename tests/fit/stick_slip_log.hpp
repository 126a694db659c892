// tests/fit/stick_slip_log.hpp: a synthetic stick-slip log (Coulomb friction with known mu_s,
// mu_k and sensor noise), for the friction estimator's tests and its calibration.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "wallpush/logs/log.hpp"
#include "wallpush/fit/parameters.hpp"

namespace wallpush::fit::test {

/// A 1 kHz log of a pushing end-effector: the lateral force ramps while it sticks, breaks away
/// at mu_s F_n, slides at ~5 cm/s against mu_k F_n for 0.3 s, sticks again. Sensor noise on the
/// forces (N) and the slip velocity (m/s); `spikes` is the share of 20 N force outliers.
inline logs::Log stick_slip_log(double mu_s, double mu_k, int cycles, std::uint64_t seed, double spikes = 0, bool slip = true) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  logs::Log log;
  log.source = "synthetic";
  std::vector<double> fn, fl, v;
  double t = 0, dir = 1;
  for (int c = 0; c < cycles; ++c) {
    const double normal = 6.0 + 2.0 * u01(rng);
    const double peak = slip ? mu_s : 0.7 * mu_s;
    for (int k = 0; k < 800; ++k) {  // stick: ramp to break-away
      log.t.push_back(t), t += 1e-3;
      fn.push_back(normal);
      fl.push_back(dir * peak * normal * (k + 1) / 800.0);
      v.push_back(0.0);
    }
    for (int k = 0; k < (slip ? 300 : 0); ++k) {  // slide
      log.t.push_back(t), t += 1e-3;
      const double speed = dir * 0.05 * std::sin(3.14159 * (k + 1) / 301.0);
      fn.push_back(normal);
      fl.push_back(mu_k * normal * (speed > 0 ? 1.0 : -1.0));  // Coulomb
      v.push_back(speed);
    }
    dir = -dir;
  }
  for (std::size_t k = 0; k < fn.size(); ++k) {
    const double spike = u01(rng) < spikes ? (u01(rng) < 0.5 ? -20.0 : 20.0) : 0.0;
    fn[k] += 0.03 * n01(rng) + spike;
    fl[k] += 0.03 * n01(rng) + (u01(rng) < spikes ? 20.0 : 0.0);
    v[k] += 0.002 * n01(rng);
  }
  log.set("force_normal", fn);
  log.set("force_lateral", fl);
  log.set("ee_slip_velocity", v);
  log.segments = {{0, log.t.size()}};
  return log;
}

/// The same stick-slip cycles in the wall plane (the 3-D plant's log): cycle c ramps the
/// tangential force along the unit direction (cos a_c, sin a_c), a_c = angles[c % size] (rad,
/// 0 = +y, pi/2 = up), to mu_s F_n, then slides along it at up to 5 cm/s against mu_k F_n
/// (the force on the wall along the slip); columns force_lateral/_vertical and
/// ee_slip_velocity_y/_z (and the speed ee_slip_velocity), noise as stick_slip_log's.
inline logs::Log stick_slip_plane_log(double mu_s, double mu_k, const std::vector<double>& angles, int cycles, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  logs::Log log;
  log.source = "synthetic plane";
  std::vector<double> fn, fy, fz, vy, vz, sp;
  double t = 0;
  const auto push = [&](double n, double f, double v, double a) {
    log.t.push_back(t), t += 1e-3;
    fn.push_back(n + 0.03 * n01(rng));
    fy.push_back(f * std::cos(a) + 0.03 * n01(rng));
    fz.push_back(f * std::sin(a) + 0.03 * n01(rng));
    vy.push_back(v * std::cos(a) + 0.002 * n01(rng));
    vz.push_back(v * std::sin(a) + 0.002 * n01(rng));
    sp.push_back(std::hypot(vy.back(), vz.back()));
  };
  for (int c = 0; c < cycles; ++c) {
    const double normal = 6.0 + 2.0 * u01(rng), a = angles[static_cast<std::size_t>(c) % angles.size()];
    for (int k = 0; k < 800; ++k) push(normal, mu_s * normal * (k + 1) / 800.0, 0.0, a);                   // stick
    for (int k = 0; k < 300; ++k) push(normal, mu_k * normal, 0.05 * std::sin(3.14159 * (k + 1) / 301.0), a);  // slide
  }
  log.set("force_normal", fn);
  log.set("force_lateral", fy);
  log.set("force_vertical", fz);
  log.set("ee_slip_velocity", sp);
  log.set("ee_slip_velocity_y", vy);
  log.set("ee_slip_velocity_z", vz);
  log.segments = {{0, log.t.size()}};
  return log;
}

/// The largest errors of the friction fit on these logs (mu_s 0.7, mu_k 0.5, 12 cycles) the
/// tests accept, above the worst over the calibration experiment's 346 seeds
/// (test_fit_calibration.cpp): 0.0309 (mu_s) and 0.0003 (mu_k).
inline constexpr double kSyntheticMuStaticTolerance = 0.035, kSyntheticMuKineticTolerance = 0.001;

/// The friction fit's settings for these logs (truth mu_s 0.7, mu_k 0.5): the defaults with
/// mu_kinetic started at 0.7, 40 % above its truth (the default 0.6 is only 20 % off).
inline FitParameters stick_slip_start() {
  FitParameters p = default_parameters(VehicleParams{});
  p[kMuKinetic].initial = 0.7;
  return p;
}

}  // namespace wallpush::fit::test
