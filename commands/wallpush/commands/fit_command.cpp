// commands/fit_command.cpp: `wallpush fit`'s option schema (fit_command.hpp).
#include "wallpush/commands/fit_command.hpp"

namespace wallpush::commands {

const Schema<fit::FitRequest>& fit_options() {
  using fit::FitRequest;
  static const Schema<FitRequest> s{
      {.name = "log", .field = &FitRequest::log,
       .help = "Canonical lab-log CSV (t in s, angles in rad, N, N m; see docs/guides/identification.md)", .positional = true},
      {.name = "map", .field = &FitRequest::map,
       .help = "Mapping YAML naming several instrument streams (files, time columns, clock offsets, columns)"},
      {.name = "out", .field = &FitRequest::out, .help = "Output folder; replaced when the fit completes", .short_name = "o",
       .program_default = "out/fit"},
      {.name = "model", .field = &FitRequest::model,
       .help = "Model whose inertias are fitted: report (eqs. 8, 15, 18: roll, pitch, contact yaw and contact pitch "
               "inertias, kg m^2) or multibody (the exact dynamics: the body's roll, pitch and yaw principal "
               "inertias, kg m^2)"},
      {.name = "vehicle", .field = &FitRequest::vehicle,
       .help = "Vehicle YAML: mass (kg) and contact distance (m), starting inertias", .default_text = "the report's"},
      {.name = "params", .field = &FitRequest::params, .help = "Parameter YAML: per parameter {initial: v} (free) or {fixed: v}"},
      {.name = "fix", .field = &FitRequest::fix, .help = "Hold a parameter: --fix inertia_contact_pitch=0.378 (SI); repeatable"},
      {.name = "free", .field = &FitRequest::free,
       .help = "Fit a parameter that is fixed by default, e.g. --free thrust_scale; repeatable"},
      {.name = "write-vehicle", .field = &FitRequest::write_vehicle,
       .help = "Write a vehicle YAML with the identified inertias and friction"},
      {.name = "smoothing", .field = &FitRequest::smoothing, .help = "Half-width of the acceleration smoothing kernel, s"},
      {.name = "discretisation", .field = &FitRequest::discretisation,
       .help = "How the log's angles came from the accelerations: zoh (a continuous plant with held accelerations: "
               "use it for a real vehicle and for the simulator at integrator: rk4) or euler (explicit Euler at the "
               "log's period: use it for logs of the simulator at its default integrator: euler); fit.json records it"},
      {.name = "slip-threshold", .field = &FitRequest::slip_threshold,
       .help = "Slip speed above which the end-effector slides, m/s"},
      max_memory_option(&FitRequest::max_memory,
                        "a log whose fit would need more (estimated before reading, about 640 bytes a sample) is refused"),
      plots_option(&FitRequest::plots, "PNG plots"),
  };
  return s;
}

fit::FitOutcome fit_command(const fit::FitRequest& r) {
  check_options(r, fit_options());
  return fit::run_fit(r);
}

}  // namespace wallpush::commands
