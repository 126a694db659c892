// tests/core/test_cli_design.cpp: `wallpush design` end to end: JSON keys, eq. 24, refusal
// of an unstabilisable design from a scenario.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

using namespace wallpush::test;

TEST(CliDesign, JsonHasTheKeysAndReproducesEq24WithTheReportMatrices) {
  const CliResult r = run_cli({"design", "--report-matrices", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"theta_bar", "thrust", "A", "B", "Q", "R", "K", "N", "closed_loop_poles"})
    EXPECT_TRUE(j.contains(k)) << k;
  const double eq24[2][4] = {{0.9888, 0.5503, 2.9306, 0.4204}, {0.0667, 0.0275, 0.0870, 0.0076}};
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(j["K"][i][k].get<double>(), eq24[i][k], 2e-3);
  ASSERT_EQ(j["closed_loop_poles"].size(), 4u);
  for (const auto& p : j["closed_loop_poles"]) {
    ASSERT_EQ(p.size(), 2u);
    EXPECT_LT(p[0].get<double>(), 0.0);
  }
  EXPECT_NEAR(j["theta_bar"].get<double>(), 0.48702, 1e-5);
}

TEST(CliDesign, VehicleFileAndForceRangeChangeTheOperatingPoint) {
  const auto dir = scratch("design");
  write_file(dir / "heavy.yaml", "name: heavy\nmass: 2.0\nmax_motor_thrust: 10.0\n");
  const CliResult r = run_cli({"design", "--json", "--vehicle", (dir / "heavy.yaml").string(), "--force-range", "5", "20"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double mg = 2.0 * 9.81;
  EXPECT_NEAR(j["theta_bar"].get<double>(), 0.5 * (std::atan(5 / mg) + std::atan(20 / mg)), 1e-12);
  EXPECT_NEAR(j["thrust"].get<double>(), mg / std::cos(j["theta_bar"].get<double>()), 1e-9);
  write_file(dir / "bad.yaml", "mass: 2.0\nmax_motor_thrust: 4.0\n");
  const CliResult b = run_cli({"design", "--vehicle", (dir / "bad.yaml").string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("bad.yaml:2: key 'max_motor_thrust'"), std::string::npos) << b.err;
  std::filesystem::remove_all(dir);
}

TEST(CliDesign, UnstabilisableScenarioDesignIsRefused) {
  const auto dir = scratch("unstab");
  write_file(dir / "s.yaml", "duration: 1\ncontroller:\n  lqr:\n    B: [[0, 0], [0, 0], [0, 0], [0, 0]]\n");
  const CliResult r = run_cli({"run", (dir / "s.yaml").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("key 'controller.lqr': the contact-yaw LQR design failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not stabilisable"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}
