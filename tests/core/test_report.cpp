// tests/core/test_report.cpp: every simulated result of the report, from the shipped
// scenarios (report-notes "Reported results to reproduce"), plus run determinism.
#include <gtest/gtest.h>

#include <map>

#include "cli_util.hpp"
#include "wallpush/run.hpp"

using namespace wallpush;
using namespace wallpush::test;

namespace {
/// Keeps the time series of a run in memory, by column name.
struct Recorder : SampleSink {
  std::map<std::string, std::vector<double>> col;
  std::vector<std::string> names;
  void columns(const std::vector<std::string>& n) override { names = n; }
  void row(std::span<const double> v) override {
    for (size_t i = 0; i < v.size(); ++i) col[names[i]].push_back(v[i]);
  }
  /// max |column| over t in [t0, t1].
  double max_abs(const std::string& c, double t0 = 0, double t1 = 1e99) const {
    double m = 0;
    for (size_t i = 0; i < col.at("t").size(); ++i)
      if (col.at("t")[i] >= t0 && col.at("t")[i] <= t1) m = std::max(m, std::abs(col.at(c)[i]));
    return m;
  }
  double mean(const std::string& c, double t0, double t1) const {
    double s = 0;
    int n = 0;
    for (size_t i = 0; i < col.at("t").size(); ++i)
      if (col.at("t")[i] >= t0 && col.at("t")[i] <= t1) s += col.at(c)[i], ++n;
    return s / n;
  }
};

struct ScenarioRun {
  Scenario s;
  RunSummary r;
  Recorder rec;
};

ScenarioRun run(const std::string& name, const std::vector<std::string>& sets = {}) {
  ScenarioRun x;
  x.s = load_scenario(scenario(name), sets);
  resolve_gains(x.s);
  x.r = run_rigid(x.s, &x.rec);
  return x;
}
}  // namespace

TEST(Report, Fig10StepResponseReachedInAboutTwoSecondsUsingRoll) {
  const ScenarioRun x = run("report-step-response");
  ASSERT_TRUE(x.r.stable);
  // The 0.2 rad step at t = 1 s: settled in the 2 % band within 2.5 s, and first within 5 %
  // of the setpoint in about two seconds.
  ASSERT_TRUE(x.r.settling_time_contact_yaw.has_value());
  EXPECT_LT(*x.r.settling_time_contact_yaw, 2.5);
  EXPECT_GT(*x.r.settling_time_contact_yaw, 0.8);  // a physical response, not an instant jump
  const auto& t = x.rec.col.at("t");
  const auto& psi = x.rec.col.at("contact_yaw");
  double reached = -1;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] > 1 && std::abs(psi[i] - 0.2) < 0.01) { reached = t[i] - 1; break; }
  EXPECT_GT(reached, 0.5);
  EXPECT_LT(reached, 2.0);
  // Roll is used to turn contact yaw (eq. 14: the 19.1 phi term), then returns to zero.
  EXPECT_GT(x.rec.max_abs("roll", 1, 2), 0.03);
  EXPECT_LT(x.rec.max_abs("roll", 5, 6), 1e-3);
  // Contact pitch stays near zero.
  EXPECT_LT(x.r.max_abs_contact_pitch, 1e-3);
}

TEST(Report, Fig11BoundedUnderTheDisturbanceForPitch0145To0826) {
  for (int seed : {1, 2, 3, 4}) {
    SCOPED_TRACE(seed);
    const ScenarioRun x = run("report-disturbance-pitch-sweep", {"seed=" + std::to_string(seed)});
    EXPECT_TRUE(x.r.stable);
    EXPECT_LT(x.r.max_abs_contact_yaw, 0.35);
    EXPECT_LT(x.r.max_abs_roll, 0.25);
    EXPECT_LT(std::abs(x.rec.mean("contact_yaw", 0, 40)), 0.04);  // around zero
    EXPECT_LT(std::abs(x.rec.mean("roll", 0, 40)), 0.02);
    // The pitch really covered both extremes.
    EXPECT_NEAR(x.rec.mean("pitch", 4, 8), 0.145, 0.02);
    EXPECT_NEAR(x.rec.mean("pitch", 20, 28), 0.826, 0.02);
    // The disturbance was really applied (noise-free the angles would stay 0).
    EXPECT_GT(x.r.max_abs_contact_yaw, 0.03);
  }
  // Without the contact-yaw controller's roll feedback the same disturbance is not rejected.
  const ScenarioRun open = run("report-disturbance-pitch-sweep",
                       {"controller.K=[[0, 0, 0, 0.42], [0, 0.0275, 0, 0]]", "controller.N=[0, 0]"});
  EXPECT_TRUE(!open.r.stable || open.r.max_abs_contact_yaw > 0.5);
}

TEST(Report, Fig12ContactPitchHeldNearZero) {
  const ScenarioRun x = run("report-contact-pitch");
  ASSERT_TRUE(x.r.stable);
  EXPECT_NEAR(x.rec.col.at("contact_pitch").front(), 0.1, 1e-12);
  EXPECT_LT(std::abs(x.rec.mean("contact_pitch", 3, 10)), 0.02);
  EXPECT_LT(x.rec.max_abs("contact_pitch", 3, 10), 0.08);
  // Without the altitude PD the offset is not removed.
  const ScenarioRun off = run("report-contact-pitch", {"controller.gains.altitude_kp=0", "controller.gains.altitude_kd=0",
                                               "disturbance.power_dbw=-100"});
  EXPECT_GT(std::abs(off.rec.mean("contact_pitch", 3, 10)), 0.05);
}

TEST(Report, Section72ForceRampTo15NHeldFiveMinutes) {
  const ScenarioRun x = run("report-force-ramp");
  ASSERT_TRUE(x.r.stable);
  EXPECT_NEAR(x.r.simulated_time, 360.0, 1e-9);
  EXPECT_NEAR(x.rec.mean("force_normal", 70, 360), 15.0, 0.3);
  EXPECT_NEAR(x.rec.mean("force_normal", 25, 35), 2.0 + 13.0 * 30 / 60, 0.4);  // follows the ramp
  EXPECT_LT(x.r.max_abs_contact_yaw, 0.35);
  EXPECT_LT(x.r.saturation_fraction, 0.01);
  // Lateral force from roll (section 8), small against the normal force.
  EXPECT_GT(x.rec.max_abs("force_lateral", 70, 360), 0.2);
  EXPECT_LT(std::abs(x.rec.mean("force_lateral", 70, 360)), 0.3);
}

TEST(Report, Section2BaselineTurnsUnstableInYawAboveAbout2N) {
  for (int seed : {1, 2, 3, 4}) {
    SCOPED_TRACE(seed);
    const std::string sd = "seed=" + std::to_string(seed);
    const auto at = [&](double f, const std::string& type) {
      return run("preliminary-position-controller",
                 {sd, "setpoints.force=" + std::to_string(f), "duration=30", "controller.type=" + type});
    };
    EXPECT_TRUE(at(1.5, "baseline").r.stable);
    const ScenarioRun lost = at(3.0, "baseline");
    EXPECT_FALSE(lost.r.stable);
    EXPECT_GT(lost.r.max_abs_contact_yaw, 0.4);  // it turned about the contact point
    EXPECT_TRUE(at(3.0, "contact").r.stable);     // same disturbance and seed: holds
    EXPECT_TRUE(at(15.0, "contact").r.stable);
  }
  // The shipped ramp: yaw runs away (|Psi| > 0.3 rad) at a force between 1.2 and 3.2 N.
  const ScenarioRun ramp = run("preliminary-position-controller");
  EXPECT_FALSE(ramp.r.stable);
  const auto& t = ramp.rec.col.at("t");
  double f_lost = -1;
  for (size_t i = 0; i < t.size(); ++i)
    if (std::abs(ramp.rec.col.at("contact_yaw")[i]) > 0.3) { f_lost = ramp.rec.col.at("setpoint_force")[i]; break; }
  EXPECT_GT(f_lost, 1.2);
  EXPECT_LT(f_lost, 3.2);
}

