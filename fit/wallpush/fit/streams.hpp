// wallpush/fit/streams.hpp: lab logs as labs record them: several streams (force sensor,
// motion capture, flight controller) at their own rates and clocks, in their own column
// names and units, brought onto one time base by a mapping YAML (`--map FILE`).
//
//   rate: 1000            # Hz, common time base (default: the fastest stream's rate)
//   max_gap: 0.05         # s, a longer step in any stream splits the log (default 3 median steps)
//   min_segment: 0.2      # s, shorter gap-free pieces are left out
//   streams:
//     sensor:                                 # any name
//       file: ft.csv                          # relative to the mapping file
//       format: ati                           # csv | ulog2csv | ati | motive
//       time: {column: sequence, unit: s}     # unit s|ms|us|ns; ati's "sequence" = RDT Sequence / rate
//       clock_offset: 0.012                   # s added to the stream's clock, or `estimate`
//       max_offset: 1.0                       # s, search range of an estimated offset
//       columns:
//         force_normal: {column: Fz, scale: -1, offset: 0}   # canonical = scale * cell + offset
//         force_lateral: Fx                                  # short form, scale 1
//       quaternion: {w: "q[0]", x: "q[1]", y: "q[2]", z: "q[3]", frame: frd, wall_yaw: 0}
//                                             # -> roll, pitch, contact_yaw (frame flu|frd|motive)
//
// Clock offsets: t_common = t_stream + clock_offset. `estimate` cross-correlates the stream's
// force_normal with the thrust model T sin(theta) cos(phi) (eq. 5) built from the other streams.
// Resampling: commands (thrust, torques, setpoints) hold their last value (they are zero-order
// holds in the flight controller); measurements are interpolated linearly.
// Formats read as they come: ATI demo-software CSV (metadata rows, counts per unit, status,
// sequence gaps = lost packets), OptiTrack Motive CSV (seven header rows, blank cells for
// occlusions, lengths converted to m, columns named "Type/Name/Quantity/Component" or
// "Name/Quantity/Component"), ulog2csv per-topic CSVs (timestamp in us).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wallpush/fit/log.hpp"

namespace wallpush::fit {

/// One mapped column: canonical = scale * value + offset.
struct ColumnMap {
  std::string canonical, column;
  double scale = 1.0, offset = 0.0;
  int line = 0;  ///< line in the mapping file
};

/// Attitude given as a quaternion: columns and the frame convention.
struct QuaternionMap {
  std::string w, x, y, z;
  std::string frame = "flu";  ///< flu (z up, x forward), frd (NED/FRD, PX4), motive (Y up)
  double wall_yaw = 0.0;      ///< heading of the wall normal in that frame, rad
  int line = 0;
};

/// One stream of the mapping.
struct StreamSpec {
  std::string name, file, format = "csv";
  std::string time_column = "t";
  double time_unit = 1.0;          ///< s per unit of the time column
  double clock_offset = 0.0;       ///< s
  bool estimate_offset = false;
  double max_offset = 1.0;         ///< s
  std::vector<ColumnMap> columns;
  std::optional<QuaternionMap> quaternion;
  int line = 0;                    ///< line of the stream's key in the mapping
};

/// A mapping file.
struct Mapping {
  std::string file;
  double rate = 0;          ///< Hz, 0 = fastest stream's
  double max_gap = 0;       ///< s, 0 = 3 median steps per stream
  double min_segment = 0.2; ///< s
  std::vector<StreamSpec> streams;
};

/// One stream after reading: its samples on the common clock, canonical columns.
struct StreamData {
  std::string name, file;
  std::vector<double> t;                    ///< s, common clock
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  std::vector<std::string> ignored, warnings;
  double max_gap = 0;                       ///< s
};

/// Parses a mapping file strictly (unknown keys rejected with their line).
Mapping load_mapping(const std::string& path);

/// Reads one stream of a mapping (before offsets are estimated).
StreamData read_stream(const Mapping& m, const StreamSpec& s);

/// Bytes a fit holds per sample of its log (the log's columns and the fit's working arrays):
/// measured 460 B (a 240,000-row, 18-column log: 118 MB peak; 60,000 rows: 38 MB), with margin.
inline constexpr double kFitBytesPerRow = 640;

/// The memory a fit may use (README "Faults and limits"); 0 = unchecked.
struct LogLimits {
  std::uint64_t memory_budget = 0;  ///< bytes
  bool budget_from_option = false;  ///< given with --max-memory (for messages)
};

/// A CSV file's size and its rows and cells per row, extrapolated from its first MiB.
struct CsvSizeEstimate {
  std::uint64_t bytes = 0;
  double rows = 0, cells_per_row = 0;
};
CsvSizeEstimate estimate_csv_size(const std::string& path);

/// Reads every stream, applies or estimates clock offsets, resamples onto one time base and
/// splits at gaps. The log's warnings name estimated offsets, lost packets, dropped segments.
/// With a memory budget, refuses (InputError) streams or a common time base that would not fit
/// in it, before reading and before allocating.
Log read_mapped_log(const Mapping& m, const LogLimits& limits = {});

/// Offset (s) to add to the times of `sig` so that it best matches `ref` (normalised cross-
/// correlation of the mean-removed signals, searched over [-max_offset, max_offset], refined to
/// a fraction of `step`). `ref` is resampled as a hold (it is built from commands).
double estimate_clock_offset(const std::vector<double>& t_ref, const std::vector<double>& ref,
                             const std::vector<double>& t_sig, const std::vector<double>& sig, double max_offset,
                             double step);

/// Linear interpolation of (t, v) at time x (or the previous sample when `hold`); NaN when x
/// falls in a step longer than max_gap or outside [t.front(), t.back()]. `hint` speeds up
/// increasing queries.
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double x, double max_gap,
                   std::size_t* hint, bool hold = false);

/// Commands (thrust, torques, setpoints) are zero-order holds in the flight controller: they
/// are resampled by holding the last value, measurements by linear interpolation.
bool is_command(std::string_view canonical);

/// Reads a log: the canonical CSV, or a mapping (`map` non-empty) naming the streams. With a
/// memory budget, a log whose fit would need more (rows estimated from the file size and its
/// first MiB, kFitBytesPerRow each) is refused with an InputError before it is read.
Log load_log(const std::string& log_file, const std::string& map_file, const LogLimits& limits = {});

}  // namespace wallpush::fit
