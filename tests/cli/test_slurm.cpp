// tests/study/test_slurm.cpp: the job-array path for real: a one-node Slurm on this host runs
// the shipped script (study/slurm/sweep-array.sh: an array of 3 shards, then a dependent
// merge) and the merged runs.csv must equal a local unsharded run byte for byte. Skipped, with
// the reason, without root or without slurmctld/slurmd/munged (CI installs slurm-wlm and munge).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "cli_util.hpp"
#include "wallpush/process.hpp"

namespace {

namespace fs = std::filesystem;

/// True when `prog` is an executable file in a folder of PATH (as `command -v` finds it) or in /usr/sbin.
bool have(const char* prog) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const fs::path file = fs::path(d.empty() ? "." : d) / prog;
    if (::access(file.c_str(), X_OK) == 0 && !fs::is_directory(file)) return true;
  }
  return fs::exists(std::string("/usr/sbin/") + prog);
}

TEST(Slurm, JobArrayAndMergeEqualTheLocalSweep) {
  if (::geteuid() != 0) GTEST_SKIP() << "the one-node Slurm test needs root (it starts munged, slurmctld and slurmd)";
  for (const char* p : {"slurmctld", "slurmd", "sbatch", "munged", "munge"})
    if (!have(p)) GTEST_SKIP() << p << " is not installed (apt-get install slurm-wlm munge; .ci/packages.txt has them)";
  const auto dir = wallpush::test::scratch("slurm");
  const fs::path sweep = dir / "array.yaml";
  wallpush::test::write_file(sweep, R"(name: array
scenario: {duration: 2.0, saturation: true, disturbance: {power_dbw: 20}, output: {rate: 0}}
seed: 11
seeds: 8
axes:
  - {key: setpoints.force, from: 10, to: 34, steps: 7}
boundary: {axis: setpoints.force, metric: p_saturated, threshold: 0.5, tolerance: 1.0}
)");
  auto r = wallpush::test::run_cli({"sweep", sweep.string(), "-o", (dir / "local").string(), "--no-plots", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rc = wallpush::run_program({"bash", WALLPUSH_SLURM_TEST_SCRIPT, (dir / "slurm").string(), WALLPUSH_EXE,
                                         WALLPUSH_SLURM_SCRIPT, sweep.string(), "3"},
                                        fs::current_path(), dir / "slurm.log");
  const std::string log = wallpush::test::read_file(dir / "slurm.log");
  ASSERT_TRUE(rc.ok()) << rc.problem() << "\n" << log;
  EXPECT_NE(log.find("COMPLETED"), std::string::npos) << log;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(dir / "slurm" / "out" / ("part-" + std::to_string(i)) / "part.json"));
  EXPECT_EQ(wallpush::test::read_file(dir / "slurm" / "out" / "merged" / "runs.csv"),
            wallpush::test::read_file(dir / "local" / "runs.csv"));
  EXPECT_EQ(wallpush::test::read_file(dir / "slurm" / "out" / "merged" / "boundary.csv"),
            wallpush::test::read_file(dir / "local" / "boundary.csv"));
  fs::remove_all(dir);
}

}  // namespace
