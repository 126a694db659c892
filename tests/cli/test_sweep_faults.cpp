// tests/study/test_faults.cpp: output faults of `wallpush sweep` and `wallpush merge`: an output
// folder below a regular file, a full disk (RLIMIT_FSIZE in the child) when the results are
// written, a merge on a full disk, and SIGINT mid-sweep. None leaves a result or a temporary
// file; the sweep keeps its finished blocks, and `--resume` then gives a runs.csv identical to
// an uninterrupted sweep's. (A SIGKILLed shard resumed: test_cli.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using namespace wallpush::test;

/// 16 x 2 grid points and two boundary lines, 5 seeds, 10 s runs through the scalar loop
/// (--no-lockstep) on one job: about 300 runs, slow enough to be interrupted between blocks.
const char* kSweep = R"(name: faults
scenario:
  duration: 10.0
  saturation: true
  disturbance: {power_dbw: 20}
  output: {rate: 0}
seed: 5
seeds: 5
axes:
  - {key: setpoints.force, from: 24, to: 34, steps: 16}
  - {key: controller.rate, values: [50, 25]}
boundary: {axis: setpoints.force, metric: p_saturated, threshold: 0.5, tolerance: 0.5}
)";
const std::vector<std::string> kFlags = {"--no-lockstep", "--no-plots", "-q"};

class SweepFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch("sweepfaults");
    sweep = dir / "s.yaml";
    write_file(sweep, kSweep);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir, sweep;

  /// The runs.csv of the uninterrupted sweep.
  std::string reference() {
    const CliResult r = run_cli(concat({"sweep", sweep.string(), "-o", (dir / "ref").string(), "--jobs", "2"}, kFlags));
    EXPECT_EQ(r.code, 0) << r.err;
    return read_file(dir / "ref" / "runs.csv");
  }
  std::size_t blocks(const fs::path& out) { return entries_starting(out / "blocks", "p").size(); }
  /// No results and no temporary files in `out` (the blocks and part.json may stay).
  void expect_no_results(const fs::path& out) {
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string n = e.path().filename().string();
      EXPECT_TRUE(n == "blocks" || n == "part.json") << e.path();
    }
    for (const auto& b : entries_starting(out / "blocks", "")) EXPECT_EQ(b.find(".tmp"), std::string::npos) << b;
    EXPECT_NE(read_file(out / "part.json").find("\"complete\": false"), std::string::npos);
  }
};

TEST_F(SweepFaults, OutputBelowARegularFileIsRefused) {
  write_file(dir / "file", "x\n");
  CliResult r = run_cli(concat({"sweep", sweep.string(), "-o", (dir / "file" / "out").string()}, kFlags));
  EXPECT_EQ(refusal_problem(r, "Not a directory", dir / "file" / "out"), "");
  for (int i = 0; i < 2; ++i) {
    r = run_cli(concat({"sweep", sweep.string(), "-o", (dir / ("p" + std::to_string(i))).string(), "--shard",
                        std::to_string(i) + "/2", "--jobs", "2"},
                       kFlags));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  r = run_cli({"merge", (dir / "p0").string(), (dir / "p1").string(), "-o", (dir / "file" / "merged").string(), "-q"});
  EXPECT_EQ(refusal_problem(r, "Not a directory", dir / "file" / "merged"), "");
}

TEST_F(SweepFaults, AWriteFailureOfTheResultsLeavesNoneAndResumeCompletesThem) {
  const std::string ref = reference();
  ASSERT_GT(ref.size(), 40000u);
  // Files limited to 20 kB: every block (about 1 kB) fits, runs.csv (about 50 kB) does not.
  const fs::path out = dir / "out";
  const CliResult r = run_cli(concat({"sweep", sweep.string(), "-o", out.string(), "--jobs", "2"}, kFlags), {.max_file_bytes = 20000});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("runs.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  expect_no_results(out);
  EXPECT_GT(blocks(out), 32u);
  // Resumed with room to write: nothing is run again, the results equal the reference.
  const CliResult again = run_cli({"sweep", sweep.string(), "-o", out.string(), "--jobs", "2", "--resume", "--no-lockstep", "--no-plots"});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("(0 simulated)"), std::string::npos) << again.out;
  EXPECT_EQ(read_file(out / "runs.csv"), ref);
  EXPECT_EQ(read_file(out / "points.csv"), read_file(dir / "ref" / "points.csv"));
  EXPECT_FALSE(fs::exists(out / "part.json"));
}

TEST_F(SweepFaults, SigintMidSweepKeepsTheBlocksWritesNoResultsAndResumes) {
  const std::string ref = reference();
  const fs::path out = dir / "out";
  Background b = start_cli(concat({"sweep", sweep.string(), "-o", out.string(), "--jobs", "1"}, kFlags));
  for (int i = 0; i < 20000 && blocks(out) < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(::kill(b.pid, SIGINT), 0);
  const CliResult r = b.wait();
  ASSERT_GE(blocks(out), 3u);
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("wallpush: interrupted: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("finished runs are kept in '" + (out / "blocks").string() +
                       "': run the same command with --resume to continue"),
            std::string::npos)
      << r.err;
  expect_no_results(out);
  const std::size_t kept = blocks(out);
  EXPECT_LT(kept, 40u) << "the sweep finished before it was interrupted";
  // Every block kept is complete: 5 rows, none cut short.
  for (const auto& f : entries_starting(out / "blocks", "p")) {
    const std::string block = read_file(out / "blocks" / f);
    EXPECT_EQ(lines(block), 5) << f;
    EXPECT_EQ(block.find(",0,0,0,0\n"), std::string::npos) << f << " holds a run of 0 steps";
  }
  const CliResult again = run_cli(concat({"sweep", sweep.string(), "-o", out.string(), "--jobs", "2", "--resume"}, kFlags));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(read_file(out / "runs.csv"), ref);
}

TEST_F(SweepFaults, MergeOnAFullDiskPublishesNothing) {
  for (int i = 0; i < 2; ++i) {
    const CliResult r = run_cli(concat({"sweep", sweep.string(), "-o", (dir / ("p" + std::to_string(i))).string(), "--shard",
                                        std::to_string(i) + "/2", "--jobs", "2"},
                                       kFlags));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::vector<std::string> merge = {"merge", (dir / "p0").string(), (dir / "p1").string(), "-o", (dir / "m").string(),
                                          "--no-plots", "-q"};
  const CliResult r = run_cli(merge, {.max_file_bytes = 20000});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m"));
  EXPECT_TRUE(entries_starting(dir, "m.").empty());
  ASSERT_EQ(run_cli(merge).code, 0);
  EXPECT_EQ(read_file(dir / "m" / "runs.csv"), reference());
}

}  // namespace
