// wallpush/plot_envelope.cpp: PlotEnvelope's buckets and their CSV (see plot_envelope.hpp).
#include "wallpush/plot_envelope.hpp"

#include <algorithm>

#include "wallpush/csv_sink.hpp"

namespace wallpush {

namespace fs = std::filesystem;

PlotEnvelope::PlotEnvelope(std::size_t max_buckets) : max_buckets_(std::max<std::size_t>((max_buckets + 1) / 2 * 2, 2)) {}

void PlotEnvelope::columns(const std::vector<std::string>& names) {
  names_ = names;
  n_cols_ = names.size();
  lo_.assign((max_buckets_ + 1) * n_cols_, 0.0);
  hi_.assign(lo_.size(), 0.0);
  lo_first_.assign(lo_.size(), 1);
}

void PlotEnvelope::row(std::span<const double> v) {
  ++rows_;
  const std::size_t base = n_buckets_ * n_cols_;
  for (std::size_t c = 0; c < n_cols_; ++c) {
    const std::size_t i = base + c;
    if (in_current_ == 0) {
      lo_[i] = hi_[i] = v[c];
      lo_first_[i] = 1;
    } else if (v[c] < lo_[i]) {
      lo_[i] = v[c];
      lo_first_[i] = 0;  // the new minimum comes after the maximum
    } else if (v[c] > hi_[i]) {
      hi_[i] = v[c];
      lo_first_[i] = 1;
    }
  }
  if (++in_current_ == width_) {
    in_current_ = 0;
    if (++n_buckets_ == max_buckets_) merge_pairs();
  }
}

void PlotEnvelope::merge_pairs() {
  // Called with every bucket full and none open: bucket k takes 2k and 2k+1.
  for (std::size_t k = 0; k < n_buckets_ / 2; ++k)
    for (std::size_t c = 0; c < n_cols_; ++c) {
      const std::size_t a = 2 * k * n_cols_ + c, b = a + n_cols_, o = k * n_cols_ + c;
      const bool lo_from_a = lo_[a] <= lo_[b], hi_from_a = hi_[a] >= hi_[b];
      const unsigned char first = lo_from_a == hi_from_a ? (lo_from_a ? lo_first_[a] : lo_first_[b])
                                                         : static_cast<unsigned char>(lo_from_a);
      lo_[o] = lo_from_a ? lo_[a] : lo_[b];
      hi_[o] = hi_from_a ? hi_[a] : hi_[b];
      lo_first_[o] = first;
    }
  n_buckets_ /= 2;
  width_ *= 2;
}

void PlotEnvelope::write(const fs::path& file) const {
  CsvSink csv(file);
  csv.columns(names_);
  std::vector<double> first(n_cols_), second(n_cols_);
  const std::size_t n = n_buckets_ + (in_current_ > 0 ? 1 : 0);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t c = 0; c < n_cols_; ++c) {
      const std::size_t i = k * n_cols_ + c;
      first[c] = lo_first_[i] ? lo_[i] : hi_[i];
      second[c] = lo_first_[i] ? hi_[i] : lo_[i];
    }
    csv.row(first);
    if (second != first) csv.row(second);
  }
  csv.close();
}

}  // namespace wallpush
