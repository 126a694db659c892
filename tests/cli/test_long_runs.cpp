// tests/core/test_long_runs.cpp: long runs on the rigid plant: a run's time
// series is a byte-identical prefix of a longer run's (whatever the final time, on or off the
// controller's grid), and the plots' data stays bounded (PlotEnvelope) however long the run.
// The memory of hour-long runs is measured by bench/long_runs.sh, not here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "wallpush/output.hpp"

namespace {

namespace fs = std::filesystem;
using wallpush::test::concat;
using wallpush::test::read_file;
using wallpush::test::read_lines;
using wallpush::test::run_cli;
using wallpush::test::scenario;
using wallpush::test::scratch;

/// Runs SCENARIO for `short_s` and `long_s` seconds (rows at every 1 ms step, no plots) and
/// checks that every line of the short run's timeseries.csv is the long run's line, byte for byte.
void expect_prefix(const std::string& name, const std::string& short_s, const std::string& long_s,
                   std::size_t short_rows, std::size_t long_rows, const std::vector<std::string>& sets = {}) {
  const fs::path dir = scratch("long-runs");
  const auto common = concat({"run", scenario(name), "--set", "output.rate=1000", "--no-plots", "-q"}, sets);
  auto r = run_cli(concat(common, {"--set", "duration=" + short_s, "-o", (dir / "short").string()}));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_cli(concat(common, {"--set", "duration=" + long_s, "-o", (dir / "long").string()}));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = read_lines(dir / "short" / "timeseries.csv"), b = read_lines(dir / "long" / "timeseries.csv");
  // Header plus one row per millisecond from t = 0 to the end, both ends included.
  ASSERT_EQ(a.size(), short_rows + 1);
  ASSERT_EQ(b.size(), long_rows + 1);
  std::size_t differing = 0, first = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i] && differing++ == 0) first = i;
  EXPECT_EQ(differing, 0u) << "first differing line " << first << ":\n short: " << a[first] << "\n long:  " << b[first];
  fs::remove_all(dir);
}

// report-force-ramp: 20 dBW disturbance, motor limits on, the force ramp from 2 to 15 N. Its end
// at 10 s falls on a controller update (50 Hz): the last row must carry that update's command.
TEST(LongRuns, RigidTimeSeriesIsAPrefixOfALongerRunEndingOnAControllerUpdate) {
  expect_prefix("report-force-ramp", "10", "30", 10001, 30001);
}

// The same ending between two controller updates (10.005 s): the held command.
TEST(LongRuns, RigidTimeSeriesIsAPrefixOfALongerRunEndingBetweenUpdates) {
  expect_prefix("report-force-ramp", "10.005", "30", 10006, 30001);
}

// The contact-yaw step of fig. 10 with the rate-form controller (inner loops at 1 kHz).
TEST(LongRuns, RateControllerTimeSeriesIsAPrefixOfALongerRun) {
  expect_prefix("report-step-response", "2", "6", 2001, 6001, {"--set", "controller.type=contact-rate"});
}

/// The signal fed to the envelopes: a slow sine with fast ripple and one spike.
double signal(std::size_t i, std::size_t spike_at) {
  const double t = 0.001 * static_cast<double>(i);
  return i == spike_at ? 5.0 : std::sin(t) + 0.01 * std::sin(977.0 * t);
}

/// Feeds `n` rows of (t, signal, a flag that is 0 on one row) into an envelope.
wallpush::PlotEnvelope envelope_of(std::size_t n, std::size_t buckets, std::size_t spike_at) {
  wallpush::PlotEnvelope e(buckets);
  e.columns({"t", "signal", "flag"});
  for (std::size_t i = 0; i < n; ++i) {
    const double row[3] = {0.001 * static_cast<double>(i), signal(i, spike_at), i == spike_at + 1 ? 0.0 : 1.0};
    e.row(row);
  }
  return e;
}

TEST(PlotEnvelope, KeepsEveryExtremeInBoundedRows) {
  const std::size_t n = 200000, buckets = 64, spike = 123457;
  const wallpush::PlotEnvelope e = envelope_of(n, buckets, spike);
  EXPECT_TRUE(e.decimated());
  EXPECT_EQ(e.rows(), static_cast<std::int64_t>(n));
  const fs::path dir = scratch("envelope");
  e.write(dir / "plots.csv");
  const auto lines = read_lines(dir / "plots.csv");
  ASSERT_EQ(lines[0], "t,signal,flag");
  // Between 32 and 64 full buckets plus the open one, two rows each.
  EXPECT_LE(lines.size(), 1 + 2 * (buckets + 1));
  EXPECT_GE(lines.size(), 1 + 2 * (buckets / 2));
  // Rows come in pairs, one pair per bucket: its first and last time, and the signal's minimum
  // and maximum over the rows between them, in the order they occurred. Checked against the
  // input, bucket by bucket: contiguous, covering every row, every extreme exact.
  struct Row {
    double t, v, f;
  };
  std::vector<Row> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    Row r{};
    char c1 = 0, c2 = 0;
    std::istringstream in(lines[i]);
    in >> r.t >> c1 >> r.v >> c2 >> r.f;
    ASSERT_TRUE(c1 == ',' && c2 == ',') << lines[i];
    rows.push_back(r);
  }
  ASSERT_EQ(rows.size() % 2, 0u);  // the open last bucket holds more than one row too
  std::size_t next = 0;
  bool spike_seen = false, flag_seen = false;
  for (std::size_t k = 0; k < rows.size(); k += 2) {
    const auto i1 = static_cast<std::size_t>(std::llround(rows[k].t / 0.001));
    const auto i2 = static_cast<std::size_t>(std::llround(rows[k + 1].t / 0.001));
    ASSERT_EQ(i1, next) << "bucket " << k / 2;
    ASSERT_GT(i2, i1);
    std::size_t at_lo = i1, at_hi = i1;
    for (std::size_t i = i1; i <= i2; ++i) {
      if (signal(i, spike) < signal(at_lo, spike)) at_lo = i;
      if (signal(i, spike) > signal(at_hi, spike)) at_hi = i;
    }
    const bool lo_first = at_lo <= at_hi;
    EXPECT_EQ(rows[k].v, signal(lo_first ? at_lo : at_hi, spike)) << "bucket " << k / 2;
    EXPECT_EQ(rows[k + 1].v, signal(lo_first ? at_hi : at_lo, spike)) << "bucket " << k / 2;
    spike_seen = spike_seen || rows[k].v == 5.0 || rows[k + 1].v == 5.0;
    flag_seen = flag_seen || rows[k].f == 0.0 || rows[k + 1].f == 0.0;
    next = i2 + 1;
  }
  EXPECT_EQ(next, n);  // the last bucket ends with the last row
  EXPECT_TRUE(spike_seen);  // the one-row spike survives
  EXPECT_TRUE(flag_seen);   // and the single 0 of the flag
  fs::remove_all(dir);
}

TEST(PlotEnvelope, AShortSeriesIsNotDecimated) {
  EXPECT_FALSE(envelope_of(63, 64, 10).decimated());
  EXPECT_TRUE(envelope_of(64, 64, 10).decimated());
}

// A run with more rows than the envelope's buckets draws its plots from plots.csv, at most
// 2 x 4096 rows; timeseries.csv keeps every row.
TEST(LongRuns, PlotsOfALongRunComeFromTheBoundedEnvelope) {
  const fs::path dir = scratch("long-plots");
  const auto r = run_cli({"run", scenario("report-force-ramp"), "--set", "duration=100", "-q", "-o", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_lines(dir / "out" / "timeseries.csv").size(), 5002u);  // 50 Hz for 100 s
  const auto env = read_lines(dir / "out" / "plots.csv");
  EXPECT_GT(env.size(), 2048u);
  EXPECT_LE(env.size(), 1 + 2 * 4096u);
  EXPECT_NE(read_file(dir / "out" / "plots.gp").find("'plots.csv' using"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "force.png"));
  // A short run plots its time series itself.
  const auto s = run_cli({"run", scenario("report-step-response"), "-q", "-o", (dir / "short").string()});
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_FALSE(fs::exists(dir / "short" / "plots.csv"));
  EXPECT_NE(read_file(dir / "short" / "plots.gp").find("'timeseries.csv' using"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
