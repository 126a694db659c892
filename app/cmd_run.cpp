// app/cmd_run.cpp: `wallpush run SCENARIO.yaml [-o DIR] [--seed N] [--set key=value ...]`: the
// run command of the library (commands/run_command.hpp) and its summary line.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "options_cli.hpp"
#include "wallpush/commands/run_command.hpp"

namespace wallpush::app {

namespace {
/// The command line's options: the library's request and the printing.
struct RunOptions : commands::RunRequest {
  bool quiet = false;
};

int do_run(const RunOptions& o) {
  commands::RunHooks hooks;
  hooks.on_loaded = [](const Scenario& s) {
    for (const auto& w : s.warnings) std::cerr << "wallpush: warning: " << w << "\n";
  };
  const commands::RunOutcome out = commands::run_command(o, hooks);
  const Scenario& s = out.scenario;
  for (const auto& w : out.warnings) std::cerr << "wallpush: warning: " << w << "\n";
  if (!o.quiet) {
    const RunSummary& r = out.summary;
    std::cout << s.name << ": " << (r.stable ? "stable" : "DIVERGED") << ", " << r.steps << " steps in "
              << r.wall_time_s << " s (" << (r.wall_time_s > 0 ? r.steps / r.wall_time_s : 0) << " steps/s)";
    if (!r.stable) std::cout << " at t = " << *r.diverged_at << " s (" << r.divergence_reason << ")";
    if (r.failure) std::cout << " [failure: " << r.failure->quantity << " from " << r.failure->source << "]";
    std::cout << "; max |contact_yaw| " << r.max_abs_contact_yaw << " rad, force " << r.force_mean << " N mean"
              << "; saturated " << 100 * r.saturation_fraction << " %; wrote " << out.out.string() << "\n";
  }
  return 0;
}
}  // namespace

void register_run(CLI::App& app, Commands& cmds) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* c = app.add_subcommand("run", "Simulate a scenario; writes timeseries.csv, summary.json and PNG plots to DIR.");
  add_options(c, std::static_pointer_cast<commands::RunRequest>(o), commands::run_options());
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  c->callback([o, &cmds] { cmds.action = [o] { return do_run(*o); }; });
}

}  // namespace wallpush::app
