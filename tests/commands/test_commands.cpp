// tests/commands/test_commands.cpp: the commands as library calls. The option schemas spell the
// defaults of the requests they fill (checked against the report's design inputs and the fit's
// documented defaults), refuse out-of-range values naming the program's option, and name every
// option once; run_command writes the folder it reports (rows against the analytic count),
// refuses an oversized time series before writing, and publishes nothing when its caller's last
// word fails; design_command reproduces the report's eq. 24 from its printed matrices; the CLI
// reference (docs/reference/cli.md) lists each command's options with the schema's defaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli_util.hpp"
#include "wallpush/commands.hpp"
#include "wallpush/run.hpp"

using namespace wallpush;
using namespace wallpush::commands;
using wallpush::test::read_file;
using wallpush::test::read_lines;
using wallpush::test::scratch;

namespace {

template <class R>
const Option<R>& option(const Schema<R>& s, const std::string& name) {
  for (const auto& o : s)
    if (o.name == name) return o;
  throw std::logic_error("no option " + name);
}

/// The key check_options refuses `r` with ("" when it accepts it).
template <class R>
std::string refused_key(const R& r, const Schema<R>& s) {
  try {
    check_options(r, s);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Every option named once for the program and once for Python, each saying what it is.
template <class R>
void expect_well_named(const Schema<R>& s, const std::string& command) {
  std::set<std::string> cli, py;
  for (const auto& o : s) {
    EXPECT_FALSE(o.help.empty()) << command << " --" << o.name;
    EXPECT_TRUE(cli.insert(cli_name(o)).second) << command << ": " << cli_name(o) << " twice";
    EXPECT_TRUE(py.insert(python_name(o)).second) << command << ": " << python_name(o) << " twice";
    EXPECT_TRUE(!o.positional || o.short_name.empty()) << command << " " << o.name;
  }
}

}  // namespace

TEST(Options, HelpSpellsTheDefaultsOfTheRequests) {
  // The report's design inputs (section 5.1): force range 2-15 N, Q = diag(1, 0, 1, 0), R = diag(1, 5).
  EXPECT_TRUE(ends_with(help_text(option(design_options(), "force-range")), "; default 2 15"));
  EXPECT_TRUE(ends_with(help_text(option(design_options(), "Q")), "; default 1 0 1 0"));
  EXPECT_TRUE(ends_with(help_text(option(design_options(), "R")), "; default 1 5"));
  EXPECT_TRUE(ends_with(help_text(option(design_options(), "model")), "; default report"));
  // The fit's documented defaults (docs/guides/identification.md): 0.05 s, 0.01 m/s, zoh.
  EXPECT_TRUE(ends_with(help_text(option(fit_options(), "smoothing")), "; default 0.05"));
  EXPECT_TRUE(ends_with(help_text(option(fit_options(), "slip-threshold")), "; default 0.01"));
  EXPECT_TRUE(ends_with(help_text(option(fit_options(), "discretisation")), "; default zoh"));
  EXPECT_TRUE(ends_with(help_text(option(fit_options(), "out")), "; default out/fit"));
  EXPECT_TRUE(ends_with(help_text(option(sweep_options(), "jobs")), "; default all cores"));
  // A flag and an option without a default say none.
  EXPECT_EQ(help_text(option(sweep_options(), "resume")), option(sweep_options(), "resume").help);
  EXPECT_EQ(help_text(option(fit_options(), "params")), option(fit_options(), "params").help);
  EXPECT_EQ(cli_name(option(sweep_options(), "lockstep")), "--no-lockstep");
  EXPECT_EQ(python_name(option(fit_options(), "slip-threshold")), "slip_threshold");
}

TEST(Options, EveryCommandNamesEachOptionOnce) {
  expect_well_named(run_options(), "run");
  expect_well_named(design_options(), "design");
  expect_well_named(fit_options(), "fit");
  expect_well_named(sweep_options(), "sweep");
  expect_well_named(merge_options(), "merge");
  expect_well_named(inspect_options(), "log inspect");
}

TEST(Options, ChecksRefuseOutOfRangeValuesNamingTheProgramsOption) {
  SweepRequest sweep;
  EXPECT_EQ(refused_key(sweep, sweep_options()), "");
  sweep.jobs = -1;
  EXPECT_EQ(refused_key(sweep, sweep_options()), "--jobs");
  sweep.jobs = 3;
  EXPECT_EQ(refused_key(sweep, sweep_options()), "");
  RunRequest run;  // seed -1 is the default: the scenario's seed
  EXPECT_EQ(refused_key(run, run_options()), "");
  run.seed = -2;
  EXPECT_EQ(refused_key(run, run_options()), "--seed");
  run.seed = 0;
  run.lab_log = {"a.csv", "sensors.yaml", "extra"};
  EXPECT_EQ(refused_key(run, run_options()), "--lab-log");
  run.lab_log.pop_back();
  EXPECT_EQ(refused_key(run, run_options()), "");
  DesignRequest design;
  design.Q = {1, 0, 1};
  EXPECT_EQ(refused_key(design, design_options()), "--Q");
  try {
    sweep.jobs = -1;
    check_options(sweep, sweep_options());
  } catch (const InputError& e) {
    EXPECT_EQ(e.problem(), "must be >= 0, not -1");
  }
}

TEST(RunCommand, WritesTheFolderItReports) {
  const auto dir = scratch("run-command");
  RunRequest r;
  r.scenario = test::scenario("report-step-response");
  r.sets = {"duration=0.5", "output.rate=100"};
  r.out = (dir / "out").string();
  r.plots = false;
  const RunOutcome o = run_command(r);
  EXPECT_EQ(o.out, dir / "out");
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "out" / "summary.json")), o.json);
  const auto lines = read_lines(dir / "out" / "timeseries.csv");
  // floor(0.5 s x 100 Hz) + 1 rows (t = 0 to 0.5 s) and the header.
  EXPECT_EQ(lines.size(), 52u);
  EXPECT_EQ(time_series_size(o.scenario).rows, 51);
  EXPECT_TRUE(o.summary.stable);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "timeseries.png"));
  std::filesystem::remove_all(dir);
}

TEST(RunCommand, RefusesAnOversizedTimeSeriesBeforeWritingAnything) {
  const auto dir = scratch("run-command-size");
  RunRequest r;
  r.scenario = test::scenario("report-step-response");
  r.out = (dir / "out").string();
  r.max_output = 1000;  // bytes: far below 18 B x the rows x the columns of the run
  try {
    run_command(r);
    ADD_FAILURE() << "an oversized time series was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.rate");
    EXPECT_NE(e.problem().find("--max-output"), std::string::npos) << e.problem();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // no folder, no temporary one
  std::filesystem::remove_all(dir);
}

TEST(RunCommand, ACallersFailingLastWordPublishesNothing) {
  const auto dir = scratch("run-command-hook");
  RunRequest r;
  r.scenario = test::scenario("report-step-response");
  r.sets = {"duration=0.2"};
  r.out = (dir / "out").string();
  r.lab_log = {(dir / "lab.csv").string()};
  RunHooks hooks;
  hooks.before_publish = [](const RunOutcome&) { throw std::runtime_error("refused"); };
  EXPECT_THROW(run_command(load_run_scenario(r), r, hooks), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // neither the folder nor the lab log
  std::filesystem::remove_all(dir);
}

TEST(RunCommand, WithoutAFolderTheCallersSinkGetsEveryRow) {
  struct Count : SampleSink {
    std::size_t rows = 0, columns_seen = 0;
    void columns(const std::vector<std::string>& n) override { columns_seen = n.size(); }
    void row(std::span<const double>) override { ++rows; }
  } sink;
  RunRequest r;
  r.scenario = test::scenario("report-step-response");
  r.sets = {"duration=0.5", "output.rate=100"};
  RunHooks hooks;
  hooks.sink = &sink;
  hooks.write_folder = false;
  const RunOutcome o = run_command(load_run_scenario(r), r, hooks);
  EXPECT_TRUE(o.out.empty());
  EXPECT_EQ(sink.rows, 51u);
  EXPECT_EQ(static_cast<double>(sink.columns_seen), time_series_size(o.scenario).columns);
}

TEST(RunCommand, TheOneCallLoadsTheScenarioOnceBeforeTheRun) {
  struct Count : SampleSink {
    std::size_t rows = 0;
    void columns(const std::vector<std::string>&) override {}
    void row(std::span<const double>) override { ++rows; }
  } sink;
  RunRequest r;
  r.scenario = test::scenario("report-step-response");
  r.sets = {"duration=0.3", "output.rate=100"};
  r.seed = 7;
  RunHooks hooks;
  hooks.sink = &sink;
  hooks.write_folder = false;
  int loaded = 0;
  std::size_t rows_then = 99;
  hooks.on_loaded = [&](const Scenario& s) {
    ++loaded;
    rows_then = sink.rows;
    EXPECT_EQ(s.seed, 7u);
    EXPECT_DOUBLE_EQ(s.duration, 0.3);
  };
  const RunOutcome o = run_command(r, hooks);
  EXPECT_EQ(loaded, 1);
  EXPECT_EQ(rows_then, 0u);  // before the first row
  EXPECT_EQ(sink.rows, 31u);
  EXPECT_EQ(o.scenario.seed, 7u);
  r.seed = -2;  // refused before the scenario is read
  loaded = 0;
  EXPECT_THROW(run_command(r, hooks), InputError);
  EXPECT_EQ(loaded, 0);
}

TEST(DesignCommand, ReportMatricesGiveEq24AndRefuseAnotherModel) {
  const double eq24[2][4] = {{0.9888, 0.5503, 2.9306, 0.4204}, {0.0667, 0.0275, 0.0870, 0.0076}};
  DesignRequest r;
  r.report_matrices = true;
  const DesignOutcome o = design_command(r);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(o.design.K(i, j), eq24[i][j], 2e-3) << "K" << i * 4 + j + 1;
  EXPECT_EQ(o.json["K"][0][0].get<double>(), o.design.K(0, 0));
  r.model = "multibody";
  try {
    design_command(r);
    ADD_FAILURE() << "--report-matrices with --model multibody was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--report-matrices");
  }
}

TEST(InspectCommand, TakesAFileOrAMappingNotBothNorNeither) {
  InspectRequest r;
  EXPECT_THROW(inspect_command(r), InputError);
  r.file = "a.csv";
  r.map = "m.yaml";
  try {
    inspect_command(r);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "FILE");
  }
}

TEST(SweepCommand, StudyOptionsFromTheRequest) {
  study::SweepSpec spec;
  spec.name = "demo";
  SweepRequest r;
  study::SweepOptions o = sweep_study_options(r, spec);
  EXPECT_EQ(o.out, std::filesystem::path("out") / "demo");
  EXPECT_EQ(o.shards, 1);
  EXPECT_TRUE(o.lockstep);
  r.shard = "1/3";
  r.lockstep = false;
  r.out = "elsewhere";
  o = sweep_study_options(r, spec);
  EXPECT_EQ(o.shard, 1);
  EXPECT_EQ(o.shards, 3);
  EXPECT_FALSE(o.lockstep);
  EXPECT_EQ(o.out, std::filesystem::path("elsewhere"));
}

namespace {

/// The text of `docs/reference/cli.md` from its "### title" line to the next heading.
std::string cli_reference_section(const std::string& title) {
  const std::string text = read_file(std::filesystem::path(WALLPUSH_SOURCE_DIR) / "docs" / "reference" / "cli.md");
  const auto start = text.find("\n### " + title + "\n");
  if (start == std::string::npos) return "";
  const auto end = text.find("\n#", start + 5);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

/// The first and second cells of each table row of a section ("| `--seed N` | ... |").
std::vector<std::pair<std::string, std::string>> table_rows(const std::string& section) {
  std::vector<std::pair<std::string, std::string>> rows;
  std::istringstream in(section);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `-", 0) != 0) continue;
    const auto a = line.find('|', 1), b = line.find('|', a + 1);
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(' '));
      s.erase(s.find_last_not_of(' ') + 1);
      return s;
    };
    rows.emplace_back(trim(line.substr(1, a - 1)), trim(line.substr(a + 1, b - a - 1)));
  }
  return rows;
}

/// The program's names of a schema's options (long and short).
template <class R>
std::set<std::string> option_names(const Schema<R>& schema) {
  std::set<std::string> names;
  for (const auto& o : schema) {
    if (o.positional) continue;
    names.insert(cli_name(o));
    if (!o.short_name.empty()) names.insert("-" + o.short_name);
  }
  return names;
}

/// The reference section of a command lists each of its schema's options, and each option its
/// table lists is the schema's (or one of `shared`: the options of another command the section
/// describes, or one of the program's printing flags); where the table has a default column, it
/// is the schema's default.
template <class R>
void expect_reference_matches(const std::string& title, const Schema<R>& schema, bool defaults_column,
                              std::set<std::string> names = {}) {
  const std::string section = cli_reference_section(title);
  ASSERT_FALSE(section.empty()) << "docs/reference/cli.md has no section " << title;
  const std::set<std::string> printing{"-q", "--quiet", "--json"};
  names.merge(option_names(schema));
  for (const auto& o : schema) {
    if (!o.positional) {
      EXPECT_NE(section.find(cli_name(o)), std::string::npos) << title << ": the reference does not list " << cli_name(o);
    }
  }
  for (const auto& [cell, def] : table_rows(section)) {
    std::istringstream words(cell);
    for (std::string w; words >> w;) {
      w.erase(std::remove(w.begin(), w.end(), '`'), w.end());
      if (!w.empty() && w.back() == ',') w.pop_back();
      if (w.rfind("-", 0) != 0) continue;
      EXPECT_TRUE(names.count(w) || printing.count(w)) << title << ": the reference lists " << w << ", not an option";
      if (!defaults_column) continue;
      for (const auto& o : schema) {
        if (cli_name(o) != w) continue;
        std::string d = def;
        d.erase(std::remove(d.begin(), d.end(), '`'), d.end());
        EXPECT_EQ(d, default_of(o)) << title << " " << w;
      }
    }
  }
}

}  // namespace

TEST(Options, TheCliReferenceListsEachCommandsOptionsWithTheirDefaults) {
  expect_reference_matches("run", run_options(), false);
  expect_reference_matches("design", design_options(), true);
  expect_reference_matches("fit", fit_options(), true);
  expect_reference_matches("sweep and merge", sweep_options(), false, option_names(merge_options()));
  expect_reference_matches("sweep and merge", merge_options(), false, option_names(sweep_options()));
  expect_reference_matches("log inspect", inspect_options(), false);
}
