// tests/fuzz/fuzz_ulog2csv.cpp: libFuzzer target for PX4 ulog2csv per-topic CSVs (and the plain
// `csv` stream format, the same reader): the input is a vehicle_attitude topic file, read
// through fixed mappings (timestamp in us with an FRD quaternion; a plain csv stream in s).
#include "fuzz_logs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return wallpush::fuzz::fuzz_stream_file("log_vehicle_attitude_0.csv", R"(streams:
  attitude:
    file: log_vehicle_attitude_0.csv
    format: ulog2csv
    quaternion: {w: "q[0]", x: "q[1]", y: "q[2]", z: "q[3]", frame: frd}
    columns:
      roll_rate: rollspeed
  plain:
    file: log_vehicle_attitude_0.csv
    format: csv
    time: {column: timestamp, unit: us}
    clock_offset: -1.0
    columns:
      thrust: {column: "q[0]", scale: 10, offset: 1}
)", data, size);
}
