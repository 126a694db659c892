// wallpush/commands/run_command.hpp: `wallpush run` as one library call: a scenario (with its
// overrides and seed) run on the plant it names, its folder written (timeseries.csv,
// summary.json, plots, the resolved scenario) and, when asked, a synthetic lab log. The program
// (app/cmd_run.cpp) and the Python package (wallpush.run) both call run_command.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wallpush/commands/options.hpp"
#include "wallpush/controller.hpp"
#include "wallpush/output.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/simulation.hpp"

namespace wallpush::commands {

/// What `wallpush run` takes, by its options (SI units).
struct RunRequest {
  std::string scenario;               ///< scenario YAML file
  std::vector<std::string> sets;      ///< --set key=value overrides (dotted path, YAML value)
  std::int64_t seed = -1;             ///< --seed: the disturbance's seed; -1: the scenario's `seed`
  std::string out;                    ///< -o: output folder; empty: out/<scenario name>
  std::vector<std::string> lab_log;   ///< --lab-log FILE [SENSORS.yaml]; empty: none
  std::uint64_t max_output = 0;       ///< --max-output, bytes; 0: the output file system's free space
  bool plots = true;                  ///< PNG plots (no --no-plots)
};

/// `wallpush run`'s options (names, fields, help with units, checks).
const Schema<RunRequest>& run_options();

struct RunOutcome;

/// Who else takes part in a run: a caller's controller instead of the scenario's, a sink that
/// also receives every row, and whether the output folder is written at all.
struct RunHooks {
  Controller* controller = nullptr;  ///< null: the scenario's controller.type
  SampleSink* sink = nullptr;        ///< also receives the rows (after the lab log), may be null
  bool write_folder = true;          ///< false: no output folder (the lab log still, when asked)
  /// Called after the run (an interrupted one too), before anything is published: an exception
  /// from it leaves nothing behind.
  std::function<void(const RunOutcome&)> before_publish;
  /// Called by run_command(r, hooks) with the scenario it loaded, before the run (the program
  /// prints its warnings there).
  std::function<void(const Scenario&)> on_loaded;
};

/// What a run did.
struct RunOutcome {
  Scenario scenario;                ///< the scenario as run (overrides and seed applied)
  RunSummary summary;               ///< its metrics
  nlohmann::json json;              ///< summary.json's object (a caller's controller under "controller")
  std::filesystem::path out;        ///< the folder written (empty without one)
  std::vector<std::string> warnings;  ///< the plots' warnings (the scenario's: scenario.warnings)
};

/// The scenario of `r`: its file with the --set overrides and --seed applied, validated (the
/// request's other options are run_command's to check).
Scenario load_run_scenario(const RunRequest& r);

/// Runs `s` with the options of `r` (its `scenario`, `sets` and `seed` already applied): checks
/// the options and the output's size before the run (InputError, key output.rate or the option),
/// writes the folder under a temporary name and publishes it, and the lab log after it, only
/// when the run completes (a run ended by a controller's failure or a divergence is a result).
/// An interrupted run throws Interrupted, leaving nothing behind.
RunOutcome run_command(const Scenario& s, const RunRequest& r, const RunHooks& hooks = {});

/// The rows of the time series of `s` a caller keeps in memory (the Python package's columns);
/// refuses (InputError, key output.rate), before the run, one whose numbers would take more than
/// the memory budget (half the usable memory, limits.hpp) at 8 B each.
std::size_t rows_in_memory(const Scenario& s);

/// Checks the options, loads the scenario (load_run_scenario) and runs it: `wallpush run` itself.
RunOutcome run_command(const RunRequest& r, const RunHooks& hooks = {});

}  // namespace wallpush::commands
