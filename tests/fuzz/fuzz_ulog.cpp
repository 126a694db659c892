// tests/fuzz/fuzz_ulog.cpp: libFuzzer target for the raw PX4 ULog reader (header, flag bits and
// appended-data offsets, format/info/parameter definitions, subscriptions, data, strings, sync,
// dropouts): the input is a .ulg file, read through fixed mappings (the attitude topic with an
// FRD quaternion, a nested field of a second instance), then with every topic decoded.
#include "fuzz_logs.hpp"
#include "wallpush/logs/formats/ulog.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  fuzz::fuzz_stream_file("log.ulg", R"(streams:
  attitude:
    file: log.ulg
    format: ulog
    topic: vehicle_attitude_0
    quaternion: {w: "q[0]", x: "q[1]", y: "q[2]", z: "q[3]", frame: frd}
  nested:
    file: log.ulg
    format: ulog
    topic: vehicle_attitude_1
    time: {column: timestamp, unit: us}
    columns:
      thrust: {column: "rate[1].x", scale: 2}
)", data, size);
  // Every topic decoded: each column holds one value per data message read.
  const std::string file = (fuzz::scratch() / "log.ulg").string();
  logs::detail::UlogFile u;
  if (fuzz::accepts([&] { u = logs::detail::read_ulog(file); }))
    for (const auto& t : u.topics) {
      if (t.cols.size() != t.columns.size()) fuzz::broken("a decoded topic lacks columns");
      for (const auto& c : t.cols)
        if (c.size() != t.samples) fuzz::broken("a topic column is not one value per sample");
    }
  return 0;
}
