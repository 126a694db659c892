// wallpush/scenario.hpp: a scenario file as plain parameters, parsed strictly and validated
// once (unknown keys, wrong types and out-of-range values are InputErrors naming file, line
// and key). The core parses the common keys; the plant's and the controller's own keys are
// parsed by their registered modules (registry.hpp) into type-erased options. See
// docs/reference/scenario.md for every key, its unit and default.
#pragma once

#include <Eigen/Core>
#include <any>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wallpush/contact_controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/disturbance.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/simulation.hpp"
#include "wallpush/vehicle.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush {

/// `controller:` block: the keys common to every controller. A controller's own keys are read
/// by its module (registry.hpp) into `options`.
struct ControllerConfig {
  std::string type = "contact";  ///< a registered controller (controller_names())
  double rate = 50.0;            ///< outer update rate, Hz
  DesignInputs design;           ///< lqr: {Q, R, A, B, force_range}
  std::optional<Eigen::Matrix<double, 2, 4>> K;  ///< given gains (else designed)
  std::optional<Eigen::Matrix2d> N;              ///< given setpoint scaling (else eq. 25)
  ContactGains gains;            ///< pitch and altitude gains; K, N filled by resolve_gains
  bool gains_resolved = false;   ///< resolve_gains has filled K and N (parse_scenario calls it)
  /// The design resolve_gains solved (or took from K): what summary.json and `design` report,
  /// kept so that the Riccati equation is solved once per scenario.
  std::optional<ContactYawDesign> resolved_design;
  bool model_mismatch = false;   ///< true when `model:` gave the controller its own vehicle
  VehicleParams model;           ///< the controller's idea of the vehicle (defaults to the plant's)
  std::any options;              ///< the controller module's own options (empty: its defaults)
};

/// `disturbance:` block, resolved to a per-sample sigma.
struct DisturbanceConfig {
  std::string kind = "none";  ///< none | power_dbw | sigma | density (as given)
  double value = 0;           ///< the given number in its unit
  DisturbanceSigma sigma;     ///< resolved, rad/s^2 per sample
};

/// `output:` block.
struct OutputConfig {
  double rate = 100.0;  ///< time-series rows per second, Hz
  bool plots = true;    ///< write PNG plots with gnuplot
};

/// A complete, validated scenario.
struct Scenario {
  std::string name;    ///< file stem or `name:`
  std::string file;    ///< path it was read from ("" for inline)
  std::string description;
  double duration = 10.0;   ///< s
  double time_step = 1e-3;  ///< plant step, s
  std::string plant = "rigid";  ///< a registered plant (plant_names())
  Integrator integrator = Integrator::euler;
  VehicleParams vehicle;
  bool saturation = true;  ///< clip motor thrusts to [0, max_motor_thrust]
  ControllerConfig controller;
  SetpointSchedules setpoints;
  DisturbanceConfig disturbance;
  RigidState initial = RigidState::Zero();  ///< initial angles and rates
  bool initial_pitch_given = false;  ///< else pitch starts at eq. 11's value for F_sp(0)
  std::uint64_t seed = 1;
  OutputConfig output;
  double divergence_angle = 1.0;  ///< rad
  std::any plant_options;  ///< the plant module's own options (empty: its defaults)
  std::vector<std::string> warnings;  ///< valid but worth saying (e.g. force beyond the motors)

  LoopConfig loop() const { return {duration, time_step, output.rate > 0 ? 1.0 / output.rate : 0.0, divergence_angle}; }
};

/// Reads a vehicle: a built-in name, a YAML file (relative paths against `base_dir`), or an
/// inline map. Validated.
VehicleParams read_vehicle(const YAML::Node& node, const MapReader& parent, const std::string& key,
                           const std::string& base_dir);
/// Reads a vehicle file on its own (e.g. `wallpush design --vehicle FILE`).
VehicleParams load_vehicle_file(const std::string& path);

/// Loads and validates a scenario file, applying --set overrides first.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets = {});
/// The first half of load_scenario: the file's YAML map with the overrides applied, and its
/// origin (for parse_scenario; relative files in it are against the file's folder).
YAML::Node load_scenario_tree(const std::string& path, const std::vector<std::string>& sets, YamlOrigin* origin);
/// Parses a scenario from a YAML node (inline scenarios of sweeps); `origin.file` names it.
Scenario parse_scenario(const YAML::Node& root, const YamlOrigin& origin, const std::string& base_dir);

/// Designs (or takes the given) contact-yaw gains; throws InputError naming `controller.lqr`
/// when the Riccati solve fails. Returns the design (K, N filled into the scenario's gains, the
/// design kept in controller.resolved_design).
/// parse_scenario and load_scenario call it, so a parsed scenario never holds unset gains; call
/// it again after changing a parsed scenario's vehicle, controller model or lqr inputs.
ContactYawDesign resolve_gains(Scenario& s);

/// A number, or a list of [time_s, value] points (times non-decreasing), read as a Schedule;
/// every value in [lo, hi]. For modules' parsers.
Schedule read_schedule(const MapReader& r, const std::string& key, double fallback, double lo, double hi);
/// Fails naming `key` unless `period` (s) is a whole multiple of the step h (s); `what` names
/// the loop ("the controller", "the inner rate loop").
void check_whole_period(const MapReader& r, const std::string& key, double period, double h, const std::string& what);

/// The timeseries.csv names accepted under `initial:`, in RigidState order.
const std::vector<std::string>& state_names();

}  // namespace wallpush
