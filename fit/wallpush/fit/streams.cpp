// wallpush/fit/streams.cpp: instrument formats, mapping, clock offsets and resampling.
#include "wallpush/fit/streams.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "wallpush/error.hpp"
#include "wallpush/fit/csv_reader.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::fit {

namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Longest common time base or correlation grid, samples (8 GB a column): beyond it the size
/// no longer fits an integer or memory, so the mapping is refused with the count.
constexpr double kMaxSamples = 1e9;

std::string lower(std::string_view s) {
  std::string o(s);
  for (auto& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

/// A file's columns by key, as read (before mapping). Cells that are empty are NaN.
struct RawTable {
  std::vector<std::string> keys;
  std::vector<std::vector<double>> cols;
  std::vector<int> lines;           ///< file line of each row
  std::vector<std::string> notes;   ///< format-specific remarks (lost packets, faults)
  std::string time_key;             ///< default time column of the format
  double time_unit = 1.0;           ///< default unit of that column, s
  std::vector<double> derived_time; ///< a time the format computes itself (ATI sequence / rate)
  std::vector<std::pair<int, std::string>> bad;  ///< per column: first cell that is not a number

  /// Throws for a column used by the mapping that holds a cell that is not a number.
  void check_numeric(std::size_t col, const std::string& file) const {
    if (col < bad.size() && bad[col].first > 0)
      throw InputError(file, bad[col].first, keys[col], "'" + bad[col].second + "' is not a number");
  }

  /// One (maybe empty) column per key, also when the file has no data rows (a header-only
  /// export): the format readers index cols by key.
  void size_columns() {
    cols.resize(keys.size());
    bad.resize(keys.size(), {0, ""});
  }

  int index(const std::string& key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return static_cast<int>(i);
    return -1;
  }
  std::string key_list() const {
    std::string s;
    for (std::size_t i = 0; i < keys.size() && i < 40; ++i) s += (i ? ", " : "") + keys[i];
    if (keys.size() > 40) s += ", ...";
    return s;
  }
};

/// Appends a data row (cells from `first_cell` on); cells that are not numbers are noted.
void add_row(RawTable& t, std::span<const std::string_view> cells, int line, const std::string& file,
             std::size_t first_cell = 0) {
  t.size_columns();
  // Short rows (trailing empty cells dropped by some exporters) are padded with NaN.
  if (cells.size() > first_cell + t.keys.size()) {
    throw InputError(file, line, "", "row has " + std::to_string(cells.size()) + " cells, the header has " +
                                         std::to_string(first_cell + t.keys.size()));
  }
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    double v = kNaN;
    if (first_cell + i < cells.size() && !parse_cell(cells[first_cell + i], &v)) {
      // Hexadecimal status words ("0x00000000", at most 64 bits) are numbers too.
      const std::string_view c = trim_cell(cells[first_cell + i]);
      std::uint64_t word = 0;
      const auto hex = c.size() > 2 && c[0] == '0' && (c[1] == 'x' || c[1] == 'X')
                           ? std::from_chars(c.data() + 2, c.data() + c.size(), word, 16)
                           : std::from_chars_result{c.data(), std::errc::invalid_argument};
      if (hex.ec == std::errc() && hex.ptr == c.data() + c.size()) {
        v = static_cast<double>(word);
      } else {
        v = kNaN;  // an error only if the mapping uses this column (check_numeric)
        if (t.bad[i].first == 0) t.bad[i] = {line, std::string(c)};
      }
    }
    t.cols[i].push_back(v);
  }
  t.lines.push_back(line);
}

RawTable read_plain(const std::string& file) {
  RawTable t;
  bool header = false;
  read_csv_records(file, [&](std::span<const std::string_view> cells, int line) {
    if (!header) {
      for (auto c : cells) t.keys.emplace_back(trim_cell(c));
      header = true;
      return true;
    }
    add_row(t, cells, line, file);
    return true;
  });
  if (!header) throw InputError(file, 0, "", "the file is empty (no header row)");
  t.size_columns();
  return t;
}

/// ATI demo software: metadata rows "Key,Value" (or "Key: Value"), then the header row that
/// starts with "Status", then data. Forces and torques are in counts.
RawTable read_ati(const std::string& file) {
  RawTable t;
  std::map<std::string, double> meta;
  bool header = false;
  read_csv_records(file, [&](std::span<const std::string_view> cells, int line) {
    if (!header) {
      const std::string first = lower(trim_cell(cells.empty() ? std::string_view() : cells[0]));
      if (first.rfind("status", 0) == 0) {
        for (auto c : cells) t.keys.emplace_back(trim_cell(c));
        header = true;
        return true;
      }
      // Metadata: the key in the first cell (maybe "Key: value"), the value in the next.
      std::string key = first, value;
      if (const auto colon = key.find(':'); colon != std::string::npos) {
        value = key.substr(colon + 1);
        key = key.substr(0, colon);
      }
      if (cells.size() > 1 && value.find_first_not_of(' ') == std::string::npos) value = std::string(trim_cell(cells[1]));
      double v = 0;
      if (parse_cell(value, &v) && std::isfinite(v)) meta[key] = v;
      (void)line;
      return true;
    }
    add_row(t, cells, line, file);
    return true;
  });
  if (!header) throw InputError(file, 0, "Status (hex)", "no ATI header row (a row starting with 'Status') was found");
  t.size_columns();
  const auto find_meta = [&](const std::string& needle) -> std::optional<double> {
    for (const auto& [k, v] : meta)
      if (k.find(needle) != std::string::npos) return v;
    return std::nullopt;
  };
  const double cpf = find_meta("counts per unit force").value_or(1.0);
  const double cpt = find_meta("counts per unit torque").value_or(1.0);
  const auto rate = find_meta("sample rate");
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    const std::string& k = t.keys[i];
    const double d = (k == "Fx" || k == "Fy" || k == "Fz") ? cpf : (k == "Tx" || k == "Ty" || k == "Tz") ? cpt : 1.0;
    if (d != 1.0)
      for (double& v : t.cols[i]) v /= d;
  }
  const int seq = t.index("RDT Sequence");
  if (seq >= 0 && !t.lines.empty()) {
    const auto& s = t.cols[static_cast<std::size_t>(seq)];
    double lost = 0;  // a double: sequence cells can be any number
    for (std::size_t r = 1; r < s.size(); ++r)
      if (s[r] > s[r - 1] + 1) lost += s[r] - s[r - 1] - 1;
    if (lost > 0) t.notes.push_back(num(lost) + " lost packet(s) (gaps in RDT Sequence)");
  }
  // Status non-zero: a fault; drop those rows (they become dropouts). A status that is not a
  // number is an error (it would otherwise count as a fault).
  const int st = t.index("Status (hex)") >= 0 ? t.index("Status (hex)") : 0;
  std::size_t faults = 0;
  if (!t.cols.empty()) {
    t.check_numeric(static_cast<std::size_t>(st), file);
    std::vector<std::size_t> keep;
    for (std::size_t r = 0; r < t.lines.size(); ++r)
      if (t.cols[static_cast<std::size_t>(st)][r] == 0) keep.push_back(r);
      else ++faults;
    if (faults) {
      for (auto& c : t.cols) {
        std::vector<double> n;
        n.reserve(keep.size());
        for (auto r : keep) n.push_back(c[r]);
        c = std::move(n);
      }
      std::vector<int> nl;
      for (auto r : keep) nl.push_back(t.lines[r]);
      t.lines = std::move(nl);
      t.notes.push_back(std::to_string(faults) + " sample(s) with a non-zero status (sensor fault) left out");
    }
  }
  if (seq >= 0 && !t.lines.empty()) {
    const auto& s = t.cols[static_cast<std::size_t>(seq)];
    if (rate && *rate > 0) {
      t.derived_time.resize(s.size());
      for (std::size_t r = 0; r < s.size(); ++r) t.derived_time[r] = s[r] / *rate;
      t.time_key = "sequence";
    }
  }
  if (t.time_key.empty()) t.time_key = "Time";
  return t;
}

/// OptiTrack Motive: line 1 key/value pairs, line 2 empty, then Type, Name, ID, quantity and
/// component rows; data rows "frame, time, values...".
RawTable read_motive(const std::string& file) {
  RawTable t;
  std::vector<std::vector<std::string>> head;
  double length_scale = 1.0;
  bool in_data = false;
  read_csv_records(file, [&](std::span<const std::string_view> cells, int line) {
    if (!in_data) {
      std::vector<std::string> row;
      for (auto c : cells) row.emplace_back(trim_cell(c));
      if (head.empty()) {
        for (std::size_t i = 0; i + 1 < row.size(); i += 2)
          if (lower(row[i]) == "length units") {
            const std::string u = lower(row[i + 1]);
            length_scale = u.rfind("milli", 0) == 0 ? 1e-3 : u.rfind("centi", 0) == 0 ? 1e-2 : 1.0;
          }
        head.push_back(row);
        return true;
      }
      if (!row.empty() && row[0] == "Frame") {
        // The component row: build keys from the rows above it.
        const auto cell = [&](const char* label, std::size_t col) -> std::string {
          for (const auto& h : head)
            if (!h.empty() && h[0].empty() && h.size() > 1 && h[1] == label && col < h.size()) return h[col];
          return "";
        };
        const auto quantity = [&](std::size_t col) -> std::string {
          for (const auto& h : head)
            if (h.size() > 2 && h[0].empty() && h[1].empty() && col < h.size()) return h[col];
          return "";
        };
        for (std::size_t c = 1; c < row.size(); ++c) {
          if (c == 1) {
            t.keys.push_back(row[1]);  // "Time (Seconds)"
            continue;
          }
          const std::string type = cell("Type", c), name = cell("Name", c), q = quantity(c);
          t.keys.push_back(type + "/" + name + "/" + q + "/" + row[c]);
        }
        in_data = true;
        return true;
      }
      head.push_back(row);
      return true;
    }
    add_row(t, cells, line, file, 1);
    return true;
  });
  if (!in_data) throw InputError(file, 0, "Frame", "no Motive component row (starting with 'Frame') was found");
  t.size_columns();
  for (std::size_t i = 0; i < t.keys.size(); ++i)
    if (t.keys[i].find("/Position/") != std::string::npos && length_scale != 1.0)
      for (double& v : t.cols[i]) v *= length_scale;
  t.time_key = "Time (Seconds)";
  return t;
}

/// Looks a mapped column up; Motive keys may leave out the type ("Box/Rotation/X") when that
/// is unambiguous.
int find_key(const RawTable& t, const std::string& key) {
  if (int i = t.index(key); i >= 0) return i;
  int found = -1;
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    const std::string& k = t.keys[i];
    const auto slash = k.find('/');
    if (slash != std::string::npos && k.substr(slash + 1) == key) {
      if (found >= 0) return -2;  // ambiguous
      found = static_cast<int>(i);
    }
  }
  return found;
}

double time_unit(const MapReader& r, const std::string& key, const std::string& unit) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  if (unit == "us") return 1e-6;
  if (unit == "ns") return 1e-9;
  r.fail(key, "unit must be s, ms, us or ns, not '" + unit + "'");
}

/// Euler angles (ZYX: yaw psi, pitch theta, roll phi) of a body in W from a quaternion in the
/// given frame convention.
void quaternion_to_euler(const QuaternionMap& q, double w, double x, double y, double z, double* roll,
                         double* pitch, double* yaw) {
  // Divided by the largest component first: the squared norm of 1e200 (or 1e-200) components
  // overflows (underflows) and normalized() would return them unchanged.
  const double m = std::max({std::abs(w), std::abs(x), std::abs(y), std::abs(z)});
  Eigen::Matrix3d R = Eigen::Quaterniond(w / m, x / m, y / m, z / m).normalized().toRotationMatrix();
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  if (q.frame == "frd") A = Eigen::Vector3d(1, -1, -1).asDiagonal();  // NED/FRD -> x, -y, -z
  else if (q.frame == "motive") A << 1, 0, 0, 0, 0, -1, 0, 1, 0;      // x = X, y = -Z, z = Y (up)
  R = A * R * A.transpose();
  *yaw = std::atan2(R(1, 0), R(0, 0)) - q.wall_yaw;
  *yaw = std::remainder(*yaw, 2 * std::numbers::pi);
  *pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  *roll = std::atan2(R(2, 1), R(2, 2));
}

}  // namespace

Mapping load_mapping(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  const YamlOrigin origin{path, {}};
  const MapReader r(root, origin, "");
  Mapping m;
  m.file = path;
  m.rate = r.number("rate", 0, 0, 1e6);
  m.max_gap = r.number("max_gap", 0, 0, kInf);
  m.min_segment = r.number("min_segment", m.min_segment, 0, kInf);
  const YAML::Node streams = r.node("streams");
  if (!streams.IsDefined() || !streams.IsMap() || streams.size() == 0) r.fail("streams", "must be a map of stream name -> {file, time, columns}");
  const fs::path base = fs::path(path).parent_path();
  for (const auto& kv : streams) {
    StreamSpec s;
    s.name = kv.first.Scalar();
    s.line = yaml_line(kv.first);
    const MapReader sr(kv.second, origin, "streams." + s.name);
    const std::string file = sr.string("file", "");
    if (file.empty()) sr.fail("file", "each stream needs `file`");
    s.file = (fs::path(file).is_relative() ? base / file : fs::path(file)).string();
    s.format = sr.choice("format", "csv", {"csv", "ulog2csv", "ati", "motive"});
    if (s.format == "ulog2csv") {
      s.time_column = "timestamp";
      s.time_unit = 1e-6;
    } else if (s.format == "ati") {
      s.time_column = "sequence";
    } else if (s.format == "motive") {
      s.time_column = "Time (Seconds)";
    }
    if (sr.has("time")) {
      const YAML::Node tn = sr.node("time");
      if (tn.IsScalar()) s.time_column = tn.Scalar();
      else {
        const MapReader tr = sr.map("time");
        s.time_column = tr.string("column", s.time_column);
        if (tr.has("unit")) s.time_unit = time_unit(tr, "unit", tr.string("unit", "s"));
        tr.finish();
      }
    } else sr.node("time");
    if (sr.has("clock_offset")) {
      const YAML::Node o = sr.node("clock_offset");
      if (o.IsScalar() && o.Scalar() == "estimate") s.estimate_offset = true;
      else s.clock_offset = sr.number("clock_offset", 0, -kInf, kInf);
    } else sr.node("clock_offset");
    s.max_offset = sr.positive("max_offset", s.max_offset);
    if (sr.has("columns")) {
      const YAML::Node cols = sr.node("columns");
      if (!cols.IsMap()) sr.fail("columns", "must be a map of canonical name -> column or {column, scale, offset}");
      for (const auto& c : cols) {
        ColumnMap cm;
        cm.canonical = c.first.Scalar();
        cm.line = yaml_line(c.first);
        if (!is_canonical(cm.canonical) || cm.canonical == "t")
          sr.fail_at(c.first, "columns." + cm.canonical, "'" + cm.canonical + "' is not a canonical column name");
        if (c.second.IsScalar()) cm.column = c.second.Scalar();
        else {
          const MapReader cr(c.second, origin, "streams." + s.name + ".columns." + cm.canonical);
          cm.column = cr.string("column", "");
          if (cm.column.empty()) cr.fail("column", "needs the name of the column in the file");
          cm.scale = cr.number("scale", 1.0, -kInf, kInf);
          cm.offset = cr.number("offset", 0.0, -kInf, kInf);
          cr.finish();
        }
        s.columns.push_back(cm);
      }
    } else sr.node("columns");
    if (sr.has("quaternion")) {
      const MapReader q = sr.map("quaternion");
      QuaternionMap qm;
      qm.w = q.string("w", "");
      qm.x = q.string("x", "");
      qm.y = q.string("y", "");
      qm.z = q.string("z", "");
      for (auto* c : {&qm.w, &qm.x, &qm.y, &qm.z})
        if (c->empty()) q.fail("w", "needs the four columns w, x, y, z");
      qm.frame = q.choice("frame", qm.frame, {"flu", "frd", "motive"});
      qm.wall_yaw = q.number("wall_yaw", 0, -10, 10);
      qm.line = q.line();
      q.finish();
      s.quaternion = qm;
    } else sr.node("quaternion");
    sr.finish();
    if (s.columns.empty() && !s.quaternion) sr.fail("columns", "the stream maps no column");
    m.streams.push_back(std::move(s));
  }
  r.finish();
  return m;
}

StreamData read_stream(const Mapping& m, const StreamSpec& s) {
  RawTable raw = s.format == "ati" ? read_ati(s.file) : s.format == "motive" ? read_motive(s.file) : read_plain(s.file);
  StreamData d;
  d.name = s.name;
  d.file = s.file;
  d.warnings = raw.notes;
  const auto missing = [&](const std::string& col, const std::string& key, int line) {
    throw InputError(m.file, line, "streams." + s.name + "." + key,
                     "column '" + col + "' is not in " + s.file + " (it has: " + raw.key_list() + ")");
  };
  const auto column = [&](const std::string& col, const std::string& key, int line) -> const std::vector<double>& {
    const int i = find_key(raw, col);
    if (i == -2) throw InputError(m.file, line, "streams." + s.name + "." + key, "column '" + col + "' is ambiguous in " + s.file + ": prefix its type");
    if (i < 0) missing(col, key, line);
    raw.check_numeric(static_cast<std::size_t>(i), s.file);
    return raw.cols[static_cast<std::size_t>(i)];
  };
  const std::size_t n = raw.lines.size();
  if (n == 0) throw InputError(s.file, 0, "", "the file has no data rows");
  // Time.
  std::vector<double> t;
  if (s.format == "ati" && s.time_column == "sequence") {
    if (raw.derived_time.empty())
      throw InputError(s.file, 0, "RDT Sequence", "time from the sequence needs an RDT sample rate in the metadata rows");
    t = raw.derived_time;
  } else {
    t = column(s.time_column, "time", s.line);
    for (double& v : t) v *= s.time_unit;
  }
  // Mapped columns.
  std::vector<const std::vector<double>*> src;
  for (const auto& c : s.columns) {
    src.push_back(&column(c.column, "columns." + c.canonical, c.line));
    d.names.push_back(c.canonical);
  }
  std::vector<const std::vector<double>*> quat;
  if (s.quaternion) {
    for (const auto* k : {&s.quaternion->w, &s.quaternion->x, &s.quaternion->y, &s.quaternion->z})
      quat.push_back(&column(*k, "quaternion", s.quaternion->line));
    for (const char* k : {"roll", "pitch", "contact_yaw"}) d.names.emplace_back(k);
  }
  d.values.resize(d.names.size());
  const bool blanks_are_dropouts = s.format == "motive";
  std::size_t dropouts = 0;
  for (std::size_t r = 0; r < n; ++r) {
    const int line = raw.lines[r];
    if (!std::isfinite(t[r])) throw InputError(s.file, line, s.time_column, "time is NaN or empty");
    bool ok = true;
    for (std::size_t c = 0; c < src.size() && ok; ++c) ok = std::isfinite((*src[c])[r]);
    for (std::size_t c = 0; c < quat.size() && ok; ++c) ok = std::isfinite((*quat[c])[r]);
    if (!ok) {
      if (blanks_are_dropouts) {
        ++dropouts;
        continue;
      }
      for (std::size_t c = 0; c < src.size(); ++c)
        if (!std::isfinite((*src[c])[r])) throw InputError(s.file, line, s.columns[c].column, "NaN, infinite or empty value");
      throw InputError(s.file, line, s.quaternion->w, "NaN, infinite or empty quaternion value");
    }
    if (!d.t.empty() && !(t[r] + s.clock_offset > d.t.back()))
      throw InputError(s.file, line, s.time_column, "time does not increase: " + num(t[r]) + " after " +
                                                        num(d.t.back() - s.clock_offset));
    // Finite cells can still overflow once shifted or scaled (1e308 * 10): never an infinity in
    // the stream (the resampling would drop those rows without a word).
    if (!std::isfinite(t[r] + s.clock_offset))
      throw InputError(s.file, line, s.time_column, "time " + num(t[r]) + " s + clock_offset overflows");
    d.t.push_back(t[r] + s.clock_offset);
    for (std::size_t c = 0; c < src.size(); ++c) {
      const double v = s.columns[c].scale * (*src[c])[r] + s.columns[c].offset;
      if (!std::isfinite(v))
        throw InputError(s.file, line, s.columns[c].column,
                         "scale * " + num((*src[c])[r]) + " + offset overflows (column mapped to " + s.columns[c].canonical + ")");
      d.values[c].push_back(v);
    }
    if (s.quaternion) {
      const double qmax = std::max({std::abs((*quat[0])[r]), std::abs((*quat[1])[r]), std::abs((*quat[2])[r]),
                                    std::abs((*quat[3])[r])});
      if (!(qmax > 0)) throw InputError(s.file, line, s.quaternion->w, "the quaternion is zero (no attitude)");
      double roll, pitch, yaw;
      quaternion_to_euler(*s.quaternion, (*quat[0])[r], (*quat[1])[r], (*quat[2])[r], (*quat[3])[r], &roll, &pitch, &yaw);
      const std::size_t b = src.size();
      d.values[b].push_back(roll);
      d.values[b + 1].push_back(pitch);
      d.values[b + 2].push_back(yaw);
    }
  }
  if (dropouts) d.warnings.push_back(std::to_string(dropouts) + " occluded sample(s) (blank cells)");
  if (d.t.size() < 2) throw InputError(s.file, 0, "", "fewer than two usable samples");
  for (const auto& k : raw.keys) {
    bool used = k == s.time_column;
    for (const auto& c : s.columns) used = used || c.column == k || k.ends_with("/" + c.column);
    if (!used) d.ignored.push_back(s.name + ":" + k);
  }
  const double dt = median_step(d.t);
  d.max_gap = m.max_gap > 0 ? m.max_gap : 3.0 * dt;
  return d;
}

double interpolate(const std::vector<double>& t, const std::vector<double>& v, double x, double max_gap,
                   std::size_t* hint, bool hold) {
  if (t.empty() || x < t.front() || x > t.back()) return kNaN;
  std::size_t i = hint ? *hint : 0;
  if (i >= t.size() || t[i] > x) i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
  while (i + 1 < t.size() && t[i + 1] <= x) ++i;
  if (hint) *hint = i;
  if (i + 1 >= t.size()) return t[i] == x ? v[i] : kNaN;
  const double h = t[i + 1] - t[i];
  if (h > max_gap) return kNaN;
  if (hold) return v[i];
  const double a = (x - t[i]) / h;
  return v[i] + a * (v[i + 1] - v[i]);
}

bool is_command(std::string_view canonical) {
  return canonical == "thrust" || canonical.starts_with("torque_") || canonical.starts_with("setpoint_");
}

namespace {

/// Mean-removed samples of (t, v) on the grid t0 + k step; NaN where not covered.
std::vector<double> on_grid(const std::vector<double>& t, const std::vector<double>& v, double t0, double step,
                            std::size_t n, double shift, bool hold) {
  std::vector<double> g(n);
  std::size_t hint = 0;
  const double gap = 3.0 * std::max(median_step(t), step);
  for (std::size_t k = 0; k < n; ++k) g[k] = interpolate(t, v, t0 + static_cast<double>(k) * step - shift, gap, &hint, hold);
  return g;
}

/// Normalised correlation of a and b shifted by `lag` samples (b[k - lag] against a[k]).
double correlation(const std::vector<double>& a, const std::vector<double>& b, long lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  long n = 0;
  for (long k = 0; k < static_cast<long>(a.size()); ++k) {
    const long j = k - lag;
    if (j < 0 || j >= static_cast<long>(b.size())) continue;
    const double x = a[static_cast<std::size_t>(k)], y = b[static_cast<std::size_t>(j)];
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
    ++n;
  }
  if (n < 10) return -kInf;
  const double dn = static_cast<double>(n);
  const double cov = sab - sa * sb / dn, va = saa - sa * sa / dn, vb = sbb - sb * sb / dn;
  return va > 0 && vb > 0 ? cov / std::sqrt(va * vb) : -kInf;
}

}  // namespace

double estimate_clock_offset(const std::vector<double>& t_ref, const std::vector<double>& ref,
                             const std::vector<double>& t_sig, const std::vector<double>& sig, double max_offset,
                             double step) {
  const double t0 = t_ref.front(), t1 = t_ref.back();
  // Beyond both spans no lag leaves samples to correlate; a larger max_offset only grew the lag
  // grid without bound (and its size overflowed the integer cast).
  max_offset = std::min(max_offset, (t1 - t0) + (t_sig.back() - t_sig.front()));
  // Coarse search on a grid of ~max_offset/100, then fine around the best lag.
  const double coarse = std::max(step, max_offset / 100.0);
  double best = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const double h = pass == 0 ? coarse : step;
    const double centre = best, half = pass == 0 ? max_offset : 2 * coarse;
    const auto n = static_cast<std::size_t>((t1 - t0) / h) + 1;
    const std::vector<double> a = on_grid(t_ref, ref, t0, h, n, 0.0, true);  // the thrust model: a hold
    const std::vector<double> b = on_grid(t_sig, sig, t0, h, n, centre, false);  // b[k] = sig(t0 + k h - centre)
    const long L = static_cast<long>(std::ceil(half / h));
    std::vector<double> c(static_cast<std::size_t>(2 * L + 1));
    long arg = 0;
    for (long l = -L; l <= L; ++l) {
      c[static_cast<std::size_t>(l + L)] = correlation(a, b, l);
      if (c[static_cast<std::size_t>(l + L)] > c[static_cast<std::size_t>(arg + L)]) arg = l;
    }
    double frac = 0;
    if (arg > -L && arg < L) {  // parabolic refinement
      const double ym = c[static_cast<std::size_t>(arg + L - 1)], y0 = c[static_cast<std::size_t>(arg + L)],
                   yp = c[static_cast<std::size_t>(arg + L + 1)];
      const double den = ym - 2 * y0 + yp;
      if (den < 0) frac = 0.5 * (ym - yp) / den;
    }
    // b shifted by lag l: a[k] ~ sig(t0 + (k - l) h - centre): the signal's time + (l h + centre) = ref time.
    best = centre + (static_cast<double>(arg) + (pass == 1 ? frac : 0.0)) * h;
  }
  return best;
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
  Log log;
  log.source = m.file;
  // Estimated offsets: force_normal of the stream against eq. 5's T sin(theta) cos(phi) from the others.
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (!m.streams[i].estimate_offset) continue;
    const auto& s = m.streams[i];
    const auto own = std::find(data[i].names.begin(), data[i].names.end(), "force_normal");
    if (own == data[i].names.end())
      throw InputError(m.file, s.line, "streams." + s.name + ".clock_offset",
                       "an estimated offset needs the stream to carry force_normal");
    const auto get = [&](const char* name) -> const StreamData* {
      for (std::size_t j = 0; j < data.size(); ++j)
        if (j != i && !m.streams[j].estimate_offset &&
            std::find(data[j].names.begin(), data[j].names.end(), name) != data[j].names.end())
          return &data[j];
      return nullptr;
    };
    const StreamData *st = get("thrust"), *sp = get("pitch"), *sr = get("roll");
    if (!st || !sp || !sr)
      throw InputError(m.file, s.line, "streams." + s.name + ".clock_offset",
                       "an estimated offset needs thrust, pitch and roll in other streams with known offsets");
    const auto col = [](const StreamData& d, const char* name) -> const std::vector<double>& {
      return d.values[static_cast<std::size_t>(std::find(d.names.begin(), d.names.end(), name) - d.names.begin())];
    };
    // Model on the thrust stream's samples.
    std::vector<double> model(st->t.size());
    std::size_t hp = 0, hr = 0;
    for (std::size_t k = 0; k < st->t.size(); ++k) {
      const double th = interpolate(sp->t, col(*sp, "pitch"), st->t[k], sp->max_gap, &hp);
      const double ph = interpolate(sr->t, col(*sr, "roll"), st->t[k], sr->max_gap, &hr);
      model[k] = col(*st, "thrust")[k] * std::sin(th) * std::cos(ph);
    }
    const double step = std::min(median_step(data[i].t), median_step(st->t));
    if (!((st->t.back() - st->t.front()) / step <= kMaxSamples))
      throw InputError(m.file, s.line, "streams." + s.name + ".clock_offset",
                       "the estimate would correlate " + num((st->t.back() - st->t.front()) / step) +
                           " samples (more than " + num(kMaxSamples) + "): the streams' steps are too fine for their span");
    const double off = estimate_clock_offset(st->t, model, data[i].t, col(data[i], "force_normal"), s.max_offset, step);
    for (double& v : data[i].t) v += off;
    log.warnings.push_back("clock offset of stream '" + s.name + "' estimated by cross-correlation: " + num(off) + " s");
  }
  // Common time base over the overlap.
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
  const auto n = static_cast<std::size_t>(samples);
  // Columns: each canonical name from the first stream that has it.
  struct Source {
    const StreamData* d;
    std::size_t col;
  };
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
  std::vector<std::size_t> hints(sources.size(), 0);
  std::vector<double> row(sources.size());
  for (auto& v : log.values) v.reserve(n);
  log.t.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = t0 + static_cast<double>(k) * h;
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
  // Clamped before the cast: min_segment may be any finite number of seconds.
  const auto min_samples = static_cast<std::size_t>(std::clamp(m.min_segment / h, 10.0, kMaxSamples + 1));
  log.segments = split_at_gaps(log.t, 1.5 * h, min_samples, &log.warnings);
  if (log.segments.empty()) throw InputError(m.file, 0, "streams", "no gap-free segment of at least " + num(m.min_segment) + " s");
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

}  // namespace wallpush::fit
