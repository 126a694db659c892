// tests/fuzz/fuzz_yaml.hpp: the fixed files the YAML-input targets put beside their input in the
// scratch folder (the shipped vehicle file in vehicles/, a base scenario for sweeps) and checks
// of what an accepted scenario or vehicle promises.
#pragma once

#include <cmath>
#include <string>

#include "fuzz_input.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::fuzz {

/// Writes the companion files once: vehicles/report-quadrotor.yaml (the shipped vehicle, found
/// by `vehicle: report-quadrotor.yaml`) and base.yaml (the shipped step-response scenario, found
/// by a sweep's `scenario: base.yaml`).
inline void write_yaml_companions() {
  static const bool done = [] {
    write_file("vehicles/report-quadrotor.yaml", shipped("vehicles/report-quadrotor.yaml"));
    write_file("base.yaml", shipped("report-step-response.yaml"));
    return true;
  }();
  (void)done;
}

/// An accepted vehicle is valid (vehicle_problem() is empty) with finite derived inertias.
inline void check_vehicle(const VehicleParams& v) {
  if (!vehicle_problem(v).empty()) broken("an accepted vehicle fails vehicle_problem()");
  const Inertias I = inertias(v);
  for (double x : {I.roll, I.pitch, I.yaw, I.contact_yaw, I.contact_pitch})
    if (!(std::isfinite(x) && x > 0)) broken("an accepted vehicle has a non-positive or non-finite inertia");
}

/// An accepted scenario: valid vehicles, step and rates in range, finite gains after
/// resolve_gains.
inline void check_scenario(const Scenario& s) {
  check_vehicle(s.vehicle);
  check_vehicle(s.controller.model);
  if (!(s.time_step >= 1e-6 && s.time_step <= 0.1)) broken("time_step out of [1e-6, 0.1] s");
  if (!(s.duration > 0) || !std::isfinite(s.duration)) broken("duration not positive and finite");
  if (!(s.controller.rate > 0) || !std::isfinite(s.controller.rate)) broken("controller rate not positive and finite");
  if (!s.controller.gains.K.allFinite() || !s.controller.gains.N.allFinite()) broken("non-finite gains K or N");
}

}  // namespace wallpush::fuzz
