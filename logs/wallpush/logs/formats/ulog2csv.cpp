// wallpush/logs/formats/ulog2csv.cpp: the header-row CSV reader (ulog2csv and plain csv).
#include "wallpush/logs/formats/ulog2csv.hpp"

#include <span>
#include <string_view>

#include "wallpush/logs/csv_reader.hpp"

namespace wallpush::logs::detail {

RawTable read_plain(const std::string& file) {
  RawTable t;
  bool header = false;
  read_csv_records(file, [&](std::span<const std::string_view> cells, int line) {
    if (!header) {
      for (auto c : cells) t.keys.emplace_back(trim_cell(c));
      if (t.keys.size() > 1 && t.keys.back().empty()) t.keys.pop_back();  // a header ending in a separator
      // An unnamed column (pandas writes its index so: ",fx,fy,..."): "column N", 1-based.
      for (std::size_t i = 0; i < t.keys.size(); ++i)
        if (t.keys[i].empty()) {
          t.keys[i] = "column " + std::to_string(i + 1);
          t.notes.push_back("column " + std::to_string(i + 1) + " has no name in the header: called '" + t.keys[i] + "'");
        }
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

}  // namespace wallpush::logs::detail
