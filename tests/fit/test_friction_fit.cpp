// tests/fit/test_friction_fit.cpp: the friction estimator on synthetic stick-slip logs
// (stick_slip_log.hpp; the spring plant's own logs: test_spring_fit.cpp): recovery, no-slip
// logs, spikes. The calibration of the intervals: test_fit_calibration.cpp (label `calibration`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "measured.hpp"
#include "stick_slip_log.hpp"
#include "wallpush/fit/friction_fit.hpp"

namespace wallpush::logs {}     // (declared: the using-directives below)
namespace wallpush::sensors {}

namespace wallpush::fit {
namespace {
using namespace wallpush::logs;     // the lab log the fit reads
using namespace wallpush::sensors;  // the simulator's lab logs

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

TEST(FrictionFit, SlipsInThreeDirectionsOfTheWallPlane) {
  // Sideways (+y), straight down and diagonal (down and to -y), four times each: the plane
  // fit (F1-F5) must find the 12 break-away events with their directions and recover both
  // coefficients as well as the planar fit does on its 1-D logs. A fit on |F_lat| alone (the
  // planar law) would see no force in the downward slips: 0.7 * cos(-pi/2) = 0.
  const std::vector<double> angles{0.0, -M_PI / 2, -3 * M_PI / 4};
  const Log log = test::stick_slip_plane_log(0.7, 0.5, angles, 12, 5);
  const FrictionFitResult r = fit_friction(log, params());
  EXPECT_FALSE(r.planar);
  ASSERT_EQ(r.slip_events, 12u);
  ASSERT_EQ(r.events.size(), 12u);
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    // atan2 over 20 samples at 0-1 cm/s with 2 mm/s noise: a few 0.01 rad.
    EXPECT_NEAR(std::remainder(r.events[i].direction - angles[i % 3], 2 * M_PI), 0.0, 0.15) << i;
    EXPECT_NEAR(r.events[i].ratio, 0.7, 0.05) << i;
  }
  EXPECT_NEAR(r.mu_static.value, 0.7, test::kSyntheticMuStaticTolerance);
  EXPECT_NEAR(r.mu_kinetic.value, 0.5, test::kSyntheticMuKineticTolerance);
  EXPECT_TRUE(r.mu_static.identifiable && r.mu_kinetic.identifiable);
  EXPECT_EQ(r.sign, 1.0);
  // Without the in-plane components the same log is planar: the downward slides carry no
  // lateral force, so the kinetic coefficient is far off (the power of the test above).
  Log planar = log;
  for (const char* n : {"ee_slip_velocity_y", "ee_slip_velocity_z"}) {
    const auto it = std::find(planar.names.begin(), planar.names.end(), n);
    planar.values.erase(planar.values.begin() + (it - planar.names.begin()));
    planar.names.erase(it);
  }
  const FrictionFitResult p = fit_friction(planar, params());
  EXPECT_TRUE(p.planar);
  EXPECT_GT(std::abs(p.mu_kinetic.value - 0.5), 0.1);
}

TEST(FrictionFit, ThePlaneBreakAwayIsReadAtTheOnset) {
  // The synthetic plane log's stick ramp reaches mu_s exactly at the onset, then the ratio drops
  // to mu_k while the slip speed rises as a sine, crossing slip_threshold about 20 samples
  // (20 ms) later. Read at the onset (F4b) each event's ratio is mu_s within 0.006: the stick
  // line's noise there is about 0.0012 (0.03 N on 6-8 N over 50 samples), and a read 7 samples
  // off the onset on the ramp (0.7 / 800 a sample) or a line taking in the slide's first samples
  // would miss by more. F4c leaves no event out of this clean log.
  const std::vector<double> angles{0.0, -M_PI / 2, -3 * M_PI / 4};
  const FrictionFitResult r = fit_friction(test::stick_slip_plane_log(0.7, 0.5, angles, 12, 7), params());
  ASSERT_EQ(r.events.size(), 12u);
  double worst = 0;
  for (const auto& e : r.events) worst = std::max(worst, std::abs(e.ratio - 0.7));
  wallpush::test::record_measured("plane break-away ratios", "plane break-away ratios: worst error %.4f", worst);
  EXPECT_LT(worst, 0.006);
  EXPECT_NEAR(r.mu_static.value, 0.7, 0.003);
  EXPECT_NE(r.mu_static.note.find("12 of 12"), std::string::npos) << r.mu_static.note;
  // The interval holds the truth and is no wider than a few stick-line errors.
  EXPECT_LE(r.mu_static.lo, 0.7);
  EXPECT_GE(r.mu_static.hi, 0.7);
  EXPECT_LT(r.mu_static.std, 0.003);
}

TEST(FrictionFit, APlanarLogGivesDirectionsAlongY) {
  const FrictionFitResult r = fit_friction(test::stick_slip_log(0.7, 0.5, 4, 6), params());
  ASSERT_EQ(r.events.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(std::abs(r.events[i].direction), i % 2 == 0 ? 0.0 : M_PI) << i;
}

}  // namespace
}  // namespace wallpush::fit
