// wallpush/csv_sink.cpp: CsvSink and append_number (see csv_sink.hpp).
#include "wallpush/csv_sink.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "wallpush/output_files.hpp"

namespace wallpush {

namespace fs = std::filesystem;

void append_number(std::string& out, double v) {
  char b[32];
  if (v == 0) v = 0;  // no "-0"
  const auto r = std::to_chars(b, b + sizeof b, v);
  out.append(b, r.ptr);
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

}  // namespace wallpush
