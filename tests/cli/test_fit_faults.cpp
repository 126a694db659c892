// tests/fit/test_faults.cpp: `wallpush fit` when its outputs cannot be written (a folder below
// a regular file, --write-vehicle below a file or onto /dev/full, a full disk by RLIMIT_FSIZE)
// publishes nothing and exits non-zero with one line; and logs too large for the memory (a
// sparse 10 GB log, a 1 TB one, a file of zeros without line breaks, streams whose common time
// base spans years) are refused before they are read, naming the limit.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "cli_util.hpp"
#include "fit_test_util.hpp"
#include "wallpush/logs/streams.hpp"
#include "wallpush/interrupt.hpp"

namespace wallpush::fit {
namespace {

using test::TempDir;
using wallpush::test::CliResult;
using wallpush::test::entries_starting;
using wallpush::test::lines;
using wallpush::test::refusal_problem;
using wallpush::test::run_cli;
namespace fs = std::filesystem;

/// The shipped three-stream lab log (30 s), fitted in about 0.3 s.
std::string shipped_map() { return std::string(WALLPUSH_SCENARIOS) + "/identification-log/log.yaml"; }

/// A few hundred canonical rows of lab-log length, the head of a huge sparse file.
std::string canonical_head() {
  std::ostringstream o;
  o.precision(17);
  o << "t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,"
       "force_lateral,force_vertical\n";
  for (int k = 0; k < 400; ++k) {
    const double t = k * 1e-3, s = std::sin(7 * t);
    o << t << "," << 0.01 * s << "," << 0.48 + 0.02 * s << "," << 0.1 * s << "," << 0.003 * s << "," << 15.5 + s
      << "," << 0.02 * s << "," << 0.01 * s << "," << 0.001 * s << "," << 7.2 + s << "," << 0.1 * s << ","
      << 0.05 * s << "\n";
  }
  return o.str();
}

class FitFaults : public ::testing::Test {
 protected:
  TempDir d;
  fs::path out() const { return d.path() / "out"; }
  /// Only these entries in the test folder (nothing half-written, no temporary file).
  void expect_only(const std::vector<std::string>& names) {
    for (const auto& e : fs::directory_iterator(d.path()))
      EXPECT_NE(std::find(names.begin(), names.end(), e.path().filename().string()), names.end()) << e.path();
  }
};

TEST_F(FitFaults, OutputBelowARegularFileOrOntoAForeignFolderIsRefused) {
  d.write("file", "x\n");
  CliResult r = run_cli({"fit", "--map", shipped_map(), "-o", (d.path() / "file" / "out").string(), "-q"});
  EXPECT_EQ(refusal_problem(r, "Not a directory", d.path() / "file" / "out"), "");
  fs::create_directories(d.path() / "data");
  d.write("data/raw.csv", "precious\n");
  r = run_cli({"fit", "--map", shipped_map(), "-o", (d.path() / "data").string(), "-q"});
  EXPECT_EQ(refusal_problem(r, "is not a wallpush result (it has no fit.json)", d.path() / "none"), "");
  EXPECT_EQ(wallpush::test::read_file(d.path() / "data" / "raw.csv"), "precious\n");
  expect_only({"file", "data"});
}

TEST_F(FitFaults, VehicleFileThatCannotBeWrittenPublishesNothing) {
  // The vehicle file is written and checked before the fit folder is published, so its
  // failure leaves no published fit behind.
  d.write("file", "x\n");
  CliResult r = run_cli({"fit", "--map", shipped_map(), "--discretisation", "euler", "-o", out().string(), "-q", "--no-plots",
                         "--write-vehicle", (d.path() / "file" / "v.yaml").string()});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  expect_only({"file"});
  // /dev/full is written directly (a device is never replaced by a rename) and fails.
  r = run_cli({"fit", "--map", shipped_map(), "--discretisation", "euler", "-o", out().string(), "-q", "--write-vehicle",
               "/dev/full"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err, "wallpush: failed: writing '/dev/full' failed: No space left on device\n");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  expect_only({"file"});
  // A good path gets both.
  r = run_cli({"fit", "--map", shipped_map(), "--discretisation", "euler", "-o", out().string(), "-q", "--no-plots",
               "--write-vehicle", (d.path() / "v.yaml").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out() / "fit.json"));
  EXPECT_NE(wallpush::test::read_file(d.path() / "v.yaml").find("inertia:"), std::string::npos);
}

TEST_F(FitFaults, FullDiskDuringTheFitPublishesNothing) {
  // accelerations.csv (about 500 kB) passes 100 kB.
  const CliResult r = run_cli({"fit", "--map", shipped_map(), "--discretisation", "euler", "-o", out().string(), "--no-plots",
                               "-q", "--write-vehicle", (d.path() / "v.yaml").string()},
                              {.max_file_bytes = 100000});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("accelerations.csv' failed: File too large"), std::string::npos) << r.err;
  expect_only({});
}

TEST_F(FitFaults, SigtermMidFitPublishesNothing) {
  // A 120 s log at 1 kHz; SIGTERM once the fit has its temporary output folder (the log is read,
  // Ceres is running).
  ASSERT_EQ(run_cli({"run", test::identification_scenario(), "-o", (d.path() / "run").string(), "-q", "--no-plots",
                     "--lab-log", (d.path() / "log.csv").string()})
                .code,
            0);
  fs::remove_all(d.path() / "run");
  wallpush::test::Background b =
      wallpush::test::start_cli({"fit", (d.path() / "log.csv").string(), "--discretisation", "euler", "-o", out().string(),
                                 "--no-plots", "-q", "--write-vehicle", (d.path() / "v.yaml").string()});
  for (int i = 0; i < 20000 && entries_starting(d.path(), "out.tmp-").empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(::kill(b.pid, SIGTERM), 0);
  const CliResult r = b.wait();
  EXPECT_EQ(r.code, 128 + 15) << r.err;
  EXPECT_EQ(r.err, "wallpush: interrupted: nothing half-written was left behind\n");
  expect_only({"log.csv"});
}

TEST_F(FitFaults, AnInterruptRequestEndsTheReadingOfALog) {
  // Ctrl-C while a long log is read (the program's handler and Python's SigintGuard set the
  // request): the reader stops at its next 64 KiB with Interrupted instead of reading on; a
  // request made before the call is seen before the first.
  const std::string f = d.write("log.csv", canonical_head());
  interrupt_requested() = true;
  EXPECT_THROW(load_log(f, ""), Interrupted);
  interrupt_requested() = false;
  EXPECT_EQ(load_log(f, "").size(), 400u);
}

TEST_F(FitFaults, TenGigabyteLogIsRefusedBeforeItIsRead) {
  const std::string f = d.write("big.csv", canonical_head());
  fs::resize_file(f, 10000000000);  // sparse: no disk space used
  const CliResult r = run_cli({"fit", f, "-o", out().string(), "--max-memory", "4G", "-q"});
  EXPECT_EQ(refusal_problem(r, f + ": the log is 10.0 GB, about ", out()), "");
  EXPECT_NE(r.err.find(" rows (from its first MiB); a fit holds about 640 B a row: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("more than the memory budget of 4.00 GB (--max-memory)"), std::string::npos) << r.err;
}

TEST_F(FitFaults, DefaultBudgetIsHalfTheMemory) {
  const std::string f = d.write("huge.csv", canonical_head());
  std::error_code ec;
  fs::resize_file(f, 1000000000000, ec);  // 1 TB, sparse
  if (ec) GTEST_SKIP() << "this file system has no 1 TB sparse files: " << ec.message();
  const CliResult r = run_cli({"fit", f, "-o", out().string(), "-q"});
  EXPECT_EQ(refusal_problem(r, f + ": the log is 1.00 TB", out()), "");
  EXPECT_NE(r.err.find("(half of this machine's "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" of memory; raise it with --max-memory SIZE)"), std::string::npos) << r.err;
}

TEST_F(FitFaults, FileOfZerosWithoutLineBreaksStopsAtTheRecordLimit) {
  // Passes the size estimate (it looks like a few rows of 1 MiB) and is refused by the reader
  // after 16 MB instead of being held whole.
  const std::string f = d.write("zeros.csv", "");
  fs::resize_file(f, 10000000000);
  const CliResult r = run_cli({"fit", f, "-o", out().string(), "--max-memory", "100G", "-q"});
  EXPECT_EQ(refusal_problem(r, f + ":1: a record longer than 16.0 MB (the limit on one CSV row)", out()), "");
}

TEST_F(FitFaults, StreamsWhoseTimeBaseSpansYearsAreRefusedBeforeAllocating) {
  // Two samples 10^8 s apart (a clock in the wrong unit): 10^11 samples at 1 kHz.
  std::string cols = "thrust,roll,pitch,contact_yaw,contact_pitch,torque_roll,torque_pitch,torque_yaw,force_normal,"
                     "force_lateral,force_vertical";
  d.write("fc.csv", "timestamp," + cols + "\n0,15,0,0.48,0,0,0,0,0,7,0,0\n100000000000000,15,0,0.48,0,0,0,0,0,7,0,0\n");
  std::string map = "rate: 1000\nstreams:\n  fc:\n    file: fc.csv\n    format: ulog2csv\n    columns:\n";
  for (std::size_t a = 0, b; a < cols.size(); a = b + 1) {
    b = cols.find(',', a);
    if (b == std::string::npos) b = cols.size();
    map += "      " + cols.substr(a, b - a) + ": " + cols.substr(a, b - a) + "\n";
  }
  d.write("map.yaml", map);
  const CliResult r = run_cli({"fit", "--map", d.file("map.yaml"), "-o", out().string(), "-q"});
  EXPECT_EQ(refusal_problem(r, d.file("map.yaml") + ": key 'rate': the common time base from 0 s to 1e+08 s at 1000 Hz "
                                                    "has 100000000001 samples",
                            out()),
            "");
  EXPECT_NE(r.err.find("check the time units and clock offsets"), std::string::npos) << r.err;
}

TEST_F(FitFaults, StreamsLargerThanTheBudgetAreRefusedBeforeTheyAreRead) {
  const CliResult r = run_cli({"fit", "--map", shipped_map(), "-o", out().string(), "--max-memory", "1M", "-q"});
  EXPECT_EQ(refusal_problem(r, shipped_map() + ": the streams (log_sensor.csv 2.00 MB, log_mocap.csv 2.08 MB, log_fc.csv 616 kB) need about ", out()), "");
  EXPECT_NE(r.err.find("more than the memory budget of 1.00 MB (--max-memory)"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli({"fit", "--map", shipped_map(), "--discretisation", "euler", "-o", out().string(), "--max-memory", "1G",
                     "-q", "--no-plots"})
                .code,
            0);
}

}  // namespace
}  // namespace wallpush::fit
