// app/cmd_fit.cpp: `wallpush fit [LOG.csv] [--map MAP.yaml] [-o DIR] [--model report|multibody]
// [--vehicle FILE] [--params FILE] [--fix name=value] [--free name] [--write-vehicle FILE]`:
// identifies the inertias of the report's or the exact model (and optional command scales) and
// the wall friction from a lab log.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "wallpush/fit/fit_request.hpp"

namespace wallpush::app {

namespace {
/// The command line's options: the library's request (fit_request.hpp) and the printing.
struct FitOptions : fit::FitRequest {
  bool no_plots = false, quiet = false;
};

int do_fit(FitOptions o) {
  o.plots = !o.no_plots;
  const fit::FitOutcome r = fit::run_fit(o);
  const fit::FitModel model = fit::fit_model_from_name(o.model);
  for (const auto& w : r.id.warnings) std::cerr << "wallpush: warning: " << w << "\n";
  if (!o.quiet) {
    std::cout << "fit of " << r.log.source << ": " << r.log.size() << " samples, " << r.log.segments.size() << " segment(s), "
              << (r.id.inertia.converged ? "converged" : "NOT converged") << "\n";
    for (int p : fit::model_parameters(model)) {
      const auto& e = r.id.params[static_cast<std::size_t>(p)];
      if (e.fixed) continue;
      std::cout << "  " << fit::param_name(p) << " = " << e.value << " +- " << e.std << " " << fit::param_unit(p)
                << (e.identifiable ? "" : "  (not identifiable: " + e.note + ")") << "\n";
    }
    std::cout << "wrote " << o.out << (o.write_vehicle.empty() ? "" : " and " + o.write_vehicle) << "\n";
  }
  return 0;
}
}  // namespace

void register_fit(CLI::App& app, Commands& cmds) {
  auto o = std::make_shared<FitOptions>();
  o->out = "out/fit";
  CLI::App* c = app.add_subcommand(
      "fit", "Identify inertias (kg m^2), command scales and wall friction from a lab log; writes fit.json and plots to DIR.");
  c->add_option("log", o->log, "Canonical lab-log CSV (t in s, angles in rad, N, N m; see docs/guides/identification.md)");
  c->add_option("--map", o->map, "Mapping YAML naming several instrument streams (files, time columns, clock offsets, columns)");
  c->add_option("-o,--out", o->out, "Output folder (default out/fit); replaced when the fit completes");
  c->add_option("--model", o->model,
                 "Model whose inertias are fitted: report (eqs. 8, 15, 18: roll, pitch, contact yaw and contact pitch "
                 "inertias, kg m^2) or multibody (the exact dynamics: the body's roll, pitch and yaw principal "
                 "inertias, kg m^2); default report");
  c->add_option("--vehicle", o->vehicle, "Vehicle YAML: mass (kg) and contact distance (m), starting inertias (default: the report's)");
  c->add_option("--params", o->params, "Parameter YAML: per parameter {initial: v} (free) or {fixed: v}");
  c->add_option("--fix", o->fix, "Hold a parameter: --fix inertia_contact_pitch=0.378 (SI); repeatable");
  c->add_option("--free", o->free, "Fit a parameter that is fixed by default, e.g. --free thrust_scale; repeatable");
  c->add_option("--write-vehicle", o->write_vehicle, "Write a vehicle YAML with the identified inertias and friction");
  c->add_option("--smoothing", o->smoothing, "Half-width of the acceleration smoothing kernel, s (default 0.05)")->check(CLI::PositiveNumber);
  c->add_option("--discretisation", o->discretisation,
                 "How the log's angles came from the accelerations: zoh (a continuous plant with held accelerations: "
                 "use it for a real vehicle and for the simulator at integrator: rk4) or euler (explicit Euler at the "
                 "log's period: use it for logs of the simulator at its default integrator: euler); default zoh; "
                 "fit.json records it")
      ->check(CLI::IsMember({"euler", "zoh"}));
  c->add_option("--slip-threshold", o->slip_threshold, "Slip speed above which the end-effector slides, m/s (default 0.01)")->check(CLI::PositiveNumber);
  c->add_option("--max-memory", o->max_memory,
                 "Memory budget of the fit, SIZE in bytes or e.g. 8G: a log whose fit would need more (estimated "
                 "before reading, about 640 bytes a sample) is refused; default: half of the machine's memory")
      ->transform(CLI::AsSizeValue(true));
  c->add_flag("--no-plots", o->no_plots, "Do not draw PNG plots");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  c->callback([o, &cmds] { cmds.action = [o] { return do_fit(*o); }; });
}

}  // namespace wallpush::app
