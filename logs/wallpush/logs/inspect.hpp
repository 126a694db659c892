// wallpush/logs/inspect.hpp: what the log readers made of a file or a mapping (`wallpush log
// inspect`): format and version, rows, time span, median step and rate per
// stream, gaps and the segments the fit would make, every column with its canonical name (when
// mapped) and unit, the unit and frame conversions applied, rigid bodies with names and IDs,
// warnings. The facts come from the readers themselves (formats/raw_table.hpp's RawTable:
// version, units, conversions, bodies, notes; streams.hpp's StreamData; the fit's own Log and
// suggest_max_gap), read once; nothing here parses a file.
//
// The rules, per stream, on the stream's clock (after its clock_offset), s:
//   h         = median of the positive time steps (median_step)            rate = 1 / h, Hz    (I1)
//   gap       : a step t[i] - t[i-1] > k h, k = GapOptions::gap_factor = 3; counted, with the
//               longest step and the time t[i-1] it starts at                                   (I2)
//   segments  : the stream split where a step exceeds its max_gap (the mapping's, default k h),
//               pieces shorter than min_segment (default 0.2 s; at least 10 samples, as
//               min_segment_samples) left out: what the fit's common time base keeps of this
//               stream alone                                                                    (I3)
//   suggested max_gap: suggest_max_gap (streams.hpp), the fit's own, shown when the stream (or
//               the mapped log) splits into more than kSegmentsBeforeHint (5) segments         (I4)
// A canonical CSV's segments are the fit's own (read_canonical_log: k h, 50 samples); a mapped
// log's totals are read_mapped_log's common time base.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallpush/logs/streams.hpp"

namespace wallpush::logs {

/// The formats `describe_file` reads, in the order auto-detection tries them.
const std::vector<std::string>& inspect_formats();

/// One column as read: its key, unit and what the mapping makes of it.
struct ColumnDescription {
  std::string key;        ///< as the reader keys it ("Rigid Body/Red_body/Rotation/Y", "Fz", "q[0]")
  std::string id_key;     ///< another key it answers to (Motive: by ID), "" = none
  std::string unit;       ///< unit of the values as read ("s", "m", "rad", "N", "N m", "us", "1"), "" = as written
  std::string canonical;  ///< canonical name it becomes ("t", "force_normal", "attitude"), "" = not used
  double scale = 1, offset = 0;  ///< canonical = scale * value + offset
};

/// A rigid body of a motion-capture export.
struct RigidBodyDescription {
  std::string name, id;
  std::string rotation;            ///< "quaternion", "Euler YXZ" (intrinsic, rad) or "" (positions only)
  std::size_t frames = 0;          ///< rows of the export
  std::size_t untracked = 0;       ///< frames with every cell of the body exactly zero
  std::size_t occluded = 0;        ///< frames with a blank cell of the body
  std::vector<std::string> shared_with;  ///< IDs of other bodies of the same name
};

/// Gaps of one stream (I2).
struct GapDescription {
  double threshold = 0;      ///< s, k median steps
  std::size_t count = 0;     ///< steps longer than threshold
  double longest = 0;        ///< s, the longest step
  double longest_at = 0;     ///< s, stream time the longest step starts at
};

/// One stream: a file, or a topic of a ULog file.
struct StreamDescription {
  std::string name, file, format, version;  ///< version "" when the file states none
  std::string time_column;                  ///< "" = no time column found (rows and columns only)
  double time_unit = 1;                     ///< s per unit of the time column
  std::size_t rows = 0;                     ///< data rows (messages) in the file
  std::size_t samples = 0;                  ///< samples kept (after occlusions, untracked frames, faults, repeats)
  double t_first = std::numeric_limits<double>::quiet_NaN(), t_last = std::numeric_limits<double>::quiet_NaN();
  double span = 0, median_step = 0, rate = 0;  ///< s, s, Hz (I1)
  GapDescription gaps;
  double max_gap = 0;                       ///< s, the step that splits the stream (I3)
  std::size_t segments = 0;                 ///< (I3)
  std::optional<MaxGapSuggestion> suggestion;  ///< (I4)
  std::vector<ColumnDescription> columns;
  std::vector<RigidBodyDescription> rigid_bodies;
  std::vector<std::string> conversions, warnings;
};

/// A file or a mapping as the readers and the fit see it.
struct LogDescription {
  std::string source;    ///< the file or the mapping
  std::string format;    ///< the file's format, "mapping" for a mapping
  std::string chosen;    ///< how the format was chosen ("--format", or what auto-detection saw)
  std::vector<StreamDescription> streams;
  bool fit_log = false;  ///< the fit reads this input as it is (a canonical CSV or a mapping)
  std::size_t samples = 0, segments = 0;  ///< the fit's log: samples and segments of its time base
  double rate = 0, span = 0;              ///< Hz, s
  std::optional<MaxGapSuggestion> suggestion;  ///< the fit's suggestion (I4)
  std::string refusal;   ///< the fit's one-line refusal of this input ("" = it reads it)
  std::vector<std::string> warnings;     ///< the log's own (not repeated from its streams)
};

/// The format auto-detection picks for `path` (inspect_formats order: ULog magic bytes, Motive
/// line 1 "Format Version" or a legacy row type, an ATI "Status" header row within the first 32
/// rows, a header starting with "timestamp" (ulog2csv), a header with t and every required
/// column (canonical), else csv); `why` gets what it saw.
std::string detect_format(const std::string& path, std::string* why = nullptr);

/// Describes one file read by its format's reader (`format` "" = detected). A ULog file gives one
/// stream per topic with data. InputError: the reader's, with the format it was read as.
LogDescription describe_file(const std::string& path, const std::string& format = "");

/// Describes a mapping's streams and the log the fit would make of them (InputError: the
/// mapping's or a stream reader's; a log the fit would refuse is described, with `refusal`,
/// also one whose common time base would not fit in the memory budget of `limits`).
LogDescription describe_mapping(const std::string& map_path, const LogLimits& limits = {});

/// The description as data (NaN as null); the same numbers as inspect_text.
nlohmann::json inspect_json(const LogDescription& d);

/// The description as a readable report with units.
std::string inspect_text(const LogDescription& d);

}  // namespace wallpush::logs
