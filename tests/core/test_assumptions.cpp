// tests/core/test_assumptions.cpp: where the report's assumptions break on the rigid plant:
// motor saturation beyond eq. 10 and a controller slower than 50 Hz.
#include <gtest/gtest.h>

#include "cli_util.hpp"
#include "wallpush/run.hpp"

using namespace wallpush;
using namespace wallpush::test;

namespace {
RunSummary run_file(const std::string& name, const std::vector<std::string>& sets = {}) {
  Scenario s = load_scenario(scenario(name), sets);
  resolve_gains(s);
  return run_rigid(s, nullptr);
}
double force_at(double t) { return 15.0 + 20.0 * t / 60.0; }  // the ramp of assumption-motor-saturation
}  // namespace

TEST(Assumptions, MotorsSaturateBeforeEq10AndTheVehicleIsLostNearIt) {
  const VehicleParams v;
  const double f_eq10 = v.mass * kGravity * std::tan(max_pitch(v));  // 31.10 N
  for (int seed : {5, 6, 7}) {
    SCOPED_TRACE(seed);
    const RunSummary r = run_file("assumption-motor-saturation", {"seed=" + std::to_string(seed)});
    ASSERT_TRUE(r.first_saturation_at.has_value());
    // Saturation starts below the static bound: the torques need headroom on top of the weight.
    EXPECT_GT(force_at(*r.first_saturation_at), 20.0);
    EXPECT_LT(force_at(*r.first_saturation_at), f_eq10);
    ASSERT_FALSE(r.stable);
    EXPECT_GT(force_at(*r.diverged_at), force_at(*r.first_saturation_at));
    EXPECT_LT(force_at(*r.diverged_at), f_eq10 + 1.0);
  }
  // Ideal motors: the same ramp holds to 35 N, so the limit is the motors'.
  EXPECT_TRUE(run_file("assumption-motor-saturation", {"saturation=false"}).stable);
}

TEST(Assumptions, ControllerRateBelow50HzLosesTheVehicle) {
  const RunSummary slow = run_file("assumption-controller-rate");
  EXPECT_FALSE(slow.stable);
  EXPECT_GT(slow.saturation_fraction, 0.5);
  ASSERT_TRUE(slow.first_saturation_at.has_value());
  EXPECT_LT(*slow.first_saturation_at, 2.0);
  const RunSummary fast = run_file("assumption-controller-rate", {"controller.rate=50"});
  EXPECT_TRUE(fast.stable);
  EXPECT_LT(fast.saturation_fraction, 0.01);
}
