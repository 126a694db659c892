// tests/study/test_bad_files.cpp: the sweep-file reader given damaged files through `wallpush
// sweep`: random bytes, one byte, header-only, and a damaged scenario file named by a sweep:
// exit code 2, one line naming the file, nothing created; a file cut at any byte runs or is
// refused so (YAML needs no final line break). And the limit: a sweep of 10^8 runs is refused
// before anything is created.
#include <gtest/gtest.h>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using namespace wallpush::test;

class SweepBadFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir = scratch("sweepbad"); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;

  CliResult sweep(const std::string& text, const std::vector<std::string>& extra = {}) {
    write_file(dir / "sweep.yaml", text);
    return run_cli(concat({"sweep", (dir / "sweep.yaml").string(), "-o", (dir / "out").string(), "-q", "--no-plots"}, extra));
  }
};

TEST_F(SweepBadFiles, SweepFileDamagedFourWays) {
  const std::string valid = read_file(std::string(WALLPUSH_SCENARIOS) + "/max-force-actuator-limit.yaml");
  for (const auto& d : yaml_damaged_versions(valid, "# a sweep, not written yet\n---\n"))
    EXPECT_EQ(refusal_problem(sweep(d.bytes), (dir / "sweep.yaml").string(), dir / "out"), "") << d.kind;
}

TEST_F(SweepBadFiles, SweepFileCutAtAnyByteInsideALineRunsOrIsRefusedInOneLine) {
  const std::string valid =
      "name: cut\nscenario:\n  duration: 0.05\n  output: {rate: 0}\nseed: 3\nseeds: 2\naxes:\n"
      "  - {key: setpoints.force, from: 5, to: 10, steps: 2}\n  - {key: controller.rate, values: [50, 25]}\n";
  int cuts = 0, refused = 0;
  for (std::size_t cut = 1; cut < valid.size(); cut += 3) {
    if (valid[cut - 1] == '\n' || valid[cut - 1] == ' ') continue;
    fs::remove_all(dir / "out");
    const CliResult r = sweep(valid.substr(0, cut));
    EXPECT_EQ(run_or_refusal_problem(r, (dir / "sweep.yaml").string(), dir / "out"), "") << "cut at byte " << cut;
    refused += r.code == 2;
    ++cuts;
  }
  EXPECT_GT(cuts, 40);
  EXPECT_GT(refused, 20);  // cut keys, values and flow maps are still refused
  fs::remove_all(dir / "out");
  EXPECT_EQ(sweep(valid).code, 0);  // the whole file runs
  fs::remove_all(dir / "out");
  EXPECT_EQ(sweep(valid.substr(0, valid.size() - 1)).code, 0);  // and so does it without its final line break
}

TEST_F(SweepBadFiles, ADamagedScenarioFileOfASweepIsNamed) {
  const std::string valid = read_file(scenario("report-step-response"));
  for (const auto& d : yaml_damaged_versions(valid, "# scenario\n")) {
    write_file(dir / "base.yaml", d.bytes);
    const CliResult r = sweep("scenario: base.yaml\naxes:\n  - {key: setpoints.force, values: [2, 3]}\n");
    EXPECT_EQ(refusal_problem(r, (dir / "base.yaml").string(), dir / "out"), "") << d.kind;
  }
}

TEST_F(SweepBadFiles, AHundredMillionRunsAreRefusedBeforeAnythingIsCreated) {
  // 10^6 points x 100 seeds: about 42 GB of per-run records, more than any default budget
  // short of 84 GB of memory; with --max-memory 8G the figures are exact.
  const std::string text =
      "scenario: {duration: 0.1, output: {rate: 0}}\nseeds: 100\n"
      "axes:\n  - {key: setpoints.force, from: 2, to: 10, steps: 1000000}\n";
  CliResult r = sweep(text, {"--max-memory", "8G"});
  EXPECT_EQ(refusal_problem(r, (dir / "sweep.yaml").string() + ": key 'axes': the sweep has 100000000 runs (1000000 "
                                                                  "points x 100 seeds)",
                            dir / "out"),
            "");
  EXPECT_NE(r.err.find("42.0 GB, more than the memory budget of 8.00 GB (--max-memory)"), std::string::npos) << r.err;
  // Grids whose point count overflows 64 bits are counted, not built.
  r = sweep("scenario: {duration: 0.1}\naxes:\n" + std::string(
                "  - {key: setpoints.force, from: 2, to: 10, steps: 1000000}\n"
                "  - {key: setpoints.contact_yaw, from: 0, to: 0.1, steps: 1000000}\n"
                "  - {key: setpoints.altitude, from: 0, to: 0.1, steps: 1000000}\n"
                "  - {key: controller.rate, values: [50, 25]}\n"));
  EXPECT_EQ(refusal_problem(r, "the sweep has 2e+18 runs", dir / "out"), "");
  EXPECT_NE(r.err.find("half of this machine's"), std::string::npos) << r.err;
  // A small budget refuses a small sweep; a large enough one lets it run.
  const std::string small = "scenario: {duration: 0.05, output: {rate: 0}}\nseeds: 4\naxes:\n"
                            "  - {key: setpoints.force, values: [5, 6, 7]}\n";
  r = sweep(small, {"--max-memory", "10k"});
  EXPECT_EQ(refusal_problem(r, "the sweep has 12 runs (3 points x 4 seeds)", dir / "out"), "");
  EXPECT_NE(r.err.find("10.8 kB, more than the memory budget of 10.0 kB (--max-memory)"), std::string::npos) << r.err;
  EXPECT_EQ(sweep(small, {"--max-memory", "11k"}).code, 0);
}

}  // namespace
