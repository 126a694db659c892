// wallpush/study/block_store.cpp: block files (names, reading back, their text).
#include "wallpush/study/block_store.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wallpush::study::detail {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

fs::path block_file(const fs::path& dir, std::uint64_t point) {
  char name[40];
  std::snprintf(name, sizeof name, "p%08llu.csv", static_cast<unsigned long long>(point));
  return dir / "blocks" / name;
}

std::optional<std::vector<RunRecord>> read_block(const fs::path& file, std::size_t n_axes, int seeds) {
  std::ifstream f(file, std::ios::binary);
  if (!f) return std::nullopt;
  std::vector<RunRecord> rows;
  try {
    for (std::string line; std::getline(f, line);)
      if (!line.empty()) rows.push_back(parse_run_row(line, n_axes));
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
  if (rows.size() != static_cast<std::size_t>(seeds)) return std::nullopt;
  return rows;
}

std::string block_text(const std::vector<RunRecord>& rows) {
  std::string t;
  for (const auto& r : rows) append_run_row(t, r);
  return t;
}

}  // namespace wallpush::study::detail
