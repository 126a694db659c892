// tests/core/test_controllers.cpp: conformance of every controller to the interface, the
// report's control laws (eqs. 11, 19, 27, 28) by value, and torque form == rate form.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "wallpush/baseline_controller.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/run.hpp"

using namespace wallpush;

namespace {
ContactGains report_gains() {
  const ContactYawDesign d = design_contact_yaw(VehicleParams{}, DesignInputs{});
  ContactGains g;
  g.K = d.K;
  g.N = d.N;
  return g;
}

Measurement sample_measurement() {
  Measurement y;
  y.contact_yaw = 0.05; y.contact_yaw_rate = -0.1; y.roll = 0.02; y.roll_rate = 0.3;
  y.pitch = 0.4; y.pitch_rate = 0.05; y.yaw = 0.05; y.yaw_rate = -0.1;
  y.contact_pitch = 0.01; y.contact_pitch_rate = 0.02; y.x = -0.5; y.z = 0.005; y.vz = 0.01;
  return y;
}

std::vector<std::unique_ptr<Controller>> all_controllers() {
  const VehicleParams v;
  std::vector<std::unique_ptr<Controller>> c;
  c.push_back(std::make_unique<ContactController>(v, report_gains(), 0.02));
  c.push_back(std::make_unique<ContactRateController>(v, report_gains(), 0.02, 0.001, RateLoopGains{}));
  c.push_back(std::make_unique<BaselineController>(v, BaselineGains{}, 0.02));
  return c;
}
}  // namespace

TEST(ControllerConformance, EveryControllerIsDeterministicFiniteAndHoldsEquilibrium) {
  const VehicleParams v;
  for (auto& c : all_controllers()) {
    SCOPED_TRACE(c->name());
    EXPECT_GT(c->period(), 0);
    const Measurement y = sample_measurement();
    const Setpoints sp{5.0, 0.0, 0.0, 0.0};
    c->reset();
    const Command a = c->update(0, y, sp);
    c->update(0.001, y, sp);
    c->reset();
    const Command b = c->update(0, y, sp);
    EXPECT_EQ(a.thrust, b.thrust);
    EXPECT_EQ(a.torque_roll, b.torque_roll);
    EXPECT_EQ(a.torque_yaw, b.torque_yaw);
    for (double x : {a.thrust, a.torque_roll, a.torque_pitch, a.torque_yaw}) EXPECT_TRUE(std::isfinite(x));
    // At the equilibrium for F_sp (pitch from eq. 11, all else zero) the torques vanish and the
    // thrust carries the weight.
    Measurement eq;
    eq.pitch = pitch_for_force(v, 5.0);
    eq.x = -v.contact_distance;
    c->reset();
    const Command e = c->update(0, eq, sp);
    EXPECT_NEAR(e.torque_roll, 0, 1e-12);
    EXPECT_NEAR(e.torque_yaw, 0, 1e-12);
    EXPECT_NEAR(e.torque_pitch, 0, 1e-9);
    EXPECT_NEAR(e.thrust * std::cos(eq.pitch), v.mass * kGravity, 1e-9);
  }
}

TEST(ContactController, TorqueFormIsEq19And27ByValue) {
  const VehicleParams v;
  const ContactGains g = report_gains();
  ContactController c(v, g, 0.02);
  const Measurement y = sample_measurement();
  const Setpoints sp{10.0, 0.1, 0.0, 0.0};
  const Command u = c.update(0, y, sp);
  const Eigen::Vector4d x(y.contact_yaw, y.contact_yaw_rate, y.roll, y.roll_rate);
  const Eigen::Vector2d tau = g.N * Eigen::Vector2d(0.1, 0.1) - g.K * x;
  EXPECT_NEAR(u.torque_roll, tau[0], 1e-15);
  EXPECT_NEAR(u.torque_yaw, tau[1], 1e-15);
  EXPECT_NEAR(u.torque_pitch, 12.9 * (std::atan(10.0 / (1.4 * 9.81)) - 0.4) - 2.0 * 0.05, 1e-12);
  // Altitude PD with attitude feed-forward (section 5.2).
  EXPECT_NEAR(u.thrust, (1.4 * 9.81 + 54.0 * (0 - 0.005) - 18.0 * 0.01) / (std::cos(0.4) * std::cos(0.02)), 1e-12);
}

TEST(ContactController, RateFormEqualsTorqueFormWhenLoopsRunAtThePlantRate) {
  Scenario s;
  s.duration = 4.0;
  s.controller.rate = 1000;  // outer = inner = plant rate
  s.controller.options = ContactRateOptions{1000.0, {}};
  s.setpoints.contact_yaw = Schedule({{0, 0}, {0.5, 0}, {0.5, 0.2}});
  s.setpoints.force = Schedule(8.0);
  s.initial[kPitch] = pitch_for_force(s.vehicle, 8.0);
  s.initial[kRoll] = 0.03;
  s.output.rate = 1000;
  s.controller.model = s.vehicle;
  resolve_gains(s);
  struct Rec : SampleSink {
    std::vector<std::vector<double>> rows;
    void columns(const std::vector<std::string>&) override {}
    void row(std::span<const double> v) override { rows.emplace_back(v.begin(), v.end()); }
  } torque, rate;
  s.controller.type = "contact";
  run_rigid(s, &torque);
  s.controller.type = "contact-rate";
  run_rigid(s, &rate);
  ASSERT_EQ(torque.rows.size(), rate.rows.size());
  double worst = 0;
  for (size_t k = 0; k < torque.rows.size(); ++k)
    for (size_t i = 1; i < 13; ++i) worst = std::max(worst, std::abs(torque.rows[k][i] - rate.rows[k][i]));
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(torque.rows.back()[1], 0.2, 0.01);  // and the step was actually made

  // At the report's split (50 Hz outer, 1 kHz inner) the forms differ, but little.
  s.controller.rate = 50;
  Rec t50, r50;
  s.controller.type = "contact";
  run_rigid(s, &t50);
  s.controller.type = "contact-rate";
  run_rigid(s, &r50);
  double dmax = 0;
  for (size_t k = 0; k < t50.rows.size(); ++k) dmax = std::max(dmax, std::abs(t50.rows[k][1] - r50.rows[k][1]));
  EXPECT_GT(dmax, 1e-6);
  EXPECT_LT(dmax, 0.02);  // within 10 % of the 0.2 rad step
}

TEST(BaselineController, PushesWithTheForceSetpointAtRest) {
  const VehicleParams v;
  BaselineController c(v, BaselineGains{}, 0.02);
  Measurement y;
  y.x = -v.contact_distance;
  y.pitch = pitch_for_force(v, 3.0);
  const Command u = c.update(0, y, {3.0, 0, 0, 0});
  // The position offset F/(m kp) makes the world-frame x force equal to F_sp.
  EXPECT_NEAR(u.thrust * std::sin(y.pitch), 3.0, 1e-9);
  EXPECT_NEAR(u.thrust * std::cos(y.pitch), v.mass * kGravity, 1e-9);
}

TEST(ContactController, NoPathRunsOnUnsetGains) {
  // A parsed scenario has its gains resolved (the design of its vehicle);
  // gains never designed nor given are NaN and refused by the controller and by make_controller.
  const Scenario parsed = load_scenario(std::string(WALLPUSH_SCENARIOS) + "/report-step-response.yaml");
  EXPECT_TRUE(parsed.controller.gains_resolved);
  const ContactYawDesign d = design_contact_yaw(parsed.controller.model, parsed.controller.design);
  EXPECT_EQ(parsed.controller.gains.K, d.K);
  EXPECT_EQ(parsed.controller.gains.N, d.N);
  EXPECT_FALSE(ContactGains{}.K.allFinite());
  EXPECT_THROW(ContactController(VehicleParams{}, ContactGains{}, 0.02), std::invalid_argument);
  EXPECT_THROW(ContactRateController(VehicleParams{}, ContactGains{}, 0.02, 0.001, RateLoopGains{}),
               std::invalid_argument);
  ContactGains nan_k = report_gains();
  nan_k.K(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ContactController(VehicleParams{}, nan_k, 0.02), std::invalid_argument);
  Scenario by_hand;  // built in code, never resolved
  EXPECT_THROW(make_controller(by_hand), std::logic_error);
  by_hand.controller.type = "baseline";  // needs no contact gains
  EXPECT_NE(make_controller(by_hand), nullptr);
  resolve_gains(by_hand);
  by_hand.controller.type = "contact";
  EXPECT_NE(make_controller(by_hand), nullptr);
}
