// wallpush/scenario.hpp: a scenario file as plain parameters, parsed strictly and validated
// once (unknown keys, wrong types and out-of-range values are InputErrors naming file, line
// and key). See README "Scenario reference" for every key, its unit and default.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wallpush/baseline_controller.hpp"
#include "wallpush/contact_controller.hpp"
#include "wallpush/design.hpp"
#include "wallpush/disturbance.hpp"
#include "wallpush/rigid_plant.hpp"
#include "wallpush/simulation.hpp"
#include "wallpush/vehicle.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush {

/// `controller:` block.
struct ControllerConfig {
  std::string type = "contact";  ///< contact | contact-rate | baseline
  double rate = 50.0;            ///< outer update rate, Hz
  double inner_rate = 1000.0;    ///< contact-rate: inner rate-loop rate, Hz
  DesignInputs design;           ///< lqr: {Q, R, A, B, force_range}
  std::optional<Eigen::Matrix<double, 2, 4>> K;  ///< given gains (else designed)
  std::optional<Eigen::Matrix2d> N;              ///< given setpoint scaling (else eq. 25)
  ContactGains gains;            ///< pitch and altitude gains; K, N filled by resolve_gains
  bool gains_resolved = false;   ///< resolve_gains has filled K and N (parse_scenario calls it)
  RateLoopGains rate_loop;       ///< contact-rate inner loop gains
  BaselineGains baseline;        ///< baseline gains
  bool model_mismatch = false;   ///< true when `model:` gave the controller its own vehicle
  VehicleParams model;           ///< the controller's idea of the vehicle (defaults to the plant's)
};

/// `wall_slide:` (plant: spring2d): the wall-slide controller wrapped around the contact
/// controller (sim2d/wallpush/sim2d/wall_slide_controller.hpp). Released brake = mu_s(t) of the
/// scenario's friction schedule below `release_below` (the controller plans the brake).
struct WallSlideConfig {
  bool enabled = false;       ///< true when the scenario has a `wall_slide:` block
  double release_below = 0.3; ///< mu_s under which the brake counts as released (slide mode)
  double kp = 1.5;            ///< roll setpoint per m of lateral tip error, rad/m
  double kd = 1.0;            ///< roll setpoint per m/s of tip velocity, rad s/m
  double max_roll = 0.03;     ///< largest |roll setpoint| while sliding, rad
  double roll_kp = 3.0;       ///< roll PD while sliding, N m/rad
  double roll_kd = 0.4;       ///< N m s/rad
  double yaw_kp = 6.0;        ///< contact-yaw hold while sliding, N m/rad (> N r: see the header)
  double yaw_kd = 0.8;        ///< N m s/rad
};

/// Largest axial arm stiffness (N/m) the spring plant integrates at step h (s) with a vehicle
/// of mass m (kg): the smaller of
///   4 m / h^2     the arm's mode against the wall (omega^2 = k / m) resolved by the step,
///                 omega h <= 2 (5.6e6 N/m for 1.4 kg at 1 ms); beyond it Box2D's implicit soft
///                 spring no longer integrates the mode (numerical damping omega h / 2 > 1)
///   1 N / 2^-23 m one float step of Box2D's positions near 1 m (1.19e-7 m) must stay below the
///                 deflection of 1 N (8.4e6 N/m); beyond it l - r and the force are float noise.
/// Measured (1.4 kg, 33 g, 1 ms, 7 N): the normal force within 1e-5 relative up to 2e6 N/m,
/// 0.5 % off at 1e7, 2 % at 1e8. See sim2d/README.md.
inline double spring2d_max_stiffness(double vehicle_mass, double h) {
  const double resolved = 4.0 * vehicle_mass / (h * h), float_resolution = 1.0 / 0x1p-23;
  return resolved < float_resolution ? resolved : float_resolution;
}

/// Spring/Box2D plant parameters (`plant: spring2d`); plain data here, used by sim2d/.
struct Spring2dConfig {
  double stiffness = 1.0e5;       ///< axial arm stiffness k, N/m (eq. 34): 0.15 mm at 15 N
  double damping = 60.0;          ///< axial damping, N s/m
  double bending_stiffness = 0;   ///< optional yaw stiffness of the arm about the wrist, N m/rad (0 = rigid in yaw)
  Schedule friction_static{kDefaultStaticFriction}, friction_kinetic{kDefaultKineticFriction};  ///< mu_s(t), mu_k(t) <= mu_s(t)
  double stick_velocity = 1e-3;   ///< sliding speed below which the contact sticks again, m/s
  int velocity_iterations = 30;   ///< Box2D solver iterations (see sim2d/README)
  int position_iterations = 10;
  WallSlideConfig wall_slide;     ///< optional wall-slide controller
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
  std::string plant = "rigid";  ///< rigid | spring2d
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
  Spring2dConfig spring2d;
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
/// Parses a scenario from a YAML node (inline scenarios of sweeps); `origin.file` names it.
Scenario parse_scenario(const YAML::Node& root, const YamlOrigin& origin, const std::string& base_dir);

/// Designs (or takes the given) contact-yaw gains; throws InputError naming `controller.lqr`
/// when the Riccati solve fails. Returns the design (K, N filled into the scenario's gains).
/// parse_scenario and load_scenario call it, so a parsed scenario never holds unset gains; call
/// it again after changing a parsed scenario's vehicle, controller model or lqr inputs.
ContactYawDesign resolve_gains(Scenario& s);

/// The timeseries.csv names accepted under `initial:`, in RigidState order.
const std::vector<std::string>& state_names();

}  // namespace wallpush
