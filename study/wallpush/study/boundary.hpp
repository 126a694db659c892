// wallpush/study/boundary.hpp: the boundary search, a bisection along the boundary axis for the
// metric's threshold on one line of the other axes' values (internal to the sweep engine).
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "wallpush/study/records.hpp"
#include "wallpush/study/sweep_spec.hpp"

namespace wallpush::study::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One bisection line's outcome.
struct LineResult {
  std::vector<double> values;  ///< the other axes (boundary axis NaN)
  double lo = kNaN, hi = kNaN, m_lo = kNaN, m_hi = kNaN, value = kNaN;
  int evaluations = 0;
  std::string status;  ///< found | above | below (metric above/below the threshold over the whole range)
  std::string limit_lo, limit_hi;  ///< what limits the runs at the bracket's ends (PointStats::limit)
};

/// Evaluates (or reads back) the point of a bisection.
using Evaluate = std::function<PointStats(const Point&, std::vector<RunRecord>*)>;

/// Bisects line `line` (the other axes at `values`): both ends of the boundary axis first, then
/// midpoints until the bracket is within the tolerance or the iterations are spent. The points
/// are numbered by boundary_point_index, so each evaluation has its own block.
LineResult bisect(const SweepSpec& s, std::size_t line, const std::vector<double>& values, const Evaluate& eval);

}  // namespace wallpush::study::detail
