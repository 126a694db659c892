// wallpush/logs/resampling.cpp: interpolation (or hold) of a stream at a time, commands held.
#include "wallpush/logs/resampling.hpp"

#include <algorithm>
#include <limits>

namespace wallpush::logs {

double interpolate(const std::vector<double>& t, const std::vector<double>& v, double x, double max_gap,
                   std::size_t* hint, bool hold) {
  if (t.empty() || x < t.front() || x > t.back()) return std::numeric_limits<double>::quiet_NaN();
  std::size_t i = hint ? *hint : 0;
  if (i >= t.size() || t[i] > x) i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
  while (i + 1 < t.size() && t[i + 1] <= x) ++i;
  if (hint) *hint = i;
  if (i + 1 >= t.size()) return t[i] == x ? v[i] : std::numeric_limits<double>::quiet_NaN();
  const double h = t[i + 1] - t[i];
  if (h > max_gap) return std::numeric_limits<double>::quiet_NaN();
  if (hold) return v[i];
  const double a = (x - t[i]) / h;
  return v[i] + a * (v[i + 1] - v[i]);
}

bool is_command(std::string_view canonical) {
  return canonical == "thrust" || canonical.starts_with("torque_") || canonical.starts_with("setpoint_");
}

}  // namespace wallpush::logs
