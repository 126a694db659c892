// wallpush/csv_sink.hpp: the time series as CSV, numbers in their shortest round-trip form
// (byte-identical files for identical runs).
#pragma once

#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "wallpush/simulation.hpp"

namespace wallpush {

/// Appends "v" in the shortest form that reads back to the same double.
void append_number(std::string& out, double v);

/// A SampleSink that writes CSV (header row, then one row per sample).
class CsvSink : public SampleSink {
 public:
  /// Creates (truncates) `file`; throws std::runtime_error naming it when that fails.
  explicit CsvSink(const std::filesystem::path& file);
  /// Closes the file without reporting errors (call close() to see them).
  ~CsvSink() override;
  /// The header row: the names separated by commas.
  void columns(const std::vector<std::string>& names) override;
  /// One row of numbers (append_number), buffered; throws std::runtime_error when a write fails.
  void row(std::span<const double> values) override;
  /// Flushes and closes; throws std::runtime_error when the write failed (e.g. disk full).
  /// row() throws already at the first buffer that cannot be written, so a full disk stops a
  /// run at once instead of at its end.
  void close();

 private:
  std::filesystem::path file_;
  std::FILE* f_ = nullptr;
  std::string buf_;
  void flush();
};

}  // namespace wallpush
