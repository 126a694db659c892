// wallpush/study/records.hpp: what a sweep keeps of each run (a row of runs.csv), how a run is
// classified, and the per-point aggregates of points.csv with Wilson score intervals.
//
// Classification: a run is `unstable` when it diverged, `slipped` when the plant reported a
// slip event (plant metric slip_events > 0), `saturated` when its share of controller updates
// with a clipped motor exceeds classify.saturation_fraction. Its outcome is the first of these
// to happen (ties: saturated, then slipped, then unstable: cause before effect), or `held`.
//
// Wilson 95 % score interval for k successes in n runs (z = 1.959964):
//   centre = (p + z^2/(2n)) / (1 + z^2/n),  half = z / (1 + z^2/n) sqrt(p(1-p)/n + z^2/(4n^2)),  p = k/n
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wallpush/simulation.hpp"
#include "wallpush/study/sweep_spec.hpp"

namespace wallpush::study {

enum class Outcome { held, slipped, saturated, unstable };
const char* outcome_name(Outcome o);

/// A run's summary plus the times of its first events (s), as the runner observed them.
struct RunEvents {
  RunSummary summary;
  std::optional<double> first_saturation;  ///< first controller update with a clipped motor
  std::optional<double> first_slip;        ///< first plant sample slipping (spring plant)
};

/// One row of runs.csv.
struct RunRecord {
  std::uint64_t point = 0, repeat = 0, seed = 0;
  std::vector<double> values;  ///< axis values
  Outcome outcome = Outcome::held;
  std::optional<double> first_event_time;  ///< s
  bool unstable = false, slipped = false, saturated = false;
  std::optional<double> diverged_at;  ///< s
  double max_abs_contact_yaw = 0, max_abs_roll = 0, max_abs_contact_pitch = 0;
  std::optional<double> settling_time;
  double force_mean = 0, force_min = 0, force_max = 0;
  double saturation_fraction = 0;
  std::int64_t steps = 0;
  double slip_events = 0, max_slip_distance = 0, time_slipping = 0;
  /// Direction of the first slip in the wall plane, rad (0 = +y, pi/2 = up), from plants that
  /// report it (spring3d's `first_slip_direction`); empty when the run did not slip.
  std::optional<double> first_slip_direction;
};

/// Classifies a run (see the formula block) into a record (point, repeat, seed, values unset).
RunRecord classify(const RunEvents& e, double saturation_threshold);

/// The CSV header of runs.csv for the given axis keys.
std::string runs_header(const std::vector<std::string>& axis_keys);
/// Appends one CSV line (with newline) in shortest round-trip number form.
void append_run_row(std::string& out, const RunRecord& r);
/// Parses a line written by append_run_row (n_axes values); throws std::runtime_error if malformed.
RunRecord parse_run_row(const std::string& line, std::size_t n_axes);

/// Wilson 95 % score interval [lo, hi] for k of n.
struct Interval {
  double lo = 0, hi = 0;
};
Interval wilson95(std::int64_t k, std::int64_t n);

/// Aggregates of one point's runs.
struct PointStats {
  std::int64_t n = 0, held = 0, stable = 0, slipped = 0, saturated = 0, unstable = 0;
  std::int64_t first_slipped = 0, first_saturated = 0, first_unstable = 0;  ///< by outcome
  double mean_max_abs_contact_yaw = 0, max_max_abs_contact_yaw = 0, mean_max_abs_roll = 0;
  double mean_force = 0, min_force = 0, mean_saturation_fraction = 0, mean_max_slip_distance = 0;
  double mean_first_event_time = 0;  ///< over runs with an event (NaN if none)
  /// Circular mean atan2(sum sin, sum cos) of the runs' first-slip directions, rad (NaN if none).
  double mean_first_slip_direction = 0;
  double first_slip_sin_sum = 0, first_slip_cos_sum = 0;  ///< the sums behind it (pooling)
  /// Runs whose first slip went down (sin d < -1/sqrt2), sideways (|cos d| >= 1/sqrt2) or up
  /// (sin d > 1/sqrt2): the 90-degree sectors around -pi/2, 0 and pi, and pi/2.
  std::int64_t first_slips_down = 0, first_slips_sideways = 0, first_slips_up = 0;
  std::int64_t steps = 0;
  /// The most frequent first event among the runs that did not hold ("none" if all held).
  std::string limit() const;
};
PointStats aggregate(const std::vector<RunRecord>& runs);
/// The probability a boundary metric names (share of the point's runs).
double metric_value(const PointStats& p, Metric m);

}  // namespace wallpush::study
