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
  ContactGains gains;            ///< pitch and altitude gains (K, N filled by resolve)
  RateLoopGains rate_loop;       ///< contact-rate inner loop gains
  BaselineGains baseline;        ///< baseline gains
  bool model_mismatch = false;   ///< true when `model:` gave the controller its own vehicle
  VehicleParams model;           ///< the controller's idea of the vehicle (defaults to the plant's)
};

/// `wall_slide:` (plant: spring2d): the wall-slide controller wrapped around the contact
/// controller (sim2d/wallpush/sim2d/wall_slide_controller.hpp).
struct WallSlideConfig {
  bool enabled = false;    ///< true when the scenario has a `wall_slide:` block
  double kp = 20.0;        ///< tan(Psi_sp) per m of lateral tip error, 1/m
  double kd = 6.0;         ///< tan(Psi_sp) per m/s of tip velocity, s/m
  double max_ratio = 0.3;  ///< largest |tan(Psi_sp)|: lateral/normal force ratio it may ask for
};

/// Largest axial arm stiffness (N/m) the spring plant accepts at step h (s) for an end-effector
/// of mass m_ee (kg): the arm's free axial mode (omega^2 = k / m_ee, the vehicle being 42 times
/// heavier) must satisfy omega h <= 2, k_max = 4 m_ee / h^2 (1.32e5 N/m for 33 g at 1 ms).
/// Beyond it Box2D's soft wheel-joint spring is over-damped to a stiff constraint whose
/// Gauss-Seidel coupling with the contact no longer converges in the iterations used, and the
/// explicit reading of l - r loses float digits. See sim2d/README.md.
inline double spring2d_max_stiffness(double end_effector_mass, double h) { return 4.0 * end_effector_mass / (h * h); }

/// Spring/Box2D plant parameters (`plant: spring2d`); plain data here, used by sim2d/.
struct Spring2dConfig {
  double stiffness = 2.0e4;       ///< axial arm stiffness k, N/m (eq. 34)
  double damping = 60.0;          ///< axial damping, N s/m
  double bending_stiffness = 0;   ///< optional yaw stiffness of the arm about the wrist, N m/rad (0 = rigid in yaw)
  Schedule friction_static{0.8};  ///< mu_s(t)
  Schedule friction_kinetic{0.6}; ///< mu_k(t) <= mu_s(t)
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
ContactYawDesign resolve_gains(Scenario& s);

/// The timeseries.csv names accepted under `initial:`, in RigidState order.
const std::vector<std::string>& state_names();

}  // namespace wallpush
