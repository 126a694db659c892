// wallpush/logs/log.hpp: a lab log in the canonical form: one time base, canonical
// column names, SI units and radians, split into segments at gaps and dropouts (never
// interpolated across).
//
// Canonical CSV: a header row, then one row per sample.
//   required: t (s), roll, pitch, contact_yaw, contact_pitch (rad), thrust (N),
//             torque_roll, torque_pitch, torque_yaw (N m),
//             force_normal, force_lateral, force_vertical (N, the sensor's reading of the push)
//   optional: roll_rate, pitch_rate, contact_yaw_rate, contact_pitch_rate (rad/s),
//             ee_slip_velocity (m/s; planar plant: signed along y, spring3d: the in-plane speed),
//             ee_slip_velocity_y, ee_slip_velocity_z (m/s, the tip's velocity in the wall plane,
//             spring3d; with both the friction fit works in the plane, friction_fit.hpp F1-F2),
//             ee_y (m), setpoint_force (N), setpoint_contact_yaw (rad)
//   other columns are ignored (and listed as ignored).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wallpush::logs {

/// Canonical columns every log must have (t excluded).
const std::vector<std::string>& required_columns();
/// Canonical columns a log may have.
const std::vector<std::string>& optional_columns();
/// True for a required or optional canonical name (or "t").
bool is_canonical(std::string_view name);

/// A sample range [begin, end) without gaps.
struct Segment {
  std::size_t begin = 0, end = 0;
  std::size_t size() const { return end - begin; }
};

/// A log on one time base.
struct Log {
  std::string source;                       ///< the file (or mapping) it came from
  std::vector<double> t;                    ///< time, s (strictly increasing)
  std::vector<std::string> names;           ///< canonical columns present (t excluded)
  std::vector<std::vector<double>> values;  ///< values[column][sample], SI units
  std::vector<Segment> segments;            ///< gap-free ranges, in time order
  std::vector<std::string> ignored;         ///< columns present in the input but not used
  std::vector<std::string> warnings;        ///< e.g. segments dropped, lost packets

  std::size_t size() const { return t.size(); }
  /// The column, or nullptr when absent.
  const std::vector<double>* find(std::string_view name) const;
  std::vector<double>* find(std::string_view name);
  bool has(std::string_view name) const { return find(name) != nullptr; }
  /// The column; throws std::out_of_range when absent (check has() or required columns).
  const std::vector<double>& at(std::string_view name) const;
  /// Adds (or replaces) a column of size().
  void set(const std::string& name, std::vector<double> v);
  /// Sample period (median step), s.
  double period() const;
};

/// How gaps are found.
struct GapOptions {
  double gap_factor = 3.0;        ///< a step longer than this many median steps is a gap
  std::size_t min_samples = 50;   ///< shorter segments are dropped (with a warning)
};

/// Median of the positive time steps, s (0 for fewer than two samples).
double median_step(const std::vector<double>& t);

/// Splits [0, t.size()) where a step exceeds max_step (s); drops runs shorter than min_samples.
std::vector<Segment> split_at_gaps(const std::vector<double>& t, double max_step, std::size_t min_samples,
                                   std::vector<std::string>* warnings);

/// Reads a canonical CSV. InputError (file, row, column) for an empty file, a missing required
/// column, a cell that is not a number, a NaN or empty value, time not increasing.
Log read_canonical_log(const std::string& path, const GapOptions& gaps = {});

}  // namespace wallpush::logs
