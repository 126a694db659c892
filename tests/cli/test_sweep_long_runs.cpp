// tests/study/test_long_runs.cpp: sweeps that grow: a sweep with more repeats
// and more points keeps every runs.csv row of the smaller sweep, byte for byte, because a run's
// seed depends only on its point and repeat index (run_seed) and a lock-step lane only on its
// own seed, not on the lanes it shares a batch with. Lock-step kernel, scalar loop, spring plant.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using wallpush::test::concat;
using wallpush::test::read_lines;
using wallpush::test::run_cli;
using wallpush::test::scratch;
using wallpush::test::write_file;

/// A Monte Carlo sweep of `seeds` repeats at each force in `forces` (motors limited, 20 dBW):
/// near the actuator limit the runs held, saturate or are lost, depending on the seed.
std::string sweep_text(const std::string& plant, int seeds, const std::string& forces) {
  return "name: grow\nscenario:\n  duration: " + std::string(plant == "rigid" ? "1.0" : "0.3") + "\n  plant: " + plant +
         "\n  saturation: true\n  disturbance: {power_dbw: 20}\n  output: {rate: 0}\nseed: 7\nseeds: " +
         std::to_string(seeds) + "\naxes:\n  - {key: setpoints.force, values: " + forces + "}\n";
}

/// Runs the small sweep (10 repeats at 2 forces) and the grown one (13 repeats at the same 2
/// forces and a third) and checks every row of the small runs.csv in the grown one.
void expect_common_rows_identical(const std::string& plant, const std::vector<std::string>& flags) {
  const fs::path dir = scratch("study-long-runs");
  write_file(dir / "small.yaml", sweep_text(plant, 10, "[28, 31]"));
  write_file(dir / "grown.yaml", sweep_text(plant, 13, "[28, 31, 33]"));
  for (const char* name : {"small", "grown"}) {
    const auto r = run_cli(
        concat({"sweep", (dir / (std::string(name) + ".yaml")).string(), "-o", (dir / name).string(), "--no-plots", "-q"}, flags));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto small = read_lines(dir / "small" / "runs.csv");
  const auto grown = read_lines(dir / "grown" / "runs.csv");
  ASSERT_EQ(small.size(), 1u + 2 * 10);
  ASSERT_EQ(grown.size(), 1u + 3 * 13);
  EXPECT_EQ(small[0], grown[0]);
  // Rows are keyed by their first two fields, point and repeat.
  const auto key = [](const std::string& row) { return row.substr(0, row.find(',', row.find(',') + 1)); };
  std::map<std::string, std::string> by_key;
  for (std::size_t i = 1; i < grown.size(); ++i) by_key[key(grown[i])] = grown[i];
  std::set<std::string> seeds, outcomes;
  const std::size_t outcome_col = [&] {
    std::istringstream h(small[0]);
    std::size_t k = 0;
    for (std::string c; std::getline(h, c, ','); ++k)
      if (c == "outcome") return k;
    return std::string::npos;
  }();
  ASSERT_NE(outcome_col, std::string::npos) << small[0];
  for (std::size_t i = 1; i < small.size(); ++i) {
    ASSERT_TRUE(by_key.count(key(small[i]))) << small[i];
    EXPECT_EQ(by_key[key(small[i])], small[i]) << plant << " " << ::testing::PrintToString(flags);
    std::istringstream row(small[i]);
    std::string field;
    for (std::size_t k = 0; std::getline(row, field, ','); ++k) {
      if (k == 2) seeds.insert(field);
      if (k == outcome_col) outcomes.insert(field);
    }
  }
  EXPECT_EQ(seeds.size(), 20u);  // every run its own seed
  if (plant == "rigid") {
    EXPECT_GE(outcomes.size(), 2u) << "the seeds decide the outcome near the limit";
  }
  fs::remove_all(dir);
}

TEST(SweepLongRuns, MoreRepeatsAndPointsKeepTheCommonRowsLockstep) { expect_common_rows_identical("rigid", {}); }

TEST(SweepLongRuns, MoreRepeatsAndPointsKeepTheCommonRowsScalar) {
  expect_common_rows_identical("rigid", {"--no-lockstep"});
}

TEST(SweepLongRuns, MoreRepeatsAndPointsKeepTheCommonRowsSpring) { expect_common_rows_identical("spring2d", {"-j", "2"}); }

}  // namespace
