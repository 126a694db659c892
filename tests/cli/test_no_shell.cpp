// tests/core/test_no_shell.cpp: no shell between wallpush and gnuplot. run_program() (the one
// way the library starts a program) and `wallpush run` / `wallpush sweep` with output folders
// and names full of shell and gnuplot syntax: the plots are drawn, nothing is executed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "wallpush/output.hpp"
#include "wallpush/process.hpp"

namespace {

namespace fs = std::filesystem;
using wallpush::run_program;
using wallpush::test::read_file;
using wallpush::test::scratch;
using wallpush::test::write_file;

/// Every file or folder under `dir` (recursively) whose name starts with "pwned": the trace of
/// an executed `touch pwned...` (the test folders have "pwned" only inside their names).
std::vector<std::string> markers(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->path().filename().string().rfind("pwned", 0) == 0) found.push_back(it->path().string());
  return found;
}

/// "" when `file` is a PNG (its 8-byte signature, then more); otherwise what is wrong.
std::string png_problem(const fs::path& file) {
  const std::string bytes = read_file(file);
  if (bytes.size() <= 8) return file.string() + ": missing or empty";
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return file.string() + ": no PNG signature";
  return "";
}

/// The names after "set output" in a gnuplot script written by wallpush (one per PNG).
std::vector<std::string> outputs_of(const fs::path& script) {
  std::vector<std::string> names;
  for (const auto& l : wallpush::test::read_lines(script)) {
    const std::string set = "set output ";
    if (l.rfind(set, 0) == 0 && l.size() > set.size() + 2) names.push_back(l.substr(set.size() + 1, l.size() - set.size() - 2));
  }
  return names;
}

bool have_gnuplot() {
  const auto d = scratch("gnuplot-check");
  const bool ok = run_program({"gnuplot", "--version"}, d, d / "log").ok();
  fs::remove_all(d);
  return ok;
}

/// Folder names a shell or gnuplot would read as commands if they reached either.
const std::vector<std::string> kNastyNames = {
    "x$(touch pwned-dollar)",   "b`touch pwned-backtick`", "s;touch pwned-semicolon;", "q'single'quote",
    "d\"double\"quote",          "with space",              "new\nline !touch pwned-nl", "-leading-dash",
    "all $(touch pwned-a) `touch pwned-b`; ' \" \\ end\\"};

/// A scenario name with quotes, backslashes, command substitutions and a line break followed by
/// gnuplot's shell escape `!`: a title that escaped its string literal would run it.
const char* kNastyTitle = R"("n'a\"m\\e $(touch pwned-title) `touch pwned-title-bt` \\\nline !touch pwned-title-nl # \\")";

class NoShell : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    base = scratch("noshell");
  }
  void TearDown() override {
    if (!base.empty()) fs::remove_all(base);
  }
  /// Runs `wallpush ARGS...` in `base` (no shell: the arguments arrive as they are).
  wallpush::ProgramResult run_wallpush(std::vector<std::string> args) {
    args.insert(args.begin(), WALLPUSH_EXE);
    return run_program(args, base, base / "wallpush.log");
  }
  /// Asserts what a clean run that drew its plots left: the scripts' PNGs valid, no log, no marker.
  void expect_drawn(const fs::path& out, const std::string& script, const std::string& log, std::size_t min_pngs) {
    const auto pngs = outputs_of(out / script);
    EXPECT_GE(pngs.size(), min_pngs) << out;
    for (const auto& p : pngs) EXPECT_EQ(png_problem(out / p), "");
    EXPECT_FALSE(fs::exists(out / log)) << read_file(out / log);
    // The folder's name is not in the script: gnuplot runs in it and reads files by name.
    EXPECT_EQ(read_file(out / script).find(out.lexically_relative(base).string()), std::string::npos) << out;
    EXPECT_EQ(markers(base), std::vector<std::string>{});
    EXPECT_FALSE(fs::exists(fs::current_path() / "pwned-dollar"));
  }
  fs::path base;
};

// -- run_program -------------------------------------------------------------------------------

TEST(RunProgram, AMissingProgramIsAClearFailure) {
  const auto d = scratch("spawn-missing");
  const auto r = run_program({"wallpush-no-such-program"}, d, d / "log");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.failure.find("cannot start 'wallpush-no-such-program': No such file or directory"), std::string::npos)
      << r.failure;
  EXPECT_EQ(r.problem(), r.failure);
  EXPECT_NE(read_file(d / "log").find(r.failure), std::string::npos);  // "see the log" shows it
  const auto no_dir = run_program({"true"}, d / "missing", d / "log2");
  EXPECT_NE(no_dir.failure.find("is not a folder"), std::string::npos) << no_dir.failure;
  EXPECT_FALSE(run_program({}, d, d / "log3").ok());
  fs::remove_all(d);
}

TEST(RunProgram, TheExitStatusAndTheEndingSignalArePropagated) {
  const auto d = scratch("spawn-status");
  auto r = run_program({"sh", "-c", "exit 7"}, d, d / "log");
  EXPECT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_EQ(r.problem(), "exit status 7");
  EXPECT_FALSE(r.ok());
  r = run_program({"sh", "-c", "kill -TERM $$"}, d, d / "log");
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_FALSE(r.ok());
  r = run_program({"true"}, d, d / "log");
  EXPECT_TRUE(r.ok()) << r.problem();
  EXPECT_EQ(r.exit_code, 0);
  fs::remove_all(d);
}

TEST(RunProgram, RunsInTheGivenFolderWithItsArgumentsAsTheyAreAndBothStreamsInTheLog) {
  const auto d = scratch("spawn-cwd");
  const fs::path cwd = d / "-in $(touch pwned) `x`; 'q' \"dq\"\nline";
  fs::create_directories(cwd);
  const auto r = run_program({"sh", "-c", "pwd; printf '%s|' \"$@\"; echo err >&2", "sh", "$(touch pwned)", "a b", "-x", ""},
                             cwd, d / "log");
  ASSERT_TRUE(r.ok()) << r.problem();
  EXPECT_EQ(read_file(d / "log"), fs::canonical(cwd).string() + "\n$(touch pwned)|a b|-x||err\n");
  EXPECT_EQ(markers(d), std::vector<std::string>{});
  // The log is named relative to the caller's folder, and a second run truncates it.
  ASSERT_TRUE(run_program({"echo", "again"}, cwd, d / "log").ok());
  EXPECT_EQ(read_file(d / "log"), "again\n");
  fs::remove_all(d);
}

// -- gnuplot string literals ---------------------------------------------------------------------

TEST(GnuplotString, EscapesQuotesAndBackslashesAndFlattensControlCharacters) {
  EXPECT_EQ(wallpush::gnuplot_string("timeseries.csv"), "'timeseries.csv'");
  EXPECT_EQ(wallpush::gnuplot_string("a\"b\\c'd`e`$(f) @m"), R"x('a"b\c''d`e`$(f) @m')x");
  EXPECT_EQ(wallpush::gnuplot_string("x\ny\r\tz\x7f"), "'x y  z '");
  EXPECT_EQ(wallpush::gnuplot_lines({"one\n!two", "three'\\"}), R"('one !two' . "\n" . 'three''\')");
}

// -- wallpush run and wallpush sweep ----------------------------------------------------------------

TEST_F(NoShell, RunDrawsItsPlotsInFoldersNamedWithShellSyntax) {
  std::string yaml = read_file(wallpush::test::scenario("report-step-response"));
  yaml += "name: " + std::string(kNastyTitle) + "\n";
  write_file(base / "s.yaml", yaml);
  std::vector<std::pair<std::string, fs::path>> outs;  // (-o argument, resulting folder)
  for (const auto& n : kNastyNames) outs.emplace_back(n[0] == '-' ? "./" + n : n, base / n);
  outs.emplace_back("--out=-another-dash", base / "-another-dash");  // the name alone, starting with '-'
  outs.emplace_back((base / "p $(touch pwned-parent)" / "out").string(), base / "p $(touch pwned-parent)" / "out");
  for (const auto& [arg, out] : outs) {
    SCOPED_TRACE(arg);
    std::vector<std::string> args = {"run", "s.yaml", "--set", "duration=1.5", "-q"};
    if (arg.rfind("--out=", 0) == 0)
      args.push_back(arg);
    else
      args.insert(args.end(), {"-o", arg});
    const auto r = run_wallpush(args);
    ASSERT_TRUE(r.ok()) << r.problem() << "\n" << read_file(base / "wallpush.log");
    EXPECT_EQ(read_file(base / "wallpush.log"), "");  // no warning
    expect_drawn(out, "plots.gp", "plots.log", 2);
  }
  // The name reached the titles whole, inside its literal.
  const std::string gp = read_file(outs.front().second / "plots.gp");
  EXPECT_NE(gp.find(R"(set title 'n''a"m\e $(touch pwned-title) `touch pwned-title-bt` \ line !touch pwned-title-nl # \: )"),
            std::string::npos)
      << gp;
}

TEST_F(NoShell, SweepDrawsItsMapsInFoldersNamedWithShellSyntax) {
  write_file(base / "sweep.yaml", std::string("name: ") + kNastyTitle + R"(
scenario:
  duration: 0.5
  saturation: true
  output: {rate: 0}
seed: 3
seeds: 2
axes:
  - {key: setpoints.force, values: [24, 34]}
  - {key: controller.rate, values: [50, 25]}
)");
  for (const std::string& n : {std::string("x$(touch pwned-dollar) `touch pwned-bt`; 'q' \"dq\"\nnl \\"),
                              std::string("-dash")}) {
    SCOPED_TRACE(n);
    const auto r = run_wallpush({"sweep", "sweep.yaml", "-o", "./" + n, "--jobs", "1", "-q"});
    ASSERT_TRUE(r.ok()) << r.problem() << "\n" << read_file(base / "wallpush.log");
    expect_drawn(base / n, "maps.gp", "maps.log", 4);
    EXPECT_EQ(read_file(base / n / "sweep.json").find("gnuplot failed"), std::string::npos);
  }
  // One axis: the probability plot.
  write_file(base / "sweep1.yaml", std::string("name: ") + kNastyTitle + R"(
scenario: {duration: 0.5, output: {rate: 0}}
seeds: 2
axes:
  - {key: setpoints.force, values: [24, 34]}
)");
  const auto r = run_wallpush({"sweep", "sweep1.yaml", "-o", "./-one $(touch pwned-one)", "--jobs", "1", "-q"});
  ASSERT_TRUE(r.ok()) << r.problem() << "\n" << read_file(base / "wallpush.log");
  expect_drawn(base / "-one $(touch pwned-one)", "maps.gp", "maps.log", 1);
}

TEST_F(NoShell, WithoutGnuplotARunWarnsAndKeepsTheLog) {
  write_file(base / "s.yaml", read_file(wallpush::test::scenario("report-step-response")));
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (base / "empty-path").c_str(), 1);  // wallpush is started by its full name
  const auto r = run_wallpush({"run", "s.yaml", "--set", "duration=0.5", "-o", "o $(touch pwned)", "-q"});
  ::setenv("PATH", saved.c_str(), 1);
  ASSERT_TRUE(r.ok()) << r.problem();
  EXPECT_NE(read_file(base / "wallpush.log")
                .find("wallpush: warning: gnuplot failed or is not installed (see plots.log); no plots were drawn"),
            std::string::npos)
      << read_file(base / "wallpush.log");
  EXPECT_NE(read_file(base / "o $(touch pwned)" / "plots.log").find("cannot start 'gnuplot'"), std::string::npos);
  for (const auto& p : outputs_of(base / "o $(touch pwned)" / "plots.gp")) EXPECT_FALSE(fs::exists(base / "o $(touch pwned)" / p));
  EXPECT_NE(read_file(base / "o $(touch pwned)" / "summary.json").find("gnuplot failed"), std::string::npos);
  EXPECT_EQ(markers(base), std::vector<std::string>{});
}

}  // namespace
