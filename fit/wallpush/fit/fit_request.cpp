// wallpush/fit/fit_request.cpp: run_fit, the whole of `wallpush fit` but the printing.
#include "wallpush/fit/fit_request.hpp"

#include <cmath>
#include <memory>

#include "wallpush/error.hpp"
#include "wallpush/logs/streams.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/output.hpp"
#include "wallpush/output_files.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::fit {

FitOutcome run_fit(const FitRequest& r) {
  // A vehicle file inside `out` would go with the old folder when the fit replaces it.
  if (!r.write_vehicle.empty() && !r.out.empty()) refuse_inside_output(r.write_vehicle, "--write-vehicle", r.out, "the fit");
  const FitModel model = fit_model_from_name(r.model);
  if (r.log.empty() == r.map.empty())
    throw InputError("", 0, "LOG", "give either a canonical log file or --map MAP.yaml (not both)");
  // (The program's option parser checks these two already; a library caller gets the same rule.)
  if (!(r.smoothing > 0 && std::isfinite(r.smoothing)))
    throw InputError("", 0, "--smoothing", "must be a positive number of seconds, not " + format_number(r.smoothing, 3));
  if (!(r.slip_threshold > 0 && std::isfinite(r.slip_threshold)))
    throw InputError("", 0, "--slip-threshold", "must be a positive speed in m/s, not " + format_number(r.slip_threshold, 3));
  if (r.discretisation != "euler" && r.discretisation != "zoh")
    throw InputError("", 0, "--discretisation", "must be euler or zoh, not '" + r.discretisation + "'");
  FitOutcome o;
  o.vehicle = r.vehicle.empty() ? VehicleParams{} : load_vehicle_file(r.vehicle);
  FitParameters params = default_parameters(o.vehicle, model);
  if (!r.params.empty()) apply_parameter_file(r.params, &params);
  apply_parameter_options(r.fix, r.free, &params);
  logs::LogLimits limits;
  limits.memory_budget = r.max_memory > 0 ? r.max_memory : default_memory_budget();
  limits.budget_from_option = r.max_memory > 0;
  o.log = logs::load_log(r.log, r.map, limits);
  InertiaFitOptions io;
  io.smoothing = r.smoothing;
  io.discretisation = r.discretisation == "zoh" ? Discretisation::zoh : Discretisation::euler;
  FrictionFitOptions fo;
  fo.slip_threshold = r.slip_threshold;
  std::unique_ptr<OutputDirectory> dir;
  if (!r.out.empty()) dir = std::make_unique<OutputDirectory>(r.out, "fit.json");
  o.id = identify(o.log, o.vehicle, params, io, fo);
  // SIGINT/SIGTERM end the solves and the jackknife early (solver_interrupt.hpp): the result is
  // not a fit, and the output folder (a temporary one until commit) goes with the exception.
  if (interrupt_requested()) throw Interrupted();
  if (dir) write_fit_outputs(dir->path(), o.id, o.log, o.vehicle, io, r.plots);
  // The vehicle file is written (under a temporary name) before anything is published.
  std::unique_ptr<OutputFile> vehicle_file;
  if (!r.write_vehicle.empty()) {
    vehicle_file = std::make_unique<OutputFile>(r.write_vehicle);
    vehicle_file->write(vehicle_yaml(o.vehicle, o.id));
    vehicle_file->close();  // a write error (disk full, /dev/full) shows now, before publishing
  }
  if (dir) dir->commit();
  if (vehicle_file) vehicle_file->commit();
  o.json = fit_json(o.id, o.log);
  return o;
}

}  // namespace wallpush::fit
