// tests/core/test_output_faults.cpp: `wallpush run` and `design` when their output cannot be
// written: an output folder that cannot be created (below a regular file: tests run as root,
// whom permissions do not stop), an existing file or foreign folder in the way, a full disk
// (RLIMIT_FSIZE in the child) for the time series and the lab log, a full standard output
// (/dev/full), a lab log inside the output folder the run replaces, and a time series larger
// than the disk or --max-output. Each exits non-zero with one clear line and leaves no
// half-written result. Also the core's pieces directly: refuse_inside_output (the check the
// program and the Python package share) and OutputFile::commit's message when its rename fails.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "cli_util.hpp"
#include "wallpush/error.hpp"
#include "wallpush/output_files.hpp"

using namespace wallpush::test;
namespace fs = std::filesystem;

namespace {

/// A short run with rows at 1 kHz: about 170 kB of time series.
const char* kScenario = "duration: 0.5\noutput:\n  rate: 1000\n  plots: false\ndisturbance:\n  power_dbw: 10\n";

class OutputFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch("outfaults");
    scen = dir / "s.yaml";
    write_file(scen, kScenario);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir, scen;

  /// No entry of dir but the given ones (nothing half-written, no temporary file or folder).
  void expect_only(const std::vector<std::string>& names) {
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_NE(std::find(names.begin(), names.end(), e.path().filename().string()), names.end()) << e.path();
  }
};

TEST_F(OutputFaults, OutputFolderBelowARegularFileIsRefusedUpFront) {
  write_file(dir / "file", "not a folder\n");
  const CliResult r = run_cli({"run", scen.string(), "-o", (dir / "file" / "out").string()});
  EXPECT_EQ(refusal_problem(r, "Not a directory", dir / "file" / "out"), "");
  EXPECT_NE(r.err.find("key '-o'"), std::string::npos) << r.err;
  expect_only({"s.yaml", "file"});
}

TEST_F(OutputFaults, AnExistingFileOrForeignFolderIsNeverReplaced) {
  write_file(dir / "notes.txt", "precious\n");
  CliResult r = run_cli({"run", scen.string(), "-o", (dir / "notes.txt").string()});
  EXPECT_EQ(refusal_problem(r, "exists and is not a folder", dir / "none"), "");
  EXPECT_EQ(read_file(dir / "notes.txt"), "precious\n");
  fs::create_directories(dir / "thesis");
  write_file(dir / "thesis" / "chapter1.tex", "precious\n");
  r = run_cli({"run", scen.string(), "-o", (dir / "thesis").string()});
  EXPECT_EQ(refusal_problem(r, "is not a wallpush result (it has no summary.json)", dir / "none"), "");
  EXPECT_EQ(read_file(dir / "thesis" / "chapter1.tex"), "precious\n");
  // An earlier result is replaced, as documented.
  r = run_cli({"run", scen.string(), "-o", (dir / "res").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_cli({"run", scen.string(), "-o", (dir / "res").string(), "-q", "--seed", "5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(read_file(dir / "res" / "summary.json").find("\"seed\": 5"), std::string::npos);
  expect_only({"s.yaml", "notes.txt", "thesis", "res"});
}

TEST_F(OutputFaults, FullDiskDuringTheRunLeavesNothing) {
  // Files limited to 64 kB: the time series (about 170 kB) fails part way.
  const CliResult r = run_cli({"run", scen.string(), "-o", (dir / "out").string()}, {.max_file_bytes = 64000});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("wallpush: failed: writing '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("timeseries.csv' failed: File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  expect_only({"s.yaml"});
}

TEST_F(OutputFaults, FullDiskWithALabLogLeavesNeitherTheLogNorTheRun) {
  // Both the time series and the lab log (each about 165 kB) pass 100 kB part way.
  for (const char* log : {"lab.csv", "lab.yaml"}) {
    const CliResult r = run_cli({"run", scen.string(), "-o", (dir / "out").string(), "--lab-log", (dir / log).string()},
                                {.max_file_bytes = 100000});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("failed: File too large"), std::string::npos) << r.err;
    expect_only({"s.yaml"});
  }
}

TEST_F(OutputFaults, LabLogOntoADeviceOrBelowAFileIsRefused) {
  // A rename onto /dev/full would replace the device node: refused before the run.
  CliResult r = run_cli({"run", scen.string(), "-o", (dir / "out").string(), "--lab-log", "/dev/full"});
  EXPECT_EQ(refusal_problem(r, "'/dev/full' exists and is not a regular file", dir / "out"), "");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  write_file(dir / "file", "x\n");
  r = run_cli({"run", scen.string(), "-o", (dir / "out").string(), "--lab-log", (dir / "file" / "lab.csv").string()});
  EXPECT_EQ(refusal_problem(r, "--lab-log", dir / "out"), "");
  EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  expect_only({"s.yaml", "file"});
}

TEST_F(OutputFaults, LabLogInsideTheOutputFolderIsRefusedUpFront) {
  // The run replaces -o DIR at the end, so a lab log inside it would go with the old folder
  // (exit 1 "cannot rename", DIR published without the log): refused before the run.
  const fs::path out = dir / "out";
  const std::string line = "key '--lab-log': '" + (out / "log.csv").string() + "' lies inside the output folder '" +
                           out.string() + "' (-o), which the run replaces";
  CliResult r = run_cli({"run", scen.string(), "-o", out.string(), "--lab-log", (out / "log.csv").string()});
  EXPECT_EQ(refusal_problem(r, line, out), "");
  expect_only({"s.yaml"});
  // The same through a trailing separator and a mapped log in a subfolder, through "..", and
  // the folder itself.
  for (const fs::path& log : {out / "sub" / "log.yaml", out / "sub" / ".." / "log.csv", out})
    for (const std::string& o : {out.string(), out.string() + "/"}) {
      r = run_cli({"run", scen.string(), "-o", o, "--lab-log", log.string()});
      EXPECT_EQ(refusal_problem(r, "key '--lab-log': '" + log.string() + "' ", out), "") << log << " " << o;
    }
  expect_only({"s.yaml"});
  // Over an earlier result: refused before anything is written, the result left as it was.
  r = run_cli({"run", scen.string(), "-o", out.string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = read_file(out / "summary.json");
  fs::create_directory_symlink("out", dir / "link");  // the log reaching the folder by a link
  for (const fs::path& log : {out / "log.csv", dir / "link" / "log.csv"}) {
    r = run_cli({"run", scen.string(), "-o", out.string(), "--seed", "5", "--lab-log", log.string()});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("lies inside the output folder"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(log)) << log;
    EXPECT_EQ(read_file(out / "summary.json"), summary);
  }
  expect_only({"s.yaml", "out", "link"});
  // A sibling whose name starts like the folder's is outside it: written, as is the run.
  r = run_cli({"run", scen.string(), "-o", out.string(), "-q", "--lab-log", (dir / "outx" / "log.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "outx" / "log.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

/// The problem refuse_inside_output reports for `path` against `out`, "" when it lets it pass;
/// the key and the empty file and line are checked on the way.
std::string inside_problem(const fs::path& path, const fs::path& out) {
  try {
    wallpush::refuse_inside_output(path, "--write-vehicle", out, "the fit");
  } catch (const wallpush::InputError& e) {
    EXPECT_EQ(e.key(), "--write-vehicle");
    EXPECT_EQ(e.file(), "");
    EXPECT_EQ(e.line(), 0);
    return e.problem();
  }
  return "";
}

TEST_F(OutputFaults, RefuseInsideOutputComparesAsWrittenAndThroughLinks) {
  const fs::path out = dir / "fit";
  const std::string file = (out / "v.yaml").string();
  EXPECT_EQ(inside_problem(file, out), std::string("'").append(file) + "' lies inside the output folder '" + out.string() +
                                           "' (-o), which the fit replaces when it completes: give a path outside that folder");
  EXPECT_NE(inside_problem(out, out).find("' is the output folder '"), std::string::npos);
  for (const fs::path& p : {out / "a" / "b.yaml", out / "a" / ".." / "v.yaml", out / "." / "v.yaml"})
    EXPECT_NE(inside_problem(p, out), "") << p;
  EXPECT_NE(inside_problem(out / "v.yaml", out.string() + "/"), "");   // a trailing separator
  EXPECT_NE(inside_problem(out / "v.yaml", dir / "x" / ".." / "fit"), "");
  // Outside: a sibling whose name starts like the folder's, the folder's parent, a path that
  // leaves it by "..".
  for (const fs::path& p : {dir / "fitx" / "v.yaml", dir / "fit.yaml", dir, out / ".." / "v.yaml"})
    EXPECT_EQ(inside_problem(p, out), "") << p;
  // Through links: the path reaching the folder by a link to it is refused. Named by a link,
  // the output folder is the link (the replacement renames the link, not what it points to):
  // a path through the link is refused, one in the folder it points to is not.
  fs::create_directories(out);
  fs::create_directory_symlink("fit", dir / "link");
  EXPECT_NE(inside_problem(dir / "link" / "v.yaml", out), "");
  EXPECT_NE(inside_problem(dir / "link" / "v.yaml", dir / "link"), "");
  EXPECT_EQ(inside_problem(out / "v.yaml", dir / "link"), "");
  // Relative to the current folder, as the program is given them.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  EXPECT_NE(inside_problem("fit/v.yaml", out), "");
  EXPECT_NE(inside_problem(out / "v.yaml", "fit"), "");
  EXPECT_EQ(inside_problem("v.yaml", "fit"), "");
  fs::current_path(cwd);
}

TEST_F(OutputFaults, AFailedCommitNamesTheRenamesReason) {
  // A file committed onto an existing folder: rename(2) fails with EISDIR. The message once
  // read "...: Success" (the removal of the temporary file reset the error code first).
  const fs::path target = dir / "folder";
  fs::create_directories(target);
  write_file(target / "kept.txt", "precious\n");
  wallpush::OutputFile f(target);
  f.write("text\n");
  try {
    f.commit();
    ADD_FAILURE() << "commit onto a folder succeeded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.substr(0, 8), "cannot r") << what;
    EXPECT_NE(what.find("' to '" + target.string() + "': Is a directory"), std::string::npos) << what;
    EXPECT_EQ(what.find("Success"), std::string::npos) << what;
  }
  EXPECT_EQ(read_file(target / "kept.txt"), "precious\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(target), fs::directory_iterator()), 1);
  expect_only({"s.yaml", "folder"});  // the temporary file removed
}

TEST_F(OutputFaults, AFullStandardOutputIsAFailure) {
  const auto to_full = [&](const std::vector<std::string>& args) {
    const CliResult r = run_cli(args, {.stdout_to = "/dev/full"});
    return std::pair{r.code, r.err};
  };
  auto [code, err] = to_full({"design", "--json"});
  EXPECT_EQ(code, 1);
  EXPECT_EQ(err, "wallpush: failed: writing the standard output failed: No space left on device\n");
  std::tie(code, err) = to_full({"run", scen.string(), "-o", (dir / "out").string()});  // its summary line
  EXPECT_EQ(code, 1);
  EXPECT_EQ(err, "wallpush: failed: writing the standard output failed: No space left on device\n");
  const CliResult r = run_cli({"design", "--json"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("\"K\""), std::string::npos);
}

TEST_F(OutputFaults, TimeSeriesLargerThanMaxOutputIsRefusedNamingBothFigures) {
  // 10 s at 1 kHz: 10,001 rows of 19 columns, about 3.4 MB, against a 1 MB limit.
  write_file(scen, "duration: 10\noutput:\n  rate: 1000\n");
  CliResult r = run_cli({"run", scen.string(), "-o", (dir / "out").string(), "--max-output", "1M"});
  EXPECT_EQ(refusal_problem(r, scen.string() + ": key 'output.rate': timeseries.csv would take about 3.42 MB", dir / "out"),
            "");
  EXPECT_NE(r.err.find("10001 rows at output.rate 1000 Hz over duration 10 s, 19 columns"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("more than --max-output 1.00 MB"), std::string::npos) << r.err;
  expect_only({"s.yaml"});
  // Within the limit it runs.
  r = run_cli({"run", scen.string(), "-o", (dir / "out").string(), "--max-output", "4M", "-q", "--no-plots"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_LT(fs::file_size(dir / "out" / "timeseries.csv"), 3420000u);
}

TEST_F(OutputFaults, TimeSeriesLargerThanTheFreeDiskIsRefusedUpFront) {
  // 1e10 plant steps with a row each: about 3.4 TB of time series.
  write_file(scen, "duration: 10000000\ntime_step: 0.001\noutput:\n  rate: 1000\n");
  const auto free = fs::space(dir).available;
  if (free > 3.4e12) GTEST_SKIP() << "this file system has more than 3.4 TB free";
  const CliResult r = run_cli({"run", scen.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(refusal_problem(r, "timeseries.csv would take about 3.42 TB", dir / "out"), "");
  EXPECT_NE(r.err.find("free on the file system of '" + dir.string() + "'"), std::string::npos) << r.err;
  expect_only({"s.yaml"});
}

}  // namespace
