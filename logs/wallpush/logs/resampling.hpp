// wallpush/logs/resampling.hpp: a stream's value at a time of the common time base: measurements
// interpolated linearly, commands held, nothing across a gap.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace wallpush::logs {

/// Linear interpolation of (t, v) at time x (or the previous sample when `hold`); NaN when x
/// falls in a step longer than max_gap or outside [t.front(), t.back()]. `hint` speeds up
/// increasing queries.
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double x, double max_gap,
                   std::size_t* hint, bool hold = false);

/// Commands (thrust, torques, setpoints) are zero-order holds in the flight controller: they
/// are resampled by holding the last value, measurements by linear interpolation.
bool is_command(std::string_view canonical);

}  // namespace wallpush::logs
