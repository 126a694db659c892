// wallpush/fit/formats/motive.cpp: the Motive reader: keys from the header rows, length units.
#include "wallpush/fit/formats/motive.hpp"

#include <span>
#include <string_view>
#include <vector>

#include "wallpush/fit/csv_reader.hpp"

namespace wallpush::fit::detail {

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

}  // namespace wallpush::fit::detail
