// wallpush/logs/streams.cpp: assembly: one stream from its file and mapping, then all of them
// on the common time base (offsets, resampling, gap splitting), and load_log.
#include "wallpush/logs/streams.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "wallpush/error.hpp"
#include "wallpush/logs/formats/ati.hpp"
#include "wallpush/logs/formats/motive.hpp"
#include "wallpush/logs/formats/ulog.hpp"
#include "wallpush/logs/formats/ulog2csv.hpp"
#include "wallpush/logs/frames.hpp"
#include "wallpush/limits.hpp"

namespace wallpush::logs {

namespace fs = std::filesystem;
using detail::num;
using detail::RawTable;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Longest common time base or correlation grid, samples (8 GB a column): beyond it the size
/// no longer fits an integer or memory, so the mapping is refused with the count.
constexpr double kMaxSamples = 1e9;

/// True when rows `a` and `b` of `t` hold the same cells (blank cells equal blank cells).
bool same_row(const RawTable& t, std::size_t a, std::size_t b) {
  for (const auto& c : t.cols)
    if (!(c[a] == c[b] || (std::isnan(c[a]) && std::isnan(c[b])))) return false;
  return true;
}

/// suggest_max_gap as the end of a message ("; with `max_gap: 0.16` ..."), or "".
std::string max_gap_hint(const std::vector<StreamData>& data) {
  const std::optional<MaxGapSuggestion> g = suggest_max_gap(data);
  if (!g) return "";
  return "; with `max_gap: " + num(g->max_gap) + "` (s) it would split only at the " + std::to_string(g->steps) +
         " stream step(s) of " + num(g->shortest) + " to " + num(g->longest) + " s (the next longest is " +
         num(g->next) + " s)";
}

}  // namespace

std::optional<MaxGapSuggestion> suggest_max_gap(const std::vector<StreamData>& data) {
  std::vector<double> steps;
  for (const auto& d : data)
    for (std::size_t i = 1; i < d.t.size(); ++i)
      if (d.t[i] - d.t[i - 1] > d.max_gap) steps.push_back(d.t[i] - d.t[i - 1]);
  if (steps.size() < 2) return std::nullopt;
  std::sort(steps.begin(), steps.end(), std::greater<>());
  std::size_t k = 1;
  for (std::size_t j = 2; j < std::min<std::size_t>(steps.size(), 21); ++j)
    if (steps[j - 1] / steps[j] > steps[k - 1] / steps[k]) k = j;
  const double digit = std::pow(10.0, std::floor(std::log10(1.1 * steps[k])) - 1);
  double gap = std::ceil(1.1 * steps[k] / digit) * digit;
  if (!(gap < steps[k - 1])) gap = 0.5 * (steps[k] + steps[k - 1]);
  return MaxGapSuggestion{gap, k, steps[k - 1], steps[0], steps[k]};
}

std::size_t min_segment_samples(double min_segment, double h) {
  // Clamped before the cast: min_segment may be any finite number of seconds.
  return static_cast<std::size_t>(std::clamp(min_segment / h, 10.0, kMaxSamples + 1));
}

RawTable read_stream_table(const StreamSpec& s) {
  return s.format == "ati"      ? detail::read_ati(s.file)
         : s.format == "motive" ? detail::read_motive(s.file)
         : s.format == "ulog"   ? detail::read_ulog_topic(s.file, s.topic)
                                : detail::read_plain(s.file);
}

StreamData read_stream(const Mapping& m, const StreamSpec& s) { return stream_from_table(m, s, read_stream_table(s)); }

namespace {

/// The file's columns a stream's mapping names, found once each (the mapping's file, line and
/// key in every refusal), and which of the file's columns were used.
class ColumnFinder {
 public:
  ColumnFinder(const Mapping& m, const StreamSpec& s, const RawTable& raw)
      : m_(m), s_(s), raw_(raw), used_(raw.keys.size(), false) {}

  /// The index of column `col`, mapped under `key` at the mapping's `line`; numeric, marked used.
  std::size_t index(const std::string& col, const std::string& key, int line) {
    const int i = detail::find_key(raw_, col);
    if (i == -2)
      throw InputError(m_.file, line, "streams." + s_.name + "." + key,
                       "column '" + col + "' is ambiguous in " + s_.file + ": it may be " +
                           detail::key_candidates(raw_, col) + "; write one of these keys in full" +
                           (std::any_of(raw_.alt_keys.begin(), raw_.alt_keys.end(), [](const std::string& k) { return !k.empty(); })
                                ? " (or its ID form, in brackets)"
                                : ""));
    if (i < 0)
      throw InputError(m_.file, line, "streams." + s_.name + "." + key,
                       "column '" + col + "' is not in " + s_.file + " (it has: " + raw_.key_list() + ")");
    mark(static_cast<std::size_t>(i));
    return static_cast<std::size_t>(i);
  }
  /// Its values.
  const std::vector<double>& column(const std::string& col, const std::string& key, int line) {
    return raw_.cols[index(col, key, line)];
  }
  /// Marks column c used, after checking it is numeric.
  void mark(std::size_t c) {
    raw_.check_numeric(c, s_.file);
    used_[c] = true;
  }
  /// Marks column c used without a check (a rigid body's rotation columns).
  void use(std::size_t c) { used_[c] = true; }
  /// The file's columns no mapping entry used, as "stream:column".
  std::vector<std::string> ignored() const {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < raw_.keys.size(); ++k)
      if (!used_[k]) out.push_back(s_.name + ":" + raw_.keys[k]);
    return out;
  }

 private:
  const Mapping& m_;
  const StreamSpec& s_;
  const RawTable& raw_;
  std::vector<bool> used_;
};

/// The stream's times (s, before the clock offset): its time column in its unit, or an ATI
/// file's times from the RDT sequence.
std::vector<double> stream_times(const StreamSpec& s, const RawTable& raw, const std::string& time_column, ColumnFinder& cols) {
  if (s.format == "ati" && time_column == "sequence") {
    if (raw.derived_time.empty())
      throw InputError(s.file, 0, "RDT Sequence", "time from the sequence needs an RDT sample rate in the metadata rows");
    return raw.derived_time;
  }
  std::vector<double> t = cols.column(time_column, "time", s.line);
  for (double& v : t) v *= s.time_unit;
  return t;
}

/// Where a stream's attitude comes from: a quaternion's w, x, y, z columns, or a rigid body's
/// (quaternion or Euler angles), and the body's position when contact_pitch comes from it.
struct AttitudeSources {
  std::vector<const std::vector<double>*> quat;  ///< w, x, y, z; or Euler angles in `euler` order
  std::vector<const std::vector<double>*> body;  ///< every cell of the rigid body (exact zeros: untracked)
  std::vector<const std::vector<double>*> pos;   ///< X, Y, Z (m) when contact_pitch comes from the position
  std::string euler, key;                         ///< the Euler order ("" for a quaternion); the key in errors
  QuaternionMap frame;
};

/// A rigid body's position columns X, Y, Z (for contact_pitch from its position).
void rigid_body_position(const Mapping& m, const StreamSpec& s, const RawTable& raw, const detail::RigidBody& b,
                         ColumnFinder& cols, AttitudeSources& a) {
  if (b.position.size() != 3)
    throw InputError(m.file, s.rigid_body->line, "streams." + s.name + ".rigid_body.contact_point",
                     "rigid body '" + b.name + "' has no Position X, Y, Z columns in " + s.file + " to give contact_pitch");
  a.pos.assign(3, nullptr);
  for (std::size_t c : b.position) {
    const char axis = raw.keys[c].back();  // ".../Position/X": the axis row's component
    if (axis < 'X' || axis > 'Z' || a.pos[static_cast<std::size_t>(axis - 'X')])
      throw InputError(s.file, 0, raw.keys[c], "rigid body '" + b.name + "' needs one Position column each for X, Y and Z");
    cols.mark(c);
    a.pos[static_cast<std::size_t>(axis - 'X')] = &raw.cols[c];
  }
}

AttitudeSources attitude_sources(const Mapping& m, const StreamSpec& s, const RawTable& raw, ColumnFinder& cols) {
  AttitudeSources a;
  if (s.quaternion) {
    a.frame = *s.quaternion;
    a.key = s.quaternion->w;
    if (const auto* e = detail::euler_body(raw, *s.quaternion))
      throw InputError(m.file, s.quaternion->line, "streams." + s.name + ".quaternion",
                       s.file + " holds Euler angles (" + e->axes + ") for rigid body '" + e->name +
                           "', not quaternions: map it with `rigid_body: " + e->name + "`");
    for (const auto* k : {&s.quaternion->w, &s.quaternion->x, &s.quaternion->y, &s.quaternion->z})
      a.quat.push_back(&cols.column(*k, "quaternion", s.quaternion->line));
  } else if (s.rigid_body) {
    const detail::RigidBody& b = detail::find_rigid_body(raw, *s.rigid_body, m.file, "streams." + s.name + ".rigid_body");
    a.frame.frame = "motive";
    a.frame.wall_yaw = s.rigid_body->wall_yaw;
    a.key = raw.keys[b.rotation[0]];
    if (b.axes.size() == 3) a.euler = b.axes;
    for (const char c : std::string(a.euler.empty() ? "WXYZ" : a.euler)) a.quat.push_back(&raw.cols[b.rotation[b.axes.find(c)]]);
    for (std::size_t c : b.rotation) cols.use(c);
    for (std::size_t c : b.position) a.body.push_back(&raw.cols[c]);
    for (const auto* c : a.quat) a.body.push_back(c);
    if (s.rigid_body->contact_point) rigid_body_position(m, s, raw, b, cols, a);
  }
  if (s.format == "motive" && s.quaternion) a.body = a.quat;
  return a;
}

/// Appends row r's attitude (roll, pitch, contact yaw; contact pitch from the position) to the
/// stream's values after its `first` mapped columns.
void append_attitude(StreamData& d, const StreamSpec& s, const AttitudeSources& a, std::size_t r, std::size_t first, int line) {
  std::array<double, 4> q{};
  if (!a.euler.empty()) q = euler_to_quaternion(a.euler, {(*a.quat[0])[r], (*a.quat[1])[r], (*a.quat[2])[r]});
  else q = {(*a.quat[0])[r], (*a.quat[1])[r], (*a.quat[2])[r], (*a.quat[3])[r]};
  const double qmax = std::max({std::abs(q[0]), std::abs(q[1]), std::abs(q[2]), std::abs(q[3])});
  if (!(qmax > 0)) throw InputError(s.file, line, a.key, "the quaternion is zero (no attitude)");
  double roll, pitch, yaw;
  quaternion_to_euler(a.frame, q[0], q[1], q[2], q[3], &roll, &pitch, &yaw);
  d.values[first].push_back(roll);
  d.values[first + 1].push_back(pitch);
  d.values[first + 2].push_back(yaw);
  if (!a.pos.empty())
    d.values[first + 3].push_back(contact_pitch_from_position({(*a.pos[0])[r], (*a.pos[1])[r], (*a.pos[2])[r]}, *s.rigid_body->contact_point));
}

/// The rows a stream leaves out, by why (each a warning).
struct SkippedRows {
  std::size_t dropouts = 0, untracked = 0, duplicates = 0;
};

/// Appends every usable row of the file to the stream: time with the clock offset, the mapped
/// columns scaled and offset, the attitude. Occluded Motive samples, untracked rigid bodies and
/// rows logged twice are skipped and counted; any other bad cell is refused with its line.
SkippedRows append_rows(StreamData& d, const StreamSpec& s, const RawTable& raw, const std::vector<double>& t,
                        const std::vector<const std::vector<double>*>& src, const AttitudeSources& a) {
  SkippedRows skipped;
  const bool motive = s.format == "motive";
  std::size_t last = 0;
  for (std::size_t r = 0; r < raw.lines.size(); ++r) {
    const int line = raw.lines[r];
    if (!std::isfinite(t[r])) throw InputError(s.file, line, d.time_column, "time is NaN or empty");
    bool ok = true;
    for (std::size_t c = 0; c < src.size() && ok; ++c) ok = std::isfinite((*src[c])[r]);
    for (std::size_t c = 0; c < a.quat.size() && ok; ++c) ok = std::isfinite((*a.quat[c])[r]);
    for (std::size_t c = 0; c < a.pos.size() && ok; ++c) ok = std::isfinite((*a.pos[c])[r]);
    if (!ok) {
      if (motive) {  // blank cells: occluded
        ++skipped.dropouts;
        continue;
      }
      for (std::size_t c = 0; c < src.size(); ++c)
        if (!std::isfinite((*src[c])[r])) throw InputError(s.file, line, s.columns[c].column, "NaN, infinite or empty value");
      throw InputError(s.file, line, a.key, "NaN, infinite or empty quaternion value");
    }
    // Motive writes a rigid body it does not track as exact zeros (0.000000, -0.000000).
    if (!a.body.empty() && std::all_of(a.body.begin(), a.body.end(), [&](const auto* c) { return (*c)[r] == 0; })) {
      ++skipped.untracked;
      continue;
    }
    if (!d.t.empty() && t[r] + s.clock_offset == d.t.back() && same_row(raw, r, last)) {
      ++skipped.duplicates;  // a logger that wrote one sample twice (Python loggers on a stalled socket)
      continue;
    }
    if (!d.t.empty() && !(t[r] + s.clock_offset > d.t.back()))
      throw InputError(s.file, line, d.time_column, "time does not increase: " + num(t[r]) + " after " +
                                                        num(d.t.back() - s.clock_offset));
    // Finite cells can still overflow once shifted or scaled (1e308 * 10): never an infinity in
    // the stream (the resampling would drop those rows without a word).
    if (!std::isfinite(t[r] + s.clock_offset))
      throw InputError(s.file, line, d.time_column, "time " + num(t[r]) + " s + clock_offset overflows");
    d.t.push_back(t[r] + s.clock_offset);
    last = r;
    for (std::size_t c = 0; c < src.size(); ++c) {
      const double v = s.columns[c].scale * (*src[c])[r] + s.columns[c].offset;
      if (!std::isfinite(v))
        throw InputError(s.file, line, s.columns[c].column,
                         "scale * " + num((*src[c])[r]) + " + offset overflows (column mapped to " + s.columns[c].canonical + ")");
      d.values[c].push_back(v);
    }
    if (!a.quat.empty()) append_attitude(d, s, a, r, src.size(), line);
  }
  return skipped;
}

}  // namespace

StreamData stream_from_table(const Mapping& m, const StreamSpec& s, const RawTable& raw) {
  StreamData d;
  d.name = s.name;
  d.file = s.file;
  d.warnings = raw.notes;
  d.rows = raw.lines.size();
  ColumnFinder cols(m, s, raw);
  const std::size_t n = raw.lines.size();
  if (n == 0) throw InputError(s.file, 0, "", "the file has no data rows");
  d.time_column = s.time_column.empty() ? raw.time_key : s.time_column;
  const std::vector<double> t = stream_times(s, raw, d.time_column, cols);
  std::vector<const std::vector<double>*> src;  // the mapped columns
  for (const auto& c : s.columns) {
    src.push_back(&cols.column(c.column, "columns." + c.canonical, c.line));
    d.names.push_back(c.canonical);
  }
  const AttitudeSources a = attitude_sources(m, s, raw, cols);
  if (!a.quat.empty())
    for (const char* k : {"roll", "pitch", "contact_yaw"}) d.names.emplace_back(k);
  if (!a.pos.empty()) d.names.emplace_back("contact_pitch");
  d.values.resize(d.names.size());
  const SkippedRows skipped = append_rows(d, s, raw, t, src, a);
  if (skipped.dropouts) d.warnings.push_back(std::to_string(skipped.dropouts) + " occluded sample(s) (blank cells)");
  if (skipped.duplicates)
    d.warnings.push_back(std::to_string(skipped.duplicates) + " duplicated row(s) (the same time and cells as the row before) left out");
  if (skipped.untracked)
    d.warnings.push_back(std::to_string(skipped.untracked) + " untracked sample(s) (the rigid body written as exact zeros)");
  if (d.t.size() < 2)
    throw InputError(s.file, 0, a.key,
                     skipped.untracked ? "fewer than two usable samples: the rigid body is untracked (exact zeros) in " +
                                             std::to_string(skipped.untracked) + " of " + std::to_string(n) + " frames"
                                       : "fewer than two usable samples");
  d.ignored = cols.ignored();
  const double dt = median_step(d.t);
  d.max_gap = m.max_gap > 0 ? m.max_gap : GapOptions{}.gap_factor * dt;
  return d;
}

Log read_mapped_log(const Mapping& m, const LogLimits& limits) {
  if (limits.memory_budget > 0) {
    // Before reading: every stream's table (8 B a cell, twice: as read and mapped) and the
    // common time base (at most about the longest stream's rows).
    double need = 0, rows = 0;
    std::string sizes;
    for (const auto& st : m.streams) {
      const CsvSizeEstimate e = estimate_csv_size(st.file);
      need += e.rows * e.cells_per_row * 16.0;
      rows = std::max(rows, e.rows);
      sizes += (sizes.empty() ? "" : ", ") + fs::path(st.file).filename().string() + " " + bytes_text(e.bytes);
    }
    need += rows * kFitBytesPerRow;
    if (need > static_cast<double>(limits.memory_budget))
      throw InputError(m.file, 0, "", "the streams (" + sizes + ") need about " +
                                          bytes_text(need) +
                                          " of memory to fit, more than the memory budget of " +
                                          budget_text(limits.memory_budget, limits.budget_from_option));
  }
  std::vector<StreamData> data;
  for (const auto& s : m.streams) data.push_back(read_stream(m, s));
  return assemble_mapped_log(m, data, limits);
}

namespace {

/// The column `name` of a stream that has it.
const std::vector<double>& stream_column(const StreamData& d, const char* name) {
  return d.values[static_cast<std::size_t>(std::find(d.names.begin(), d.names.end(), name) - d.names.begin())];
}

/// A stream other than stream i, with a known offset, that carries `name` (nullptr: none).
const StreamData* known_stream(const Mapping& m, const std::vector<StreamData>& data, std::size_t i, const char* name) {
  for (std::size_t j = 0; j < data.size(); ++j)
    if (j != i && !m.streams[j].estimate_offset &&
        std::find(data[j].names.begin(), data[j].names.end(), name) != data[j].names.end())
      return &data[j];
  return nullptr;
}

/// Shifts stream i by its clock offset, estimated by correlating its force_normal with eq. 5's
/// T sin(theta) cos(phi) from the other streams, and says so in the log's warnings.
void estimate_offset(const Mapping& m, std::vector<StreamData>& data, std::size_t i, Log& log) {
  const auto& s = m.streams[i];
  const auto own = std::find(data[i].names.begin(), data[i].names.end(), "force_normal");
  if (own == data[i].names.end())
    throw InputError(m.file, s.line, "streams." + s.name + ".clock_offset",
                     "an estimated offset needs the stream to carry force_normal");
  const StreamData *st = known_stream(m, data, i, "thrust"), *sp = known_stream(m, data, i, "pitch"),
                   *sr = known_stream(m, data, i, "roll");
  if (!st || !sp || !sr)
    throw InputError(m.file, s.line, "streams." + s.name + ".clock_offset",
                     "an estimated offset needs thrust, pitch and roll in other streams with known offsets");
  // Model on the thrust stream's samples.
  std::vector<double> model(st->t.size());
  std::size_t hp = 0, hr = 0;
  for (std::size_t k = 0; k < st->t.size(); ++k) {
    const double th = interpolate(sp->t, stream_column(*sp, "pitch"), st->t[k], sp->max_gap, &hp);
    const double ph = interpolate(sr->t, stream_column(*sr, "roll"), st->t[k], sr->max_gap, &hr);
    model[k] = stream_column(*st, "thrust")[k] * std::sin(th) * std::cos(ph);
  }
  const double step = std::min(median_step(data[i].t), median_step(st->t));
  if (!((st->t.back() - st->t.front()) / step <= kMaxSamples))
    throw InputError(m.file, s.line, "streams." + s.name + ".clock_offset",
                     "the estimate would correlate " + num((st->t.back() - st->t.front()) / step) +
                         " samples (more than " + num(kMaxSamples) + "): the streams' steps are too fine for their span");
  const double off =
      estimate_clock_offset(st->t, model, data[i].t, stream_column(data[i], "force_normal"), s.max_offset, step);
  for (double& v : data[i].t) v += off;
  log.warnings.push_back("clock offset of stream '" + s.name + "' estimated by cross-correlation: " + num(off) + " s");
}

/// The common time base: n samples from t0 at step h over the streams' overlap.
struct TimeBase {
  double t0 = 0, h = 0;
  std::size_t n = 0;
};

/// The common time base over the streams' overlap, at the mapping's rate or the fastest
/// stream's step; refused when it would not fit the memory budget or an integer count.
TimeBase common_time_base(const Mapping& m, const std::vector<StreamData>& data, const LogLimits& limits) {
  double t0 = -kInf, t1 = kInf, fastest = kInf;
  for (const auto& d : data) {
    t0 = std::max(t0, d.t.front());
    t1 = std::min(t1, d.t.back());
    fastest = std::min(fastest, median_step(d.t));
  }
  if (!(t1 > t0)) throw InputError(m.file, 0, "streams", "the streams do not overlap in time (check clock_offset)");
  const double h = m.rate > 0 ? 1.0 / m.rate : fastest;
  const double samples = std::floor((t1 - t0) / h + 1e-9) + 1;
  // The common time base spans the streams' overlap: timestamps far apart (a wrong unit, a
  // clock jump) would make it longer than the memory allows.
  if (limits.memory_budget > 0 && samples * kFitBytesPerRow > static_cast<double>(limits.memory_budget))
    throw InputError(m.file, 0, "rate",
                     "the common time base from " + num(t0) + " s to " + num(t1) + " s at " + num(1.0 / h) + " Hz has " +
                         count_text(samples) + " samples; a fit holds about " + num(kFitBytesPerRow) +
                         " B a sample: " + bytes_text(samples * kFitBytesPerRow) +
                         ", more than the memory budget of " + budget_text(limits.memory_budget, limits.budget_from_option) +
                         " (check the time units and clock offsets)");
  if (!(samples <= kMaxSamples))
    throw InputError(m.file, 0, m.rate > 0 ? "rate" : "streams",
                     "the common time base would have " + num(samples) + " samples (more than " + num(kMaxSamples) +
                         "): give a lower rate");
  return {t0, h, static_cast<std::size_t>(samples)};
}

/// Where a column of the log comes from: a stream and its column.
struct Source {
  const StreamData* d;
  std::size_t col;
};

/// The log's columns, each canonical name from the first stream that has it, with the
/// streams' warnings and ignored columns; refuses a log without a required column.
std::vector<Source> log_columns(const Mapping& m, const std::vector<StreamData>& data, Log& log) {
  std::vector<Source> sources;
  for (const auto& d : data) {
    for (std::size_t c = 0; c < d.names.size(); ++c) {
      if (log.find(d.names[c])) continue;
      log.names.push_back(d.names[c]);
      log.values.emplace_back();
      sources.push_back({&d, c});
    }
    for (const auto& w : d.warnings) log.warnings.push_back(d.name + ": " + w);
    for (const auto& ig : d.ignored) log.ignored.push_back(ig);
  }
  if (!log.find("t")) {
    for (const auto& r : required_columns())
      if (!log.find(r)) throw InputError(m.file, 0, "streams", "no stream maps the required column '" + r + "'");
  }
  return sources;
}

/// The columns on the time base: the samples at which every column is finite.
void resample(const std::vector<Source>& sources, const TimeBase& base, Log& log) {
  std::vector<std::size_t> hints(sources.size(), 0);
  std::vector<double> row(sources.size());
  for (auto& v : log.values) v.reserve(base.n);
  log.t.reserve(base.n);
  for (std::size_t k = 0; k < base.n; ++k) {
    const double x = base.t0 + static_cast<double>(k) * base.h;
    bool ok = true;
    for (std::size_t c = 0; c < sources.size() && ok; ++c) {
      row[c] = interpolate(sources[c].d->t, sources[c].d->values[sources[c].col], x, sources[c].d->max_gap, &hints[c],
                           is_command(log.names[c]));
      ok = std::isfinite(row[c]);
    }
    if (!ok) continue;
    log.t.push_back(x);
    for (std::size_t c = 0; c < sources.size(); ++c) log.values[c].push_back(row[c]);
  }
}

/// The log's gap-free segments (none: refused). Many segments: logging dropouts and timing
/// jitter both split the log; the warning says which max_gap would split it at the dropouts only.
void split_segments(const Mapping& m, const std::vector<StreamData>& data, double h, Log& log) {
  log.segments = split_at_gaps(log.t, 1.5 * h, min_segment_samples(m.min_segment, h), &log.warnings);
  const std::string hint =
      log.segments.empty() || log.segments.size() > kSegmentsBeforeHint ? max_gap_hint(data) : "";
  if (log.segments.empty())
    throw InputError(m.file, 0, m.max_gap > 0 ? "max_gap" : "streams",
                     "no gap-free segment of at least " + num(m.min_segment) + " s" + hint);
  if (!hint.empty())
    log.warnings.push_back("the log splits into " + std::to_string(log.segments.size()) + " segments" + hint);
}

}  // namespace

Log assemble_mapped_log(const Mapping& m, std::vector<StreamData>& data, const LogLimits& limits) {
  Log log;
  log.source = m.file;
  for (std::size_t i = 0; i < data.size(); ++i)
    if (m.streams[i].estimate_offset) estimate_offset(m, data, i, log);
  const TimeBase base = common_time_base(m, data, limits);
  const std::vector<Source> sources = log_columns(m, data, log);
  resample(sources, base, log);
  split_segments(m, data, base.h, log);
  return log;
}

CsvSizeEstimate estimate_csv_size(const std::string& path) {
  CsvSizeEstimate e;
  std::error_code ec;
  e.bytes = fs::is_regular_file(path, ec) ? fs::file_size(path, ec) : 0;
  if (ec || e.bytes == 0) return e;
  std::ifstream in(path, std::ios::binary);
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(e.bytes, 1u << 20)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  if (head.empty()) return e;
  // Rows from the complete lines of the sample (a sample without a line break: one row).
  const auto end = head.rfind('\n');
  const std::size_t used = end == std::string::npos ? head.size() : end + 1;
  const auto lines = static_cast<double>(std::max<std::ptrdiff_t>(std::count(head.begin(), head.end(), '\n'), 1));
  const auto cells = static_cast<double>(std::count(head.begin(), head.begin() + static_cast<std::ptrdiff_t>(used), ','));
  e.rows = std::ceil(static_cast<double>(e.bytes) / (static_cast<double>(used) / lines));
  e.cells_per_row = cells / lines + 1;
  return e;
}

Log load_log(const std::string& log_file, const std::string& map_file, const LogLimits& limits) {
  if (!map_file.empty()) return read_mapped_log(load_mapping(map_file), limits);
  if (limits.memory_budget > 0) {
    const CsvSizeEstimate e = estimate_csv_size(log_file);
    const double need = e.rows * kFitBytesPerRow;
    if (need > static_cast<double>(limits.memory_budget))
      throw InputError(log_file, 0, "",
                       "the log is " + bytes_text(e.bytes) + ", about " + count_text(e.rows) +
                           " rows (from its first MiB); a fit holds about " + num(kFitBytesPerRow) +
                           " B a row: " + bytes_text(need) +
                           ", more than the memory budget of " +
                           budget_text(limits.memory_budget, limits.budget_from_option) +
                           "; or fit a part of the log (e.g. split it with head/tail)");
  }
  return read_canonical_log(log_file);
}

}  // namespace wallpush::logs
