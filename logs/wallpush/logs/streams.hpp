// wallpush/logs/streams.hpp: lab logs as labs record them: several streams (force sensor,
// motion capture, flight controller) at their own rates and clocks, in their own column
// names and units, brought onto one time base by a mapping YAML (`--map FILE`, mapping.hpp).
// The public entry of log reading: reading one stream, assembling the mapped log, load_log.
//
// Clock offsets: t_common = t_stream + clock_offset. `estimate` cross-correlates the stream's
// force_normal with the thrust model T sin(theta) cos(phi) (eq. 5) built from the other streams
// (clock_offset.hpp). Resampling (resampling.hpp): commands (thrust, torques, setpoints) hold
// their last value (they are zero-order holds in the flight controller); measurements are
// interpolated linearly. Attitude quaternions: frames.hpp.
// Formats read as they come (formats/): ATI demo-software CSV (metadata rows, counts per unit,
// status, sequence gaps = lost packets), OptiTrack Motive CSV (seven header rows, blank cells
// for occlusions, lengths converted to m, columns named "Type/Name/Quantity/Component" or
// "Name/Quantity/Component"), ulog2csv per-topic CSVs (timestamp in us), raw ULog files (a topic
// per stream, named and with columns as ulog2csv names them; timestamp in us).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wallpush/logs/clock_offset.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/logs/mapping.hpp"
#include "wallpush/logs/resampling.hpp"

namespace wallpush::logs {

namespace detail {
struct RawTable;
}

/// One stream after reading: its samples on the common clock, canonical columns.
struct StreamData {
  std::string name, file;
  std::vector<double> t;                    ///< s, common clock
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  std::vector<std::string> ignored, warnings;
  double max_gap = 0;                       ///< s
  std::string time_column;                  ///< the column its time came from ("sequence": ATI's RDT sequence / rate)
  std::size_t rows = 0;                     ///< data rows (messages) in the file, before dropouts and duplicates
};

/// Reads one stream of a mapping (before offsets are estimated): read_stream_table, then
/// stream_from_table.
StreamData read_stream(const Mapping& m, const StreamSpec& s);

/// The stream's file by its format's reader: its columns as read (formats/).
detail::RawTable read_stream_table(const StreamSpec& s);

/// The stream from its file's columns: time, mapped columns, attitude; occlusions, untracked
/// frames and repeated rows left out (and counted in its warnings).
StreamData stream_from_table(const Mapping& m, const StreamSpec& s, const detail::RawTable& raw);

/// Samples a gap-free piece of the common time base (step h, s) needs to count as a segment:
/// min_segment / h, at least 10.
std::size_t min_segment_samples(double min_segment, double h);

/// More segments than this and the mapped log's warnings suggest a max_gap (suggest_max_gap).
inline constexpr std::size_t kSegmentsBeforeHint = 5;

/// A `max_gap` that would split a log only at its dropouts. The streams' steps longer than
/// their max_gap (what splits the log now), longest first, are cut after the k-th (k <= 20)
/// where one step is most times the next (dropouts against timing jitter); the suggestion is
/// 1.1 times the longest step left joined, rounded up to 2 significant digits (or halfway to the
/// k-th step when that rounding would reach it), s.
struct MaxGapSuggestion {
  double max_gap = 0;            ///< s, the suggestion
  std::size_t steps = 0;         ///< k: the stream steps it still splits at
  double shortest = 0, longest = 0;  ///< s, the shortest and longest of those k steps
  double next = 0;               ///< s, the longest step it joins
};

/// The suggestion for these streams, or nullopt when fewer than two steps exceed their max_gap.
std::optional<MaxGapSuggestion> suggest_max_gap(const std::vector<StreamData>& data);

/// Bytes a fit holds per sample of its log (the log's columns and the fit's working arrays):
/// measured 460 B (a 240,000-row, 18-column log: 118 MB peak; 60,000 rows: 38 MB), with margin.
inline constexpr double kFitBytesPerRow = 640;

/// The memory a fit may use (docs/reference/cli.md, "Faults and limits"); 0 = unchecked.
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

/// The second half of read_mapped_log: the streams read (estimated clock offsets are added to
/// their times) onto one time base, split at gaps.
Log assemble_mapped_log(const Mapping& m, std::vector<StreamData>& data, const LogLimits& limits = {});

/// Reads a log: the canonical CSV, or a mapping (`map` non-empty) naming the streams. With a
/// memory budget, a log whose fit would need more (rows estimated from the file size and its
/// first MiB, kFitBytesPerRow each) is refused with an InputError before it is read.
Log load_log(const std::string& log_file, const std::string& map_file, const LogLimits& limits = {});

}  // namespace wallpush::logs
