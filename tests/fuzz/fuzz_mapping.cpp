// tests/fuzz/fuzz_mapping.cpp: libFuzzer target for the fit's mapping file
// (logs/wallpush/logs/streams.hpp load_mapping) and the mapped log it describes (read_mapped_log: every stream, clock offsets
// given or estimated by cross-correlation, resampling, gap splitting). The streams it may name
// are the small sample files of tests/fuzz/fixtures/, copied beside the input.
#include <filesystem>

#include "fuzz_logs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  static const bool fixtures = [] {
    std::filesystem::copy(WALLPUSH_FUZZ_FIXTURES, fuzz::scratch(), std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
    return true;
  }();
  (void)fixtures;
  const std::string path = fuzz::write_file("mapping.yaml", data, size);
  logs::Log log;
  if (fuzz::accepts([&] { log = logs::load_log("", path); })) fuzz::check_log(log);
  return 0;
}
