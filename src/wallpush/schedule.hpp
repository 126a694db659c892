// wallpush/schedule.hpp: a setpoint (or parameter) that follows a piecewise-linear schedule in
// time: points [t_i, v_i] with t non-decreasing; linear in between, the first value before the
// first point, the last value held after the last; a repeated time makes a step (the later
// point applies from that time on).
#pragma once

#include <utility>
#include <vector>

namespace wallpush {

/// Piecewise-linear function of time (s) in the unit of the quantity it schedules.
class Schedule {
 public:
  Schedule() = default;
  /// A constant.
  explicit Schedule(double value) : points_{{0.0, value}} {}
  /// Points must be non-empty with non-decreasing times (checked by the parser).
  explicit Schedule(std::vector<std::pair<double, double>> points) : points_(std::move(points)) {}

  /// Value at time t.
  double operator()(double t) const;
  /// True when the schedule has one value for all time.
  bool constant() const;
  /// Time after which the value no longer changes (0 for a constant), s.
  double last_change_time() const;
  /// Value just before and at/after last_change_time() (the last step or ramp's ends).
  std::pair<double, double> last_change() const;
  /// Largest and smallest value reached.
  double max() const;
  double min() const;
  const std::vector<std::pair<double, double>>& points() const { return points_; }

 private:
  std::vector<std::pair<double, double>> points_{{0.0, 0.0}};
};

}  // namespace wallpush
