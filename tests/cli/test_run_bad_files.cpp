// tests/core/test_bad_files.cpp: the core's readers (scenario and vehicle YAML) given damaged
// files through the program: random bytes, one byte, a header-only file (and one too large to
// parse) each end with exit code 2 and one line naming the file, and nothing is written; a file
// cut at any byte runs or is refused so (YAML needs no final line break).
#include <gtest/gtest.h>

#include "cli_util.hpp"

using namespace wallpush::test;
namespace fs = std::filesystem;

namespace {

/// The comments of a YAML file and its document marker, nothing else.
const char* kYamlHeaderOnly = "# a scenario written by hand, not finished\n---\n";

class BadFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir = scratch("badfiles"); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;

  /// `wallpush run FILE` on `bytes`; the refusal contract, naming the file.
  void expect_run_refused(const std::string& bytes, const std::string& what, const std::vector<std::string>& extra = {}) {
    const fs::path f = dir / "s.yaml", out = dir / "out";
    write_file(f, bytes);
    const CliResult r = run_cli(concat({"run", f.string(), "-o", out.string(), "--no-plots"}, extra));
    EXPECT_EQ(refusal_problem(r, f.string(), out), "") << what;
  }
};

TEST_F(BadFiles, ScenarioDamagedFourWays) {
  const std::string valid = read_file(scenario("report-force-ramp"));
  for (const auto& d : yaml_damaged_versions(valid, kYamlHeaderOnly)) expect_run_refused(d.bytes, d.kind);
  // Cut 3/5 in: the YAML is read (no final line break is needed); what is
  // left either runs or is refused in one line naming the file, never a crash.
  write_file(dir / "s.yaml", damaged_versions(valid, kYamlHeaderOnly)[0].bytes);
  const CliResult r = run_cli({"run", (dir / "s.yaml").string(), "-o", (dir / "out").string(), "--no-plots"});
  EXPECT_EQ(run_or_refusal_problem(r, (dir / "s.yaml").string(), dir / "out"), "");
  EXPECT_EQ(r.err.find("looks truncated"), std::string::npos) << r.err;
}

TEST_F(BadFiles, ScenarioWithoutAFinalLineBreakRunsLikeTheCompleteFile) {
  // A YAML file whose last line has no line break is accepted.
  std::string valid = read_file(scenario("report-step-response"));
  while (!valid.empty() && (valid.back() == '\n' || valid.back() == '\r')) valid.pop_back();
  ASSERT_NE(valid.back(), '\n');
  write_file(dir / "s.yaml", valid);
  const CliResult r = run_cli({"run", (dir / "s.yaml").string(), "-o", (dir / "out").string(), "--no-plots", "-q",
                               "--set", "duration=0.01"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
}

TEST_F(BadFiles, ScenarioCutAtAnyByteInsideALineRunsOrIsRefusedInOneLine) {
  // A cut file is read as YAML: what is left runs (a shorter valid file) or
  // is refused in one line naming the file (a syntax error, a cut key or value); never a crash.
  const std::string valid = read_file(scenario("report-step-response"));
  int cuts = 0, refused = 0;
  for (std::size_t cut = 1; cut < valid.size(); cut += 9) {
    if (valid[cut - 1] == '\n' || valid[cut - 1] == ' ') continue;
    const fs::path f = dir / "s.yaml", out = dir / "out";
    fs::remove_all(out);
    write_file(f, valid.substr(0, cut));
    const CliResult r = run_cli({"run", f.string(), "-o", out.string(), "--no-plots", "-q", "--set", "duration=0.01"});
    EXPECT_EQ(run_or_refusal_problem(r, f.string(), out), "") << "cut at byte " << cut;
    refused += r.code == 2;
    ++cuts;
  }
  EXPECT_GT(cuts, 40);
  EXPECT_GT(refused, 10);  // cut keys (unknown key) and cut structures are still refused
}

TEST_F(BadFiles, VehicleFileDamagedFourWays) {
  const std::string valid = read_file(std::string(WALLPUSH_SCENARIOS) + "/vehicles/report-quadrotor.yaml");
  for (const auto& d : yaml_damaged_versions(valid, kYamlHeaderOnly)) {
    const fs::path v = dir / "v.yaml", s = dir / "s.yaml", out = dir / "out";
    write_file(v, d.bytes);
    // Named by a scenario...
    write_file(s, "duration: 0.01\nvehicle: v.yaml\n");
    CliResult r = run_cli({"run", s.string(), "-o", out.string(), "--no-plots"});
    EXPECT_EQ(refusal_problem(r, v.string(), out), "") << d.kind;
    // ... and given to `design`.
    r = run_cli({"design", "--vehicle", v.string()});
    EXPECT_EQ(refusal_problem(r, v.string(), out), "") << d.kind;
    EXPECT_EQ(r.out, "") << d.kind;
  }
}

TEST_F(BadFiles, MessagesStayOneLineWhateverBytesTheFileHolds) {
  // A key made of control characters (a line break in a quoted key, an escape sequence, a
  // bell): the message names it with the characters written as \xNN.
  expect_run_refused("duration: 1\n\"bad\\nkey\\e[2J\\a\": 3\n", "control characters");
  write_file(dir / "s.yaml", "duration: 1\n\"bad\\nkey\\e[2J\\a\": 3\n");
  const CliResult r = run_cli({"run", (dir / "s.yaml").string(), "-o", (dir / "out").string()});
  EXPECT_NE(r.err.find("s.yaml:2: key 'bad\\x0akey\\x1b[2J\\x07': unknown key"), std::string::npos) << r.err;
}

TEST_F(BadFiles, YamlLargerThanTheLimitIsRefusedBeforeParsing) {
  // A sparse 1 GB file: no disk space used, and yaml-cpp never sees it.
  const fs::path f = dir / "s.yaml";
  write_file(f, "duration: 1\n");
  fs::resize_file(f, 1000000000);
  const CliResult r = run_cli({"run", f.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(refusal_problem(r, f.string(), dir / "out"), "");
  EXPECT_NE(r.err.find("is 1.00 GB, larger than the 16.0 MB limit on YAML inputs"), std::string::npos) << r.err;
}

}  // namespace
