// wallpush/registry.hpp: the registry of plants and controllers. A module (a plant or a
// controller) registers its name, the parser of its own YAML keys and its factory; the scenario
// parser knows only the common keys and hands every other key to the module the scenario names.
// The core registers its own modules (the rigid plant; the contact, contact-rate and baseline
// controllers); a program registers the others with one line each (modules/wallpush/modules/modules.cpp).
//
// Parsed options are held type-erased in the Scenario (std::any) and read back by the module
// with options_of<T>. See ARCHITECTURE.md "Adding a plant or a controller".
#pragma once

#include <any>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include <Eigen/Core>

#include "wallpush/controller.hpp"
#include "wallpush/plots.hpp"
#include "wallpush/schedule.hpp"
#include "wallpush/simulation.hpp"
#include "wallpush/vehicle.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush {

struct Scenario;

/// How a plant's tip may slip on the wall.
enum class SlipFreedom {
  none,        ///< not at all: the contact point is fixed (rigid, multibody)
  along_wall,  ///< along the wall only (a planar plant seen from above: no height)
  wall_plane,  ///< anywhere on the wall plane, and off it (lift-off)
};

/// A plant module: what `plant: <name>` selects.
struct PlantModule {
  std::string name;         ///< the `plant:` value
  std::string description;  ///< one line, for listings and errors
  /// Top-level scenario keys this plant owns (blocks like `spring:`); a scenario naming another
  /// plant that gives one of them fails with "applies only to plant: <name>".
  std::vector<std::string> keys;
  /// Reads the plant's own keys from the scenario's root map (every key in `keys` must be read
  /// or marked with root.node(key)); `s` holds the common keys already parsed. Returns the
  /// plant's options (stored in Scenario::plant_options). Throws InputError. May be empty.
  std::function<std::any(const MapReader& root, Scenario& s)> parse;
  /// Runs the scenario on this plant (controller: a caller's own, else the scenario's).
  std::function<RunSummary(const Scenario& s, SampleSink* sink, Controller* controller)> run;
  /// The plant's time-series columns after common_columns() (its kExtraColumns) and its summary
  /// metrics (its Metrics::kOutputs): name, unit and role of each (plant_outputs.hpp).
  std::span<const OutputSpec> columns;
  std::span<const OutputSpec> metrics;
  /// Extra plots drawn after the standard ones (may be empty).
  std::function<std::vector<PlotSpec>(const Scenario& s)> plots;
  /// How its tip may slip (controllers that need a slipping tip refuse the other plants).
  SlipFreedom slip = SlipFreedom::none;
  /// Its static friction coefficient mu_s(t) (the friction schedule the wall-slide controller
  /// plans its brake on; its smallest value bounds the sweep's analytic bounds); empty: the plant
  /// models no friction (the vehicle's `friction.static`, or 0.8, stands in for the bounds).
  std::function<Schedule(const Scenario& s)> static_friction;
  /// The contact-yaw subsystem of this plant linearised at design pitch theta_bar (rad), in the
  /// design's coordinates [Psi, Psi', phi, phi'] with inputs [tau_phi, tau_psi] (design.hpp):
  /// what `controller.lqr.model: <name>` designs on. Empty: the plant offers none.
  std::function<void(const VehicleParams& v, double theta_bar, Eigen::Matrix4d* A, Eigen::Matrix<double, 4, 2>* B)>
      contact_yaw_linearisation;
  /// Lock-step Monte Carlo runs of the scenario under the `contact` controller, one summary per
  /// seed, each the scalar loop's to the bit (lockstep.hpp). Empty: the scalar loop only.
  std::function<std::vector<RunSummary>(const Scenario& s, std::span<const std::uint64_t> seeds)> lockstep;
};

/// A controller module: what `controller.type: <name>` selects.
struct ControllerModule {
  std::string name;         ///< the `controller.type` value
  std::string description;  ///< one line
  /// Keys of the `controller:` block this controller owns (beyond the common rate, model, lqr,
  /// K, N, gains); another type giving one fails with "applies only to type: <name>".
  std::vector<std::string> keys;
  /// Reads its own keys from the `controller:` map (`c` is null when the scenario has no
  /// controller block); returns its options (Scenario::controller.options). May be empty.
  std::function<std::any(const MapReader* c, Scenario& s)> parse;
  /// Checks the resolved contact gains (called by resolve_gains; throws InputError). May be empty.
  std::function<void(const Scenario& s)> check_gains;
  /// Builds the controller; the scenario's gains are resolved.
  std::function<std::unique_ptr<Controller>(const Scenario& s)> make;
  /// Whether it uses the contact-yaw gains (K, N) that resolve_gains designs.
  bool uses_contact_gains = true;
  /// Whether it is meant to hold a wall push (the report's section 2 baseline, a free-flight
  /// controller, is not: it turns about the contact point above about 2 N). The conformance
  /// test checks the claim both ways.
  bool holds_contact = true;
  /// Whether it needs a plant whose tip slips (PlantModule::slip, e.g. the wall-slide
  /// controller); the scenario parser refuses it on the other plants, naming those that fit.
  bool needs_slip = false;
};

/// Adds a plant; throws std::logic_error if the name is taken by a different module.
void register_plant(PlantModule m);
/// Adds a controller; throws std::logic_error if the name is taken.
void register_controller(ControllerModule m);

/// Registered plants and controllers, in registration order (the core's first). Register before
/// any run starts: registration is not synchronised with readers (a deque: references stay valid).
const std::deque<PlantModule>& registered_plants();
const std::deque<ControllerModule>& registered_controllers();
/// Their names, in registration order.
std::vector<std::string> plant_names();
/// The names of the registered plants for which `pred` holds, comma-separated, in registration
/// order (for messages that name the plants that fit: "spring2d, spring3d").
std::string plant_names_where(const std::function<bool(const PlantModule&)>& pred);
std::vector<std::string> controller_names();
/// The module of that name, or nullptr.
const PlantModule* find_plant(const std::string& name);
const ControllerModule* find_controller(const std::string& name);

/// The scenario's plant module (throws std::logic_error if it is not registered: a Scenario is
/// only built by the parser, which refuses unregistered names).
const PlantModule& plant_of(const Scenario& s);
/// The scenario's controller module (as plant_of).
const ControllerModule& controller_of(const Scenario& s);

/// The names `controller.lqr.model` accepts: "report" (eq. 17) and every registered plant other
/// than the rigid one (whose linearisation eq. 17 is) that offers a contact-yaw linearisation.
std::vector<std::string> design_model_names();

/// Runs the scenario on the plant it names (controller: a caller's own, else the scenario's).
RunSummary run_on_plant(const Scenario& s, SampleSink* sink, Controller* controller = nullptr);

/// A module's options of type T from a Scenario's std::any; throws std::logic_error naming
/// `what` if they hold another type (a module reading another module's options).
template <class T>
const T& options_of(const std::any& a, const char* what) {
  if (const T* p = std::any_cast<T>(&a)) return *p;
  throw std::logic_error(std::string(what) + ": the scenario holds no options of type " + typeid(T).name());
}
/// The options of type T, or T's defaults when `a` is empty (a Scenario built in code, not
/// parsed); throws like options_of when it holds another type.
template <class T>
T options_or_default(const std::any& a, const char* what) {
  return a.has_value() ? options_of<T>(a, what) : T{};
}
/// Mutable access, for code that adjusts a parsed scenario (tests, benchmarks).
template <class T>
T& options_of(std::any& a, const char* what) {
  if (T* p = std::any_cast<T>(&a)) return *p;
  throw std::logic_error(std::string(what) + ": the scenario holds no options of type " + typeid(T).name());
}

}  // namespace wallpush
