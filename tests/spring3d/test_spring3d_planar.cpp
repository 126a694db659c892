// tests/spring3d/test_spring3d_planar.cpp: spring3d with the
// planar constraint ((S9)-(S12) of spring3d_model.hpp: contact pitch and the tip's height held)
// against sim2d (Box2D 2.4.1: another engine, float32, an iterative solver and the rigid model's
// rotations) on the same lateral slip: onset, sliding force, slip distance and velocity; the
// residual explained by the yaw inertia (S12); how far the unconstrained spring3d is (the cone
// also carries the tip's weight, and the tip slides down: physics); and the option's parser.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "measured.hpp"
#include "sim2d/helpers.hpp"
#include "spring3d/slip_rows.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/spring3d/spring3d_plant.hpp"

namespace wallpush::spring3d {
namespace {

using sim2d::test::Capture;
using sim2d::test::shipped;

/// What a run shows of its first slip (rows at 1 kHz).
struct LateralSlip {
  bool slipped = false;
  double onset_t = 0;        ///< s, the first row not stuck
  double onset_mu_s = 0;     ///< mu_s(t) on the last stuck row
  double onset_ratio = 0;    ///< force_ratio on the last stuck row
  double lateral = 0;        ///< |force_lateral| / force_normal on the last stuck row
  double normal = 0;         ///< force_normal on the last stuck row, N
  double sliding_ratio = 1;  ///< the force_ratio / mu_k furthest from 1 over the window's sliding rows (from its 5th)
  double distance = 0;       ///< |ee_y| travelled in the window, m
  double velocity = 0;       ///< |lateral slip velocity| at the window's end, m/s
  double vertical = 0;       ///< |ee_z| travelled in the window (spring3d), m
};

/// The vehicle with I_roll = I_yaw (0.056 kg m^2): (S12)'s exact yaw inertia is then sim2d's I_psi
/// at every pitch.
const std::string kIsotropic = "vehicle={inertia: {roll: 0.056}}";

/// The lateral slip of report-step-response.yaml (7.27 N, no disturbance, the contact-yaw step to
/// 0.3 rad at 1 s: a lateral load of tan(0.3) = 0.309 of the push) while mu_s falls from 0.8 to 0
/// over 40 s (0.02 /s) with mu_k = 0.75 mu_s, on `plant` with `sets`; the window is `window` s
/// from the onset.
LateralSlip lateral_slip(const std::string& plant, std::vector<std::string> sets, double window) {
  sets.insert(sets.begin(), {"plant=" + plant, "duration=26", "output.rate=1000",
                             "setpoints.contact_yaw=[[0, 0], [1, 0], [1, 0.3]]", "friction.static=[[0, 0.8], [40, 0]]",
                             "friction.kinetic=[[0, 0.6], [40, 0]]"});
  Scenario s = shipped("report-step-response.yaml", sets);
  Capture c;
  run_on_plant(s, &c);
  LateralSlip o;
  const auto has = [&](const char* n) { return c.col(n) < static_cast<int>(c.names.size()); };
  const int t = c.col("t"), stick = c.col("stick"), ratio = c.col("force_ratio"), mus = c.col("mu_static"),
            muk = c.col("mu_kinetic"), ey = c.col("ee_y"), fn = c.col("force_normal"), fl = c.col("force_lateral");
  const int vy = has("ee_slip_velocity_y") ? c.col("ee_slip_velocity_y") : c.col("ee_slip_velocity");
  const std::size_t first = test::first_slip_row(c);
  if (first == 0) return o;
  o.slipped = true;
  const auto& last = c.rows[first - 1];
  o.onset_t = c.rows[first][t];
  o.onset_mu_s = last[mus];
  o.onset_ratio = last[ratio];
  o.normal = last[fn];
  o.lateral = std::abs(last[fl]) / last[fn];
  const std::size_t end = std::min(first + static_cast<std::size_t>(std::lround(window * 1000)), c.rows.size() - 1);
  for (std::size_t i = first + 5; i <= end; ++i)
    if (c.rows[i][stick] == 0 && std::abs(c.rows[i][ratio] / c.rows[i][muk] - 1) > std::abs(o.sliding_ratio - 1))
      o.sliding_ratio = c.rows[i][ratio] / c.rows[i][muk];
  o.distance = std::abs(c.rows[end][ey] - last[ey]);
  o.velocity = std::abs(c.rows[end][vy]);
  if (has("ee_z")) o.vertical = std::abs(c.rows[end][c.col("ee_z")] - last[c.col("ee_z")]);
  return o;
}

/// Records a slip's figures as the test's property `name` (with the window, when given).
void record(const char* name, const LateralSlip& o, double window = 0) {
  char key[96];
  if (window > 0)
    std::snprintf(key, sizeof key, "%s, %.1f s", name, window);
  else
    std::snprintf(key, sizeof key, "%s", name);
  wallpush::test::record_measured(
      key,
      "%s onset %.4f s at mu_s %.5f (ratio %.5f, lateral %.5f, N %.4f N); sliding ratio/mu_k %.5f; "
      "slid %.5g m at %.5g m/s (vertical %.3g m)",
      name, o.onset_t, o.onset_mu_s, o.onset_ratio, o.lateral, o.normal, o.sliding_ratio, o.distance, o.velocity,
      o.vertical);
}

double rel(double a, double b) { return std::abs(a / b - 1); }

TEST(Spring3dPlanar, AgreesWithSim2dOnTheLateralSlip) {
  // The constrained spring3d and sim2d on the same lateral slip, the vehicle
  // with I_roll = I_yaw so that the yaw inertia about the centre of mass is the same in both
  // (S12). Tolerances and why: sim2d detects the onset when Box2D's friction impulse is within
  // 1e-3 of mu_s and the tip already moves at stick_velocity (a step or more later), in float32
  // positions (1.2e-7 m near 1 m) with an iterative solver, and its roll and pitch are the rigid
  // model's, not the exact ones: the onset's mu_s within 1 % (measured 0.36 %), its time within
  // 0.1 s (measured 0.056 s; mu_s falls 0.002 in 0.1 s), the sliding force at mu_k N within 1 %
  // in each, and the slide's distance and velocity after 0.1 s and 0.2 s within 5 % (measured
  // 1.7-3.3 %).
  // Power: the same run with mu_k swapped for mu_s while sliding (friction.kinetic = the static
  // schedule) slides a fraction of sim2d's distance (checked below: off by more than 50 %), and
  // with the onset at mu_k (0.75 mu_s) the tip would slip 10 s earlier; the 1 % on the sliding
  // ratio separates mu_k from mu_s by 25x.
  for (const double window : {0.1, 0.2}) {
    const LateralSlip box = lateral_slip("spring2d", {kIsotropic}, window);
    const LateralSlip con = lateral_slip("spring3d", {kIsotropic, "planar.enabled=true"}, window);
    record("sim2d", box, window);
    record("spring3d planar", con, window);
    ASSERT_TRUE(box.slipped);
    ASSERT_TRUE(con.slipped);
    EXPECT_LT(rel(con.onset_ratio, con.onset_mu_s), 0.01);
    EXPECT_LT(rel(box.onset_ratio, box.onset_mu_s), 0.01);
    EXPECT_LT(rel(con.onset_mu_s, box.onset_mu_s), 0.01);
    EXPECT_NEAR(con.onset_t, box.onset_t, 0.1);
    EXPECT_NEAR(con.sliding_ratio, 1.0, 0.01);
    EXPECT_NEAR(box.sliding_ratio, 1.0, 0.01);
    EXPECT_EQ(con.vertical, 0.0);  // on the rail (S10)
    EXPECT_GT(box.distance, 0.01);  // a slide, not a creep: 1.2 cm after 0.1 s, 5.5 cm after 0.2 s
    EXPECT_LT(rel(con.distance, box.distance), 0.05) << window << " s";
    EXPECT_LT(rel(con.velocity, box.velocity), 0.05) << window << " s";
    const LateralSlip swapped = lateral_slip(
        "spring3d", {kIsotropic, "planar.enabled=true", "friction.kinetic=[[0, 0.8], [40, 0]]"}, window);
    record("spring3d planar, mu_k = mu_s", swapped, window);
    EXPECT_GT(rel(swapped.distance, box.distance), 0.5) << "the comparison cannot see mu_k swapped for mu_s";
  }
}

TEST(Spring3dPlanar, TheYawInertiaIsWhatRemainsOnTheReportVehicle) {
  // On the report's vehicle (I_roll 0.028, I_yaw 0.056 kg m^2) the exact yaw inertia at the
  // 0.49 rad pitch is 0.0499 kg m^2 (S12), 11 % under sim2d's I_psi: the lighter vehicle turns
  // faster as the tip slides and the slide after 0.2 s is 16 % longer and 18 % faster than
  // sim2d's (measured), while the onset and the sliding force still agree. Asserted: more than
  // 8 % and under 30 % off in velocity (physics of the exact rotations, not a bug), onset within
  // 1 %, sliding at mu_k within 1 %.
  const LateralSlip box = lateral_slip("spring2d", {}, 0.2);
  const LateralSlip con = lateral_slip("spring3d", {"planar.enabled=true"}, 0.2);
  record("sim2d, report vehicle", box);
  record("spring3d planar, report", con);
  ASSERT_TRUE(box.slipped && con.slipped);
  EXPECT_LT(rel(con.onset_mu_s, box.onset_mu_s), 0.01);
  EXPECT_NEAR(con.sliding_ratio, 1.0, 0.01);
  EXPECT_GT(rel(con.velocity, box.velocity), 0.08);
  EXPECT_LT(rel(con.velocity, box.velocity), 0.30);
  EXPECT_GT(con.velocity, box.velocity);  // the smaller inertia
}

TEST(Spring3dPlanar, UnconstrainedTheConeAlsoCarriesTheTipsWeight) {
  // The same run without the constraint: the cone carries the lateral load and the tip's weight
  // m_e g (the massless arm on the free servo hinge leaves the tip's weight to the wall,
  // docs/results.md "Where the tip first slips"), so it slips where
  // mu_s = hypot(F_y / N, m_e g / N) (within 0.5 %; measured 0.31284 against
  // hypot(0.30934, 0.0466) = 0.31283), earlier than sim2d (0.1-0.4 s; measured 0.23 s at
  // 0.02 /s), and slides down as well as sideways (measured 1.7 cm in 0.2 s).
  const LateralSlip box = lateral_slip("spring2d", {kIsotropic}, 0.2);
  const LateralSlip free = lateral_slip("spring3d", {kIsotropic}, 0.2);
  record("sim2d", box);
  record("spring3d unconstrained", free);
  ASSERT_TRUE(box.slipped && free.slipped);
  const VehicleParams v;
  const double weight = v.end_effector_mass * kGravity / free.normal;
  EXPECT_LT(rel(free.onset_mu_s, std::hypot(free.lateral, weight)), 0.005);
  EXPECT_GT(box.onset_t - free.onset_t, 0.1);
  EXPECT_LT(box.onset_t - free.onset_t, 0.4);
  EXPECT_GT(free.vertical, 0.005);
  EXPECT_NEAR(free.sliding_ratio, 1.0, 0.01);
}

TEST(Spring3dPlanar, TheOptionIsStrict) {
  const std::string path = sim2d::test::scenario_path("report-step-response.yaml");
  EXPECT_NO_THROW(load_scenario(path, {"plant=spring3d", "planar.enabled=true"}));
  EXPECT_NO_THROW(load_scenario(path, {"plant=spring3d", "planar.enabled=false"}));
  EXPECT_THROW(load_scenario(path, {"plant=spring3d", "planar.enable=true"}), InputError);  // unknown key
  EXPECT_THROW(load_scenario(path, {"plant=spring3d", "planar.enabled=3"}), InputError);    // not a boolean
  EXPECT_THROW(load_scenario(path, {"plant=spring3d", "planar.enabled=true", "initial.contact_pitch=0.1"}), InputError);
  EXPECT_THROW(load_scenario(path, {"plant=spring2d", "planar.enabled=true"}), InputError);  // spring3d's key
}

}  // namespace
}  // namespace wallpush::spring3d
