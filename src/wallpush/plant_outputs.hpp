// wallpush/plant_outputs.hpp: how a plant describes its outputs to the rest of wallpush. Each
// extra time-series column and each summary metric is an OutputSpec: its name (the column's or
// summary.json's key), its SI unit and, where a consumer outside the plant reads it, its role.
// Consumers (the sweep's slip outcome, the lab-log writer's noise classes) ask for a role and
// never spell a plant's names (tests/layers/check_layers.py checks it).
#pragma once

#include <span>
#include <string_view>

namespace wallpush {

/// What an output means to a consumer outside the plant.
enum class OutputRole {
  none,                  ///< the plant's own: no consumer outside the plant reads it
  stick,                 ///< column: 1 while the tip sticks to the wall, 0 while it slides or is lifted
  tip_lateral,           ///< column: the tip's position along the wall (horizontal), m
  tip_slip_velocity,     ///< column: a component of the tip's sliding velocity on the wall, m/s
  slip_events,           ///< metric: slips started (stuck to sliding), count
  max_slip_distance,     ///< metric: the longest slide, m
  time_slipping,         ///< metric: time spent sliding, s
  first_slip_direction,  ///< metric: the first slip's direction in the wall plane, rad (0: +y, pi/2: up); NaN: none
};

/// One output of a plant: a time-series column or a summary metric.
struct OutputSpec {
  std::string_view name;  ///< the column's header or summary.json's key
  std::string_view unit;  ///< SI unit ("1" for ratios, flags and counts)
  OutputRole role = OutputRole::none;
};

/// A plant metric's value in a run's summary, with its description.
struct PlantMetric {
  OutputSpec spec;
  double value = 0;
};

/// The first output of `outputs` with that role, or nullptr.
inline const OutputSpec* find_role(std::span<const OutputSpec> outputs, OutputRole role) {
  for (const OutputSpec& o : outputs)
    if (o.role == role) return &o;
  return nullptr;
}

/// The role of the output called `name`, or OutputRole::none.
inline OutputRole role_of(std::span<const OutputSpec> outputs, std::string_view name) {
  for (const OutputSpec& o : outputs)
    if (o.name == name) return o.role;
  return OutputRole::none;
}

}  // namespace wallpush
