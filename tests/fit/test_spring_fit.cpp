// tests/fit/test_spring_fit.cpp: identification on the spring plant's lab logs (sim2d, Box2D),
// whose truth is the vehicle file, every fit started away from the truth: the rigid-model
// inertia fit on a no-slip excitation log (recovery within 5 %, friction identifiability without
// slip), and the friction fit on stick-slip from brake releases (within the README's 0.035 and
// 0.002). The 95 % intervals over many seeds: test_fit_calibration.cpp (label `calibration`).
#include <gtest/gtest.h>

#include <cmath>

#include "fit_test_util.hpp"
#include "measured.hpp"
#include "wallpush/fit/friction_fit.hpp"
#include "wallpush/fit/inertia_fit.hpp"

namespace wallpush::fit {
namespace {

using test::kInertiaParams;
using test::TempDir;

using test::kMuKineticTruth;
using test::kMuStaticTruth;

TEST(SpringFit, InertiasWithin5PercentAndNoSlipFrictionBounds) {
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::spring_identification_scenario(), {}, SensorModel{}, "log.csv", &s);
  ASSERT_EQ(s.plant, "spring2d");
  const FitParameters start = test::start_away(s.vehicle, FitModel::report, kInertiaParams);
  test::expect_fit_starts_at(start, kInertiaParams, [&](const InertiaFitOptions& o) { return fit_inertias(log, s.vehicle, start, o); });
  const InertiaFitResult r = fit_inertias(log, s.vehicle, start, test::euler_log_options());
  EXPECT_TRUE(r.converged) << r.solver_message;
  test::expect_recovered("spring recovery", r, s, kInertiaParams, 0.05);
  // mu_s 0.9 never reached: a lower bound below it, mu_k unknown.
  const FrictionFitResult f = fit_friction(log, default_parameters(s.vehicle));
  EXPECT_EQ(f.slip_events, 0u);
  EXPECT_TRUE(f.mu_static.lower_bound);
  EXPECT_FALSE(f.mu_static.identifiable);
  EXPECT_GT(f.mu_static.value, 0.05);
  EXPECT_LT(f.mu_static.value, 0.9);
  EXPECT_FALSE(f.mu_kinetic.identifiable);
}

TEST(SpringFit, FrictionWithinTheReadmesFigures) {
  // Seed 1 of the calibration experiment (test_fit_calibration.cpp measures the worst error over
  // all its seeds); mu_kinetic starts at the default 0.6, three times the truth.
  TempDir d;
  Scenario s;
  const Log log = test::simulate_lab_log(d, test::friction_identification_scenario(), {}, SensorModel{}, "log.csv", &s);
  const FitParameters start = default_parameters(s.vehicle);
  EXPECT_GT(start[kMuKinetic].initial / kMuKineticTruth - 1, 0.3);
  const FrictionFitResult f = fit_friction(log, start);
  wallpush::test::record_measured("friction seed 1",
                                  "spring friction seed 1: mu_static %.4f (truth %.1f), mu_kinetic %.4f (truth %.1f)",
                                  f.mu_static.value, kMuStaticTruth, f.mu_kinetic.value, kMuKineticTruth);
  EXPECT_GE(f.slip_events, 10u);  // five releases, stick-slip in each
  EXPECT_TRUE(f.mu_static.identifiable) << f.mu_static.note;
  EXPECT_TRUE(f.mu_kinetic.identifiable) << f.mu_kinetic.note;
  EXPECT_NEAR(f.mu_static.value, kMuStaticTruth, test::kSpringMuStaticTolerance);
  EXPECT_NEAR(f.mu_kinetic.value, kMuKineticTruth, test::kSpringMuKineticTolerance);
}

}  // namespace
}  // namespace wallpush::fit
