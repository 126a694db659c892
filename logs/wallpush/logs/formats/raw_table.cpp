// wallpush/logs/formats/raw_table.cpp: rows into a RawTable, column look-up, message helpers.
#include "wallpush/logs/formats/raw_table.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <sstream>

#include "wallpush/logs/csv_reader.hpp"

namespace wallpush::logs::detail {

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

void add_row(RawTable& t, std::span<const std::string_view> cells, int line, const std::string& file,
             std::size_t first_cell) {
  t.size_columns();
  // Rows ending in a separator (ATI's demo: every row ends in ", "): one blank cell more.
  if (cells.size() == first_cell + t.keys.size() + 1 && trim_cell(cells.back()).empty()) cells = cells.first(cells.size() - 1);
  // Short rows (trailing empty cells dropped by some exporters) are padded with NaN.
  if (cells.size() > first_cell + t.keys.size()) {
    throw InputError(file, line, "", "row has " + std::to_string(cells.size()) + " cells, the header has " +
                                         std::to_string(first_cell + t.keys.size()) + " names (" + t.key_list() +
                                         "): a name is missing from the header, or rows and header disagree");
  }
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    double v = std::numeric_limits<double>::quiet_NaN();
    if (first_cell + i < cells.size() && (t.hex[i] || !parse_cell(cells[first_cell + i], &v))) {
      // Hexadecimal status words ("0x00000000", at most 64 bits; in a hex column also without
      // the "0x": ATI's demo writes "0002A000") are numbers too.
      const std::string_view c = trim_cell(cells[first_cell + i]);
      if (c.empty()) {  // a blank cell of a hex column: missing, like any blank cell
        t.cols[i].push_back(v);
        continue;
      }
      const bool prefix = c.size() > 2 && c[0] == '0' && (c[1] == 'x' || c[1] == 'X');
      const std::string_view digits = prefix ? c.substr(2) : t.hex[i] ? c : std::string_view();
      std::uint64_t word = 0;
      const auto hex = !digits.empty() ? std::from_chars(digits.data(), digits.data() + digits.size(), word, 16)
                                       : std::from_chars_result{c.data(), std::errc::invalid_argument};
      if (hex.ec == std::errc() && hex.ptr == digits.data() + digits.size()) {
        v = static_cast<double>(word);
      } else {
        v = std::numeric_limits<double>::quiet_NaN();  // an error only if the mapping uses this column (check_numeric)
        if (t.bad[i].first == 0) t.bad[i] = {line, std::string(c)};
      }
    }
    t.cols[i].push_back(v);
  }
  t.lines.push_back(line);
}

namespace {

/// True when column `i` answers to `key`: its key or alternative key, whole or without its
/// first part (the Motive type).
bool answers_to(const RawTable& t, std::size_t i, const std::string& key, bool whole) {
  for (const std::string* k : {&t.keys[i], i < t.alt_keys.size() ? &t.alt_keys[i] : nullptr}) {
    if (!k || k->empty()) continue;
    if (whole) {
      if (*k == key) return true;
      continue;
    }
    const auto slash = k->find('/');
    if (slash != std::string::npos && std::string_view(*k).substr(slash + 1) == key) return true;
  }
  return false;
}

}  // namespace

int find_key(const RawTable& t, const std::string& key) {
  for (const bool whole : {true, false}) {
    int found = -1;
    for (std::size_t i = 0; i < t.keys.size(); ++i) {
      if (!answers_to(t, i, key, whole)) continue;
      if (found >= 0) return -2;  // ambiguous
      found = static_cast<int>(i);
    }
    if (found >= 0) return found;
  }
  return -1;
}

std::string key_candidates(const RawTable& t, const std::string& key) {
  std::string s;
  int n = 0;
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    if (!answers_to(t, i, key, true) && !answers_to(t, i, key, false)) continue;
    if (++n > 6) return s + ", ...";
    s += (s.empty() ? "" : ", ") + t.keys[i];
    if (i < t.alt_keys.size() && !t.alt_keys[i].empty()) s += " (" + t.alt_keys[i] + ")";
  }
  return s;
}

}  // namespace wallpush::logs::detail
