// tests/fuzz/fuzz_sqlite_bag.cpp: libFuzzer target for the rosbag2 sqlite3 reader: the input is a
// .db3 file (a damaged database, tables of the wrong shape, blobs that are no CDR), opened alone
// (no metadata.yaml), its topics counted and every message of a topic of a built-in type
// decoded. A refused database is an InputError naming it; counts add up to the messages.
#include <string>

#include "fuzz_ros.hpp"
#include "wallpush/logs/ros/sqlite_bag.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  using namespace wallpush::logs::ros;
  const std::string file = fuzz::write_file("bag.db3", data, size);
  fuzz::accepts([&] {
    const SqliteBag bag(file);
    std::uint64_t sum = 0;
    for (const BagTopic& t : bag.info().topics) sum += t.messages;
    if (sum > bag.info().messages) fuzz::broken("topic counts exceed the bag's messages");
    for (const BagTopic& t : bag.info().topics) {
      const MessageDef* def = builtin_definitions().find(t.type);
      std::uint64_t seen = 0;
      bag.for_each(t.name, [&](std::int64_t, std::span<const std::uint8_t> bytes) {
        ++seen;
        fuzz::decode_checked(bytes, def, builtin_definitions());
      });
      if (seen != t.messages) fuzz::broken("a topic's messages differ from its count");
    }
  });
  return 0;
}
