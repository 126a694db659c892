// wallpush/output.cpp: atomic output directories, CSV, JSON and gnuplot plots.
#include "wallpush/output.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "wallpush/error.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/process.hpp"

namespace wallpush {

namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(const fs::path& target, const std::string& marker) : target_(target) {
  static std::atomic<int> counter{0};
  std::error_code ec;
  const auto st = fs::status(target_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st))
      throw InputError("", 0, "-o", "'" + target_.string() + "' exists and is not a folder: refusing to replace it");
    if (!marker.empty() && !fs::is_empty(target_, ec) && !fs::exists(target_ / marker, ec))
      throw InputError("", 0, "-o", "the folder '" + target_.string() + "' exists and is not a wallpush result (it has no " +
                                        marker + "): refusing to replace it; give a new or an empty folder");
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) throw InputError("", 0, "-o", "cannot create the folder '" + parent.string() + "': " + ec.message());
  tmp_ = target_;
  tmp_ += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  fs::remove_all(tmp_, ec);
  if (!fs::create_directory(tmp_, ec) || ec)
    throw InputError("", 0, "-o", "cannot create the output folder '" + tmp_.string() + "': " + ec.message());
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void OutputDirectory::commit() {
  if (interrupt_requested()) throw Interrupted();
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    old = target_;
    old += ".old-" + std::to_string(::getpid());
    fs::remove_all(old, ec);
    fs::rename(target_, old, ec);
    if (ec) throw std::runtime_error("cannot replace '" + target_.string() + "': " + ec.message());
  }
  fs::rename(tmp_, target_, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp_.string() + "' to '" + target_.string() + "': " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

void append_number(std::string& out, double v) {
  char b[32];
  if (v == 0) v = 0;  // no "-0"
  const auto r = std::to_chars(b, b + sizeof b, v);
  out.append(b, r.ptr);
}

std::string write_failure(const fs::path& file) {
  return "writing '" + file.string() + "' failed: " + std::strerror(errno);
}

OutputFile::OutputFile(const fs::path& target) : target_(target), tmp_(target) {
  static std::atomic<int> counter{0};
  std::error_code ec;
  const auto st = fs::status(target_, ec);
  direct_ = fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);
  if (!direct_) tmp_ += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write '" + tmp_.string() + "': " + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (f_) std::fclose(f_);
  std::error_code ec;
  if ((f_ || closed_) && !direct_) fs::remove(tmp_, ec);
}

void OutputFile::fail() {
  const std::string why = write_failure(tmp_);  // before fclose and remove change errno
  if (f_) std::fclose(f_);
  f_ = nullptr;
  closed_ = false;
  std::error_code ec;
  if (!direct_) fs::remove(tmp_, ec);
  throw std::runtime_error(why);
}

void OutputFile::write(const std::string& text) {
  if (!f_) throw std::logic_error("OutputFile::write after commit");
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) fail();
}

void OutputFile::close() {
  if (!f_) return;
  if (std::fflush(f_) != 0) fail();
  const int rc = std::fclose(f_);
  f_ = nullptr;
  closed_ = true;
  if (rc != 0) fail();
}

void OutputFile::commit() {
  close();
  if (direct_ || !closed_) return;
  closed_ = false;
  std::error_code ec;
  fs::rename(tmp_, target_, ec);
  if (ec) {
    fs::remove(tmp_, ec);
    throw std::runtime_error("cannot rename '" + tmp_.string() + "' to '" + target_.string() + "': " + ec.message());
  }
}

void write_file_atomic(const fs::path& file, const std::string& text) {
  OutputFile f(file);
  f.write(text);
  f.commit();
}

CsvSink::CsvSink(const fs::path& file) : file_(file) {
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write '" + file.string() + "': " + std::strerror(errno));
  buf_.reserve(1 << 16);
}

CsvSink::~CsvSink() {
  if (f_) std::fclose(f_);
}

void CsvSink::flush() {
  if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size()) {
    const std::string why = write_failure(file_);
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error(why);
  }
  buf_.clear();
}

void CsvSink::columns(const std::vector<std::string>& names) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) buf_ += ',';
    buf_ += names[i];
  }
  buf_ += '\n';
}

void CsvSink::row(std::span<const double> v) {
  if (!f_) throw std::logic_error("CsvSink::row after close or a failed write");
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) buf_ += ',';
    append_number(buf_, v[i]);
  }
  buf_ += '\n';
  if (buf_.size() > (1 << 16) - 1024) flush();
}

void CsvSink::close() {
  if (!f_) return;
  flush();
  const bool ok = std::fflush(f_) == 0;
  const std::string why = ok ? "" : write_failure(file_);
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok) throw std::runtime_error(why);
  if (!closed) throw std::runtime_error(write_failure(file_));
}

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

void write_json(const fs::path& file, const nlohmann::json& j) { write_file_atomic(file, j.dump(2) + "\n"); }

std::string gnuplot_lines(const std::vector<std::string>& lines) {
  std::string q = "'";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i) q += "' . \"\\n\" . '";  // concatenated with gnuplot's line break "\n"
    for (const char c : lines[i]) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7f)
        q += ' ';  // a raw line break would end the literal and the command
      else if (c == '\'')
        q += "''";
      else
        q += c;
    }
  }
  return q + "'";
}

std::string gnuplot_string(const std::string& text) { return gnuplot_lines({text}); }

bool run_gnuplot(const fs::path& dir, const std::string& script, const std::string& log) {
  return run_program({"gnuplot", script}, dir, dir / log).ok();
}

std::string draw_plots(const fs::path& dir, const std::string& csv, const std::vector<std::string>& columns,
                       const std::vector<PlotSpec>& plots) {
  const auto col = [&](const std::string& name) -> int {
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i) + 1;
    return 0;
  };
  const fs::path script = dir / "plots.gp";
  {
    std::ofstream g(script);
    g << "# gnuplot script written by wallpush: re-run with `gnuplot plots.gp` in this folder\n";
    g << "set datafile separator ','\nset terminal pngcairo size 1000,600 enhanced font 'sans,11'\n";
    g << "set grid\nset key outside right top\n";
    for (const auto& p : plots) {
      g << "set output " << gnuplot_string(p.file) << "\n";
      g << "set title " << gnuplot_string(p.title) << "\nset xlabel " << gnuplot_string(p.xlabel) << "\nset ylabel " << gnuplot_string(p.ylabel)
        << "\n";
      if (col(p.shade_column)) g << "set y2range [0:1]\nunset y2tics\n";
      g << "plot ";
      bool first = true;
      if (const int k = col(p.shade_column), x = col(p.xcolumn); k && x) {
        g << gnuplot_string(csv) << " using " << x << ":($" << k << " == 0 ? 1 : 0) skip 1 axes x1y2 with fillsteps"
          << " fs solid 0.25 noborder lc rgb '#d95f02' title " << gnuplot_string(p.shade_title);
        first = false;
      }
      for (const auto& [c, legend] : p.series) {
        const int k = col(c), x = col(p.xcolumn);
        if (!k || !x) continue;
        g << (first ? "" : ", ") << gnuplot_string(csv) << " using " << x << ":" << k << " skip 1 with " << p.style
          << " title " << gnuplot_string(legend);
        first = false;
      }
      if (first) g << "0 notitle";
      g << "\nunset output\n";
      if (col(p.shade_column)) g << "set y2range [*:*]\n";
    }
  }
  std::error_code ec;
  if (!run_gnuplot(dir, "plots.gp", "plots.log")) {
    for (const auto& p : plots) fs::remove(dir / p.file, ec);  // a PNG cut off by a full disk
    return "gnuplot failed or is not installed (see plots.log); no plots were drawn";
  }
  fs::remove(dir / "plots.log", ec);
  return "";
}

}  // namespace wallpush
