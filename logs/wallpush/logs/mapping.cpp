// wallpush/logs/mapping.cpp: load_mapping, strict (unknown keys and bad values named with their
// line): the mapping's own keys, then each stream's file, format, clock, columns and attitude.
#include "wallpush/logs/mapping.hpp"

#include <filesystem>
#include <limits>

#include "wallpush/logs/log.hpp"
#include "wallpush/logs/yaml_vector.hpp"
#include "wallpush/yaml_reader.hpp"

namespace wallpush::logs {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double time_unit(const MapReader& r, const std::string& key, const std::string& unit) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  if (unit == "us") return 1e-6;
  if (unit == "ns") return 1e-9;
  r.fail(key, "unit must be s, ms, us or ns, not '" + unit + "'");
}

/// The stream's format, its ULog topic and the time column and unit its format implies.
void read_format(const MapReader& sr, StreamSpec& s) {
  s.format = sr.choice("format", "csv", {"csv", "ulog2csv", "ulog", "ati", "motive"});
  if (sr.has("topic") && s.format != "ulog") sr.fail("topic", "is for `format: ulog` streams (the topic of a .ulg file)");
  if (s.format == "ulog") {
    s.topic = sr.string("topic", "");
    if (s.topic.empty()) sr.fail("topic", "a `format: ulog` stream needs `topic: <topic>_<multi_id>` (e.g. vehicle_attitude_0)");
  } else sr.node("topic");
  if (s.format == "ulog2csv" || s.format == "ulog") {
    s.time_column = "timestamp";
    s.time_unit = 1e-6;
  } else if (s.format == "ati") {
    s.time_column = "sequence";
  } else if (s.format == "motive") {
    s.time_column = "";  // the export's: "Time (Seconds)" or "Time"
  }
}

/// `time` (a column, or {column, unit}), `clock_offset` (s, or `estimate`) and `max_offset` (s).
void read_clock(const MapReader& sr, StreamSpec& s) {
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
}

/// `columns`: canonical name -> the file's column, or {column, scale, offset}.
void read_columns(const MapReader& sr, const YamlOrigin& origin, StreamSpec& s) {
  if (!sr.has("columns")) {
    sr.node("columns");
    return;
  }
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
}

/// `quaternion`: the columns w, x, y, z, their frame and the wall's yaw.
void read_quaternion(const MapReader& sr, StreamSpec& s) {
  if (!sr.has("quaternion")) {
    sr.node("quaternion");
    return;
  }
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
}

/// `rigid_body` of a Motive stream: a name or an ID, or {name or id, wall_yaw, contact_point}.
void read_rigid_body(const MapReader& sr, StreamSpec& s) {
  if (!sr.has("rigid_body")) {
    sr.node("rigid_body");
    return;
  }
  RigidBodyMap b;
  b.line = yaml_line(sr.node("rigid_body"));
  if (s.format != "motive") sr.fail("rigid_body", "is for `format: motive` streams (use `quaternion` for others)");
  if (s.quaternion) sr.fail("rigid_body", "give either `quaternion` or `rigid_body`, not both");
  if (sr.node("rigid_body").IsScalar()) {
    b.name = b.id = sr.string("rigid_body", "");
  } else {
    const MapReader br = sr.map("rigid_body");
    b.name = br.string("name", "");
    b.id = br.string("id", "");
    if (b.name.empty() == b.id.empty()) br.fail("name", "needs either `name` or `id` of the rigid body");
    b.wall_yaw = br.number("wall_yaw", 0, -10, 10);
    b.contact_point = optional_vector3(br, "contact_point", "needs the three coordinates [X, Y, Z] of the contact point, m, in Motive's frame");
    br.finish();
  }
  if (b.name.empty() && b.id.empty()) sr.fail("rigid_body", "needs the name or ID of a rigid body");
  s.rigid_body = b;
}

/// One entry of `streams:` (its files relative to the mapping's folder `base`).
StreamSpec read_stream_spec(const YAML::Node& key, const YAML::Node& value, const YamlOrigin& origin, const fs::path& base) {
  StreamSpec s;
  s.name = key.Scalar();
  s.line = yaml_line(key);
  const MapReader sr(value, origin, "streams." + s.name);
  const std::string file = sr.string("file", "");
  if (file.empty()) sr.fail("file", "each stream needs `file`");
  s.file = (fs::path(file).is_relative() ? base / file : fs::path(file)).string();
  read_format(sr, s);
  read_clock(sr, s);
  read_columns(sr, origin, s);
  read_quaternion(sr, s);
  read_rigid_body(sr, s);
  sr.finish();
  if (s.columns.empty() && !s.quaternion && !s.rigid_body) sr.fail("columns", "the stream maps no column");
  return s;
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
  for (const auto& kv : streams) m.streams.push_back(read_stream_spec(kv.first, kv.second, origin, base));
  r.finish();
  return m;
}

}  // namespace wallpush::logs
