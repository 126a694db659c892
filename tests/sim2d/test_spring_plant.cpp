// tests/sim2d/test_spring_plant.cpp: the spring plant's physics against the rigid model and
// against Coulomb friction, stepped directly or through the loop.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "measured.hpp"
#include "wallpush/sim2d/spring_plant.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/sliding/wall_slide.hpp"

namespace wallpush::sim2d {
namespace {

using test::Capture;

static_assert(Plant<SpringPlant>, "the spring plant satisfies the core's Plant concept");

constexpr double kH = 1e-3;  // s

/// Holds roll and pitch where the test puts them (zero torques keep them) and contact pitch at
/// zero; thrust T; yaw torque cancelling the wall's lateral force on the arm (measured) plus
/// a PD on contact yaw.
struct Pusher {
  const SpringPlant& p;
  double thrust;
  Command command(const SpringState& x) const {
    const double r = p.vehicle().contact_distance;
    const double tau_z = r * x.force_lateral - 2.0 * x.rigid[kContactYaw] - 0.3 * x.rigid[kContactYawRate];
    Command u;
    u.thrust = thrust;
    u.torque_yaw = tau_z / (std::cos(x.rigid[kPitch]) * std::cos(x.rigid[kRoll]));
    return u;
  }
  SpringState step(SpringState x, double roll, double pitch) const {
    x.rigid[kRoll] = roll;
    x.rigid[kPitch] = pitch;
    x.rigid[kContactPitch] = x.rigid[kContactPitchRate] = 0;
    return p.step(x, command(x), {}, kH);
  }
};

/// A plant pushing with pitch theta and thrust T, settled for n steps at zero roll.
struct Bench {
  VehicleParams v;
  SpringPlant p;
  Pusher push;
  double theta;
  SpringState x;
  Bench(const Spring2dConfig& c, double theta_, double thrust, int n = 200)
      : p(v, c, Integrator::euler), push{p, thrust}, theta(theta_), x(p.initial_state(RigidState::Zero())) {
    for (int i = 0; i < n; ++i) step(0.0);
  }
  /// Pushing at the design pitch with thrust m g / cos(theta): the weight carried, F = m g tan(theta).
  static double hover_thrust(double theta) { return VehicleParams{}.mass * kGravity / std::cos(theta); }
  void step(double roll) { x = push.step(x, roll, theta); }
};

Spring2dConfig config(double mu_s, double mu_k, double k = 1e5) {
  Spring2dConfig c;
  c.stiffness = k;
  c.friction_static = Schedule(mu_s);
  c.friction_kinetic = Schedule(mu_k);
  return c;
}

TEST(SpringPlant, ForceBalanceAtRest) {
  // Pitch 0.487 rad with T = m g / cos(theta): the horizontal thrust along the arm is
  // m g tan(theta) = 7.27 N. After 1 s at rest the wall's normal force must equal it within 2 %
  // and the arm must be compressed by F / k within 2 %.
  const double theta = 0.487, T = Bench::hover_thrust(theta), F = T * std::sin(theta);
  for (double k : {2e4, 1e5, 1e6}) {
    Bench b(config(0.8, 0.6, k), theta, T, 1000);
    const SpringState& x = b.x;
    const SpringPlant& p = b.p;
    EXPECT_NEAR(x.force_normal, F, 0.02 * F) << "k " << k;
    EXPECT_NEAR(x.force_lateral, 0.0, 1e-3 * F) << "k " << k;
    EXPECT_NEAR(p.spring_extension(x), -F / k, 0.02 * F / k) << "k " << k;
    EXPECT_TRUE(x.stick);
    // The contact rests at the wall frame's origin (b2_linearSlop accounted in the geometry).
    EXPECT_NEAR(x.ee_x, 0.0, 1e-4);
  }
}

TEST(SpringPlant, SlipStartsAtMuStaticAndSlidesAtMuKinetic) {
  // Normal force held (pitch fixed), lateral force rising (roll ramp): the load ratio on the
  // wall is tan(phi) / sin(theta). Slip must start when it reaches mu_s and the measured
  // Box2D contact ratio must be mu_k while sliding, both within 3 %.
  const double mu_s = 0.5, mu_k = 0.35, theta = 0.6;
  Bench b(config(mu_s, mu_k), theta, 15.0);
  const SpringState& x = b.x;
  double onset_ratio = -1;
  int slide_steps = 0;
  double ratio_sum = 0;
  int ratio_n = 0;
  for (int i = 0; i < 3000 && slide_steps < 300; ++i) {
    const double load = 0.7 * i / 3000.0;  // applied lateral/normal ratio, rising 0.23 per s
    const double roll = std::atan(load * std::sin(theta));
    const bool was_stuck = x.stick;
    b.step(roll);
    if (was_stuck && !x.stick && onset_ratio < 0) onset_ratio = std::tan(roll) / std::sin(theta);
    if (onset_ratio >= 0 && !x.stick) {
      ++slide_steps;
      if (slide_steps > 20) {  // after the switch to mu_k has taken effect
        ratio_sum += std::abs(x.force_lateral / x.force_normal);
        ++ratio_n;
      }
    }
  }
  ASSERT_GT(onset_ratio, 0) << "never slipped";
  wallpush::test::record_measured("slip onset",
                                  "slip onset at load ratio %.4f (mu_s %.2f), sliding ratio %.4f (mu_k %.2f)",
                                  onset_ratio, mu_s, ratio_sum / std::max(ratio_n, 1), mu_k);
  EXPECT_NEAR(onset_ratio, mu_s, 0.03 * mu_s);
  ASSERT_GT(ratio_n, 100);
  EXPECT_NEAR(ratio_sum / ratio_n, mu_k, 0.03 * mu_k);
  EXPECT_GT(std::abs(x.ee_vy), b.p.config().stick_velocity);  // really sliding
}

/// Under a sudden lateral load of `fraction` mu_s N for 0.5 s: the step of the first slip
/// (-1: none) and the tip's creep, m.
std::pair<int, double> sudden_load(int velocity_iterations, double fraction) {
  Spring2dConfig c = config(0.5, 0.35);
  c.velocity_iterations = velocity_iterations;
  const double theta = 0.6;
  Bench b(c, theta, 15.0);
  const double roll = std::atan(fraction * 0.5 * std::sin(theta)), y0 = b.x.ee_y;
  for (int i = 0; i < 500; ++i) {
    b.step(roll);
    if (!b.x.stick) return {i, std::abs(b.x.ee_y - y0)};
  }
  return {-1, std::abs(b.x.ee_y - y0)};
}

TEST(SpringPlant, IterationsHoldASuddenLoadBelowMuStatic) {
  // The 42:1 mass ratio: a sudden lateral load at 0.95 mu_s N must neither slip nor creep at
  // the default iteration counts (an unconverged Gauss-Seidel friction impulse lets the tip go).
  for (int it : {4, 8, 30}) {
    const auto [slip, creep] = sudden_load(it, 0.95);
    wallpush::test::record_measured(
        "velocity iterations " + std::to_string(it),
        "velocity iterations %d: sudden 0.95 mu_s N load: first slip at step %d, creep %.3g m", it, slip, creep);
  }
  const auto [slip, creep] = sudden_load(Spring2dConfig{}.velocity_iterations, 0.95);
  EXPECT_EQ(slip, -1);
  EXPECT_LT(creep, 1e-6);
}

/// Max |contact yaw (spring) - contact yaw (rigid)| over the samples of the report's step.
double step_response_difference(double stiffness) {
  Scenario s = test::shipped("spring-step-response.yaml", {"spring.stiffness=" + std::to_string(stiffness),
                                                            "friction.static=2.0", "friction.kinetic=1.5"});
  Capture rigid, spring;
  const RunSummary a = run_rigid(s, &rigid);
  const RunSummary b = run_spring2d(s, &spring);
  EXPECT_TRUE(a.stable && b.stable);
  EXPECT_EQ(rigid.rows.size(), spring.rows.size());
  const int k = rigid.col("contact_yaw");
  double d = 0;
  for (size_t i = 0; i < std::min(rigid.rows.size(), spring.rows.size()); ++i)
    d = std::max(d, std::abs(rigid.rows[i][k] - spring.rows[i][k]));
  EXPECT_EQ(b.plant_metrics[0].spec.name, "slip_events");
  EXPECT_EQ(b.plant_metrics[0].value, 0.0);
  return d;
}

TEST(SpringPlant, ConvergesToTheRigidModel) {
  // Noise-free fig. 10 step (0.2 rad): contact yaw within 5 % of the step at every sample, and
  // the difference shrinks as the arm stiffens.
  const double step = 0.2;
  const double d1 = step_response_difference(2e3), d2 = step_response_difference(2e4),
               d3 = step_response_difference(1e6);
  EXPECT_LT(d1, 0.05 * step);
  EXPECT_LT(d2, 0.05 * step);
  EXPECT_LT(d3, 0.05 * step);
  EXPECT_LT(d2, d1);
  EXPECT_LT(d3, d2);
}

/// Largest |lateral/normal| of a run, and its slip events.
std::pair<double, double> ramp_needs(const std::vector<std::string>& sets) {
  Scenario s = test::shipped("spring-force-ramp.yaml", sets);
  Capture c;
  const RunSummary r = run_spring2d(s, &c);
  EXPECT_TRUE(r.stable);
  const auto ratio = c.column("force_ratio");
  return {*std::max_element(ratio.begin(), ratio.end()), r.plant_metrics[0].value};
}

TEST(SpringPlant, SlipsOnlyWhenMuStaticIsBelowTheNeededRatio) {
  // The ramp under the report's disturbance needs some |lateral/normal|; with mu_s above it
  // nothing slips, with mu_s below it the end-effector slips.
  const std::vector<std::string> base{"duration=10", "output.rate=1000"};
  const auto [needed, events] = ramp_needs(base);
  EXPECT_EQ(events, 0.0);
  EXPECT_GT(needed, 0.05);
  EXPECT_LT(needed, 0.8);
  auto with = [&](double mu_s) {
    auto s = base;
    s.push_back("friction.static=" + std::to_string(mu_s));
    s.push_back("friction.kinetic=" + std::to_string(0.8 * mu_s));
    return ramp_needs(s).second;
  };
  EXPECT_EQ(with(1.05 * needed), 0.0);
  EXPECT_GE(with(0.9 * needed), 1.0);
}

/// Runs wall-slide-brake's controller for 5 s against a plant of the given friction, the
/// controller believing the brake released. Returns the tip's lateral travel. Motors unclipped:
/// against an engaged brake the yaw hold needs more than the rotors' 0.27 N m.
double slide_travel(double mu_s, double mu_k) {
  Scenario s = test::shipped("wall-slide-brake.yaml",
                             {"duration=5", "saturation=false", "setpoints.force=1.5", "setpoints.lateral=[[0, 0], [0.5, 0], [3, 0.1]]",
                              "friction.static=" + std::to_string(mu_s), "friction.kinetic=" + std::to_string(mu_k)});
  sliding::WallSlideController slide(find_controller("contact")->make(s), s.vehicle.contact_distance, nullptr,
                                     options_of<sliding::WallSlideConfig>(s.controller.options, "wall-slide"),
                                     Schedule(0.08));
  Capture c;
  const RunSummary r = run_spring2d(s, &c, &slide);
  EXPECT_TRUE(r.stable) << "mu_s " << mu_s << ": " << r.divergence_reason << " at " << r.diverged_at.value_or(0) << " s";
  const auto y = c.column("ee_y");
  double travel = 0;
  for (double v : y) travel = std::max(travel, std::abs(v - y.front()));
  return travel;
}

TEST(SpringPlant, BrakeReleasedSlidesEngagedHolds) {
  EXPECT_GT(slide_travel(0.08, 0.05), 0.08);  // towards the 0.1 m target
  // Engaged: the controller still pushes sideways, the tip must not creep more than the stick
  // threshold allows (stick_velocity over the run), in practice far less.
  const double held = slide_travel(0.8, 0.6);
  EXPECT_LT(held, 1e-3 * 5.0);
  EXPECT_LT(held, 1e-5);
}

TEST(SpringPlant, SameSeedSameRows) {
  Scenario s = test::shipped("slip-low-friction.yaml", {"duration=10"});
  Capture a, b;
  run_spring2d(s, &a);
  run_spring2d(s, &b);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i)
    for (size_t j = 0; j < a.rows[i].size(); ++j) ASSERT_EQ(a.rows[i][j], b.rows[i][j]) << "row " << i << " col " << j;
}

TEST(SpringPlant, SteppingAnOlderStateLeavesTheNewerOneAlone) {
  // A step continues the Box2D world of its state only when that state is the latest; stepping
  // an older one builds a fresh world from its values.
  const double theta = 0.487;
  Bench b(config(0.8, 0.6), theta, Bench::hover_thrust(theta), 0);
  const Pusher& push = b.push;
  const SpringState x0 = b.x;
  for (int i = 0; i < 100; ++i) b.step(0.02);
  const SpringState x = b.x;
  const SpringState branch = push.step(x0, 0.02, theta);  // x0's world has moved on: rebuilt
  EXPECT_EQ(branch.steps, 1);
  SpringState y = x, y2 = x;
  for (int i = 0; i < 100; ++i) y = push.step(y, 0.02, theta);  // the original world continues
  for (int i = 0; i < 100; ++i) y2 = push.step(y2, 0.02, theta);  // x's world is taken: rebuilt
  EXPECT_EQ(y.steps, 200);
  EXPECT_NEAR(y.rigid[kContactYaw], y2.rigid[kContactYaw], 1e-4);
  EXPECT_NEAR(y.force_normal, y2.force_normal, 1e-2);
}

TEST(SpringPlant, StiffnessLimitIsValidated) {
  const double k_max = spring2d_max_stiffness(1.4, 1e-3);
  EXPECT_NEAR(k_max, 5.6e6, 1e3);
  try {
    test::shipped("spring-step-response.yaml", {"spring.stiffness=1e7"});
    FAIL() << "accepted a stiffness above the limit";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "spring.stiffness");
    EXPECT_NE(std::string(e.what()).find("5.6e+06"), std::string::npos) << e.what();
  }
  // Just below the limit the plant is stable and the force right.
  const double theta = 0.487, T = Bench::hover_thrust(theta), F = T * std::sin(theta);
  const Bench b(config(0.8, 0.6, 0.9 * k_max), theta, T, 1000);
  const SpringState& x = b.x;
  EXPECT_NEAR(x.force_normal, F, 0.01 * F);
}

}  // namespace
}  // namespace wallpush::sim2d

namespace wallpush::sim2d {
namespace {

TEST(SpringPlant, BendingArmAboveNLFollowsTheStep) {
  // An arm with yaw stiffness k_b = 20 N m/rad > N r = 3.6 N m/rad: the step is still tracked.
  Scenario s = test::shipped("spring-step-response.yaml", {"spring.bending_stiffness=20"});
  EXPECT_TRUE(s.warnings.empty());
  test::Capture c;
  const RunSummary r = run_spring2d(s, &c);
  ASSERT_TRUE(r.stable);
  EXPECT_NEAR(c.rows.back()[c.col("contact_yaw")], 0.2, 0.01);
  EXPECT_LT(r.max_abs_contact_yaw, 0.25);
  // Below N r the scenario warns that the compressed arm buckles.
  EXPECT_FALSE(test::shipped("spring-step-response.yaml", {"spring.bending_stiffness=2"}).warnings.empty());
}

}  // namespace
}  // namespace wallpush::sim2d
