// tests/core/test_cli_errors.cpp: bad input gets exit code 2, one clear line naming the
// file, the line and the key, and leaves no output directory behind.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "cli_util.hpp"

using namespace wallpush::test;
namespace fs = std::filesystem;

namespace {
const char* kGood = R"(duration: 0.5
time_step: 0.001
plant: rigid
controller:
  type: contact
  rate: 50
setpoints:
  force: 5.0
)";

/// Writes `text` as a scenario, runs it, and checks the error contract; returns stderr.
std::string expect_bad(const std::string& text, const std::string& must_contain, const std::vector<std::string>& extra = {}) {
  const auto dir = scratch("bad");
  write_file(dir / "s.yaml", text);
  const auto out = dir / "out";
  const CliResult r = run_cli(concat({"run", (dir / "s.yaml").string(), "-o", out.string()}, extra));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(must_contain), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir))  // no temporary directory left either
    EXPECT_EQ(e.path().filename().string().find("out"), std::string::npos) << e.path();
  fs::remove_all(dir);
  return r.err;
}
}  // namespace

TEST(CliErrors, GoodScenarioRuns) {
  const auto dir = scratch("good");
  write_file(dir / "s.yaml", kGood);
  const CliResult r = run_cli({"run", (dir / "s.yaml").string(), "-o", (dir / "out").string(), "--no-plots"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir);
}

TEST(CliErrors, MissingFile) {
  const CliResult r = run_cli({"run", "/nonexistent/scenario.yaml", "-o", "/tmp/wallpush-never"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scenario.yaml: no such file"), std::string::npos) << r.err;
}

TEST(CliErrors, YamlSyntaxErrorNamesTheLine) {
  expect_bad("duration: 1\nsetpoints:\n  force: [1, 2\n", "s.yaml:");
}

TEST(CliErrors, UnknownKeyNamesItsLine) {
  const std::string err = expect_bad(std::string(kGood) + "controller_rate: 25\n", "s.yaml:9: key 'controller_rate': unknown key");
  (void)err;
  expect_bad("duration: 1\ncontroller:\n  type: contact\n  rte: 50\n", "s.yaml:4: key 'controller.rte': unknown key");
}

TEST(CliErrors, WrongType) {
  expect_bad("duration: fast\n", "s.yaml:1: key 'duration': must be a number, not 'fast'");
  expect_bad("saturation: maybe\n", "key 'saturation': must be true or false");
}

TEST(CliErrors, NegativeMass) {
  expect_bad("vehicle:\n  mass: -1.4\n", "s.yaml:2: key 'vehicle.mass': must be a positive number");
}

TEST(CliErrors, TimeStepThatDoesNotDivideTheControllerPeriod) {
  expect_bad("time_step: 0.003\ncontroller:\n  rate: 50\n", "key 'controller.rate': the controller period 0.02 s is not a whole multiple of time_step 0.003 s");
}

TEST(CliErrors, NaN) {
  expect_bad("setpoints:\n  force: .nan\n", "s.yaml:2: key 'setpoints.force': must be a finite number");
}

TEST(CliErrors, UnknownKeyFromSetIsNamedAsCommandLine) {
  const auto dir = scratch("set");
  write_file(dir / "s.yaml", kGood);
  const CliResult r = run_cli({"run", (dir / "s.yaml").string(), "-o", (dir / "out").string(), "--set", "controller.rte=3"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--set: key 'controller.rte': unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(CliErrors, RangeAndChoiceErrors) {
  expect_bad("plant: soft\n", "key 'plant': must be one of rigid, spring2d, multibody, spring3d, not 'soft'");
  expect_bad("spring:\n  stiffness: 1000\n", "key 'spring': applies only to plant: spring2d, spring3d");
  expect_bad("controller:\n  type: baseline\n  rate: 50\n  inner_rate: 500\n", "applies only to type: contact-rate");
  expect_bad("controller:\n  type: baseline\n  gains:\n    pitch_kp: 3\n",
             "key 'controller.gains': type: baseline does not use the contact-yaw gains");
  expect_bad("controller:\n  lqr:\n    model: exact\n", "key 'controller.lqr.model': must be one of report, multibody, not 'exact'");
  expect_bad("controller:\n  type: pid\n", "key 'controller.type': must be one of contact, contact-rate, baseline, wall-slide, not 'pid'");
}

TEST(CliErrors, ForceBeyondTheMotorsIsAWarningAndTheRunShowsSaturation) {
  const auto dir = scratch("sat");
  write_file(dir / "s.yaml", "duration: 2\nsaturation: true\nsetpoints:\n  force: 40.0\n");
  const CliResult r = run_cli({"run", (dir / "s.yaml").string(), "-o", (dir / "out").string(), "--no-plots"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: force setpoint 40 N needs pitch"), std::string::npos) << r.err;
  const std::string summary = read_file(dir / "out" / "summary.json");
  const auto pos = summary.find("\"saturation_fraction\": ");
  ASSERT_NE(pos, std::string::npos);
  EXPECT_GT(std::stod(summary.substr(pos + 23)), 0.5) << summary;
  fs::remove_all(dir);
}

TEST(CliErrors, BadCommandLine) {
  const CliResult r = run_cli({"run"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenario is required"), std::string::npos) << r.err;
  const CliResult d = run_cli({"design", "--force-range", "5", "1"});
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.err.find("--force-range"), std::string::npos) << d.err;
}

TEST(CliErrors, SigtermMidRunLeavesNoOutputAndSaysSo) {
  // SIGTERM (a scheduler ending a job) and SIGINT (Ctrl-C) alike.
  for (const auto& [name, sig] : {std::pair{"TERM", 15}, std::pair{"INT", 2}}) {
    const auto dir = scratch("term");
    write_file(dir / "long.yaml", "duration: 100000\noutput:\n  rate: 10\n  plots: false\n");
    const auto out = dir / "out";
    // The signal comes 0.5 s after the start; the program's own exit code says how it ended.
    Background b = start_cli({"run", (dir / "long.yaml").string(), "-o", out.string()});
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ::kill(b.pid, sig);
    const CliResult r = b.wait();
    ASSERT_GE(r.code, 0) << name;  // it exited (a signal that ended it gives -signal)
    EXPECT_EQ(r.code, 128 + sig) << name;
    EXPECT_EQ(r.err, "wallpush: interrupted: nothing half-written was left behind\n") << name;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find("out."), std::string::npos) << e.path();
    fs::remove_all(dir);
  }
}
