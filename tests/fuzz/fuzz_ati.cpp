// tests/fuzz/fuzz_ati.cpp: libFuzzer target for the ATI F/T demo-software CSV reader (metadata
// rows, counts per unit, status words, RDT sequence gaps): the input is the sensor file, read
// through two fixed mappings (time from the RDT sequence, and from the F/T sequence in ms).
#include "fuzz_logs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wallpush::fuzz::fuzz_stream_file("ft.csv", R"(rate: 1000
min_segment: 0.05
streams:
  sequence:
    file: ft.csv
    format: ati
    columns:
      force_normal: {column: Fz, scale: -1}
      force_lateral: Fy
      force_vertical: Fx
      torque_yaw: Tz
  ft_sequence:
    file: ft.csv
    format: ati
    time: {column: F/T Sequence, unit: ms}
    columns:
      force_normal: {column: Fz, scale: -1}
)", data, size);
}
