// tests/study/test_cli.cpp: `wallpush sweep` and `wallpush merge` as a user runs them:
// determinism over --jobs and --shard (3 shards merged == unsharded, byte for byte), a shard
// killed midway and resumed, and bad sweep files (exit 2, one clear line).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using wallpush::test::concat;
using wallpush::test::read_file;
using wallpush::test::run_cli;
using wallpush::test::scratch;
using wallpush::test::write_file;

/// A small rigid-plant sweep with a grid and a boundary search (both shardable units).
const char* kSweep = R"(name: small
scenario:
  duration: 1.0
  saturation: true
  disturbance: {power_dbw: 20}
  output: {rate: 0}
seed: 3
seeds: 5
axes:
  - {key: setpoints.force, from: 24, to: 34, steps: 4}
  - {key: controller.rate, values: [50, 25]}
boundary: {axis: setpoints.force, metric: p_saturated, threshold: 0.5, tolerance: 0.5}
)";

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch("sweep");
    sweep = dir / "small.yaml";
    write_file(sweep, kSweep);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir, sweep;
};

/// The sweep `file` through the lock-step kernel and through the scalar loop (--no-lockstep)
/// writes the same runs, points and boundary, byte for byte.
void expect_scalar_loop_gives_the_lockstep_files(const fs::path& dir, const fs::path& file) {
  auto r = run_cli({"sweep", file.string(), "-o", (dir / "lanes").string(), "--jobs", "2", "--no-plots", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_cli({"sweep", file.string(), "-o", (dir / "scalar").string(), "--jobs", "2", "--no-lockstep", "--no-plots", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string runs = read_file(dir / "lanes" / "runs.csv");
  EXPECT_GT(std::count(runs.begin(), runs.end(), '\n'), 40);
  EXPECT_NE(runs.find("saturated"), std::string::npos);  // not only held runs
  EXPECT_EQ(read_file(dir / "scalar" / "runs.csv"), runs);
  EXPECT_EQ(read_file(dir / "scalar" / "points.csv"), read_file(dir / "lanes" / "points.csv"));
  EXPECT_EQ(read_file(dir / "scalar" / "boundary.csv"), read_file(dir / "lanes" / "boundary.csv"));
}

TEST_F(SweepCli, TheScalarLoopGivesTheLockstepFilesByteForByte) {
  // One source for the physics, the control law and the noise (20 dBW here).
  expect_scalar_loop_gives_the_lockstep_files(dir, sweep);
}

TEST_F(SweepCli, TheScalarLoopGivesTheMultibodyLockstepFilesByteForByte) {
  // The same sweep on the exact plant, through its own kernel.
  std::string text = kSweep;
  text.replace(text.find("scenario:\n"), 10, "scenario:\n  plant: multibody\n");
  const fs::path file = dir / "small-multibody.yaml";
  write_file(file, text);
  expect_scalar_loop_gives_the_lockstep_files(dir, file);
}

TEST_F(SweepCli, ShardsMergedEqualTheUnshardedSweepByteForByte) {
  auto r = run_cli({"sweep", sweep.string(), "-o", (dir / "all").string(), "--jobs", "1", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"runs.csv", "points.csv", "boundary.csv", "sweep.json"}) EXPECT_TRUE(fs::exists(dir / "all" / f)) << f;
  r = run_cli({"sweep", sweep.string(), "-o", (dir / "jobs2").string(), "--jobs", "2", "--no-plots", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "jobs2" / "runs.csv"), read_file(dir / "all" / "runs.csv"));
  std::vector<std::string> merge = {"merge"};
  for (int i = 0; i < 3; ++i) {
    const fs::path p = dir / ("part-" + std::to_string(i));
    r = run_cli({"sweep", sweep.string(), "-o", p.string(), "--shard", std::to_string(i) + "/3", "--jobs", "2", "-q"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(p / "runs.csv"));
    merge.push_back(p.string());
  }
  r = run_cli(concat(merge, {"-o", (dir / "merged").string(), "-q"}));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string all = read_file(dir / "all" / "runs.csv");
  EXPECT_GT(std::count(all.begin(), all.end(), '\n'), 40);
  EXPECT_EQ(read_file(dir / "merged" / "runs.csv"), all);
  EXPECT_EQ(read_file(dir / "merged" / "points.csv"), read_file(dir / "all" / "points.csv"));
  EXPECT_EQ(read_file(dir / "merged" / "boundary.csv"), read_file(dir / "all" / "boundary.csv"));
  const std::string json = read_file(dir / "all" / "sweep.json");
  for (const char* k : {"inputs_hash", "version", "\"runs\"", "wall_time_s", "runs_per_second", "run_steps_per_second", "\"jobs\""})
    EXPECT_NE(json.find(k), std::string::npos) << k;
  EXPECT_TRUE(fs::exists(dir / "all" / "map_p_held.png"));

  // Merging a part of another sweep (different seed): exit 2, one line naming the hash.
  write_file(dir / "other.yaml", std::string(kSweep).replace(std::string(kSweep).find("seed: 3"), 7, "seed: 4"));
  r = run_cli({"sweep", (dir / "other.yaml").string(), "-o", (dir / "other-1").string(), "--shard", "1/3", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_cli({"merge", (dir / "part-0").string(), (dir / "other-1").string(), (dir / "part-2").string(), "-o",
               (dir / "bad").string(), "-q"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("inputs hash"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // A missing shard.
  r = run_cli({"merge", (dir / "part-0").string(), (dir / "part-2").string(), "-o", (dir / "bad").string(), "-q"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("shard 1 of 3 is missing"), std::string::npos) << r.err;
}

TEST_F(SweepCli, MergingPartsInsideTheOutputFolderIsRefusedAndKeepsThem) {
  // merge replaces -o OUT at the end: parts inside an earlier result OUT would go with it
  // (exit 0, the parts deleted), so they are refused.
  const fs::path out = dir / "m";
  auto r = run_cli({"sweep", sweep.string(), "-o", out.string(), "--no-plots", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> merge = {"merge"};
  for (int i = 0; i < 2; ++i) {
    const fs::path p = out / ("part-" + std::to_string(i));
    r = run_cli({"sweep", sweep.string(), "-o", p.string(), "--shard", std::to_string(i) + "/2", "--no-plots", "-q"});
    ASSERT_EQ(r.code, 0) << r.err;
    merge.push_back(p.string());
  }
  const std::string json = read_file(out / "sweep.json"), runs = read_file(out / "runs.csv");
  r = run_cli(concat(merge, {"-o", out.string(), "--no-plots", "-q"}));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "wallpush: error: key 'parts': '" + (out / "part-0").string() + "' lies inside the output folder '" +
                       out.string() + "' (-o), which the merge replaces when it completes: give a path outside that folder\n");
  for (const char* p : {"part-0/part.json", "part-1/part.json"}) EXPECT_TRUE(fs::exists(out / p)) << p;
  EXPECT_EQ(read_file(out / "sweep.json"), json);
  EXPECT_TRUE(wallpush::test::entries_starting(dir, "m.").empty());
  // Moved out of it, the same parts merge onto it: the unsharded sweep's runs.
  for (int i = 0; i < 2; ++i) fs::rename(out / ("part-" + std::to_string(i)), dir / ("part-" + std::to_string(i)));
  r = run_cli({"merge", (dir / "part-0").string(), (dir / "part-1").string(), "-o", out.string(), "--no-plots", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(std::count(runs.begin(), runs.end(), '\n'), 40);
  EXPECT_EQ(read_file(out / "runs.csv"), runs);
  EXPECT_FALSE(fs::exists(out / "part-0"));
}

TEST_F(SweepCli, AShardKilledMidwayAndResumedLosesAndDoublesNothing) {
  // Slower runs through the scalar loop (--no-lockstep everywhere), one job, so the kill lands
  // between blocks.
  std::string text = kSweep;
  text.replace(text.find("duration: 1.0"), 13, "duration: 10.0");
  text.replace(text.find("steps: 4"), 8, "steps: 16");
  write_file(sweep, text);
  const std::vector<std::string> flags = {"--no-lockstep", "--no-plots", "-q"};
  auto r = run_cli(concat({"sweep", sweep.string(), "-o", (dir / "ref").string(), "--jobs", "2"}, flags));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string ref = read_file(dir / "ref" / "runs.csv");
  r = run_cli(concat({"sweep", sweep.string(), "-o", (dir / "p0").string(), "--shard", "0/2", "--jobs", "2"}, flags));
  ASSERT_EQ(r.code, 0) << r.err;

  const fs::path p1 = dir / "p1";
  wallpush::test::Background shard =
      wallpush::test::start_cli(concat({"sweep", sweep.string(), "-o", p1.string(), "--shard", "1/2", "--jobs", "1"}, flags));
  // Kill it once a few blocks are on disk.
  std::size_t blocks = 0;
  for (int i = 0; i < 20000 && blocks < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::error_code ec;
    blocks = 0;
    for (auto it = fs::directory_iterator(p1 / "blocks", ec); !ec && it != fs::directory_iterator(); it.increment(ec))
      blocks += it->path().extension() == ".csv";
  }
  kill(shard.pid, SIGKILL);
  ASSERT_LT(shard.wait().code, 0) << "the shard finished before it could be killed";  // -signal: a signal ended it
  ASSERT_GE(blocks, 3u);
  // Not complete: merge refuses it.
  r = run_cli({"merge", (dir / "p0").string(), p1.string(), "-o", (dir / "m").string(), "-q"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  r = run_cli(concat({"sweep", sweep.string(), "-o", p1.string(), "--shard", "1/2", "--jobs", "2", "--resume"}, flags));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_cli({"merge", (dir / "p0").string(), p1.string(), "-o", (dir / "m").string(), "--no-plots", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "m" / "runs.csv"), ref);
}

TEST_F(SweepCli, BadSweepFilesExitTwoWithOneClearLine) {
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {"scenario: {duration: 1}\naxes:\n  - {key: setpoints.forse, values: [1, 2]}\n", "sweep.yaml:3: key 'axes[0].key'"},
      {"scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, from: 2, to: 2, steps: 5}\n", "empty range"},
      {"scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, from: 2, to: 5, steps: 0}\n", "must be >= 1"},
      {"scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, values: []}\n", "empty list"},
      {"scenario: {duration: 1}\naxes: []\n", "axes"},
      {"scenario: {duration: 1}\naxes:\n  - {key: nothing.here, values: [1]}\n", "axes[0].key"},
      {"scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, values: [1, 2]}\nboundary: {axis: seed}\n", "boundary.axis"},
  };
  for (const auto& c : cases) {
    write_file(dir / "sweep.yaml", c.text);
    const auto r = run_cli({"sweep", (dir / "sweep.yaml").string(), "-o", (dir / "o").string(), "-q"});
    EXPECT_EQ(r.code, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.text << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("wallpush: error: ", 0), 0u) << r.err;
  }
  for (const char* shard : {"3/3", "-1/2", "1/0", "x"}) {
    const auto r = run_cli({"sweep", sweep.string(), "-o", (dir / "o").string(), "--shard", shard, "-q"});
    EXPECT_EQ(r.code, 2) << shard;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
}

}  // namespace
