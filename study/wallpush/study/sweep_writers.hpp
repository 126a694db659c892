// wallpush/study/sweep_writers.hpp: a sweep's results from its blocks: runs.csv, points.csv,
// boundary.csv, sweep.json and the maps (internal to the sweep engine and merge).
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallpush/study/block_store.hpp"
#include "wallpush/study/sweep.hpp"

namespace wallpush::study::detail {

/// Writes the results of a whole sweep into `out` from its blocks (unit u read from
/// stores[u mod stores.size()], the boundary lines bisected again over the blocks). `timing`'s
/// keys go into sweep.json as they are; rep.runs, rep.warnings and rep.finalised are set.
/// Throws InputError when a block is missing (runs.csv is then not left behind).
void finalise(const SweepSpec& s, const std::vector<BlockStore>& stores, const std::filesystem::path& out, bool plots,
              const nlohmann::json& timing, SweepReport& rep);

/// The timing keys of sweep.json for `r`'s runs, jobs and wall time over `shards` shards.
nlohmann::json timing_json(const SweepReport& r, int shards);

}  // namespace wallpush::study::detail
