// app/cmd_run.cpp: `wallpush run SCENARIO.yaml [-o DIR] [--seed N] [--set key=value ...]`.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "wallpush/output.hpp"
#include "wallpush/sensors/lab_log_writer.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/run.hpp"

namespace wallpush::app {

namespace {
struct RunOptions {
  std::string scenario, out;
  std::vector<std::string> sets, lab_log;
  std::int64_t seed = -1;
  std::uint64_t max_output = 0;  ///< bytes; 0 = the free space of the output's file system
  bool no_plots = false, quiet = false;
};

/// Average bytes of one number in timeseries.csv (shortest round-trip form and a comma):
/// measured 13.9 to 17.4 B on the shipped scenarios (noisy runs are the longest).
constexpr double kBytesPerCell = 18;

/// Refuses, before the run, a time series that would not fit: rows x columns x kBytesPerCell
/// against the free space of the output folder's file system (or --max-output).
void check_output_space(const Scenario& s, const std::filesystem::path& dir, std::uint64_t max_output) {
  if (s.output.rate <= 0) return;
  const double rows = std::floor(s.duration * s.output.rate + 1e-9) + 1;
  const auto cols = static_cast<double>(common_columns().size() + plant_of(s).columns.size());
  const double need = rows * cols * kBytesPerCell;
  std::error_code ec;
  const std::uint64_t free = max_output > 0 ? max_output : std::filesystem::space(dir, ec).available;
  if (ec || need <= static_cast<double>(free)) return;
  std::ostringstream why;
  why << "timeseries.csv would take about " << bytes_text(need) << " ("
      << rows << " rows at output.rate " << s.output.rate << " Hz over duration " << s.duration << " s, " << cols
      << " columns of about " << kBytesPerCell << " B), more than "
      << (max_output > 0 ? "--max-output " + bytes_text(max_output)
                         : "the " + bytes_text(free) + " free on the file system of '" + dir.parent_path().string() + "'")
      << ": lower output.rate (0 writes no time series), shorten the run or write elsewhere (-o)";
  throw InputError(s.file, 0, "output.rate", why.str());
}

int do_run(const RunOptions& o) {
  std::vector<std::string> sets = o.sets;
  if (o.seed >= 0) sets.push_back("seed=" + std::to_string(o.seed));
  Scenario s = load_scenario(o.scenario, sets);
  if (o.no_plots) s.output.plots = false;
  const ContactYawDesign& design = *s.controller.resolved_design;  // solved by the parser
  for (const auto& w : s.warnings) std::cerr << "wallpush: warning: " << w << "\n";
  const std::filesystem::path target = o.out.empty() ? std::filesystem::path("out") / s.name : std::filesystem::path(o.out);
  if (!o.lab_log.empty()) refuse_inside_output(o.lab_log.front(), "--lab-log", target, "the run");
  OutputDirectory dir(target, "summary.json");
  check_output_space(s, dir.path(), o.max_output);
  CsvSink csv(dir.path() / "timeseries.csv");
  std::vector<std::string> columns;
  PlotEnvelope envelope;  // bounded plot data: a long run's plots cost what a short run's do
  struct Tee : SampleSink {
    CsvSink* csv;
    PlotEnvelope* plot;
    std::vector<std::string>* names;
    void columns(const std::vector<std::string>& n) override {
      *names = n;
      csv->columns(n);
      if (plot) plot->columns(n);
    }
    void row(std::span<const double> v) override {
      csv->row(v);
      if (plot) plot->row(v);
    }
  } tee;
  tee.csv = &csv;
  tee.plot = s.output.plots ? &envelope : nullptr;
  tee.names = &columns;
  sensors::LabLogSink lab(o.lab_log, s.seed, s.output.rate > 0 ? &tee : nullptr);
  const RunSummary r = run_on_plant(s, lab.wrap());
  if (r.interrupted) throw Interrupted();  // nothing is published; the temporary folder goes
  csv.close();
  lab.finish();  // everything is written under temporary names before anything is published
  nlohmann::json summary = summary_json(s, r, design, s.plant);
  if (s.output.plots && s.output.rate > 0) {
    auto plots = standard_plots(s);
    if (plant_of(s).plots) for (auto& p : plant_of(s).plots(s)) plots.push_back(p);
    // More rows than the envelope's buckets: the plots are drawn from its min/max rows.
    std::string data = "timeseries.csv";
    if (envelope.decimated()) envelope.write(dir.path() / (data = "plots.csv"));
    const std::string why = draw_plots(dir.path(), data, columns, plots);
    if (!why.empty()) {
      std::cerr << "wallpush: warning: " << why << "\n";
      summary["warnings"].push_back(why);
    }
  }
  write_json(dir.path() / "summary.json", summary);
  dir.commit();
  lab.commit();
  if (!o.quiet) {
    std::cout << s.name << ": " << (r.stable ? "stable" : "DIVERGED") << ", " << r.steps << " steps in "
              << r.wall_time_s << " s (" << (r.wall_time_s > 0 ? r.steps / r.wall_time_s : 0) << " steps/s)";
    if (!r.stable) std::cout << " at t = " << *r.diverged_at << " s (" << r.divergence_reason << ")";
    if (r.failure) std::cout << " [failure: " << r.failure->quantity << " from " << r.failure->source << "]";
    std::cout << "; max |contact_yaw| " << r.max_abs_contact_yaw << " rad, force " << r.force_mean << " N mean"
              << "; saturated " << 100 * r.saturation_fraction << " %; wrote " << target.string() << "\n";
  }
  return 0;
}
}  // namespace

void register_run(CLI::App& app, Commands& cmds) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* c = app.add_subcommand("run", "Simulate a scenario; writes timeseries.csv, summary.json and PNG plots to DIR.");
  c->add_option("scenario", o->scenario, "Scenario YAML file (see docs/reference/scenario.md)")->required();
  c->add_option("-o,--out", o->out, "Output folder (default out/<scenario name>); replaced when the run completes");
  c->add_option("--seed", o->seed, "Random seed of the disturbance (overrides the scenario's `seed`)")->check(CLI::NonNegativeNumber);
  c->add_option("--set", o->sets, "Override a scenario key: --set controller.rate=25 (dotted path, YAML value); repeatable");
  c->add_option("--lab-log", o->lab_log, "Also write a synthetic lab log: FILE.csv (canonical) or FILE.yaml (three streams + mapping), optional sensor-model YAML (noise in N, rad, rad/s; rates in Hz; clock offsets in s)")->expected(1, 2);
  c->add_option("--max-output", o->max_output,
                 "Refuse a run whose timeseries.csv would be larger than SIZE (bytes, or e.g. 500M, 2G); default: "
                 "the free space of the output folder's file system, estimated before the run at about 18 bytes a number")
      ->transform(CLI::AsSizeValue(true));
  c->add_flag("--no-plots", o->no_plots, "Do not draw PNG plots");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  c->callback([o, &cmds] { cmds.action = [o] { return do_run(*o); }; });
}

}  // namespace wallpush::app
