// wallpush/plot_envelope.hpp: a bounded min/max envelope of a run's rows, so that plotting a
// long run costs what plotting a short one does.
#pragma once

#include <cstdint>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "wallpush/simulation.hpp"

namespace wallpush {

/// A SampleSink that keeps a bounded min/max envelope of the rows for plotting, so that the
/// plots of a long run cost the same as those of a short one. Rows go into buckets of `width`
/// consecutive rows; when `max_buckets` are full, neighbours are merged pairwise and the width
/// doubles. A bucket keeps, for every column, its smallest and largest value in the order they
/// occurred; written out it is two rows (the earlier extreme of each column, then the later),
/// so a line through them covers what the full series covers at a plot's resolution. The time
/// column (increasing) becomes the bucket's first and last time. Memory: max_buckets x columns
/// x 17 bytes, whatever the length of the run.
class PlotEnvelope : public SampleSink {
 public:
  /// max_buckets: rounded up to an even number >= 2 (4096: 2 to 4 buckets per pixel of a
  /// 1000-pixel wide plot).
  explicit PlotEnvelope(std::size_t max_buckets = 4096);
  /// Sets the columns (and allocates the buckets for them).
  void columns(const std::vector<std::string>& names) override;
  /// Adds a row to the open bucket; merges the buckets pairwise when they are all full.
  void row(std::span<const double> values) override;
  /// True when buckets were merged: more rows came than max_buckets, plot from write()'s file.
  bool decimated() const { return width_ > 1; }
  /// Rows received.
  std::int64_t rows() const { return rows_; }
  /// Writes the envelope as CSV with the columns' header; throws std::runtime_error on failure.
  void write(const std::filesystem::path& file) const;

 private:
  std::size_t max_buckets_, n_cols_ = 0, n_buckets_ = 0;
  std::int64_t width_ = 1, rows_ = 0, in_current_ = 0;  ///< rows per bucket; rows in the open bucket
  std::vector<std::string> names_;
  std::vector<double> lo_, hi_;         ///< [bucket * n_cols + column]; bucket n_buckets_ is the open one
  std::vector<unsigned char> lo_first_; ///< 1 when the minimum occurred before (or with) the maximum
  void merge_pairs();
};

}  // namespace wallpush
