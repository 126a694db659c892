// tests/sim2d/test_cli.cpp: the spring plant through the `wallpush` program: the shipped
// scenarios and their claims, bad input (exit 2, one line), byte-identical reruns.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_util.hpp"
#include "helpers.hpp"

namespace {

namespace fs = std::filesystem;
using wallpush::test::CliResult;
using wallpush::test::concat;
using wallpush::test::run_cli;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wallpush-sim2d-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json summary(const fs::path& out) { return nlohmann::json::parse(read(out / "summary.json")); }

std::string scenario(const std::string& name) { return wallpush::sim2d::test::scenario_path(name); }

TEST(Sim2dCli, ShippedScenariosKeepTheirClaims) {
  const fs::path d = temp_dir("shipped");
  ASSERT_EQ(run_cli({"run", scenario("spring-step-response.yaml"), "-o", (d / "step").string()}).code, 0);
  auto j = summary(d / "step");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["plant"], "spring2d");
  EXPECT_EQ(j["slip_events"].get<double>(), 0.0);
  for (const char* png : {"ee_position.png", "force_ratio.png", "angles.png"}) {
    if (!fs::exists(d / "step" / "plots.log")) {
      EXPECT_TRUE(fs::exists(d / "step" / png)) << png;
    }
  }

  ASSERT_EQ(run_cli({"run", "--no-plots", scenario("spring-force-ramp.yaml"), "-o", (d / "ramp").string()}).code, 0);
  j = summary(d / "ramp");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["slip_events"].get<double>(), 0.0);
  EXPECT_GT(j["contact_force"]["max"].get<double>(), 14.0);  // the ramp reached 15 N (plus the disturbance)

  ASSERT_EQ(run_cli({"run", "--no-plots", scenario("slip-low-friction.yaml"), "-o", (d / "slip").string()}).code, 0);
  j = summary(d / "slip");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_GE(j["slip_events"].get<double>(), 1.0);
  EXPECT_GT(j["max_slip_distance"].get<double>(), 1e-3);
  EXPECT_GT(j["time_slipping"].get<double>(), 0.0);

  ASSERT_EQ(run_cli({"run", "--no-plots", scenario("wall-slide-brake.yaml"), "-o", (d / "slide").string()}).code, 0);
  j = summary(d / "slide");
  EXPECT_TRUE(j["stable"].get<bool>());
  // The tip ends within 1 cm of 0.3 m and does not move once the brake is on again (t >= 7 s).
  std::ifstream csv(d / "slide" / "timeseries.csv");
  std::string line;
  std::getline(csv, line);
  int k_t = -1, k_y = -1, i = 0;
  for (std::stringstream h(line); std::getline(h, line, ','); ++i) {
    if (line == "t") k_t = i;
    if (line == "ee_y") k_y = i;
  }
  double y_brake = NAN, y_last = NAN, drift = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    for (std::stringstream r(line); std::getline(r, line, ',');) v.push_back(std::stod(line));
    if (v[k_t] >= 7.2 && std::isnan(y_brake)) y_brake = v[k_y];
    if (!std::isnan(y_brake)) drift = std::max(drift, std::abs(v[k_y] - y_brake));
    y_last = v[k_y];
  }
  EXPECT_NEAR(y_last, 0.3, 0.01);
  EXPECT_LT(drift, 1e-5);
  fs::remove_all(d);
}

TEST(Sim2dCli, ReportScenarioRunsOnTheSpringPlant) {
  const fs::path d = temp_dir("report");
  const CliResult r = run_cli(
      {"run", "--no-plots", scenario("report-step-response.yaml"), "--set", "plant=spring2d", "-o", (d / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = summary(d / "out");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["plant"], "spring2d");
  EXPECT_LT(j["settling_time_contact_yaw"].get<double>(), 3.0);
  fs::remove_all(d);
}

TEST(Sim2dCli, BadInputExitsTwoWithOneLine) {
  const fs::path d = temp_dir("bad");
  const std::array<std::pair<std::vector<std::string>, const char*>, 5> cases{{
      {{"--set", "friction.static=0.5", "--set", "friction.kinetic=0.6"}, "friction.kinetic"},
      {{"--set", "spring.stiffness=-5"}, "spring.stiffness"},
      {{"--set", "spring.stiffness=1e8"}, "k_max"},
      {{"--set", "vehicle.end_effector_mass=0"}, "end_effector_mass"},
      {{"--set", "vehicle.end_effector_mass=-0.01"}, "end_effector_mass"},
  }};
  for (const auto& [set_args, needle] : cases) {
    const std::string sets = ::testing::PrintToString(set_args);  // for the messages
    const CliResult r =
        run_cli(concat(concat({"run", "--no-plots", scenario("spring-step-response.yaml")}, set_args), {"-o", (d / "out").string()}));
    EXPECT_EQ(r.code, 2) << sets << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << sets << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << sets << ": " << r.err;
  }
  fs::remove_all(d);
}

// The height keys of the wall-slide controller (W7-W8, W10) act on spring3d only: on the
// planar plant they are refused (exit 2, one line naming the key), not read and ignored, and no
// output folder is left. Without the refusal the run exits 0 and writes the folder.
TEST(Sim2dCli, WallSlideHeightKeysAreRefusedOnTheSpringPlant) {
  const fs::path d = temp_dir("wall-slide-height");
  for (const char* key : {"vertical_kp", "contact_pitch_kp", "step_gain", "step_tolerance"}) {
    const std::string set = std::string("controller.") + key + "=0.1";
    const CliResult r = run_cli({"run", "--no-plots", scenario("wall-slide-brake.yaml"), "--set", set, "-o", (d / "out").string()});
    EXPECT_EQ(r.code, 2) << set << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << set << ": " << r.err;
    EXPECT_NE(r.err.find(std::string("controller.") + key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("spring3d"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << set;
  }
  fs::remove_all(d);
}

TEST(Sim2dCli, SameSeedTwiceIsByteIdentical) {
  const fs::path d = temp_dir("seed");
  for (const char* o : {"a", "b"})
    ASSERT_EQ(run_cli({"run", "--no-plots", scenario("slip-low-friction.yaml"), "--set", "duration=10", "--seed", "7", "-o",
                       (d / o).string()})
                  .code,
              0);
  EXPECT_EQ(read(d / "a" / "timeseries.csv"), read(d / "b" / "timeseries.csv"));
  auto a = summary(d / "a"), b = summary(d / "b");
  for (auto* j : {&a, &b})
    for (const char* k : {"wall_time_s", "steps_per_second"}) j->erase(k);
  EXPECT_EQ(a.dump(), b.dump());
  fs::remove_all(d);
}

}  // namespace
