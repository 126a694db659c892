// tests/fit/test_fit_cli.cpp: the program end to end: `wallpush run --lab-log`, `wallpush fit`
// with its outputs and --write-vehicle (refused inside the output folder), and bad logs (exit 2,
// file and row named, nothing written).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "fit_test_util.hpp"
#include "measured.hpp"
#include "wallpush/fit/gmm.hpp"

namespace wallpush::fit {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

/// Runs the program with `args` in d's folder (see run_cli); returns the exit code, stderr into *err.
int wallpush(const TempDir& d, const std::vector<std::string>& args, std::string* err = nullptr) {
  const auto r = wallpush::test::run_cli(args, {.cwd = d.path()});
  if (err) *err = r.err;
  return r.code;
}

const std::string kHeader =
    "t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,force_lateral,"
    "force_vertical\n";

std::string rows(int n) {
  std::string s;
  for (int k = 0; k < n; ++k) s += std::to_string(k * 0.001) + ",0,0.48,0,0,15.5,0,0,0,7.2,0,0\n";
  return s;
}

TEST(FitCli, BadLogsExitWith2NamingFileAndRowAndWriteNothing) {
  TempDir d;
  d.write("missing.csv", "t,roll,pitch\n0,0,0\n");
  d.write("backwards.csv", kHeader + rows(100) + "0.05,0,0.48,0,0,15.5,0,0,0,7.2,0,0\n");
  d.write("nan.csv", kHeader + rows(10) + "0.5,0,nan,0,0,15.5,0,0,0,7.2,0,0\n");
  d.write("empty.csv", "");
  d.write("ft.csv", "time,Fx\n0,1\n0.001,1\n");
  d.write("map.yaml", "streams:\n  sensor:\n    file: ft.csv\n    time: time\n    columns:\n      force_normal: Fz\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"missing.csv", "-o", "o1"}, "missing.csv:1: key 'contact_yaw'"},
      {{"backwards.csv", "-o", "o2"}, "backwards.csv:102: key 't'"},
      {{"nan.csv", "-o", "o3"}, "nan.csv:12: key 'pitch'"},
      {{"empty.csv", "-o", "o4"}, "empty.csv"},
      {{"--map", "map.yaml", "-o", "o5"}, "map.yaml:6: key 'streams.sensor.columns.force_normal'"}};
  int i = 1;
  for (const auto& [fit_args, expected] : cases) {
    const std::string args = ::testing::PrintToString(fit_args);  // for the messages
    std::string err;
    EXPECT_EQ(wallpush(d, wallpush::test::concat({"fit"}, fit_args), &err), 2) << args;
    EXPECT_NE(err.find(expected), std::string::npos) << args << ": " << err;
    EXPECT_FALSE(fs::exists((d.path() / "o") += std::to_string(i++))) << args;  // o1, o2, ...
  }
}

TEST(FitCli, LabLogThenFitThenVehicleFile) {
  TempDir d;
  const std::string sc = test::identification_scenario();
  ASSERT_EQ(wallpush(d, {"run", sc, "--set", "duration=40", "-o", "run", "--no-plots", "-q", "--lab-log", "log.csv"}), 0);
  ASSERT_TRUE(fs::exists(d.path() / "log.csv"));
  std::string err;
  ASSERT_EQ(wallpush(d, {"fit", "log.csv", "--discretisation", "euler", "-o", "fit", "--write-vehicle", "identified.yaml", "-q"}, &err),
            0)
      << err;
  std::ifstream f(d.path() / "fit" / "fit.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  for (const char* p : {"inertia_roll", "inertia_pitch", "inertia_contact_yaw", "inertia_contact_pitch", "mu_static",
                        "mu_kinetic", "thrust_scale"}) {
    ASSERT_TRUE(j["parameters"].contains(p)) << p;
    EXPECT_TRUE(j["parameters"][p].contains("ci95"));
  }
  EXPECT_TRUE(j["parameters"]["mu_static"]["lower_bound"].get<bool>());  // the rigid plant never slips
  // Each interval is Student's t with its std's effective degrees of freedom (gmm.hpp T2-T3): at most the
  // 40 blocks less one, and wider than -+ 1.96 std.
  for (const char* p : {"inertia_roll", "inertia_pitch", "inertia_contact_yaw", "inertia_contact_pitch"}) {
    const auto& e = j["parameters"][p];
    const double dof = e["dof"].get<double>(), sd = e["std"].get<double>();
    EXPECT_GE(dof, 1.0) << p;
    EXPECT_LE(dof, 39.0) << p;
    const double half = 0.5 * (e["ci95"][1].get<double>() - e["ci95"][0].get<double>());
    EXPECT_NEAR(half / sd, t_quantile_975(dof), 1e-9) << p;
    EXPECT_GT(half / sd, 1.97) << p;
  }
  EXPECT_FALSE(j["parameters"]["mu_kinetic"]["identifiable"].get<bool>());
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["discretisation"], "euler");
  EXPECT_EQ(j["rank"].get<int>(), 4);
  EXPECT_TRUE(j["residual_rms"].contains("eq8_contact_yaw"));
  const VehicleParams v = load_vehicle_file((d.path() / "identified.yaml").string());
  ASSERT_TRUE(v.inertia.contact_yaw.has_value());
  EXPECT_NEAR(*v.inertia.contact_yaw / 0.40611, 1.0, 0.08);
  // identify -> simulate: the vehicle file drives a scenario directly.
  EXPECT_EQ(wallpush(d, {"run", sc, "--set", "duration=2", "--set", "vehicle=identified.yaml", "-o", "run2", "--no-plots", "-q"}, &err),
            0)
      << err;
}

TEST(FitCli, TheDefaultDiscretisationIsZohAndFitJsonRecordsIt) {
  // No --discretisation is --discretisation zoh (the same fit.json byte for byte: the default is
  // used, not only written), and fit.json names the one used. On this log of the simulator's
  // default Euler integrator zoh is the wrong filter pair: its roll inertia is below the euler
  // fit's by the half-sample bias of inertia_fit.hpp (noise-free -1.28 % of the truth,
  // test_inertia_fit.cpp). Measured on this 20 s log: roll zoh / euler - 1 = -1.54 %.
  TempDir d;
  ASSERT_EQ(wallpush(d, {"run", test::identification_scenario(), "--set", "duration=20", "-o", "run", "--no-plots", "-q",
                         "--lab-log", "log.csv"}),
            0);
  std::string err;
  const auto fit = [&](const std::string& out, const std::vector<std::string>& extra) {
    EXPECT_EQ(wallpush(d, wallpush::test::concat({"fit", "log.csv", "-o", out, "-q", "--no-plots"}, extra), &err), 0) << err;
    return wallpush::test::read_file(d.path() / out / "fit.json");
  };
  const std::string by_default = fit("default", {}), zoh = fit("zoh", {"--discretisation", "zoh"}),
                    euler = fit("euler", {"--discretisation", "euler"});
  EXPECT_EQ(by_default, zoh);
  const nlohmann::json jd = nlohmann::json::parse(by_default), je = nlohmann::json::parse(euler);
  EXPECT_EQ(jd["discretisation"], "zoh");
  EXPECT_EQ(je["discretisation"], "euler");
  const double roll = jd["parameters"]["inertia_roll"]["value"].get<double>() /
                          je["parameters"]["inertia_roll"]["value"].get<double>() - 1;
  wallpush::test::record_measured("roll inertia zoh / euler", "20 s Euler log: roll inertia zoh / euler - 1 = %+.3f %%",
                                  100 * roll);
  EXPECT_LT(roll, -0.005);
  EXPECT_GT(roll, -0.025);
}

TEST(FitCli, MultiStreamLabLogAndMapping) {
  TempDir d;
  d.write("sensors.yaml", "seed: 3\nsensor: {rate: 1000, clock_offset: 0.004}\nmocap: {rate: 200}\nfc: {rate: 100}\n");
  ASSERT_EQ(wallpush(d, {"run", test::identification_scenario(), "--set", "duration=20", "-o", "run", "--no-plots", "-q",
                         "--lab-log", "lab/log.yaml", "sensors.yaml"}),
            0);
  for (const char* f : {"lab/log.yaml", "lab/log_sensor.csv", "lab/log_mocap.csv", "lab/log_fc.csv"})
    EXPECT_TRUE(fs::exists(d.path() / f)) << f;
  std::string err;
  EXPECT_EQ(wallpush(d, {"fit", "--map", "lab/log.yaml", "--discretisation", "euler", "-o", "fit", "-q", "--no-plots"}, &err), 0)
      << err;
}

TEST(FitCli, VehicleFileInsideTheOutputFolderIsRefusedUpFront) {
  // The fit replaces -o DIR at the end, so a vehicle file inside it would go with the old
  // folder (and its rename fail after DIR is replaced): refused before anything is written.
  TempDir d;
  const std::string map = WALLPUSH_SCENARIOS "/identification-log/log.yaml";
  const std::vector<std::string> fit{"fit", "--map", map, "-o", "fit", "-q", "--no-plots"};
  const std::string line =
      "wallpush: error: key '--write-vehicle': 'fit/v.yaml' lies inside the output folder 'fit' (-o), which the fit "
      "replaces when it completes: give a path outside that folder\n";
  std::string err;
  EXPECT_EQ(wallpush(d, wallpush::test::concat(fit, {"--write-vehicle", "fit/v.yaml"}), &err), 2);
  EXPECT_EQ(err, line);
  EXPECT_FALSE(fs::exists(d.path() / "fit"));
  ASSERT_EQ(wallpush(d, fit, &err), 0) << err;  // an earlier fit: left as it was
  const std::string before = wallpush::test::read_file(d.path() / "fit" / "fit.json");
  EXPECT_EQ(wallpush(d, wallpush::test::concat(fit, {"--write-vehicle", "fit/v.yaml"}), &err), 2);
  EXPECT_EQ(err, line);
  EXPECT_FALSE(fs::exists(d.path() / "fit" / "v.yaml"));
  EXPECT_EQ(wallpush::test::read_file(d.path() / "fit" / "fit.json"), before);
  EXPECT_TRUE(wallpush::test::entries_starting(d.path(), "fit.").empty());
}

TEST(FitCli, FrictionFromTheSpringPlantsBrakeRelease) {
  // sim2d's wall-slide scenario: the brake is released (mu_s 0.08, mu_k 0.05) from 2 s to 7 s
  // and the end-effector slides 0.3 m along the wall.
  TempDir d;
  std::string err;
  const int rc = wallpush(d,
                          {"run", WALLPUSH_SCENARIOS "/wall-slide-brake.yaml", "--set", "output.rate=1000", "-o", "run", "-q",
                           "--no-plots", "--lab-log", "log.csv"},
                          &err);
  ASSERT_EQ(rc, 0) << err;
  ASSERT_EQ(wallpush(d, {"fit", "log.csv", "--discretisation", "euler", "-o", "fit", "-q", "--no-plots"}, &err), 0) << err;
  std::ifstream f(d.path() / "fit" / "fit.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  const auto& p = j["parameters"];
  EXPECT_NEAR(p["mu_static"]["value"].get<double>(), 0.08, 0.03);
  EXPECT_NEAR(p["mu_kinetic"]["value"].get<double>(), 0.05, 0.03);
  EXPECT_TRUE(p["mu_kinetic"]["identifiable"].get<bool>());
  EXPECT_GE(j["slip_events"].get<int>(), 1);
}

TEST(FitCli, LabLogNeedsRowsAtTheSensorRate) {
  TempDir d;
  std::string err;
  EXPECT_EQ(wallpush(d,
                     {"run", test::identification_scenario(), "--set", "duration=2", "--set", "output.rate=100", "-o", "run",
                      "-q", "--lab-log", "log.csv"},
                     &err),
            2);
  EXPECT_NE(err.find("--lab-log"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d.path() / "log.csv"));
  EXPECT_FALSE(fs::exists(d.path() / "run"));
}

}  // namespace
}  // namespace wallpush::fit
