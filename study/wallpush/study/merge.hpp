// wallpush/study/merge.hpp: `wallpush sweep merge`: the shard folders of one sweep into its
// results, as an unsharded sweep would have written them.
#pragma once

#include <filesystem>
#include <vector>

#include "wallpush/study/sweep.hpp"

namespace wallpush::study {

/// Merges the shard folders of one sweep into `out` (written under a temporary name, renamed
/// when complete). Refuses (InputError) parts of different sweeps (inputs_hash), a missing or
/// doubled shard, an incomplete part, a part inside `out` (refuse_inside_output: the replaced
/// folder would take it), or a sweep beyond `limits`.
SweepReport merge_parts(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& out, bool plots,
                        const SweepLimits& limits = {});

}  // namespace wallpush::study
