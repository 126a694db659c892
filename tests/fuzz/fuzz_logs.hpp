// tests/fuzz/fuzz_logs.hpp: checks of the lab-log readers' promises (logs/wallpush/logs/log.hpp,
// streams.hpp) on an accepted input, and the shared body of the instrument-format targets (the
// input is one stream file read through a fixed mapping).
#pragma once

#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "wallpush/logs/log.hpp"
#include "wallpush/logs/streams.hpp"

namespace wallpush::fuzz {

/// A Log on one time base: strictly increasing finite times, every column as long as t and
/// finite, segments ordered, non-empty and inside [0, size()).
inline void check_log(const logs::Log& log) {
  if (!strictly_increasing(log.t)) broken("log times not finite and strictly increasing");
  if (log.names.size() != log.values.size()) broken("log names and columns differ in number");
  for (const auto& c : log.values) {
    if (c.size() != log.t.size()) broken("a log column is not as long as t");
    if (!all_finite(c)) broken("a log column holds a non-finite value");
  }
  std::size_t end = 0;
  for (const auto& s : log.segments) {
    if (s.begin < end || s.end <= s.begin || s.end > log.t.size()) broken("log segments out of order or range");
    end = s.end;
  }
  if (log.segments.empty()) broken("an accepted log has no segment");
  for (const auto& r : logs::required_columns())
    if (!log.has(r)) broken("an accepted log lacks a required column");
}

/// One stream as read: at least two samples, strictly increasing finite times, every mapped
/// column as long as t and finite, a positive gap threshold.
inline void check_stream(const logs::StreamData& d) {
  if (d.t.size() < 2) broken("an accepted stream has fewer than two samples");
  if (!strictly_increasing(d.t)) broken("stream times not finite and strictly increasing");
  if (d.names.size() != d.values.size()) broken("stream names and columns differ in number");
  for (const auto& c : d.values) {
    if (c.size() != d.t.size()) broken("a stream column is not as long as t");
    if (!all_finite(c)) broken("a stream column holds a non-finite value");
  }
  if (!(d.max_gap > 0) || !std::isfinite(d.max_gap)) broken("stream max_gap is not a positive finite number");
}

/// The body of an instrument-format target: `mapping` (YAML naming `stream_file`) is written
/// and parsed once; each input becomes `stream_file` and every stream of the mapping is read.
inline int fuzz_stream_file(const char* stream_file, const char* mapping, const std::uint8_t* data, std::size_t size) {
  static const logs::Mapping m = [&] {
    const std::string map = write_file("mapping.yaml", mapping);
    return logs::load_mapping(map);
  }();
  write_file(stream_file, data, size);
  for (const auto& s : m.streams) {
    logs::StreamData d;
    if (accepts([&] { d = logs::read_stream(m, s); })) check_stream(d);
  }
  return 0;
}

}  // namespace wallpush::fuzz
