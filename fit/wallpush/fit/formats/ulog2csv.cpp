// wallpush/fit/formats/ulog2csv.cpp: the header-row CSV reader (ulog2csv and plain csv).
#include "wallpush/fit/formats/ulog2csv.hpp"

#include <span>
#include <string_view>

#include "wallpush/fit/csv_reader.hpp"

namespace wallpush::fit::detail {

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

}  // namespace wallpush::fit::detail
