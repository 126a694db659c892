// tests/study/test_engine.cpp: the sweep engine as a library: Wilson intervals against hand
// computation, classification, run seeds, the lock-step kernel against the scalar loop, and
// the boundary search against eq. 10's analytic actuator limit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "cli_util.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/run.hpp"
#include "wallpush/study/lockstep.hpp"
#include "wallpush/study/sweep.hpp"

namespace {

using namespace wallpush;
using namespace wallpush::study;

SweepSpec spec_from(const std::string& text) { return parse_sweep(YAML::Load(text), "", "."); }

const RunFunction kRigid = [](const Scenario& s, SampleSink* sink) { return run_rigid(s, sink); };

TEST(Wilson, MatchesHandComputedIntervals) {
  // k/n = 3/10: p = 0.3, z^2/n = 0.38415; centre = (0.3 + 0.19207)/1.38415 = 0.35550;
  // half = 1.95996/1.38415 * sqrt(0.021 + 0.0096037) = 0.24771  ->  [0.10779, 0.60322].
  Interval w = wilson95(3, 10);
  EXPECT_NEAR(w.lo, 0.10779, 2e-5);
  EXPECT_NEAR(w.hi, 0.60322, 2e-5);
  // 0/20: [0, z^2/(n + z^2)] = [0, 3.84146/23.84146] = [0, 0.16113].
  w = wilson95(0, 20);
  EXPECT_NEAR(w.lo, 0.0, 1e-12);
  EXPECT_NEAR(w.hi, 0.16113, 2e-5);
  w = wilson95(20, 20);
  EXPECT_NEAR(w.lo, 1 - 0.16113, 2e-5);
  EXPECT_NEAR(w.hi, 1.0, 1e-12);
  // 50/100: centre 0.5, half = 1.95996/1.0384146 * sqrt(0.0025 + 0.0000960) = 0.096177.
  w = wilson95(50, 100);
  EXPECT_NEAR(w.lo, 0.40383, 2e-5);
  EXPECT_NEAR(w.hi, 0.59617, 2e-5);
}

TEST(Aggregate, ProbabilitiesAndFirstEvents) {
  std::vector<RunRecord> runs(10);
  for (int i = 0; i < 3; ++i) runs[i].outcome = Outcome::saturated, runs[i].saturated = true;
  runs[3].outcome = Outcome::unstable, runs[3].unstable = true;
  runs[0].unstable = true;  // saturated first, then diverged
  const PointStats p = aggregate(runs);
  EXPECT_EQ(p.n, 10);
  EXPECT_EQ(p.held, 6);
  EXPECT_EQ(p.stable, 8);
  EXPECT_EQ(p.saturated, 3);
  EXPECT_EQ(p.first_saturated, 3);
  EXPECT_EQ(p.first_unstable, 1);
  EXPECT_DOUBLE_EQ(metric_value(p, Metric::p_held), 0.6);
  EXPECT_DOUBLE_EQ(metric_value(p, Metric::p_unstable), 0.2);
  EXPECT_EQ(p.limit(), "saturated");
}

TEST(Classify, FirstEventWins) {
  RunEvents e;
  e.summary.stable = false;
  e.summary.diverged_at = 3.0;
  e.summary.saturation_fraction = 0.2;
  e.summary.saturated_updates = 10;
  e.first_saturation = 2.0;
  RunRecord r = classify(e, 0.0);
  EXPECT_EQ(r.outcome, Outcome::saturated);
  EXPECT_TRUE(r.unstable && r.saturated && !r.slipped);
  EXPECT_DOUBLE_EQ(*r.first_event_time, 2.0);
  e.summary.plant_metrics = {{{"slip_events", "1", OutputRole::slip_events}, 1.0}};
  e.first_slip = 1.5;
  EXPECT_EQ(classify(e, 0.0).outcome, Outcome::slipped);
  // Above the threshold only counts as saturated.
  e = RunEvents{};
  e.summary.saturation_fraction = 0.01;
  e.summary.saturated_updates = 1;
  e.first_saturation = 0.5;
  EXPECT_EQ(classify(e, 0.05).outcome, Outcome::held);
  EXPECT_EQ(classify(e, 0.0).outcome, Outcome::saturated);
}

TEST(Records, RowRoundTrip) {
  RunRecord r;
  r.point = 12, r.repeat = 3, r.seed = 0xFFFFFFFFFFFFFFF0ULL;
  r.values = {0.1, 1.0 / 3.0};
  r.outcome = Outcome::unstable, r.unstable = true, r.diverged_at = 2.345, r.first_event_time = 2.345;
  r.max_abs_contact_yaw = 1.0000000000000002, r.force_min = -0.5, r.steps = 2345;
  std::string line;
  append_run_row(line, r);
  line.pop_back();
  std::string again;
  append_run_row(again, parse_run_row(line, 2));
  EXPECT_EQ(again, line + "\n");
}

TEST(Seeds, DependOnlyOnSweepSeedPointAndRepeat) {
  EXPECT_EQ(run_seed(1, 2, 3), run_seed(1, 2, 3));
  EXPECT_NE(run_seed(1, 2, 3), run_seed(1, 3, 2));
  EXPECT_NE(run_seed(1, 2, 3), run_seed(2, 2, 3));
  const auto s = spec_from(R"(
scenario: {duration: 1.0, disturbance: {power_dbw: 20}, output: {rate: 0}}
seed: 5
seeds: 11
axes: [{key: setpoints.force, values: [2, 8]}])");
  const auto pts = design_points(s);
  ASSERT_EQ(pts.size(), 2u);
  // A point alone, by either path, reproduces its rows; the runs differ from each other.
  for (bool lockstep : {true, false}) {
    const auto a = run_point(s, pts[1], kRigid, lockstep), b = run_point(s, pts[1], kRigid, lockstep);
    ASSERT_EQ(a.size(), 11u);
    std::string ta, tb;
    for (const auto& r : a) append_run_row(ta, r);
    for (const auto& r : b) append_run_row(tb, r);
    EXPECT_EQ(ta, tb);
    EXPECT_NE(a[0].max_abs_contact_yaw, a[1].max_abs_contact_yaw);
    EXPECT_EQ(a[4].seed, run_seed(5, 1, 4));
  }
}

/// A lane of the kernel of `plant` and the scalar loop with the same seed give the same summary,
/// every field to the bit, with the report's 20 dBW disturbance on or off, Euler or RK4, at the
/// forces given (holding, saturating, diverging with the motors limited).
void expect_lanes_equal_the_scalar_loop(const std::string& plant, std::initializer_list<double> forces) {
  bool held = false, saturated = false, diverged = false;  // the regimes the forces reach
  for (const char* integ : {"euler", "rk4"}) {
    for (const char* noise : {"", ", disturbance: {power_dbw: 20}"}) {
      for (double force : forces) {
        const auto s = spec_from(std::string("scenario: {plant: ") + plant + ", duration: 3.0, integrator: " + integ +
                                 noise + ", setpoints: {contact_yaw: [[0, 0], [0.5, 0.2]]}, initial: {roll: 0.05}}\n"
                                 "axes: [{key: setpoints.force, values: [" + number_text(force) + "]}]\n");
        Scenario sc = point_scenario(s, {force});
        ASSERT_TRUE(lockstep_supported(sc));
        const std::uint64_t seeds[] = {11, 12, 13};
        const auto ev = run_lockstep(sc, seeds);
        sc.seed = seeds[1];
        const RunSummary ref = run_on_plant(sc, nullptr);
        const RunSummary& m = ev[1].summary;
        SCOPED_TRACE(plant + " " + integ + noise + " " + number_text(force));
        EXPECT_EQ(m.stable, ref.stable);
        EXPECT_EQ(m.steps, ref.steps);
        EXPECT_EQ(m.diverged_at, ref.diverged_at);
        EXPECT_EQ(m.divergence_reason, ref.divergence_reason);
        EXPECT_EQ(m.max_abs_contact_yaw, ref.max_abs_contact_yaw);
        EXPECT_EQ(m.max_abs_roll, ref.max_abs_roll);
        EXPECT_EQ(m.max_abs_contact_pitch, ref.max_abs_contact_pitch);
        EXPECT_EQ(m.force_mean, ref.force_mean);
        EXPECT_EQ(m.force_min, ref.force_min);
        EXPECT_EQ(m.force_max, ref.force_max);
        EXPECT_EQ(m.force_samples, ref.force_samples);
        EXPECT_EQ(m.controller_updates, ref.controller_updates);
        EXPECT_EQ(m.saturated_updates, ref.saturated_updates);
        EXPECT_EQ(m.saturation_fraction, ref.saturation_fraction);
        EXPECT_EQ(ev[1].first_saturation, ref.first_saturation_at);
        EXPECT_EQ(m.settling_time_contact_yaw, ref.settling_time_contact_yaw);
        EXPECT_EQ(m.simulated_time, ref.simulated_time);
        held |= ref.stable && ref.saturated_updates == 0;
        saturated |= ref.stable && ref.saturated_updates > 0;
        diverged |= !ref.stable;
      }
    }
  }
  EXPECT_TRUE(held && saturated && diverged) << plant << ": held " << held << ", saturated " << saturated
                                             << ", diverged " << diverged;
}

TEST(Lockstep, EqualsTheScalarLoopBitForBitWithNoise) {
  // One source for the physics, the control law and the noise: 4 N holds, 27 N saturates, 33 N
  // diverges (motors limited).
  expect_lanes_equal_the_scalar_loop("rigid", {4.0, 27.0, 33.0});
}

TEST(Lockstep, MultibodyEqualsTheScalarLoopBitForBitWithNoise) {
  // The exact plant's kernel (Kane's equations and the Euler angles on lanes): 4 N holds, 29 N
  // saturates under the disturbance and holds, 36 N diverges.
  expect_lanes_equal_the_scalar_loop("multibody", {4.0, 29.0, 36.0});
}

TEST(Lockstep, ARunDoesNotDependOnItsBatch) {
  const auto s = spec_from("scenario: {duration: 2.0, disturbance: {power_dbw: 20}}\n"
                           "axes: [{key: setpoints.force, values: [12]}]\n");
  const Scenario sc = point_scenario(s, {12.0});
  std::vector<std::uint64_t> many;
  for (std::uint64_t k = 0; k < 13; ++k) many.push_back(100 + k);
  const auto all = run_lockstep(sc, many);
  const std::uint64_t one[] = {109};
  const auto single = run_lockstep(sc, one);
  EXPECT_EQ(all[9].summary.max_abs_contact_yaw, single[0].summary.max_abs_contact_yaw);
  EXPECT_EQ(all[9].summary.force_mean, single[0].summary.force_mean);
  // And every run is the scalar loop's with the same seed.
  Scenario sc2 = sc;
  for (std::size_t k = 0; k < many.size(); ++k) {
    sc2.seed = many[k];
    EXPECT_EQ(all[k].summary.max_abs_contact_yaw, run_rigid(sc2, nullptr).max_abs_contact_yaw) << k;
  }
}

TEST(Boundary, LandsWithinToleranceOfTheActuatorBoundOfEq10) {
  // No disturbance, motors limited: at the operating point each motor gives m g / (4 cos theta)
  // (eq. 11's pitch), so the motors saturate exactly beyond theta_max = arccos(m g / (4 f_max))
  // (eq. 10), i.e. for F > m g tan(theta_max).
  const double mg = 1.4 * kGravity, f_act = mg * std::tan(std::acos(mg / (4 * 8.5)));
  const double tol = 0.05;
  const auto s = spec_from(R"(
scenario: {duration: 0.2, saturation: true, output: {rate: 0}}
seeds: 1
axes:
  - {key: setpoints.force, from: 20, to: 40, steps: 3}
  - {key: vehicle.max_motor_thrust, values: [8.5]}
boundary: {axis: setpoints.force, metric: p_saturated, threshold: 0.5, tolerance: 0.05})");
  const auto dir = wallpush::test::scratch("boundary");
  SweepOptions opt;
  opt.out = dir;
  opt.plots = false;
  opt.jobs = 2;
  run_sweep(s, kRigid, opt);
  const std::string b = wallpush::test::read_file(dir / "boundary.csv");
  // line,vehicle.max_motor_thrust,axis,metric,threshold,status,value,...
  const auto row = b.substr(b.find('\n') + 1);
  std::vector<std::string> f;
  std::stringstream ss(row);
  for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
  ASSERT_GE(f.size(), 8u) << b;
  EXPECT_EQ(f[5], "found");
  const double value = std::stod(f[6]);
  EXPECT_NEAR(value, f_act, tol) << "analytic " << f_act;
  EXPECT_LE(std::stod(f[8]) - std::stod(f[7]), tol);
  EXPECT_NEAR(f_act, 31.10, 0.01);  // eq. 10 for the report's vehicle: 1.155 rad
  std::filesystem::remove_all(dir);
}

TEST(StaticBounds, ActuatorAndFrictionMargins) {
  const auto s = spec_from("scenario: {setpoints: {force: 10, contact_yaw: 0.3}}\naxes: [{key: seed, values: [1]}]\n");
  const Scenario sc = point_scenario(s, {1.0});
  const StaticBounds b = static_bounds(sc);
  EXPECT_NEAR(b.max_pitch, 1.1550, 1e-4);
  EXPECT_NEAR(b.actuator_margin, b.max_pitch - std::atan(10 / (1.4 * kGravity)), 1e-12);
  // At the operating point the wall sees F cos(Psi) normal and F sin(Psi) lateral: the static
  // friction bound is mu_s cos(Psi) - sin(Psi) per newton (mu_s = 0.8 by default).
  EXPECT_NEAR(b.friction_margin, 10 * (0.8 * std::cos(0.3) - std::sin(0.3)), 1e-9);
}

}  // namespace
