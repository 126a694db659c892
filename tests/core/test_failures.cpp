// tests/core/test_failures.cpp: numerical faults and exceptions end a run at the step they
// appear, with stable = false and a failure naming the quantity, the time and the source;
// no non-finite value reaches the time series.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "fault_injection.hpp"
#include "wallpush/run.hpp"

using namespace wallpush;
using test::AllFinite;
using test::BadController;
using test::expect_failure;
using test::kNaN;

namespace {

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
  expect_failure(r, &rec, "roll_rate", "plant rigid", 0.5, 500);  // rows at t = 0 .. 0.499 s
  EXPECT_EQ(r.steps, 500);
  const auto j = summary_json(s, r, design_contact_yaw(s.vehicle, {}), "rigid");
  EXPECT_EQ(j["failure"]["quantity"], "roll_rate");
  EXPECT_EQ(j["stable"], false);
}

TEST(Failures, NonFiniteControllerOutputIsNamed) {
  const Scenario s = base();
  BadController c(make_controller(s), 0.3, false);
  AllFinite rec;
  expect_failure(run_rigid(s, &rec, &c), &rec, "controller output torque_yaw", "controller user-bad", 0.3, 300);
}

TEST(Failures, ThrowingUserControllerGetsTheSameTreatment) {
  const Scenario s = base();
  BadController c(make_controller(s), 0.2, true);
  expect_failure(run_rigid(s, nullptr, &c), nullptr, "exception: boom", "controller user-bad", 0.2, 0);
}

TEST(Failures, StopFlagEndsTheRunEarly) {
  Scenario s = base();
  std::atomic<bool> stop{true};
  LoopConfig cfg = s.loop();
  cfg.stop = &stop;
  const RigidPlant plant(s.vehicle, s.integrator);
  auto c = make_controller(s);
  const Mixer m(s.vehicle, true);
  DisturbanceSource d({}, 1);
  const RunSummary r = simulate(plant, s.initial, *c, m, s.setpoints, d, cfg);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.steps, 0);
}

namespace {
/// The rigid plant with one extra time-series column that turns NaN from t_bad on while the
/// state stays finite: a value no state check sees.
struct NaNColumnPlant : RigidPlant {
  static constexpr std::array<OutputSpec, 1> kExtraColumns{{{"probe", "1"}}};
  double t_bad;
  NaNColumnPlant(double tb) : RigidPlant(VehicleParams{}, Integrator::euler), t_bad(tb) {}
  mutable double t = 0;
  State step(const State& x, const Command& u, const AngularDisturbance& w, double h) const {
    t += h;
    return RigidPlant::step(x, u, w, h);
  }
  void extra_values(const State&, std::span<double> out) const { out[0] = t >= t_bad - 1e-12 ? kNaN : t; }
};
}  // namespace

TEST(Failures, ANonFiniteColumnIsCaughtByNameAndItsRowIsNotWritten) {
  const Scenario s = base();
  const NaNColumnPlant plant(0.25);
  AllFinite rec;
  expect_failure(run_scenario(s, plant, s.initial, &rec), &rec, "probe", "plant rigid", 0.25, 250);
  EXPECT_NEAR(rec.last_t, 0.249, 1e-12);
}
