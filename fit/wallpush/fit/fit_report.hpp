// wallpush/fit/fit_report.hpp: one identification run (inertias + friction) and its outputs:
// fit.json, accelerations.csv / friction.csv with their PNG plots, and the vehicle YAML with
// the identified values (and a friction block) so identify -> simulate is one step.
//
// fit.json: { model: report | multibody, discretisation: euler | zoh (the filter pair's,
//             inertia_fit.hpp D1, D2), parameters: {name: {value, std, ci95: [lo, hi],
//             dof, identifiable, note, fixed, lower_bound, unit}} (the model's parameters;
//             ci95: value -+ t_{0.975, dof} std, dof the std's effective degrees of freedom,
//             gmm.hpp T1-T3, 0 when ci95 is -+ 1.96 std),
//             residual_rms: {equation: value (rad/s^2, N)}, samples, segments, converged,
//             rank, flat_directions, correlated_pairs, specification_test: {statistic, df,
//             p_value, alpha, rejected, ...} (Hansen's J, gmm.hpp), model_rejected,
//             ignored_columns, warnings, solver }
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "wallpush/fit/friction_fit.hpp"
#include "wallpush/fit/inertia_fit.hpp"

namespace wallpush::fit {

/// Both fits of one log.
struct Identification {
  InertiaFitResult inertia;
  FrictionFitResult friction;
  std::array<ParamEstimate, kParamCount> params{};  ///< merged
  std::vector<std::string> warnings;                ///< log + fits
};

/// Runs both fits: the inertias of params.model's model, and the friction.
Identification identify(const logs::Log& log, const VehicleParams& vehicle, const FitParameters& params,
                        const InertiaFitOptions& inertia_options = {}, const FrictionFitOptions& friction_options = {});

/// fit.json's content.
nlohmann::json fit_json(const Identification& id, const logs::Log& log);

/// Writes fit.json, the CSVs and (when `plots`) the PNGs into `dir`. Plot failures become warnings.
void write_fit_outputs(const std::filesystem::path& dir, Identification& id, const logs::Log& log, const VehicleParams& vehicle,
                       const InertiaFitOptions& inertia_options, bool plots);

/// The vehicle YAML: `vehicle` with the identified inertias (identifiable ones; with the
/// multibody model roll, pitch and yaw, the contact inertias left to the simulator's Steiner
/// formulas) and a friction block when both coefficients were identified.
std::string vehicle_yaml(const VehicleParams& vehicle, const Identification& id);

}  // namespace wallpush::fit
