// wallpush/logs/formats/motive.cpp: the Motive reader: line 1's key/value pairs, the header rows
// (labelled or not), keys by name and by ID, rigid bodies, length units and Euler degrees to SI.
#include "wallpush/logs/formats/motive.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <span>
#include <string_view>
#include <vector>

#include "wallpush/logs/csv_reader.hpp"

namespace wallpush::logs::detail {

namespace {

/// First cells of the legacy row-typed export (format 1.1 and earlier).
bool legacy_row_type(const std::string& first) {
  for (const char* t : {"comment", "righthanded", "lefthanded", "info", "frame", "rigidbody", "marker"})
    if (first == t) return true;
  return false;
}

/// A header row between line 1 and the component row, with its line.
struct HeadRow {
  std::vector<std::string> cells;
  int line = 0;
  std::string cell(std::size_t c) const { return c < cells.size() ? cells[c] : ""; }
};

/// Which header row holds the types, names, IDs and quantities: by their labels in column 2
/// (",Type,...", 1.23 and later) or, without labels (1.21, 1.22), by position: Type, Name, ID,
/// then the quantity row last.
struct HeadRoles {
  const HeadRow *type = nullptr, *name = nullptr, *id = nullptr, *quantity = nullptr;
};

HeadRoles head_roles(const std::vector<HeadRow>& head, const std::string& file, int frame_line) {
  HeadRoles r;
  std::vector<const HeadRow*> unlabelled;
  for (const auto& h : head) {
    const std::string label = h.cell(0).empty() ? lower(h.cell(1)) : "";
    if (label == "type") r.type = &h;
    else if (label == "name") r.name = &h;
    else if (label == "id") r.id = &h;
    else if (label == "parent") continue;  // Motive 3.x: the parent of a skeleton segment
    else if (h.cell(0).empty() && h.cell(1).empty()) unlabelled.push_back(&h);
    else
      throw InputError(file, h.line, h.cell(0).empty() ? h.cell(1) : h.cell(0),
                       "not a Motive header row (expected Type, Name, ID, Parent or the quantity row)");
  }
  if (!r.type && !r.name && !r.id) {  // no labels: by position
    if (unlabelled.size() != 4)
      throw InputError(file, frame_line, "Frame",
                       std::to_string(unlabelled.size()) +
                           " header rows without labels above the 'Frame' row; a Motive export has 4 (type, name, "
                           "ID, quantity)");
    r = {unlabelled[0], unlabelled[1], unlabelled[2], unlabelled[3]};
    return r;
  }
  if (unlabelled.size() != 1 || !r.type || !r.name)
    throw InputError(file, frame_line, "Frame",
                     "the header rows above the 'Frame' row need Type, Name and one quantity row (,,Rotation,...)");
  r.quantity = unlabelled[0];
  return r;
}

/// Length unit of line 1's "Length Units", m per unit; 0 when the value is not a length unit.
double length_unit(const std::string& u) {
  const std::string v = lower(u);
  if (v == "meters" || v == "metres" || v == "m") return 1.0;
  if (v == "centimeters" || v == "centimetres" || v == "cm") return 1e-2;
  if (v == "millimeters" || v == "millimetres" || v == "mm") return 1e-3;
  return 0;
}

/// Quantities in the export's length unit.
bool is_length(const std::string& quantity) {
  return quantity == "Position" || quantity == "Error Per Marker" || quantity == "Mean Marker Error";
}

/// Line 1's key/value pairs (lower-case keys).
using MotiveMeta = std::map<std::string, std::string>;

/// What the header rows say of each column (the time column's entries empty): its type
/// ("Rigid Body", "Marker", ...), name, ID and quantity ("Rotation", "Position", ...).
struct MotiveColumns {
  std::vector<std::string> type, name, id, quantity;
  int axis_line = 0;  ///< the line of the component row ("Frame,Time,...")
};

/// Line 1: refuses a legacy row-typed export and a file that is no Motive export; reads the
/// key/value pairs (values may be empty, "Take Notes,,"; padding commas end the row).
void read_motive_line1(const std::vector<std::string>& row, int line, const std::string& file, RawTable& t, MotiveMeta& meta) {
  const std::string c0 = row.empty() ? "" : lower(row[0]);
  if (legacy_row_type(c0))
    throw InputError(file, line, row[0],
                     "a legacy row-typed Motive export (format 1.1: rows typed comment, info, frame, "
                     "rigidbody) is not read; export the take again as CSV from Motive 1.2 or later");
  if (c0 != "format version")
    throw InputError(file, line, row.empty() ? "" : row[0], "not a Motive CSV export: line 1 must start with 'Format Version'");
  for (std::size_t i = 0; i + 1 < row.size(); i += 2)
    if (!row[i].empty()) meta[lower(row[i])] = row[i + 1];
  t.version = meta["format version"];
  double version = 0;
  if (parse_cell(meta["format version"], &version) && version < 1.2)
    throw InputError(file, line, "Format Version",
                     "Motive format " + meta["format version"] +
                         " (the legacy row-typed export) is not read; export the take again from Motive 1.2 or later");
}

/// The component row ("Frame,Time,..."): the keys "type/name/quantity[/component]" from the
/// header rows above it, and the same with the ID for the name.
void read_component_row(const std::vector<std::string>& row, int line, const std::vector<HeadRow>& head,
                        const std::string& file, RawTable& t, MotiveColumns& cols) {
  cols.axis_line = line;
  const HeadRoles roles = head_roles(head, file, line);
  if (row.size() < 2 || lower(row[1]).rfind("time", 0) != 0)
    throw InputError(file, line, row.size() > 1 ? row[1] : "", "the second column of the 'Frame' row must be the time");
  t.keys.push_back(row[1]);  // "Time (Seconds)" (1.22 and later) or "Time" (1.21)
  cols.type.emplace_back();
  cols.name.emplace_back();
  cols.id.emplace_back();
  cols.quantity.emplace_back();
  for (std::size_t c = 2; c < row.size(); ++c) {
    cols.type.push_back(roles.type ? roles.type->cell(c) : "");
    cols.name.push_back(roles.name ? roles.name->cell(c) : "");
    cols.id.push_back(roles.id ? roles.id->cell(c) : "");
    cols.quantity.push_back(roles.quantity ? roles.quantity->cell(c) : "");
    // Per-body extras ("Error Per Marker", "Marker Quality") have no component.
    const std::string tail = cols.quantity.back() + (row[c].empty() ? "" : "/" + row[c]);
    t.keys.push_back(cols.type.back() + "/" + cols.name.back() + "/" + tail);
  }
  t.size_columns();
  for (std::size_t c = 1; c < t.keys.size(); ++c)
    if (!cols.id[c].empty())
      t.alt_keys[c] = cols.type[c] + "/" + cols.id[c] + "/" + t.keys[c].substr(cols.type[c].size() + cols.name[c].size() + 2);
}

/// Reads the file: line 1, the header rows, the component row, then the frames.
RawTable read_motive_rows(const std::string& file, MotiveMeta& meta, MotiveColumns& cols) {
  RawTable t;
  std::vector<HeadRow> head;
  bool first = true, in_data = false;
  read_csv_records(file, [&](std::span<const std::string_view> cells, int line) {
    if (in_data) {
      add_row(t, cells, line, file, 1);
      return true;
    }
    std::vector<std::string> row;
    for (auto c : cells) row.emplace_back(trim_cell(c));
    if (first) {
      first = false;
      read_motive_line1(row, line, file, t, meta);
      return true;
    }
    if (std::all_of(row.begin(), row.end(), [](const std::string& c) { return c.empty(); })) return true;  // line 2
    if (row[0] != "Frame") {
      head.push_back({std::move(row), line});
      return true;
    }
    read_component_row(row, line, head, file, t, cols);
    in_data = true;
    return true;
  });
  if (!in_data) throw InputError(file, 0, "Frame", "no Motive component row (starting with 'Frame') was found");
  t.size_columns();
  t.time_key = t.keys[0];
  t.units[0] = "s";
  return t;
}

/// Rigid bodies: consecutive "Rigid Body" columns of one ID (or name), their rotation and
/// position columns.
void collect_rigid_bodies(RawTable& t, const MotiveColumns& cols) {
  for (std::size_t c = 1; c < t.keys.size(); ++c) {
    if (cols.type[c] != "Rigid Body") continue;
    if (cols.type[c - 1] != "Rigid Body" || cols.id[c - 1] != cols.id[c] || cols.name[c - 1] != cols.name[c])
      t.bodies.push_back({cols.name[c], cols.id[c], "", {}, {}});
    RigidBody& b = t.bodies.back();
    const std::string axis = t.keys[c].substr(t.keys[c].rfind('/') + 1);
    if (cols.quantity[c] == "Rotation") {
      b.rotation.push_back(c);
      b.axes += axis;
    } else if (cols.quantity[c] == "Position") {
      b.position.push_back(c);
    }
  }
}

/// Rotations: a quaternion (X, Y, Z, W), or Euler angles in degrees (to rad), the axis row in
/// rotation order, checked against line 1's Rotation Type.
void rotations_to_si(RawTable& t, MotiveMeta& meta, const MotiveColumns& cols, const std::string& file) {
  const std::string rotation_type = meta.count("rotation type") ? meta["rotation type"] : "";
  for (const RigidBody& b : t.bodies) {
    if (b.rotation.empty()) continue;  // positions only: find_rigid_body refuses it for attitude
    const std::string what = "rigid body '" + b.name + "' (ID " + b.id + ")";
    std::string sorted = b.axes;
    std::sort(sorted.begin(), sorted.end());
    if (sorted == "WXYZ") {
      static const std::string dimensionless = "1";  // a unit quaternion's components
      for (std::size_t c : b.rotation) t.units[c] = dimensionless;
      if (!rotation_type.empty() && lower(rotation_type) != "quaternion")
        throw InputError(file, cols.axis_line, "Rotation Type",
                         "line 1 says Rotation Type " + rotation_type + " but " + what + " has quaternion columns X,Y,Z,W");
    } else if (sorted == "XYZ") {
      if (!rotation_type.empty() && rotation_type != b.axes)
        throw InputError(file, cols.axis_line, "Rotation Type",
                         "line 1 says Rotation Type " + rotation_type + " but the axis row lists the rotation of " +
                             what + " in the order " + b.axes);
      for (std::size_t c : b.rotation) {
        for (double& v : t.cols[c]) v *= std::numbers::pi / 180;
        t.units[c] = "rad";
      }
    } else {
      throw InputError(file, cols.axis_line, t.keys[b.rotation[0]],
                       what + " has rotation columns '" + b.axes + "': neither a quaternion (X,Y,Z,W) nor Euler angles");
    }
  }
  for (const RigidBody& b : t.bodies)
    if (b.axes.size() == 3) {
      t.notes.push_back("rotations as Euler angles in the order " + b.axes + " (intrinsic, degrees, converted to rad)" +
                        (rotation_type.empty() ? " from the axis row: line 1 has no Rotation Type" : ""));
      t.conversions.push_back("rotations: Euler angles in the order " + b.axes + " (intrinsic; " +
                              (rotation_type.empty() ? "from the axis row, line 1 has no Rotation Type"
                                                     : "Rotation Type " + rotation_type) +
                              "), degrees -> rad");
      break;
    }
  if (std::any_of(t.bodies.begin(), t.bodies.end(), [](const RigidBody& b) { return b.axes.size() == 4; }))
    t.conversions.push_back("rotations: quaternions (X, Y, Z, W), as written");
}

/// Lengths in m: line 1's unit, or inferred from the positions' magnitude when it gives none (a
/// capture volume is under 20 m across, and a millimetre export of anything but a still point at
/// the origin has positions beyond 20 mm).
void lengths_to_si(RawTable& t, MotiveMeta& meta, const MotiveColumns& cols, const std::string& file) {
  double unit = 0;
  if (meta.count("length units")) {
    unit = length_unit(meta["length units"]);
    if (unit == 0) throw InputError(file, 1, "Length Units", "'" + meta["length units"] + "' is not a length unit (Meters, Centimeters, Millimeters)");
  } else {
    double largest = 0;
    for (std::size_t c = 1; c < t.keys.size(); ++c)
      if (cols.quantity[c] == "Position")
        for (double v : t.cols[c])
          if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
    unit = largest > 20 ? 1e-3 : 1.0;
    t.notes.push_back(std::string("line 1 has no Length Units: ") + (unit == 1.0 ? "metres" : "millimetres") +
                      " inferred from the positions (largest |value| " + num(largest) + ")");
  }
  for (std::size_t c = 1; c < t.keys.size(); ++c)
    if (is_length(cols.quantity[c])) {
      t.units[c] = "m";
      if (unit != 1.0)
        for (double& v : t.cols[c]) v *= unit;
    }
  t.conversions.push_back(std::string("lengths: ") + (unit == 1.0 ? "metres, as written" : unit == 1e-2 ? "centimetres -> m" : "millimetres -> m") + " (" +
                          (meta.count("length units") ? "Length Units " + meta["length units"]
                                                      : "inferred from the positions: line 1 has no Length Units") +
                          ")");
}

}  // namespace

RawTable read_motive(const std::string& file) {
  MotiveMeta meta;
  MotiveColumns cols;
  RawTable t = read_motive_rows(file, meta, cols);
  collect_rigid_bodies(t, cols);
  rotations_to_si(t, meta, cols, file);
  lengths_to_si(t, meta, cols, file);
  if (lower(meta["coordinate space"]) == "local")
    t.notes.push_back("Coordinate Space Local: rigid-body marker positions are in their body's frame");
  return t;
}

const RigidBody& find_rigid_body(const RawTable& t, const RigidBodyMap& b, const std::string& mapping_file,
                                 const std::string& key) {
  std::vector<const RigidBody*> named, by_id;
  for (const RigidBody& r : t.bodies) {
    if (!b.name.empty() && r.name == b.name) named.push_back(&r);
    if (!b.id.empty() && r.id == b.id) by_id.push_back(&r);
  }
  if (named.size() > 1) {
    std::string ids;
    for (const auto* r : named) ids += (ids.empty() ? "" : ", ") + r->id;
    throw InputError(mapping_file, b.line, key,
                     "rigid body name '" + b.name + "' is ambiguous: " + std::to_string(named.size()) +
                         " rigid bodies have it (IDs " + ids + "); choose one with `rigid_body: {id: ...}`");
  }
  const RigidBody* found = !named.empty() ? named[0] : !by_id.empty() ? by_id[0] : nullptr;
  if (!found) {
    std::string all;
    for (const RigidBody& r : t.bodies) all += (all.empty() ? "" : ", ") + r.name + " (ID " + r.id + ")";
    throw InputError(mapping_file, b.line, key,
                     "no rigid body '" + (b.name.empty() ? b.id : b.name) + "' (by name or ID) in the export; it has: " +
                         (all.empty() ? "none" : all));
  }
  if (found->rotation.empty())
    throw InputError(mapping_file, b.line, key, "rigid body '" + found->name + "' has no rotation columns in the export");
  return *found;
}

const RigidBody* euler_body(const RawTable& t, const QuaternionMap& q) {
  for (const std::string* k : {&q.x, &q.y, &q.z}) {
    const int i = find_key(t, *k);
    for (const RigidBody& b : t.bodies)
      if (b.axes.size() == 3 && i >= 0 && std::find(b.rotation.begin(), b.rotation.end(), static_cast<std::size_t>(i)) != b.rotation.end())
        return &b;
  }
  return nullptr;
}

}  // namespace wallpush::logs::detail
