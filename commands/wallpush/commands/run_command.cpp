// commands/run_command.cpp: `wallpush run` as a library call (run_command.hpp).
#include "wallpush/commands/run_command.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "wallpush/error.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/output_files.hpp"
#include "wallpush/plot_envelope.hpp"
#include "wallpush/run.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"

namespace wallpush::commands {

const Schema<RunRequest>& run_options() {
  static const Schema<RunRequest> s{
      {.name = "scenario", .field = &RunRequest::scenario, .help = "Scenario YAML file (see docs/reference/scenario.md)",
       .positional = true, .required = true},
      {.name = "out", .field = &RunRequest::out,
       .help = "Output folder; replaced when the run completes", .short_name = "o", .default_text = "out/<scenario name>"},
      {.name = "seed", .field = &RunRequest::seed,
       .help = "Random seed of the disturbance (overrides the scenario's `seed`)", .min = 0, .default_text = "the scenario's"},
      {.name = "set", .field = &RunRequest::sets,
       .help = "Override a scenario key: --set controller.rate=25 (dotted path, YAML value); repeatable"},
      {.name = "lab-log", .field = &RunRequest::lab_log,
       .help = "Also write a synthetic lab log: FILE.csv (canonical) or FILE.yaml (three streams + mapping), optional "
               "sensor-model YAML (noise in N, rad, rad/s; rates in Hz; clock offsets in s)",
       .min_count = 1, .max_count = 2},
      {.name = "max-output", .field = &RunRequest::max_output,
       .help = "Refuse a run whose timeseries.csv would be larger than SIZE (bytes, or e.g. 500M, 2G), estimated "
               "before the run at about 18 bytes a number",
       .bytes = true, .default_text = "the free space of the output folder's file system"},
      plots_option(&RunRequest::plots, "PNG plots"),
  };
  return s;
}

namespace {

/// Average bytes of one number in timeseries.csv (shortest round-trip form and a comma):
/// measured 13.9 to 17.4 B on the shipped scenarios (noisy runs are the longest).
constexpr double kBytesPerCell = 18;

/// "about X (R rows at output.rate F Hz over duration D s, C columns of B B)": the size of the
/// time series of `s` at `bytes_each` bytes a number, for the refusals below.
std::string time_series_words(const Scenario& s, const TimeSeriesSize& size, double bytes_each) {
  return "about " + bytes_text(size.rows * size.columns * bytes_each) + " (" + count_text(size.rows) +
         " rows at output.rate " + format_number(s.output.rate) + " Hz over duration " + format_number(s.duration) +
         " s, " + count_text(size.columns) + " columns of " + format_number(bytes_each) + " B)";
}

/// Refuses, before the run, a time series that would not fit: rows x columns x kBytesPerCell
/// against the free space of the output folder's file system (or --max-output).
void check_output_space(const Scenario& s, const std::filesystem::path& dir, std::uint64_t max_output) {
  const TimeSeriesSize size = time_series_size(s);
  if (size.rows == 0) return;
  const double need = size.rows * size.columns * kBytesPerCell;
  std::error_code ec;
  const std::uint64_t free = max_output > 0 ? max_output : std::filesystem::space(dir, ec).available;
  if (ec || need <= static_cast<double>(free)) return;
  throw InputError(s.file, 0, "output.rate",
                   "timeseries.csv would take " + time_series_words(s, size, kBytesPerCell) + ", more than " +
                       (max_output > 0 ? "--max-output " + bytes_text(static_cast<double>(max_output))
                                       : "the " + bytes_text(static_cast<double>(free)) + " free on the file system of '" +
                                             dir.parent_path().string() + "'") +
                       ": lower output.rate (0 writes no time series), shorten the run or write elsewhere (-o)");
}

/// Passes the rows on to the time series, the plots' envelope and the caller's sink, keeping
/// the column names for the plots.
struct Tee : SampleSink {
  std::vector<SampleSink*> next;
  std::vector<std::string> names;
  void plant_columns(std::span<const OutputSpec> extra) override {
    for (auto* n : next) n->plant_columns(extra);
  }
  void columns(const std::vector<std::string>& n) override {
    names = n;
    for (auto* s : next) s->columns(n);
  }
  void row(std::span<const double> v) override {
    for (auto* s : next) s->row(v);
  }
};

}  // namespace

Scenario load_run_scenario(const RunRequest& r) {
  std::vector<std::string> sets = r.sets;
  if (r.seed >= 0) sets.push_back("seed=" + std::to_string(r.seed));
  return load_scenario(r.scenario, sets);
}

namespace {
/// Runs `scenario` with the options of `r`, already checked (run_command).
RunOutcome run_checked(const Scenario& scenario, const RunRequest& r, const RunHooks& hooks) {
  RunOutcome o;
  o.scenario = scenario;
  Scenario& s = o.scenario;
  if (!r.plots) s.output.plots = false;
  std::unique_ptr<OutputDirectory> dir;
  std::unique_ptr<CsvSink> csv;
  PlotEnvelope envelope;  // bounded plot data: a long run's plots cost what a short run's do
  Tee tee;
  if (hooks.write_folder) {
    o.out = r.out.empty() ? std::filesystem::path("out") / s.name : std::filesystem::path(r.out);
    if (!r.lab_log.empty()) refuse_inside_output(r.lab_log.front(), "--lab-log", o.out, "the run");
    dir = std::make_unique<OutputDirectory>(o.out, "summary.json");
    check_output_space(s, dir->path(), r.max_output);
    csv = std::make_unique<CsvSink>(dir->path() / "timeseries.csv");
    tee.next.push_back(csv.get());
    if (s.output.plots) tee.next.push_back(&envelope);
  }
  if (hooks.sink) tee.next.push_back(hooks.sink);
  SampleSink* rows = tee.next.empty() ? nullptr : &tee;
  // Inactive without a lab log; its files stay under temporary names until commit() (removed
  // when the run ends by an exception or an interrupt).
  sensors::LabLogSink lab(r.lab_log, s.seed, s.output.rate > 0 ? rows : nullptr);
  o.summary = run_on_plant(s, lab.wrap(), hooks.controller);
  o.json = summary_json(s, o.summary, *s.controller.resolved_design, s.plant);
  if (hooks.controller) o.json["controller"] = hooks.controller->name();
  if (hooks.before_publish) hooks.before_publish(o);
  if (o.summary.interrupted) throw Interrupted();  // nothing is published; the temporary folder goes
  if (dir) {
    csv->close();
    lab.finish();  // everything is written under temporary names before anything is published
    if (s.output.plots && s.output.rate > 0) {
      auto plots = standard_plots(s);
      if (plant_of(s).plots)
        for (auto& p : plant_of(s).plots(s)) plots.push_back(p);
      // More rows than the envelope's buckets: the plots are drawn from its min/max rows.
      std::string data = "timeseries.csv";
      if (envelope.decimated()) envelope.write(dir->path() / (data = "plots.csv"));
      const std::string why = draw_plots(dir->path(), data, tee.names, plots);
      if (!why.empty()) {
        o.warnings.push_back(why);
        o.json["warnings"].push_back(why);
      }
    }
    write_json(dir->path() / "summary.json", o.json);
    dir->commit();
  }
  lab.commit();
  return o;
}

}  // namespace

std::size_t rows_in_memory(const Scenario& s) {
  const TimeSeriesSize size = time_series_size(s);
  const double need = size.rows * size.columns * sizeof(double);
  if (const std::uint64_t budget = default_memory_budget(); need > static_cast<double>(budget))
    throw InputError(s.file, 0, "output.rate",
                     "the time series would take " + time_series_words(s, size, sizeof(double)) +
                         " of memory, more than " + bytes_text(static_cast<double>(budget)) + " (half of this machine's " +
                         bytes_text(static_cast<double>(usable_memory_bytes())) +
                         " of memory): lower output.rate (0 keeps no time series) or shorten the run");
  return static_cast<std::size_t>(size.rows);
}

RunOutcome run_command(const Scenario& scenario, const RunRequest& r, const RunHooks& hooks) {
  check_options(r, run_options());
  return run_checked(scenario, r, hooks);
}

RunOutcome run_command(const RunRequest& r, const RunHooks& hooks) {
  check_options(r, run_options());  // before the scenario is read
  const Scenario s = load_run_scenario(r);
  if (hooks.on_loaded) hooks.on_loaded(s);
  return run_checked(s, r, hooks);
}

}  // namespace wallpush::commands
