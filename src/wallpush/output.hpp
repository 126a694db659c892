// wallpush/output.hpp: writing a run's results: an output directory that appears only when
// complete (written under a temporary name, renamed at the end), the time series as CSV with
// shortest round-trip number formatting (byte-identical for identical runs), summary.json,
// and PNG plots drawn by gnuplot.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "wallpush/simulation.hpp"

namespace wallpush {

/// A directory written under a temporary sibling name and renamed onto `target` by commit().
/// Destroyed without commit(), it removes the temporary directory. An existing target is
/// replaced only at commit time, and only when it is an earlier result: an empty directory or
/// one holding `marker` (e.g. summary.json). Anything else (a regular file, a folder of other
/// files) is refused up front, so `-o` never deletes what wallpush did not write.
class OutputDirectory {
 public:
  /// Creates `<target>.tmp-<pid>-<n>`; throws InputError (key "-o") when that fails or when
  /// the target exists and is not a directory with `marker` in it (an empty marker: any
  /// directory).
  explicit OutputDirectory(const std::filesystem::path& target, const std::string& marker = "");
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// Where to write files now.
  const std::filesystem::path& path() const { return tmp_; }
  const std::filesystem::path& target() const { return target_; }
  /// Renames the temporary directory onto the target; throws std::runtime_error on failure.
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  bool committed_ = false;
};

/// One output file written under a temporary sibling name and renamed onto its target by
/// commit(); destroyed without commit() (an exception, an interrupt), the temporary file is
/// removed. A target that exists and is not a regular file (a device such as /dev/stdout or
/// /dev/full, a pipe) is written directly, so a rename never replaces it.
class OutputFile {
 public:
  /// Opens the temporary file; throws std::runtime_error naming the file and the reason.
  explicit OutputFile(const std::filesystem::path& target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends text; throws std::runtime_error when the write fails (e.g. disk full).
  void write(const std::string& text);
  /// Flushes and closes (the file stays under its temporary name): every write error shows
  /// here, before anything is published. Throws std::runtime_error on failure.
  void close();
  /// close() if still open, then renames onto the target; throws std::runtime_error on failure.
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  std::FILE* f_ = nullptr;
  bool direct_ = false, closed_ = false;  ///< closed_: closed and not yet renamed
  /// Throws write_failure(tmp_) after closing and removing the temporary file.
  void fail();
};

/// Writes `text` to `file` through an OutputFile (temporary name, then rename).
void write_file_atomic(const std::filesystem::path& file, const std::string& text);

/// "writing 'FILE' failed: REASON" with the reason of errno (e.g. "No space left on device").
std::string write_failure(const std::filesystem::path& file);

/// Appends "v" in the shortest form that reads back to the same double.
void append_number(std::string& out, double v);

/// A SampleSink that writes CSV (header row, then one row per sample).
class CsvSink : public SampleSink {
 public:
  explicit CsvSink(const std::filesystem::path& file);
  ~CsvSink() override;
  void columns(const std::vector<std::string>& names) override;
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
  void columns(const std::vector<std::string>& names) override;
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

/// Writes JSON with two-space indentation and a final newline; throws on failure.
void write_json(const std::filesystem::path& file, const nlohmann::json& j);

/// One plot of some columns of a CSV against its first column.
struct PlotSpec {
  std::string file;      ///< PNG name in the output directory
  std::string title;
  std::string ylabel;    ///< with unit, e.g. "angle (rad)"
  std::vector<std::pair<std::string, std::string>> series;  ///< (column, legend title)
  std::string xlabel = "time t (s)";
  std::string xcolumn = "t";
  std::string style = "lines";
  std::string shade_column{};  ///< if set: intervals where this column is 0 are shaded (e.g. "stick")
  std::string shade_title{};   ///< legend of the shading
};

/// A gnuplot string literal that shows `text` as it is: single-quoted, the only kind gnuplot
/// neither expands backquotes (`...` runs a shell command even inside double quotes) nor
/// interprets backslashes in; a quote is doubled, control characters (a line break would end
/// the command) become spaces. Everything but numbers that wallpush writes into a gnuplot
/// script goes through it.
std::string gnuplot_string(const std::string& text);
/// The gnuplot_string() of each line, concatenated with gnuplot's line break: a string
/// expression such as 'first' . "\n" . 'second' (a two-line title).
std::string gnuplot_lines(const std::vector<std::string>& lines);

/// Runs `gnuplot SCRIPT` (a file name in `dir`) with `dir` as its working folder, its output
/// in `dir`/LOG; no shell, so the folder's name is never parsed. True when gnuplot succeeded.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script, const std::string& log);

/// Draws the plots with gnuplot from `csv` (a file name in `dir`; the script plots.gp refers to
/// files by name only and runs in `dir`). Returns "" on success, otherwise why
/// not (gnuplot missing or failed): plots are a convenience, their absence a warning. When
/// gnuplot fails, the PNGs it may have left cut off (a full disk) are removed.
std::string draw_plots(const std::filesystem::path& dir, const std::string& csv, const std::vector<std::string>& columns,
                       const std::vector<PlotSpec>& plots);

}  // namespace wallpush
