// tests/sim2d/test_long_runs.cpp: long runs on the spring plant: the time
// series of a run is a byte-identical prefix of a longer run's, through the program (Box2D's
// world carried from step to step, the stick/slip state, the brake schedules and the
// wall-slide controller). The memory of hour-long runs is measured by bench/long_runs.sh.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using wallpush::test::concat;
using wallpush::test::read_lines;
using wallpush::test::run_cli;
using wallpush::test::scenario;
using wallpush::test::scratch;

/// Runs NAME for T and 3T seconds with a row every 1 ms step and checks that the T run's
/// timeseries.csv (1000 T + 1 rows) is the first lines of the 3T run's, byte for byte.
/// Returns how many rows of the T run were slipping (stick = 0).
int expect_prefix(const std::string& name, int T) {
  const fs::path dir = scratch("sim2d-long-runs");
  const std::vector<std::string> common = {"run", scenario(name), "--set", "output.rate=1000", "--no-plots", "-q"};
  for (int k : {1, 3}) {
    const auto r =
        run_cli(concat(common, {"--set", "duration=" + std::to_string(k * T), "-o", (dir / std::to_string(k)).string()}));
    EXPECT_EQ(r.code, 0) << r.err;
    if (r.code != 0) return -1;
  }
  const auto a = read_lines(dir / "1" / "timeseries.csv"), b = read_lines(dir / "3" / "timeseries.csv");
  EXPECT_EQ(a.size(), static_cast<std::size_t>(1000 * T + 2));
  EXPECT_EQ(b.size(), static_cast<std::size_t>(3000 * T + 2));
  if (a.size() > b.size()) return -1;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i] && differing++ == 0) ADD_FAILURE() << name << ": line " << i << " differs:\n" << a[i] << "\n" << b[i];
  EXPECT_EQ(differing, 0u);
  // The column of the stick flag (the spring plant's), and the slipping rows.
  std::istringstream header(a[0]);
  int stick = -1, k = 0;
  for (std::string c; std::getline(header, c, ','); ++k)
    if (c == "stick") stick = k;
  EXPECT_GE(stick, 0) << a[0];
  int slipping = 0;
  for (std::size_t i = 1; i < a.size() && stick >= 0; ++i) {
    std::istringstream row(a[i]);
    std::string v;
    for (int j = 0; j <= stick; ++j) std::getline(row, v, ',');
    slipping += v == "0";
  }
  fs::remove_all(dir);
  return slipping;
}

// 2 -> 15 N ramp under the 20 dBW disturbance, realistic friction: 4 s vs 12 s.
TEST(SpringLongRuns, ForceRampTimeSeriesIsAPrefixOfALongerRun) { EXPECT_EQ(expect_prefix("spring-force-ramp", 4), 0); }

// The brake released at 2 s, sliding (kinetic friction, wall-slide controller): 4 s vs 12 s.
TEST(SpringLongRuns, WallSlideTimeSeriesIsAPrefixOfALongerRun) {
  EXPECT_GT(expect_prefix("wall-slide-brake", 4), 500);  // it slides in the common part
}

}  // namespace
