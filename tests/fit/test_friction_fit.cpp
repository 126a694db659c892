// tests/fit/test_friction_fit.cpp: the friction estimator on synthetic stick-slip logs
// (stick_slip_log.hpp; the spring plant's own logs: test_spring_fit.cpp): recovery, no-slip
// logs, spikes. The calibration of the intervals: test_fit_calibration.cpp (label `calibration`).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stick_slip_log.hpp"
#include "wallpush/fit/friction_fit.hpp"

namespace wallpush::fit {
namespace {

using test::stick_slip_log;

using test::stick_slip_start;

FitParameters params() { return stick_slip_start(); }

TEST(FrictionFit, RecoversStaticAndKineticWithinTheirWorstErrorOverTheSeeds) {
  const FitParameters start = params();
  EXPECT_GT(start[kMuKinetic].initial / 0.5 - 1, 0.3);  // the fit has to move
  const FrictionFitResult r = fit_friction(stick_slip_log(0.7, 0.5, 12, 1), start);
  EXPECT_EQ(r.slip_events, 12u);
  EXPECT_NEAR(r.mu_static.value, 0.7, test::kSyntheticMuStaticTolerance);
  EXPECT_NEAR(r.mu_kinetic.value, 0.5, test::kSyntheticMuKineticTolerance);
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
