// tests/fuzz/fuzz_ros_cdr.cpp: libFuzzer target for ROS 2 message definitions and the CDR
// decoder. The input is a ros2msg schema (the text before the first NUL byte, read as the type
// fuzz_msgs/msg/T with its `===` dependencies) and a serialised message (the bytes after it),
// decoded with that schema and the built-in types; an input without a schema (a NUL first) is
// decoded as the built-in type its second byte picks (the message starts after that byte). A refused definition is an InputError, a
// refused message a CdrError that names a byte inside the message; the decoder reads no leaf
// past the message's end.
#include <algorithm>
#include <string>

#include "fuzz_input.hpp"
#include "wallpush/logs/ros/cdr.hpp"

namespace {

using namespace wallpush::logs::ros;

/// Counts the leaves and checks that every path is non-empty.
struct Count : CdrVisitor {
  std::size_t leaves = 0;
  void number(std::string_view path, double) override {
    if (path.empty()) wallpush::fuzz::broken("a leaf without a path");
    ++leaves;
  }
  void text(std::string_view path, std::string_view) override { number(path, 0); }
};

constexpr const char* kBuiltins[] = {"geometry_msgs/msg/WrenchStamped", "geometry_msgs/msg/PoseStamped",
                                     "sensor_msgs/msg/JointState",      "sensor_msgs/msg/Imu",
                                     "nav_msgs/msg/Odometry",           "tf2_msgs/msg/TFMessage",
                                     "std_msgs/msg/String"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  const std::uint8_t* nul = std::find(data, data + size, std::uint8_t{0});
  const std::string schema(reinterpret_cast<const char*>(data), static_cast<std::size_t>(nul - data));
  std::span<const std::uint8_t> message(nul == data + size ? data + size : nul + 1, data + size);
  Definitions defs = builtin_definitions();
  std::string type;
  if (!schema.empty()) {
    if (!fuzz::accepts([&] { defs.add_ros2msg(schema, "fuzz_msgs/msg/T", "schema"); })) return 0;
    type = "fuzz_msgs/msg/T";
  } else {
    if (message.empty()) return 0;
    type = kBuiltins[message[0] % std::size(kBuiltins)];
    message = message.subspan(1);
  }
  const MessageDef* def = defs.find(type);
  if (!def) fuzz::broken("a parsed schema has no definition of its own type");
  Count c;
  try {
    decode_cdr(message, *def, defs, c);
  } catch (const CdrError& e) {
    if (e.offset() > message.size()) fuzz::broken("a CdrError names a byte past the message");
  }
  return 0;
}
