// tests/sim2d/test_failures.cpp: numerical faults on the spring plant. A non-finite value in its
// state (also a velocity that is not a column) or in its Box2D contact forces, a NaN from the
// controller and a throwing user controller each end the run at the step they appear, with
// stable = false and a failure naming the quantity, the time and the plant or controller; the
// time series stops before that step, with only finite numbers in it.
#include <gtest/gtest.h>

#include "fault_injection.hpp"
#include "helpers.hpp"
#include "wallpush/sim2d/spring_plant.hpp"

namespace wallpush::sim2d {
namespace {

using wallpush::test::AllFinite;
using wallpush::test::BadController;
using wallpush::test::expect_failure;
using wallpush::test::kNaN;

/// The spring plant with a NaN written into one quantity of every state from t_bad on.
struct FaultySpringPlant : SpringPlant {
  enum class Where { slip_velocity, contact_force, yaw_rate };
  Where where;
  double t_bad;
  FaultySpringPlant(const Scenario& s, Where w, double tb)
      : SpringPlant(s.vehicle, spring_config(s), s.integrator), where(w), t_bad(tb) {}
  State step(const State& x, const Command& u, const AngularDisturbance& d, double h) const {
    State y = SpringPlant::step(x, u, d, h);
    if (y.t >= t_bad - 1e-12) {
      if (where == Where::slip_velocity) y.ee_vy = kNaN;
      if (where == Where::contact_force) y.force_normal = kNaN;
      if (where == Where::yaw_rate) y.yaw_rate = kNaN;
    }
    return y;
  }
};

Scenario scenario() { return test::shipped("spring-step-response.yaml", {"duration=1", "output.rate=1000"}); }

/// Runs the faulty plant and checks the failure, its summary.json entry and the rows before it.
void expect_plant_fault(FaultySpringPlant::Where where, const std::string& quantity) {
  const Scenario s = scenario();
  const FaultySpringPlant plant(s, where, 0.5);
  AllFinite rec;
  const RunSummary r = run_scenario(s, plant, plant.initial_state(s.initial), &rec);
  expect_failure(r, &rec, quantity, "plant spring2d", 0.5, 500);  // t = 0 .. 0.499 s
  EXPECT_EQ(r.steps, 500);
  EXPECT_NEAR(rec.last_t, 0.499, 1e-12);
  const auto j = summary_json(s, r, design_contact_yaw(s.controller.model, s.controller.design), "spring2d");
  EXPECT_EQ(j["stable"], false);
  EXPECT_EQ(j["failure"]["quantity"], quantity);
  EXPECT_EQ(j["failure"]["source"], "plant spring2d");
  EXPECT_NEAR(j["failure"]["time"].get<double>(), 0.5, 1e-9);
}

TEST(SpringFailures, NonFiniteSlipVelocityInTheStateIsCaughtAtItsStep) {
  expect_plant_fault(FaultySpringPlant::Where::slip_velocity, "ee_slip_velocity");
}

TEST(SpringFailures, NonFiniteContactForceIsNamed) {
  expect_plant_fault(FaultySpringPlant::Where::contact_force, "force_normal");
}

TEST(SpringFailures, NonFiniteVelocityThatIsNotAColumnIsCaughtToo) {
  expect_plant_fault(FaultySpringPlant::Where::yaw_rate, "yaw_rate");
}

TEST(SpringFailures, ControllerNaNOnTheSpringPlant) {
  const Scenario s = scenario();
  BadController c(make_controller(s), 0.3, false);
  AllFinite rec;
  expect_failure(run_spring2d(s, &rec, &c), &rec, "controller output torque_yaw", "controller user-bad", 0.3, 300);
}

TEST(SpringFailures, ThrowingUserControllerOnTheSpringPlant) {
  const Scenario s = scenario();
  BadController c(make_controller(s), 0.2, true);
  AllFinite rec;
  expect_failure(run_spring2d(s, &rec, &c), &rec, "exception: boom", "controller user-bad", 0.2, 200);
}

}  // namespace
}  // namespace wallpush::sim2d
