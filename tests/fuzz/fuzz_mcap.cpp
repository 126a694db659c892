// tests/fuzz/fuzz_mcap.cpp: libFuzzer target for the MCAP reader: the input is an .mcap file
// (magic, records, chunks uncompressed, zstd or lz4, a summary, a cut-off end), scanned, then
// every topic's messages read again and, where a ros2msg schema parses, decoded. A refused file
// is an InputError naming it; the second scan finds the messages the first counted.
#include <string>

#include "fuzz_ros.hpp"
#include "wallpush/logs/ros/mcap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  using namespace wallpush::logs::ros;
  const std::string file = fuzz::write_file("log.mcap", data, size);
  fuzz::accepts([&] {
    const McapFile f(file);
    Definitions defs = builtin_definitions();
    for (const auto& entry : f.info().schemas) {
      const McapSchema& s = entry.second;  // a named reference: lambdas may not capture a structured binding
      if (s.encoding == "ros2msg" && !s.data.empty()) fuzz::accepts([&] { defs.add_ros2msg(s.data, s.name, "schema"); });
    }
    for (const McapChannel& c : f.info().channels) {
      const auto it = f.info().schemas.find(c.schema_id);
      const MessageDef* def = it == f.info().schemas.end() ? nullptr : defs.find(it->second.name);
      std::uint64_t seen = 0;
      f.for_each(c.topic, [&](std::uint64_t, std::span<const std::uint8_t> bytes) {
        ++seen;
        fuzz::decode_checked(bytes, def, defs);
      });
      std::uint64_t counted = 0;
      for (const McapChannel* k : f.info().topic(c.topic)) counted += k->messages;
      if (seen != counted) fuzz::broken("the second scan finds other messages than the first counted");
    }
  });
  return 0;
}
