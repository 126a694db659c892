// tests/core/test_failures.cpp: numerical faults and exceptions end a run at the step they
// appear, with stable = false and a failure naming the quantity, the time and the source;
// no non-finite value reaches the time series.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "wallpush/run.hpp"

using namespace wallpush;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The rigid plant with a NaN injected into the roll rate from time t_bad on.
struct FaultyPlant : RigidPlant {
  double t_bad;
  mutable double t = 0;
  FaultyPlant(double tb) : RigidPlant(VehicleParams{}, Integrator::euler), t_bad(tb) {}
  State step(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
    State n = RigidPlant::step(x, u, w, h);
    t += h;
    if (t >= t_bad - 1e-12) n[kRollRate] = kNaN;
    return n;
  }
};

/// A user controller that misbehaves from t_bad on: NaN output or an exception.
struct BadController : Controller {
  std::unique_ptr<Controller> inner;
  double t_bad;
  bool throws;
  BadController(std::unique_ptr<Controller> c, double tb, bool th) : inner(std::move(c)), t_bad(tb), throws(th) {}
  std::string name() const override { return "user-bad"; }
  double period() const override { return inner->period(); }
  Command update(double t, const Measurement& y, const Setpoints& sp) override {
    Command u = inner->update(t, y, sp);
    if (t >= t_bad - 1e-12) {
      if (throws) throw std::runtime_error("boom");
      u.torque_yaw = kNaN;
    }
    return u;
  }
};

struct AllFinite : SampleSink {
  size_t rows = 0;
  bool finite = true;
  void columns(const std::vector<std::string>&) override {}
  void row(std::span<const double> v) override {
    ++rows;
    for (double x : v) finite &= std::isfinite(x);
  }
};

Scenario base() {
  Scenario s;
  s.duration = 2.0;
  s.setpoints.force = Schedule(5.0);
  s.initial[kPitch] = pitch_for_force(s.vehicle, 5.0);
  s.controller.model = s.vehicle;
  s.output.rate = 1000;
  resolve_gains(s);
  return s;
}
}  // namespace

TEST(Failures, NonFiniteInThePlantStateIsCaughtAtItsStep) {
  const Scenario s = base();
  const FaultyPlant plant(0.5);
  AllFinite rec;
  const RunSummary r = run_scenario(s, plant, s.initial, &rec);
  EXPECT_FALSE(r.stable);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->quantity, "roll_rate");
  EXPECT_EQ(r.failure->source, "plant rigid");
  EXPECT_NEAR(r.failure->time, 0.5, 1e-9);
  EXPECT_EQ(r.steps, 500);
  EXPECT_TRUE(rec.finite);
  EXPECT_EQ(rec.rows, 500u);  // rows at t = 0 .. 0.499 s, nothing after the fault
  const auto j = summary_json(s, r, design_contact_yaw(s.vehicle, {}), "rigid");
  EXPECT_EQ(j["failure"]["quantity"], "roll_rate");
  EXPECT_EQ(j["stable"], false);
}

TEST(Failures, NonFiniteControllerOutputIsNamed) {
  const Scenario s = base();
  BadController c(make_controller(s), 0.3, false);
  AllFinite rec;
  const RunSummary r = run_rigid(s, &rec, &c);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->quantity, "controller output torque_yaw");
  EXPECT_EQ(r.failure->source, "controller user-bad");
  EXPECT_NEAR(r.failure->time, 0.3, 1e-9);
  EXPECT_FALSE(r.stable);
  EXPECT_TRUE(rec.finite);
}

TEST(Failures, ThrowingUserControllerGetsTheSameTreatment) {
  const Scenario s = base();
  BadController c(make_controller(s), 0.2, true);
  const RunSummary r = run_rigid(s, nullptr, &c);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->quantity, "exception: boom");
  EXPECT_EQ(r.failure->source, "controller user-bad");
  EXPECT_NEAR(r.failure->time, 0.2, 1e-9);
  EXPECT_FALSE(r.stable);
}

TEST(Failures, StopFlagEndsTheRunEarly) {
  Scenario s = base();
  std::atomic<bool> stop{true};
  LoopConfig cfg = s.loop();
  cfg.stop = &stop;
  const RigidPlant plant(s.vehicle, s.integrator);
  auto c = make_controller(s);
  const Mixer m(s.vehicle, true);
  DisturbanceSource d({});
  std::mt19937_64 rng(1);
  const RunSummary r = simulate(plant, s.initial, *c, m, s.setpoints, d, rng, cfg);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.steps, 0);
}
