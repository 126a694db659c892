// wallpush/study/maps.hpp: PNG maps of a sweep drawn by gnuplot (script maps.gp kept beside
// them): heat maps of p_held, p_stable, p_slip and p_saturated over the first two axes (pooled
// over any others), with the simulated boundary and the analytic static bounds (the zero
// contours of the actuator and friction margins, the combined one and its lateral and
// vertical parts, see static_bounds) drawn on them, and on the p_slip map an arrow per point
// along the circular mean of its first slips' directions (x = +y, up = up); for a
// one-axis sweep, the probabilities against the axis with their Wilson intervals.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wallpush/study/records.hpp"
#include "wallpush/study/sweep_spec.hpp"

namespace wallpush::study {

/// One design point's aggregates and static bounds.
struct MapCell {
  std::vector<double> values;
  PointStats stats;
  double actuator_margin = 0, friction_margin = 0;
  double lateral_margin = 0, vertical_margin = 0;  ///< static_bounds (B4), (B5), N
};

/// One boundary line's result (value NaN unless status is "found").
struct BoundaryLine {
  std::vector<double> values;
  double value;
  std::string status;
};

/// Writes map.dat, maps.gp and the PNGs into `dir`. Returns "" or why no plots were drawn.
std::string draw_maps(const std::filesystem::path& dir, const SweepSpec& s, const std::vector<MapCell>& cells,
                      const std::vector<BoundaryLine>& boundary, double actuator_force, double max_pitch);

}  // namespace wallpush::study
