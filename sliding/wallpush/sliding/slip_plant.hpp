// wallpush/sliding/slip_plant.hpp: what the modules of the plants whose tip slips (spring2d,
// spring3d) share beyond the `friction:` block: their options at the defaults with the
// vehicle's identified friction, their options of a scenario, and the two plots every slipping
// plant draws (the tip's position and the friction use against mu_s and mu_k, shaded where the
// tip is not stuck).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wallpush/plots.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/scenario.hpp"
#include "wallpush/sliding/friction.hpp"

namespace wallpush::sliding {

/// A slipping plant's options (a struct with the Schedules `friction_static` and
/// `friction_kinetic`) at their defaults, with the vehicle's identified friction when it gives it.
template <class Config>
Config defaults_with_vehicle_friction(const VehicleParams& v) {
  Config c;
  vehicle_wall_friction(v, c.friction_static, c.friction_kinetic);
  return c;
}

/// The plant's options of a scenario: the ones its parser read, or, for a scenario built in
/// code (no options parsed), the defaults with the vehicle's friction. `plant` names the plant
/// in the error of options of another type ("plant spring2d").
template <class Config>
Config plant_config(const Scenario& s, const char* plant) {
  if (!s.plant_options.has_value()) return defaults_with_vehicle_friction<Config>(s.vehicle);
  return options_of<Config>(s.plant_options, plant);
}

/// The words of a slipping plant's two plots.
struct SlipPlotText {
  std::string position_title;  ///< after "<scenario name>: "
  std::vector<std::pair<std::string, std::string>> positions;  ///< the tip's position columns (m), with their legends
  std::string ratio_title;     ///< after "<scenario name>: "
  std::string ratio_legend;    ///< the legend of force_ratio
  std::string shade_title;     ///< the legend of the shading (where `stick` is 0)
};

/// ee_position.png (the tip's position, m) and force_ratio.png (force_ratio against mu_static
/// and mu_kinetic, dimensionless), both shaded where the column `stick` is 0.
std::vector<PlotSpec> slip_plots(const Scenario& s, const SlipPlotText& text);

}  // namespace wallpush::sliding
