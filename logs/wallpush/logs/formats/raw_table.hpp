// wallpush/logs/formats/raw_table.hpp: a stream file's columns as read, before mapping, and the
// helpers the instrument format readers share (internal to the log readers).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wallpush/error.hpp"

namespace wallpush::logs::detail {

/// A rigid body of a motion-capture export (Motive): its name, ID and columns (indices into
/// RawTable::keys). Rotation is a quaternion (axes "XYZW") or Euler angles in rad (axes in
/// rotation order, e.g. "YXZ", intrinsic); position in m.
struct RigidBody {
  std::string name, id;
  std::string axes;                  ///< component of each rotation column, in file order
  std::vector<std::size_t> rotation; ///< 4 (quaternion) or 3 (Euler) columns
  std::vector<std::size_t> position; ///< X, Y, Z columns (may be empty)
};

/// A file's columns by key, as read (before mapping). Cells that are empty are NaN.
struct RawTable {
  std::vector<std::string> keys;
  std::vector<std::string> alt_keys; ///< per column, another key it answers to ("" = none; Motive: by ID)
  std::vector<RigidBody> bodies;     ///< rigid bodies (Motive)
  std::vector<std::vector<double>> cols;
  std::vector<int> lines;           ///< file line of each row
  std::vector<std::string> notes;   ///< format-specific remarks (lost packets, faults)
  std::string time_key;             ///< default time column of the format
  double time_unit = 1.0;           ///< default unit of that column, s
  std::vector<double> derived_time; ///< a time the format computes itself (ATI sequence / rate)
  std::vector<std::pair<int, std::string>> bad;  ///< per column: first cell that is not a number
  std::vector<bool> hex;            ///< per column: cells are hexadecimal words, "0x" or not (ATI status)
  // What the reader made of the file, for `wallpush log inspect` (inspect.hpp):
  std::string version;                  ///< the format version the file states (Motive "1.24", ULog "1"), "" = none
  std::vector<std::string> units;       ///< per column: unit of the values as read ("m", "rad", "N", "N m"), "" = as written
  std::vector<std::string> conversions; ///< the unit and frame conversions the reader applied, one line each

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
    alt_keys.resize(keys.size());
    hex.resize(keys.size(), false);
    units.resize(keys.size());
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

/// Appends a data row (cells from `first_cell` on); cells that are not numbers are noted (an
/// error only when the mapping uses their column), hexadecimal status words are numbers. A
/// blank cell after the last column (rows ending in a separator) is not a cell.
void add_row(RawTable& t, std::span<const std::string_view> cells, int line, const std::string& file,
             std::size_t first_cell = 0);

/// Looks a mapped column up by its key or alternative key: its index, -1 when absent, -2 when
/// ambiguous. Motive keys may leave out the type ("Box/Rotation/X") when that is unambiguous.
int find_key(const RawTable& t, const std::string& key);

/// The columns an ambiguous `key` could mean, for the message: "key (alternative key)", at most 6.
std::string key_candidates(const RawTable& t, const std::string& key);

/// Lower-case copy (ASCII).
std::string lower(std::string_view s);
/// A number for messages (6 significant digits).
std::string num(double v);

}  // namespace wallpush::logs::detail
