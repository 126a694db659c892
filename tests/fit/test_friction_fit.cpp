// tests/fit/test_friction_fit.cpp: the friction estimator on stick-slip logs synthesised here
// (the spring plant's own logs come with sim2d): recovery within 0.03, no-slip logs, spikes,
// calibration of mu_kinetic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wallpush/fit/friction_fit.hpp"

namespace wallpush::fit {
namespace {

/// A 1 kHz log of a pushing end-effector: the lateral force ramps while it sticks, breaks away
/// at mu_s F_n, slides at ~5 cm/s against mu_k F_n for 0.3 s, sticks again. Sensor noise on the
/// forces (N) and the slip velocity (m/s); `spikes` is the share of 20 N force outliers.
Log stick_slip_log(double mu_s, double mu_k, int cycles, std::uint64_t seed, double spikes = 0, bool slip = true) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  Log log;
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

FitParameters params() { return default_parameters(VehicleParams{}); }

TEST(FrictionFit, RecoversStaticAndKineticWithin003) {
  const FrictionFitResult r = fit_friction(stick_slip_log(0.7, 0.5, 12, 1), params());
  EXPECT_EQ(r.slip_events, 12u);
  EXPECT_NEAR(r.mu_static.value, 0.7, 0.03);
  EXPECT_NEAR(r.mu_kinetic.value, 0.5, 0.03);
  EXPECT_TRUE(r.mu_static.identifiable);
  EXPECT_TRUE(r.mu_kinetic.identifiable);
  EXPECT_GT(r.mu_kinetic.std, 0);
  EXPECT_FALSE(r.curve.empty());
}

TEST(FrictionFit, NoSlipGivesALowerBoundAndNoKineticCoefficient) {
  const FrictionFitResult r = fit_friction(stick_slip_log(0.7, 0.5, 6, 2, 0, false), params());
  EXPECT_EQ(r.slip_events, 0u);
  EXPECT_TRUE(r.mu_static.lower_bound);
  EXPECT_FALSE(r.mu_static.identifiable);
  EXPECT_NEAR(r.mu_static.value, 0.49, 0.03);  // the largest ratio held: 0.7 * 0.7
  EXPECT_FALSE(r.mu_kinetic.identifiable);
  EXPECT_NE(r.mu_kinetic.note.find("not identifiable"), std::string::npos);
}

TEST(FrictionFit, OnePercentForceSpikesMoveTheEstimatesLessThanTheirStd) {
  const FrictionFitResult a = fit_friction(stick_slip_log(0.7, 0.5, 12, 3), params());
  const FrictionFitResult b = fit_friction(stick_slip_log(0.7, 0.5, 12, 3, 0.01), params());
  EXPECT_LT(std::abs(a.mu_kinetic.value - b.mu_kinetic.value), a.mu_kinetic.std);
  EXPECT_LT(std::abs(a.mu_static.value - b.mu_static.value), a.mu_static.std);
}

TEST(FrictionFit, CalibratedIntervalsOver20Seeds) {
  int hits_k = 0, hits_s = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const FrictionFitResult r = fit_friction(stick_slip_log(0.7, 0.5, 12, 100 + seed), params());
    hits_k += r.mu_kinetic.lo <= 0.5 && 0.5 <= r.mu_kinetic.hi;
    hits_s += r.mu_static.lo <= 0.7 && 0.7 <= r.mu_static.hi;
  }
  std::printf("friction calibration: mu_kinetic %d / 20, mu_static %d / 20\n", hits_k, hits_s);
  EXPECT_GE(hits_k, 17);
  EXPECT_GE(hits_s, 17);
}

TEST(FrictionFit, NoSlipVelocityColumn) {
  Log log = stick_slip_log(0.7, 0.5, 3, 4);
  log.names.pop_back();
  log.values.pop_back();
  const FrictionFitResult r = fit_friction(log, params());
  EXPECT_TRUE(r.mu_static.lower_bound);
  EXPECT_FALSE(r.mu_kinetic.identifiable);
}

}  // namespace
}  // namespace wallpush::fit
