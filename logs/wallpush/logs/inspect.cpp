// wallpush/logs/inspect.cpp: describe_file / describe_mapping from what the readers return, and
// the description's text and JSON forms.
#include "wallpush/logs/inspect.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "wallpush/error.hpp"
#include "wallpush/logs/csv_reader.hpp"
#include "wallpush/logs/formats/ati.hpp"
#include "wallpush/logs/formats/motive.hpp"
#include "wallpush/logs/formats/raw_table.hpp"
#include "wallpush/logs/formats/ulog.hpp"
#include "wallpush/logs/formats/ulog2csv.hpp"

namespace wallpush::logs {

using detail::num;
using detail::RawTable;

const std::vector<std::string>& inspect_formats() {
  static const std::vector<std::string> f{"ulog", "motive", "ati", "ulog2csv", "canonical", "csv"};
  return f;
}

namespace {

constexpr std::size_t kDetectRows = 32;  ///< rows auto-detection looks at

/// The SI unit of a canonical column (log.hpp's list), "" for another name.
std::string canonical_unit(std::string_view n) {
  if (!is_canonical(n)) return "";
  if (n == "t") return "s";
  if (n.ends_with("_rate")) return "rad/s";
  if (n == "thrust" || n.starts_with("force_") || n == "setpoint_force") return "N";
  if (n.starts_with("torque_")) return "N m";
  if (n.starts_with("ee_slip_velocity")) return "m/s";  // and its _y, _z components
  if (n == "ee_y") return "m";
  return "rad";  // roll, pitch, contact_yaw, contact_pitch, setpoint_contact_yaw
}

/// Timing of a stream's samples: (I1) to (I3).
void describe_timing(StreamDescription& s, const std::vector<double>& t, double max_gap, std::size_t min_samples) {
  s.samples = t.size();
  if (t.empty()) return;
  s.t_first = t.front();
  s.t_last = t.back();
  s.span = t.back() - t.front();
  s.median_step = median_step(t);
  s.rate = s.median_step > 0 ? 1 / s.median_step : 0;
  s.gaps.threshold = GapOptions{}.gap_factor * s.median_step;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step = t[i] - t[i - 1];
    if (step > s.gaps.threshold) ++s.gaps.count;
    if (step > s.gaps.longest) {
      s.gaps.longest = step;
      s.gaps.longest_at = t[i - 1];
    }
  }
  s.max_gap = max_gap;
  s.segments = split_at_gaps(t, max_gap, min_samples, nullptr).size();
}

/// The rigid bodies of a table, with their tracked frames and shared names.
std::vector<RigidBodyDescription> describe_bodies(const RawTable& raw) {
  std::vector<RigidBodyDescription> out;
  for (const auto& b : raw.bodies) {
    RigidBodyDescription r;
    r.name = b.name;
    r.id = b.id;
    r.rotation = b.axes.size() == 4 ? "quaternion" : b.axes.size() == 3 ? "Euler " + b.axes : "";
    r.frames = raw.lines.size();
    std::vector<std::size_t> cells = b.rotation;
    cells.insert(cells.end(), b.position.begin(), b.position.end());
    for (std::size_t row = 0; row < r.frames && !cells.empty(); ++row) {
      bool zero = true, blank = false;
      for (std::size_t c : cells) {
        zero = zero && raw.cols[c][row] == 0;
        blank = blank || std::isnan(raw.cols[c][row]);
      }
      r.untracked += zero;
      r.occluded += blank;
    }
    for (const auto& o : raw.bodies)
      if (&o != &b && o.name == b.name) r.shared_with.push_back(o.id);
    out.push_back(std::move(r));
  }
  return out;
}

/// One stream from its spec, its file's table and (when its time was read) its samples.
StreamDescription describe_stream(const Mapping& m, const StreamSpec& spec, const RawTable& raw, const StreamData* d) {
  StreamDescription s;
  s.name = spec.name;
  s.file = spec.file;
  s.format = spec.format;
  s.version = raw.version;
  s.rows = raw.lines.size();
  s.conversions = raw.conversions;
  s.rigid_bodies = describe_bodies(raw);
  // Columns: the reader's keys and units, the mapping's canonical names.
  std::vector<std::size_t> attitude, position;
  if (spec.quaternion)
    for (const auto* k : {&spec.quaternion->w, &spec.quaternion->x, &spec.quaternion->y, &spec.quaternion->z})
      if (const int i = detail::find_key(raw, *k); i >= 0) attitude.push_back(static_cast<std::size_t>(i));
  if (spec.rigid_body) {
    const auto& b = detail::find_rigid_body(raw, *spec.rigid_body, m.file, "streams." + spec.name + ".rigid_body");
    attitude = b.rotation;
    s.conversions.push_back("attitude: rigid body '" + b.name + "' (ID " + b.id + "), " +
                            (b.axes.size() == 3 ? "Euler " + b.axes : std::string("quaternion")) +
                            " in Motive's Y-up frame -> roll, pitch, contact_yaw (rad; wall_yaw " +
                            num(spec.rigid_body->wall_yaw) + " rad)");
    if (const auto& c = spec.rigid_body->contact_point) {
      position = b.position;
      s.conversions.push_back("contact pitch: rigid body '" + b.name + "' position about the contact point [" + num((*c)[0]) +
                              ", " + num((*c)[1]) + ", " + num((*c)[2]) + "] m -> contact_pitch (rad; frames.hpp F4)");
    }
  } else if (spec.quaternion) {
    const auto& q = *spec.quaternion;
    s.conversions.push_back("attitude: quaternion (w " + q.w + ", x " + q.x + ", y " + q.y + ", z " + q.z + ") in frame " +
                            q.frame + " -> roll, pitch, contact_yaw (rad; wall_yaw " + num(q.wall_yaw) + " rad)");
  }
  const int time_index = !d ? -1 : detail::find_key(raw, d->time_column == "sequence" ? "RDT Sequence" : d->time_column);
  for (std::size_t k = 0; k < raw.keys.size(); ++k) {
    ColumnDescription c;
    c.key = raw.keys[k];
    c.id_key = raw.alt_keys[k];
    c.unit = raw.units[k];
    if (static_cast<int>(k) == time_index) c.canonical = "t";
    if (std::find(attitude.begin(), attitude.end(), k) != attitude.end()) c.canonical = "attitude";
    if (std::find(position.begin(), position.end(), k) != position.end()) c.canonical = "contact_pitch";
    for (const auto& cm : spec.columns)
      if (detail::find_key(raw, cm.column) == static_cast<int>(k)) {
        c.canonical = cm.canonical;
        c.scale = cm.scale;
        c.offset = cm.offset;
      }
    s.columns.push_back(std::move(c));
  }
  if (!d) return s;
  s.time_column = d->time_column;
  s.time_unit = d->time_column == "sequence" ? 1.0 : spec.time_unit;
  const std::string time_unit = spec.time_unit == 1.0    ? "s"
                                : spec.time_unit == 1e-3 ? "ms"
                                : spec.time_unit == 1e-6 ? "us"
                                : spec.time_unit == 1e-9 ? "ns"
                                                         : num(spec.time_unit) + " s";
  if (time_index >= 0 && s.columns[static_cast<std::size_t>(time_index)].unit.empty())
    s.columns[static_cast<std::size_t>(time_index)].unit = d->time_column == "sequence" ? "" : time_unit;
  if (d->time_column != "sequence" && spec.time_unit != 1.0)
    s.conversions.push_back("time: '" + d->time_column + "' in " + time_unit + " -> s");
  if (spec.estimate_offset) s.conversions.push_back("clock offset: estimated by cross-correlation (see the log's warnings)");
  else if (spec.clock_offset != 0) s.conversions.push_back("clock offset: " + num(spec.clock_offset) + " s added");
  s.warnings = d->warnings;
  const double step = median_step(d->t);
  describe_timing(s, d->t, d->max_gap, min_segment_samples(m.min_segment, step > 0 ? step : 1));
  if (s.segments > kSegmentsBeforeHint) s.suggestion = suggest_max_gap({*d});
  return s;
}

/// The first rows of a text file as cells (trimmed), at most kDetectRows; the reader's errors
/// (an unopenable or truncated file) pass through.
std::vector<std::vector<std::string>> first_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  read_csv_records(path, [&](std::span<const std::string_view> cells, int) {
    std::vector<std::string> r;
    for (auto c : cells) r.emplace_back(trim_cell(c));
    rows.push_back(std::move(r));
    return rows.size() < kDetectRows;
  });
  return rows;
}

/// The time column of a single plain CSV: "t", else the first whose name starts with "time".
std::string plain_time_column(const RawTable& raw) {
  if (raw.index("t") >= 0) return "t";
  for (const auto& k : raw.keys)
    if (detail::lower(k).rfind("time", 0) == 0) return k;
  return "";
}

/// A one-stream mapping of `path` in `format` with the format's own time column (mapping.cpp's
/// defaults), as `wallpush fit --map` would read it with no column mapped.
StreamSpec single_spec(const std::string& path, const std::string& format, const std::string& name) {
  StreamSpec s;
  s.name = name;
  s.file = path;
  s.format = format;
  if (format == "ulog2csv" || format == "ulog") {
    s.time_column = "timestamp";
    s.time_unit = 1e-6;
  } else if (format == "ati") {
    s.time_column = "sequence";
  } else if (format == "motive") {
    s.time_column = "";
  }
  return s;
}

/// A description of one table read without a mapping.
StreamDescription describe_table(const std::string& path, const std::string& format, const std::string& name,
                                 const RawTable& raw) {
  Mapping m;
  m.file = path;
  StreamSpec spec = single_spec(path, format, name);
  if (format == "csv") spec.time_column = plain_time_column(raw);
  // ATI: the time is the RDT sequence / rate (the host-clock Time column is not a number).
  const bool has_time = format == "ati" ? !raw.derived_time.empty()
                                        : detail::find_key(raw, spec.time_column.empty() ? raw.time_key : spec.time_column) >= 0;
  if (!has_time || raw.lines.empty()) {
    StreamDescription s = describe_stream(m, spec, raw, nullptr);
    s.warnings = raw.notes;
    s.warnings.push_back(raw.lines.empty()       ? "the file has no data rows"
                         : format == "ati"        ? "no RDT sequence and RDT Sample Rate: rows and columns only"
                                                  : "no time column ('t' or a name starting with 'time'): rows and columns "
                                                    "only; a mapping names the time (`time: {column: ..., unit: ...}`)");
    return s;
  }
  const StreamData d = stream_from_table(m, spec, raw);
  StreamDescription s = describe_stream(m, spec, raw, &d);
  if (format == "csv" && spec.time_column != "t")
    s.conversions.push_back("time: column '" + spec.time_column + "' taken as s (its name starts with 'time')");
  return s;
}

/// A canonical CSV: the fit's own reader and segments.
LogDescription describe_canonical(const std::string& path) {
  const Log log = read_canonical_log(path);
  LogDescription out;
  out.fit_log = true;
  StreamDescription s;
  s.name = "log";
  s.file = path;
  s.format = "canonical";
  s.time_column = "t";
  s.rows = log.size();
  describe_timing(s, log.t, GapOptions{}.gap_factor * log.period(), GapOptions{}.min_samples);
  s.segments = log.segments.size();
  s.columns.push_back({"t", "", "s", "t"});
  for (const auto& n : log.names) s.columns.push_back({n, "", canonical_unit(n), n});
  for (const auto& n : log.ignored) s.columns.push_back({n, "", "", ""});
  s.warnings = log.warnings;
  out.samples = log.size();
  out.segments = log.segments.size();
  out.rate = s.rate;
  out.span = s.span;
  out.streams.push_back(std::move(s));
  return out;
}

/// A ULog file: one stream per topic with data; the file's notes once, at the log.
LogDescription describe_ulog(const std::string& path) {
  detail::UlogFile u = detail::read_ulog(path, {"*"});
  LogDescription out;
  std::vector<std::string> empty;
  for (auto& topic : u.topics) {
    if (topic.samples == 0) {
      empty.push_back(topic.key());
      continue;
    }
    const std::string key = topic.key();
    RawTable raw = detail::ulog_topic_table(u, std::move(topic));
    if (out.warnings.empty()) out.warnings = raw.notes;
    raw.notes.clear();
    StreamSpec spec = single_spec(path, "ulog", key);
    spec.topic = key;
    Mapping m;
    m.file = path;
    try {
      const StreamData d = stream_from_table(m, spec, raw);
      out.streams.push_back(describe_stream(m, spec, raw, &d));
    } catch (const InputError& e) {
      StreamDescription s = describe_stream(m, spec, raw, nullptr);
      s.warnings.push_back("not readable as a stream: " + format_input_error(e.file(), e.line(), e.key(), e.problem()));
      out.streams.push_back(std::move(s));
    }
  }
  if (!empty.empty()) {
    std::string list;
    for (std::size_t i = 0; i < empty.size() && i < 10; ++i) list += (i ? ", " : "") + empty[i];
    out.warnings.push_back(std::to_string(empty.size()) + " subscribed topic(s) without data messages: " + list +
                           (empty.size() > 10 ? ", ..." : ""));
  }
  return out;
}

/// The format's reader on the file.
LogDescription describe_as(const std::string& path, const std::string& format) {
  if (format == "canonical") return describe_canonical(path);
  if (format == "ulog") return describe_ulog(path);
  const RawTable raw = format == "ati"      ? detail::read_ati(path)
                       : format == "motive" ? detail::read_motive(path)
                                            : detail::read_plain(path);
  LogDescription out;
  out.streams.push_back(describe_table(path, format, std::filesystem::path(path).stem().string(), raw));
  return out;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// The text, or null when it is empty (not stated, not mapped).
nlohmann::json text_or_null(const std::string& v) { return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(v); }

nlohmann::json suggestion_json(const std::optional<MaxGapSuggestion>& g) {
  if (!g) return nullptr;
  return {{"max_gap", g->max_gap}, {"steps", g->steps}, {"shortest", g->shortest}, {"longest", g->longest}, {"next", g->next}};
}

std::string suggestion_text(const MaxGapSuggestion& g) {
  return "max_gap: " + num(g.max_gap) + " s would split only at the " + std::to_string(g.steps) + " step(s) of " +
         num(g.shortest) + " to " + num(g.longest) + " s (the next longest is " + num(g.next) + " s)";
}

}  // namespace

std::string detect_format(const std::string& path, std::string* why) {
  std::string said;
  const auto pick = [&](const char* format, std::string reason) {
    said = std::move(reason);
    if (why) *why = said;
    return std::string(format);
  };
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError(path, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
    std::array<char, 7> head{};
    f.read(head.data(), head.size());
    if (f.gcount() == 7 && std::string(head.data(), 7) == std::string("ULog\x01\x12\x35", 7))
      return pick("ulog", "the file starts with the ULog magic bytes");
  }
  const auto rows = first_rows(path);
  if (rows.empty()) throw InputError(path, 0, "", "the file is empty");
  const std::string first = rows[0].empty() ? "" : detail::lower(rows[0][0]);
  for (const char* t : {"format version", "comment", "righthanded", "lefthanded", "info"})
    if (first == t) return pick("motive", "line 1 starts with '" + rows[0][0] + "' (an OptiTrack Motive export)");
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (!rows[r].empty() && detail::lower(rows[r][0]).rfind("status", 0) == 0)
      return pick("ati", "row " + std::to_string(r + 1) + " starts with '" + rows[r][0] + "' (the ATI demo's header)");
  if (first == "timestamp") return pick("ulog2csv", "the header starts with 'timestamp' (us), as ulog2csv writes");
  const auto& h = rows[0];
  const auto has = [&](const std::string& n) { return std::find(h.begin(), h.end(), n) != h.end(); };
  if (has("t") && std::all_of(required_columns().begin(), required_columns().end(), has))
    return pick("canonical", "the header has t and every required canonical column");
  return pick("csv", "no other format's mark (ULog magic, Motive line 1, ATI 'Status' row, 'timestamp' or canonical header)");
}

LogDescription describe_file(const std::string& path, const std::string& format) {
  std::string chosen = "--format " + format;
  std::string f = format;
  if (f.empty()) {
    try {
      f = detect_format(path, &chosen);
    } catch (const InputError& e) {
      throw InputError(e.file(), e.line(), e.key(), e.problem() + " (while detecting its format; --format chooses one)");
    }
    chosen = "detected: " + chosen;
  } else if (std::find(inspect_formats().begin(), inspect_formats().end(), f) == inspect_formats().end()) {
    std::string all;
    for (const auto& n : inspect_formats()) all += (all.empty() ? "" : ", ") + n;
    throw InputError("", 0, "--format", "'" + f + "' is not a format (" + all + ")");
  }
  try {
    LogDescription d = describe_as(path, f);
    d.source = path;
    d.format = f;
    d.chosen = chosen;
    return d;
  } catch (const InputError& e) {
    throw InputError(e.file(), e.line(), e.key(), e.problem() + " (read as format " + f + ", " + chosen + ")");
  }
}

LogDescription describe_mapping(const std::string& map_path, const LogLimits& limits) {
  const Mapping m = load_mapping(map_path);
  LogDescription out;
  out.source = map_path;
  out.format = "mapping";
  out.chosen = "--map";
  out.fit_log = true;
  std::vector<RawTable> tables;
  std::vector<StreamData> data;
  for (const auto& s : m.streams) {
    tables.push_back(read_stream_table(s));
    data.push_back(stream_from_table(m, s, tables.back()));
  }
  try {
    const Log log = assemble_mapped_log(m, data, limits);
    out.samples = log.size();
    out.segments = log.segments.size();
    out.rate = log.period() > 0 ? 1 / log.period() : 0;
    out.span = log.t.empty() ? 0 : log.t.back() - log.t.front();
    if (out.segments > kSegmentsBeforeHint) out.suggestion = suggest_max_gap(data);
    for (const auto& w : log.warnings) {
      const bool from_stream = std::any_of(data.begin(), data.end(), [&](const StreamData& d) {
        return std::any_of(d.warnings.begin(), d.warnings.end(), [&](const std::string& sw) { return w == d.name + ": " + sw; });
      });
      if (!from_stream) out.warnings.push_back(w);
    }
  } catch (const InputError& e) {
    out.refusal = format_input_error(e.file(), e.line(), e.key(), e.problem());
  }
  for (std::size_t i = 0; i < m.streams.size(); ++i) out.streams.push_back(describe_stream(m, m.streams[i], tables[i], &data[i]));
  return out;
}

nlohmann::json inspect_json(const LogDescription& d) {
  nlohmann::json j;
  j["source"] = d.source;
  j["format"] = d.format;
  j["format_chosen"] = d.chosen;
  j["fit_log"] = d.fit_log;
  if (d.fit_log) {
    j["log"] = {{"samples", d.samples}, {"segments", d.segments}, {"rate", number(d.rate)}, {"span", number(d.span)},
                {"suggestion", suggestion_json(d.suggestion)},
                {"refusal", text_or_null(d.refusal)}};
  }
  j["warnings"] = d.warnings;
  j["streams"] = nlohmann::json::array();
  for (const auto& s : d.streams) {
    nlohmann::json js{{"name", s.name},
                      {"file", s.file},
                      {"format", s.format},
                      {"version", text_or_null(s.version)},
                      {"time_column", text_or_null(s.time_column)},
                      {"time_unit", s.time_unit},
                      {"rows", s.rows},
                      {"samples", s.samples},
                      {"t_first", number(s.t_first)},
                      {"t_last", number(s.t_last)},
                      {"span", s.span},
                      {"median_step", s.median_step},
                      {"rate", s.rate},
                      {"gaps",
                       {{"threshold", s.gaps.threshold},
                        {"count", s.gaps.count},
                        {"longest", s.gaps.longest},
                        {"longest_at", s.gaps.longest_at}}},
                      {"max_gap", s.max_gap},
                      {"segments", s.segments},
                      {"suggestion", suggestion_json(s.suggestion)},
                      {"conversions", s.conversions},
                      {"warnings", s.warnings}};
    js["columns"] = nlohmann::json::array();
    for (const auto& c : s.columns)
      js["columns"].push_back({{"key", c.key},
                               {"id_key", text_or_null(c.id_key)},
                               {"unit", text_or_null(c.unit)},
                               {"canonical", text_or_null(c.canonical)},
                               {"scale", c.scale},
                               {"offset", c.offset}});
    js["rigid_bodies"] = nlohmann::json::array();
    for (const auto& b : s.rigid_bodies)
      js["rigid_bodies"].push_back({{"name", b.name},
                                    {"id", b.id},
                                    {"rotation", text_or_null(b.rotation)},
                                    {"frames", b.frames},
                                    {"untracked", b.untracked},
                                    {"occluded", b.occluded},
                                    {"shared_with", b.shared_with}});
    j["streams"].push_back(std::move(js));
  }
  return j;
}

std::string inspect_text(const LogDescription& d) {
  std::ostringstream o;
  o << d.source << ": " << (d.format == "mapping" ? "mapping of " + std::to_string(d.streams.size()) + " stream(s)" : d.format)
    << " (" << d.chosen << ")\n";
  if (d.fit_log) {
    if (!d.refusal.empty()) o << "fit: refuses this log: " << d.refusal << "\n";
    else
      o << "fit: " << d.samples << " samples at " << num(d.rate) << " Hz over " << num(d.span) << " s, " << d.segments
        << " segment(s)\n";
    if (d.suggestion) o << "  suggested " << suggestion_text(*d.suggestion) << "\n";
  } else {
    o << "fit: reads this file only through a mapping (--map)\n";
  }
  for (const auto& w : d.warnings) o << "warning: " << w << "\n";
  for (const auto& s : d.streams) {
    o << "\nstream " << s.name << " (" << s.format << (s.version.empty() ? "" : " " + s.version) << ", " << s.file << ")\n";
    o << "  rows        " << s.rows << " (" << s.samples << " samples kept)\n";
    if (!s.time_column.empty() && s.samples > 0) {
      o << "  time        column '" << s.time_column << "': " << num(s.t_first) << " s to " << num(s.t_last) << " s (span "
        << num(s.span) << " s)\n";
      o << "  step        median " << num(s.median_step) << " s, rate " << num(s.rate) << " Hz\n";
      o << "  gaps        " << s.gaps.count << " step(s) > 3 median steps (" << num(s.gaps.threshold) << " s)";
      if (s.gaps.longest > 0)
        o << "; longest step " << num(s.gaps.longest) << " s at t = " << num(s.gaps.longest_at) << " s ("
          << num(s.gaps.longest_at - s.t_first) << " s after the first sample)";
      o << "\n  segments    " << s.segments << " (split where a step > max_gap " << num(s.max_gap) << " s)\n";
      if (s.suggestion) o << "  suggested   " << suggestion_text(*s.suggestion) << "\n";
    }
    if (!s.conversions.empty()) {
      o << "  conversions\n";
      for (const auto& c : s.conversions) o << "    " << c << "\n";
    }
    if (!s.rigid_bodies.empty()) {
      o << "  rigid bodies (" << s.rigid_bodies.size() << ")\n";
      for (const auto& b : s.rigid_bodies) {
        o << "    '" << b.name << "' ID " << b.id << ": " << (b.rotation.empty() ? "positions only" : b.rotation) << ", "
          << (b.frames - b.untracked - b.occluded) << " of " << b.frames << " frames tracked";
        if (b.untracked) o << ", " << b.untracked << " untracked (exact zeros)";
        if (b.occluded) o << ", " << b.occluded << " occluded (blank)";
        for (const auto& id : b.shared_with) o << "; name shared with ID " << id;
        o << "\n";
      }
    }
    o << "  columns (" << s.columns.size() << ")\n";
    for (const auto& c : s.columns) {
      o << "    " << c.key;
      if (!c.id_key.empty()) o << " | " << c.id_key;
      if (!c.unit.empty()) o << " [" << c.unit << "]";
      if (!c.canonical.empty()) {
        o << " -> " << c.canonical;
        if (c.scale != 1 || c.offset != 0) o << " = " << num(c.scale) << " x value + " << num(c.offset);
        if (c.canonical != "attitude") o << " [" << canonical_unit(c.canonical) << "]";
      }
      o << "\n";
    }
    for (const auto& w : s.warnings) o << "  warning: " << w << "\n";
  }
  return o.str();
}

}  // namespace wallpush::logs
