// tests/study/test_slip_study.cpp: the slip study on the 3-D contact plant:
// the lateral (B4) and vertical (B5) static bounds of bounds.hpp, and the shipped sweep
// scenarios/spring3d-slip-limit.yaml run reduced (its own file, a few keys overridden as with
// --set), checked against them: the bisected boundary against (B5) where the disturbance is
// small, and the direction of the first slips.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "cli_util.hpp"
#include "wallpush/study/bounds.hpp"
#include "wallpush/study/sweep.hpp"
#include "wallpush/vehicle.hpp"

namespace {

using namespace wallpush;
using namespace wallpush::study;

/// The report vehicle's tip weight, m_e g (N): (B5)'s vertical load at the operating point.
const double kTipWeight = 0.033 * kGravity;

/// A CSV file (no quoting) as rows of header -> field.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& p) {
  const auto lines = wallpush::test::read_lines(p);
  const auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (!l.empty() && l.back() == ',') f.emplace_back();
    return f;
  };
  std::vector<std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const auto h = split(lines[0]);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = split(lines[i]);
    std::map<std::string, std::string> r;
    for (std::size_t k = 0; k < h.size() && k < f.size(); ++k) r[h[k]] = f[k];
    rows.push_back(r);
  }
  return rows;
}

/// The shipped study with `edit` applied to its YAML (what --set does on the command line).
SweepSpec shipped_study(const std::function<void(YAML::Node&)>& edit) {
  const std::string file = std::string(WALLPUSH_SCENARIOS) + "/spring3d-slip-limit.yaml";
  YAML::Node root = YAML::LoadFile(file);
  edit(root);
  return parse_sweep(root, file, WALLPUSH_SCENARIOS);
}

std::filesystem::path run_study(const SweepSpec& s, const std::string& name, bool plots) {
  const auto dir = wallpush::test::scratch(name);
  SweepOptions opt;
  opt.out = dir;
  opt.plots = plots;
  opt.jobs = 2;
  run_sweep(s, registered_plants_run(), opt);
  return dir;
}

double field(const std::map<std::string, std::string>& r, const std::string& k) { return std::stod(r.at(k)); }

TEST(StaticBounds, LateralAndVerticalBoundsApart) {
  // Pushing at contact yaw Psi, the wall sees F cos(Psi) normal and F sin(Psi) sideways, so the
  // lateral bound binds at mu_s = tan(Psi); the vertical one carries only the tip's weight (the
  // thrust holds the vehicle), binding at mu_s = m_e g / (F cos(Psi)).
  const auto s = parse_sweep(YAML::Load("scenario: {plant: spring3d, setpoints: {force: 10, contact_yaw: 0.3}, "
                                        "friction: {static: 0.5, kinetic: 0.4}}\naxes: [{key: seed, values: [1]}]\n"),
                             "", ".");
  const StaticBounds b = static_bounds(point_scenario(s, {1.0}));
  const double fx = 10 * std::cos(0.3);
  EXPECT_NEAR(b.mu_lateral, std::tan(0.3), 1e-12);
  EXPECT_NEAR(b.mu_vertical, kTipWeight / fx, 1e-12);
  EXPECT_NEAR(b.lateral_margin, 0.5 * fx - 10 * std::sin(0.3), 1e-9);
  EXPECT_NEAR(b.vertical_margin, 0.5 * fx - kTipWeight, 1e-9);
  // The combined margin (B3) keeps the rigid model's wall force (no tip weight), as the
  // lateral margin does.
  EXPECT_NEAR(b.friction_margin, 0.5 * fx - 10 * std::sin(0.3), 1e-9);
}

TEST(SlipStudy, TheOnsetFollowsTheVerticalBoundWhereTheDisturbanceIsSmall) {
  // At -20 dBW (1 % of the report's disturbance's amplitude) and contact yaw 0 the lateral bound
  // is 0 and the vertical one, m_e g / F (B5), binds: the smallest mu_s that holds, bisected to
  // 0.004, is within 8 % + 0.004 of it (measured: +1.1 %, +2.9 %, -1.0 %, -2.0 % at 2, 8, 14,
  // 20 N). The run is all but deterministic here: each bracket's ends had p_slip 1 and 0. A
  // vertical load without the tip's weight (bound 0) or twice it (0.32 at 2 N) fails.
  const auto s = shipped_study([](YAML::Node& r) {
    r["scenario"]["disturbance"]["power_dbw"] = -20;
    r["seeds"] = 4;
    r["axes"][0]["steps"] = 4;  // 2, 8, 14, 20 N
    r["axes"][1]["from"] = 0.01;
    r["axes"][1]["to"] = 0.31;
    r["axes"][1]["steps"] = 4;  // 0.01, 0.11, 0.21, 0.31
    r["boundary"]["tolerance"] = 0.004;
  });
  const auto dir = run_study(s, "slip-study-small", false);
  const auto lines = read_csv(dir / "boundary.csv");
  ASSERT_EQ(lines.size(), 4u);
  for (const auto& l : lines) {
    const double f = field(l, "setpoints.force"), bound = kTipWeight / f;
    ASSERT_EQ(l.at("status"), "found") << f << " N";
    EXPECT_NEAR(field(l, "value"), bound, 0.08 * bound + 0.004) << f << " N: the vertical bound is " << bound;
  }
  // Below the vertical bound every run slips, and its first slip goes down the wall.
  int below = 0;
  for (const auto& p : read_csv(dir / "points.csv")) {
    if (p.at("kind") != "grid") continue;
    EXPECT_NEAR(field(p, "mu_bound_vertical"), kTipWeight / field(p, "setpoints.force"), 1e-12);
    EXPECT_EQ(field(p, "mu_bound_lateral"), 0.0);
    if (field(p, "friction.static") < 0.9 * field(p, "mu_bound_vertical")) {
      ++below;
      EXPECT_EQ(field(p, "p_slip"), 1.0);
      EXPECT_EQ(field(p, "first_slips_down"), 4.0);
      EXPECT_NEAR(field(p, "mean_first_slip_direction"), -std::numbers::pi / 2, 0.05);
    }
    if (field(p, "friction.static") > 1.5 * field(p, "mu_bound_vertical") + 0.01) {
      EXPECT_EQ(field(p, "p_slip"), 0.0);
    }
  }
  EXPECT_EQ(below, 5);  // (0.01, 0.11 at 2 N; 0.01 at 8, 14 and 20 N)
  std::filesystem::remove_all(dir);
}

TEST(SlipStudy, UnderTheReportsDisturbanceTheTipSlipsDownAtLowForceAndSidewaysAtHigh) {
  // The shipped study at its 20 dBW, two forces and two mu_s, 10 repeats each, maps drawn.
  // At 2 N both mu_s are under the vertical bound (0.162): every run slips, first down (the
  // disturbance does not matter: the tip's weight alone needs more than mu_s). At 20 N (bound
  // 0.016) the disturbance's contact-yaw swings load the tip sideways: at mu_s 0.14 we ask for
  // at least 7 of 10 first slips sideways (measured in the full study at 20 N: 12 of 20 at mu_s
  // 0.08 and 19 of 20 at 0.14 went sideways). Power: were sideways and down equally likely (p = 0.5),
  // 7 of 10 would pass with probability 17 %; at p = 0.3, 1.1 %; at the measured p >= 0.9 it
  // fails with probability 1.3 %.
  const auto s = shipped_study([](YAML::Node& r) {
    r["seeds"] = 10;
    r["axes"][0] = YAML::Load("{key: setpoints.force, values: [2, 20]}");
    r["axes"][1] = YAML::Load("{key: friction.static, values: [0.06, 0.14]}");
    r["boundary"] = YAML::Load("{axis: friction.static, metric: p_slip, threshold: 0.05, tolerance: 0.04}");
  });
  const auto dir = run_study(s, "slip-study-report", true);
  std::map<std::pair<double, double>, std::map<std::string, std::string>> grid;
  for (const auto& p : read_csv(dir / "points.csv"))
    if (p.at("kind") == "grid") grid[{field(p, "setpoints.force"), field(p, "friction.static")}] = p;
  ASSERT_EQ(grid.size(), 4u);
  for (double mu : {0.06, 0.14}) {
    const auto& p = grid.at({2.0, mu});
    EXPECT_EQ(field(p, "p_slip"), 1.0) << mu;
    EXPECT_EQ(field(p, "first_slips_down"), 10.0) << mu;
    EXPECT_NEAR(field(p, "mean_first_slip_direction"), -std::numbers::pi / 2, 0.1) << mu;
  }
  EXPECT_GE(field(grid.at({20.0, 0.14}), "first_slips_sideways"), 7.0);
  // The map's arrows: one per point, pointing down at 2 N.
  const auto arrows = wallpush::test::read_lines(dir / "slip_direction.dat");
  int down = 0;
  for (std::size_t i = 1; i < arrows.size(); ++i) {
    std::istringstream in(arrows[i]);
    double x, y, dx, dy;
    in >> x >> y >> dx >> dy;
    if (x == 2.0) down += dy < 0 && std::abs(dx) < 0.2 * std::abs(dy);
  }
  EXPECT_EQ(arrows.size(), 5u);
  EXPECT_EQ(down, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
