// tests/fuzz/fuzz_canonical_log.cpp: libFuzzer target for the canonical lab-log CSV reader
// (logs/wallpush/logs/log.hpp read_canonical_log): header, required columns, numbers, increasing
// time, gap splitting. An accepted log must keep the Log promises (check_log).
#include "fuzz_logs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  const std::string path = fuzz::write_file("log.csv", data, size);
  // The program's gap options, then segments of two samples so that short inputs get through.
  for (const logs::GapOptions& gaps : {logs::GapOptions{}, logs::GapOptions{3.0, 2}}) {
    logs::Log log;
    if (fuzz::accepts([&] { log = logs::read_canonical_log(path, gaps); })) fuzz::check_log(log);
  }
  return 0;
}
