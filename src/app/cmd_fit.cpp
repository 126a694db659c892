// app/cmd_fit.cpp: `wallpush fit [LOG.csv] [--map MAP.yaml] [-o DIR] [--model report|multibody]
// [--vehicle FILE] [--params FILE] [--fix name=value] [--free name] [--write-vehicle FILE]`:
// identifies the inertias of the report's or the exact model (and optional command scales) and
// the wall friction from a lab log.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "wallpush/error.hpp"
#include "wallpush/fit/fit_report.hpp"
#include "wallpush/fit/streams.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/output.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::app {

namespace {
struct FitOptions {
  std::string log, map, out = "out/fit", vehicle, params, write_vehicle, model = "report";
  std::vector<std::string> fix, free;
  double smoothing = 0.05, slip_threshold = 0.01;
  std::uint64_t max_memory = 0;  ///< bytes; 0 = the default budget (half of the memory)
  bool no_plots = false, quiet = false;
};

int do_fit(const FitOptions& o) {
  const fit::FitModel model = fit::fit_model_from_name(o.model);
  if (o.log.empty() == o.map.empty())
    throw InputError("", 0, "LOG", "give either a canonical log file or --map MAP.yaml (not both)");
  const VehicleParams vehicle = o.vehicle.empty() ? VehicleParams{} : load_vehicle_file(o.vehicle);
  fit::FitParameters params = fit::default_parameters(vehicle, model);
  if (!o.params.empty()) fit::apply_parameter_file(o.params, &params);
  fit::apply_parameter_options(o.fix, o.free, &params);
  fit::LogLimits limits;
  limits.memory_budget = o.max_memory > 0 ? o.max_memory : default_memory_budget();
  limits.budget_from_option = o.max_memory > 0;
  const fit::Log log = fit::load_log(o.log, o.map, limits);
  fit::InertiaFitOptions io;
  io.smoothing = o.smoothing;
  fit::FrictionFitOptions fo;
  fo.slip_threshold = o.slip_threshold;
  OutputDirectory dir(o.out, "fit.json");
  fit::Identification id = fit::identify(log, vehicle, params, io, fo);
  fit::write_fit_outputs(dir.path(), id, log, vehicle, io, !o.no_plots);
  // The vehicle file is written (under a temporary name) before anything is published.
  std::unique_ptr<OutputFile> vehicle_file;
  if (!o.write_vehicle.empty()) {
    vehicle_file = std::make_unique<OutputFile>(o.write_vehicle);
    vehicle_file->write(fit::vehicle_yaml(vehicle, id));
    vehicle_file->close();  // a write error (disk full, /dev/full) shows now, before publishing
  }
  dir.commit();
  if (vehicle_file) vehicle_file->commit();
  for (const auto& w : id.warnings) std::cerr << "wallpush: warning: " << w << "\n";
  if (!o.quiet) {
    std::cout << "fit of " << log.source << ": " << log.size() << " samples, " << log.segments.size() << " segment(s), "
              << (id.inertia.converged ? "converged" : "NOT converged") << "\n";
    for (int p : fit::model_parameters(model)) {
      const auto& e = id.params[static_cast<std::size_t>(p)];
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
  CLI::App* c = app.add_subcommand(
      "fit", "Identify inertias (kg m^2), command scales and wall friction from a lab log; writes fit.json and plots to DIR.");
  c->add_option("log", o->log, "Canonical lab-log CSV (t in s, angles in rad, N, N m; see README: Identification)");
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
