// tests/cli/test_determinism.cpp: the program's run is deterministic: the same scenario and seed
// give byte-identical timeseries.csv, another seed another one.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_util.hpp"

namespace wallpush {
namespace {

using test::CliResult;
using test::read_file;
using test::run_cli;
using test::scenario;
using test::scratch;

TEST(Determinism, SameSeedGivesByteIdenticalTimeseries) {
  const auto dir = scratch("det");
  const std::string sc = scenario("report-disturbance-pitch-sweep");
  for (const char* o : {"a", "b"}) {
    const CliResult r = run_cli({"run", sc, "--no-plots", "-q", "--set", "duration=5", "-o", (dir / o).string()});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const CliResult c = run_cli({"run", sc, "--no-plots", "-q", "--set", "duration=5", "--seed", "99", "-o", (dir / "c").string()});
  ASSERT_EQ(c.code, 0);
  const std::string a = read_file(dir / "a" / "timeseries.csv"), b = read_file(dir / "b" / "timeseries.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, read_file(dir / "c" / "timeseries.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wallpush
