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

#include "helpers.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string err;
};

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wallpush-sim2d-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Result wallpush(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(WALLPUSH_EXE) + " " + args + " > /dev/null 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  std::ifstream f(err);
  std::stringstream ss;
  ss << f.rdbuf();
  return {WEXITSTATUS(rc), ss.str()};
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
  ASSERT_EQ(wallpush("run " + scenario("spring-step-response.yaml") + " -o " + (d / "step").string(), d).code, 0);
  auto j = summary(d / "step");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["plant"], "spring2d");
  EXPECT_EQ(j["slip_events"].get<double>(), 0.0);
  for (const char* png : {"ee_position.png", "force_ratio.png", "angles.png"}) {
    if (!fs::exists(d / "step" / "plots.log")) {
      EXPECT_TRUE(fs::exists(d / "step" / png)) << png;
    }
  }

  ASSERT_EQ(wallpush("run --no-plots " + scenario("spring-force-ramp.yaml") + " -o " + (d / "ramp").string(), d).code, 0);
  j = summary(d / "ramp");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["slip_events"].get<double>(), 0.0);
  EXPECT_GT(j["contact_force"]["max"].get<double>(), 14.0);  // the ramp reached 15 N (plus the disturbance)

  ASSERT_EQ(wallpush("run --no-plots " + scenario("slip-low-friction.yaml") + " -o " + (d / "slip").string(), d).code, 0);
  j = summary(d / "slip");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_GE(j["slip_events"].get<double>(), 1.0);
  EXPECT_GT(j["max_slip_distance"].get<double>(), 1e-3);
  EXPECT_GT(j["time_slipping"].get<double>(), 0.0);

  ASSERT_EQ(wallpush("run --no-plots " + scenario("wall-slide-brake.yaml") + " -o " + (d / "slide").string(), d).code, 0);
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
  const Result r = wallpush("run --no-plots " + scenario("report-step-response.yaml") + " --set plant=spring2d -o " +
                                (d / "out").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = summary(d / "out");
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_EQ(j["plant"], "spring2d");
  EXPECT_LT(j["settling_time_contact_yaw"].get<double>(), 3.0);
  fs::remove_all(d);
}

TEST(Sim2dCli, BadInputExitsTwoWithOneLine) {
  const fs::path d = temp_dir("bad");
  const std::array<std::pair<const char*, const char*>, 5> cases{{
      {"--set friction.static=0.5 --set friction.kinetic=0.6", "friction.kinetic"},
      {"--set spring.stiffness=-5", "spring.stiffness"},
      {"--set spring.stiffness=1e8", "k_max"},
      {"--set vehicle.end_effector_mass=0", "end_effector_mass"},
      {"--set vehicle.end_effector_mass=-0.01", "end_effector_mass"},
  }};
  for (const auto& [sets, needle] : cases) {
    const Result r = wallpush("run --no-plots " + scenario("spring-step-response.yaml") + " " + sets + " -o " +
                                  (d / "out").string(), d);
    EXPECT_EQ(r.code, 2) << sets << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << sets << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << sets << ": " << r.err;
  }
  fs::remove_all(d);
}

TEST(Sim2dCli, SameSeedTwiceIsByteIdentical) {
  const fs::path d = temp_dir("seed");
  for (const char* o : {"a", "b"})
    ASSERT_EQ(wallpush("run --no-plots " + scenario("slip-low-friction.yaml") + " --set duration=10 --seed 7 -o " +
                           (d / o).string(), d).code, 0);
  EXPECT_EQ(read(d / "a" / "timeseries.csv"), read(d / "b" / "timeseries.csv"));
  auto a = summary(d / "a"), b = summary(d / "b");
  for (auto* j : {&a, &b})
    for (const char* k : {"wall_time_s", "steps_per_second"}) j->erase(k);
  EXPECT_EQ(a.dump(), b.dump());
  fs::remove_all(d);
}

}  // namespace
