// wallpush/study/block_store.hpp: the sweep's blocks, one file of runs.csv rows per point in
// DIR/blocks/, written atomically so an interrupted shard resumes from them (internal).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "wallpush/study/records.hpp"

namespace wallpush::study::detail {

/// Where a unit's blocks are read from and written to (a shard's folder and its sweep's shape).
struct BlockStore {
  std::filesystem::path dir;
  std::size_t n_axes = 0;
  int seeds = 1;
};

/// DIR/blocks/p<point, 8 digits>.csv.
std::filesystem::path block_file(const std::filesystem::path& dir, std::uint64_t point);

/// Reads a block back; nullopt when it is absent or not a complete block of `seeds` rows.
std::optional<std::vector<RunRecord>> read_block(const std::filesystem::path& file, std::size_t n_axes, int seeds);

/// The runs.csv rows of a block, as written to its file.
std::string block_text(const std::vector<RunRecord>& rows);

/// A whole file's bytes ("" when it cannot be read).
std::string read_text(const std::filesystem::path& p);

}  // namespace wallpush::study::detail
