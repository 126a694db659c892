// wallpush/logs/clock_offset.hpp: estimating a stream's clock offset (`clock_offset: estimate`)
// against a reference built from the other streams.
#pragma once

#include <vector>

namespace wallpush::logs {

/// Offset (s) to add to the times of `sig` so that it best matches `ref` (normalised cross-
/// correlation of the mean-removed signals, searched over [-max_offset, max_offset], refined to
/// a fraction of `step`). `ref` is resampled as a hold (it is built from commands).
double estimate_clock_offset(const std::vector<double>& t_ref, const std::vector<double>& ref,
                             const std::vector<double>& t_sig, const std::vector<double>& sig, double max_offset,
                             double step);

}  // namespace wallpush::logs
