// wallpush/logs/log.cpp: the canonical log reader and gap splitting.
#include "wallpush/logs/log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "wallpush/error.hpp"
#include "wallpush/logs/csv_reader.hpp"
#include "wallpush/logs/streams.hpp"

namespace wallpush::logs {

const std::vector<std::string>& required_columns() {
  static const std::vector<std::string> c{"roll",        "pitch",        "contact_yaw",  "contact_pitch",
                                          "thrust",      "torque_roll",  "torque_pitch", "torque_yaw",
                                          "force_normal", "force_lateral", "force_vertical"};
  return c;
}

const std::vector<std::string>& optional_columns() {
  static const std::vector<std::string> c{"roll_rate",        "pitch_rate",         "contact_yaw_rate",
                                          "contact_pitch_rate", "ee_slip_velocity", "ee_slip_velocity_y",
                                          "ee_slip_velocity_z", "ee_y",             "setpoint_force",
                                          "setpoint_contact_yaw"};
  return c;
}

bool is_canonical(std::string_view n) {
  if (n == "t") return true;
  for (const auto* list : {&required_columns(), &optional_columns()})
    if (std::find(list->begin(), list->end(), n) != list->end()) return true;
  return false;
}

const std::vector<double>* Log::find(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &values[i];
  return nullptr;
}

std::vector<double>* Log::find(std::string_view name) {
  return const_cast<std::vector<double>*>(static_cast<const Log*>(this)->find(name));
}

const std::vector<double>& Log::at(std::string_view name) const {
  if (const auto* v = find(name)) return *v;
  throw std::out_of_range("log has no column '" + std::string(name) + "'");
}

void Log::set(const std::string& name, std::vector<double> v) {
  if (auto* c = find(name)) {
    *c = std::move(v);
    return;
  }
  names.push_back(name);
  values.push_back(std::move(v));
}

double Log::period() const { return median_step(t); }

double median_step(const std::vector<double>& t) {
  if (t.size() < 2) return 0;
  std::vector<double> d;
  d.reserve(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > t[i - 1]) d.push_back(t[i] - t[i - 1]);
  if (d.empty()) return 0;
  auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  return *mid;
}

std::vector<Segment> split_at_gaps(const std::vector<double>& t, double max_step, std::size_t min_samples,
                                   std::vector<std::string>* warnings) {
  std::vector<Segment> out;
  std::size_t begin = 0, dropped = 0, gaps = 0;
  const auto close = [&](std::size_t end) {
    if (end - begin >= min_samples) out.push_back({begin, end});
    else if (end > begin) dropped += end - begin;
  };
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] - t[i - 1] > max_step) {
      ++gaps;
      close(i);
      begin = i;
    }
  }
  close(t.size());
  if (warnings && gaps > 0)
    warnings->push_back(std::to_string(gaps) + " gap(s) longer than " + std::to_string(max_step) +
                        " s: the log is split into " + std::to_string(out.size()) + " segment(s)");
  if (warnings && dropped > 0)
    warnings->push_back(std::to_string(dropped) + " sample(s) in segments shorter than " +
                        std::to_string(min_samples) + " samples were left out");
  return out;
}

namespace {

/// Asks Linux for transparent huge pages (2 MiB) under a column's reserved room: a page fault
/// per 2 MiB instead of per 4 KiB when the rows are written (in a virtual machine a fault costs
/// microseconds). Only whole huge pages inside the room; a no-op elsewhere or when refused.
void advise_huge_pages(std::vector<double>& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + v.capacity() * sizeof(double)) & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)v;
#endif
}

}  // namespace

Log read_canonical_log(const std::string& path, const GapOptions& gaps) {
  Log log;
  log.source = path;
  std::vector<std::string> header;
  std::vector<int> use;  // per input column: index into log.values, -1 = ignored, -2 = t
  bool have_header = false;
  std::size_t rows = 0;
  read_csv_records(path, [&](std::span<const std::string_view> cells, int line) {
    if (!have_header) {
      have_header = true;
      for (auto c : cells) header.emplace_back(trim_cell(c));
      for (const auto& h : header) {
        if (h == "t") use.push_back(-2);
        else if (is_canonical(h) && !log.find(h)) {
          use.push_back(static_cast<int>(log.names.size()));
          log.names.push_back(h);
          log.values.emplace_back();
        } else {
          use.push_back(-1);
          log.ignored.push_back(h);
        }
      }
      if (std::find(header.begin(), header.end(), "t") == header.end())
        throw InputError(path, line, "t", "required column 't' (time, s) is missing from the header");
      for (const auto& r : required_columns())
        if (!log.find(r)) throw InputError(path, line, r, "required column '" + r + "' is missing from the header");
      // The columns' room up front (rows estimated from the file's size and its first MiB, at
      // most one row per 2 bytes a cell): growing them by doubling copied each column about
      // twice, with a page fault per fresh page (a third of the read of a 600,000-row log).
      const CsvSizeEstimate e = estimate_csv_size(path);
      const double most = static_cast<double>(e.bytes) / (2.0 * static_cast<double>(header.size()));
      const auto rows_room = static_cast<std::size_t>(std::min(1.02 * e.rows + 64, most));
      log.t.reserve(rows_room);
      advise_huge_pages(log.t);
      for (auto& v : log.values) {
        v.reserve(rows_room);
        advise_huge_pages(v);
      }
      return true;
    }
    if (cells.size() != header.size())
      throw InputError(path, line, "", "row has " + std::to_string(cells.size()) + " cells, the header has " +
                                           std::to_string(header.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (use[i] == -1) continue;
      double v = 0;
      if (!parse_cell(cells[i], &v))
        throw InputError(path, line, header[i], "'" + std::string(trim_cell(cells[i])) + "' is not a number");
      if (!std::isfinite(v))
        throw InputError(path, line, header[i], "NaN, infinite or empty value (row " + std::to_string(line) + ")");
      if (use[i] == -2) {
        if (!log.t.empty() && !(v > log.t.back()))
          throw InputError(path, line, "t",
                           "time does not increase: " + std::to_string(v) + " s after " + std::to_string(log.t.back()) + " s");
        log.t.push_back(v);
      } else {
        log.values[static_cast<std::size_t>(use[i])].push_back(v);
      }
    }
    ++rows;
    return true;
  });
  if (!have_header) throw InputError(path, 0, "", "the file is empty (no header row)");
  if (rows == 0) throw InputError(path, 1, "", "the file has a header but no data rows");
  const double dt = log.period();
  log.segments = split_at_gaps(log.t, gaps.gap_factor * dt, gaps.min_samples, &log.warnings);
  if (log.segments.empty())
    throw InputError(path, 0, "", "no segment of at least " + std::to_string(gaps.min_samples) + " gap-free samples");
  return log;
}

}  // namespace wallpush::logs
