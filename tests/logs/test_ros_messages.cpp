// tests/logs/test_ros_messages.cpp: ROS 2 message definitions (the .msg parser, ros2msg
// schemas, the px4_msgs folder of a real vehicle's bag) and the CDR decoder against messages
// serialised here by hand, byte by byte, in both byte orders (cdr.hpp, C1-C4).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "real_files.hpp"
#include "wallpush/error.hpp"
#include "wallpush/logs/ros/cdr.hpp"
#include "wallpush/logs/ros/msg_definitions.hpp"

namespace {

using namespace wallpush::logs::ros;
using wallpush::InputError;

/// A CDR writer written from C1-C4 for the tests: aligned primitives in either byte order.
class CdrWriter {
 public:
  explicit CdrWriter(bool little) : little_(little) { b_ = {0, static_cast<std::uint8_t>(little ? 1 : 0), 0, 0}; }
  template <class T>
  CdrWriter& put(T v) {
    while ((b_.size() - 4) % sizeof(T)) b_.push_back(0xAB);  // padding bytes of any value
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));  // this machine is little endian
    for (std::size_t i = 0; i < sizeof(T); ++i) b_.push_back(raw[little_ ? i : sizeof(T) - 1 - i]);
    return *this;
  }
  CdrWriter& str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    for (char c : s) b_.push_back(static_cast<std::uint8_t>(c));
    b_.push_back(0);
    return *this;
  }
  std::vector<std::uint8_t>& bytes() { return b_; }

 private:
  bool little_;
  std::vector<std::uint8_t> b_;
};

/// Collects the decoded leaves by path.
struct Leaves : CdrVisitor {
  std::map<std::string, double> numbers;
  std::map<std::string, std::int64_t> integers;
  std::map<std::string, std::string> texts;
  std::vector<std::string> order;
  void number(std::string_view p, double v) override {
    numbers[std::string(p)] = v;
    order.emplace_back(p);
  }
  void integer(std::string_view p, std::int64_t v) override {
    integers[std::string(p)] = v;
    number(p, static_cast<double>(v));
  }
  void text(std::string_view p, std::string_view v) override {
    texts[std::string(p)] = std::string(v);
    order.emplace_back(p);
  }
};

Leaves decode(std::vector<std::uint8_t>& bytes, const std::string& type, const Definitions& defs = builtin_definitions()) {
  const MessageDef* def = defs.find(type);
  EXPECT_NE(def, nullptr) << type;
  Leaves l;
  if (def) decode_cdr(bytes, *def, defs, l);
  return l;
}

TEST(RosMsg, TypeNamesAsBagsAndFilesWriteThem) {
  EXPECT_EQ(full_type_name("geometry_msgs/msg/Point"), "geometry_msgs/msg/Point");
  EXPECT_EQ(full_type_name("geometry_msgs/Point"), "geometry_msgs/msg/Point");
  EXPECT_EQ(full_type_name("Header"), "std_msgs/msg/Header");
  EXPECT_EQ(full_type_name("Point", "geometry_msgs"), "geometry_msgs/msg/Point");
  EXPECT_EQ(full_type_name("Point"), "");          // no package to resolve it in
  EXPECT_EQ(full_type_name("a/srv/B"), "");        // a service, not a message
  EXPECT_EQ(full_type_name("a//B"), "");
  EXPECT_EQ(full_type_name("a/b/c/D"), "");
  EXPECT_EQ(full_type_name("pkg/Ty-pe"), "");
}

TEST(RosMsg, FieldsArraysBoundsConstantsAndComments) {
  const MessageDef d = parse_msg("# a comment\n"
                                 "uint32 MESSAGE_VERSION = 0\n"
                                 "int8 LIMIT=3   # a constant without spaces\n"
                                 "float32[3] position # in metres\n"
                                 "string<=8 label\n"
                                 "Point[<=4] corners\n"
                                 "geometry_msgs/Vector3[] arrows\n"
                                 "float64 gain 1.5\n",
                                 "demo_msgs/msg/Demo", "demo.msg");
  ASSERT_EQ(d.fields.size(), 5u);
  EXPECT_EQ(d.fields[0].name, "position");
  EXPECT_EQ(d.fields[0].type, FieldType::float32);
  EXPECT_EQ(d.fields[0].array, ArrayKind::fixed);
  EXPECT_EQ(d.fields[0].array_size, 3u);
  EXPECT_EQ(d.fields[1].type, FieldType::string);
  EXPECT_EQ(d.fields[1].string_bound, 8u);
  EXPECT_EQ(d.fields[2].message_type, "demo_msgs/msg/Point");  // bare: the file's package
  EXPECT_EQ(d.fields[2].array, ArrayKind::bounded);
  EXPECT_EQ(d.fields[2].array_size, 4u);
  EXPECT_EQ(d.fields[3].message_type, "geometry_msgs/msg/Vector3");
  EXPECT_EQ(d.fields[3].array, ArrayKind::unbounded);
  EXPECT_EQ(d.fields[4].name, "gain");  // a default value is not part of the wire
  // An empty message is one uint8 on the wire.
  const MessageDef e = parse_msg("# nothing\n", "std_msgs/msg/Empty", "built-in");
  ASSERT_EQ(e.fields.size(), 1u);
  EXPECT_EQ(e.fields[0].type, FieldType::uint8);
}

TEST(RosMsg, MalformedLinesAreRefusedWithTheirLine) {
  const auto refused = [](const std::string& text) -> std::pair<int, std::string> {
    try {
      parse_msg(text, "p/msg/T", "t.msg");
    } catch (const InputError& e) {
      return {e.line(), e.key()};
    }
    return {-1, ""};
  };
  EXPECT_EQ(refused("float64 x\nfloat64\n").first, 2);
  EXPECT_EQ(refused("float64[0] x\n"), (std::pair<int, std::string>{1, "x"}));
  EXPECT_EQ(refused("float64[-1] x\n").first, 1);
  EXPECT_EQ(refused("int32<=3 x\n").first, 1);
  EXPECT_EQ(refused("a/b/c/D x\n").first, 1);
  EXPECT_EQ(refused("float64 9x\n").first, 1);
}

TEST(RosMsg, Ros2msgSchemasCarryTheirDependencies) {
  Definitions defs;
  defs.add_ros2msg("builtin_interfaces/Time stamp\nuint8 level\nstring name\n"
                   "================================================================================\n"
                   "MSG: builtin_interfaces/Time\n"
                   "int32 sec\nuint32 nanosec\n",
                   "rcl_interfaces/msg/Log", "schema 1");
  EXPECT_EQ(defs.names(), (std::vector<std::string>{"builtin_interfaces/msg/Time", "rcl_interfaces/msg/Log"}));
  EXPECT_TRUE(defs.missing("rcl_interfaces/msg/Log").empty());
  EXPECT_EQ(defs.find("rcl_interfaces/Log")->fields.size(), 3u);
  EXPECT_EQ(defs.find("builtin_interfaces/msg/Time")->fields[1].type, FieldType::uint32);
  Definitions broken;
  EXPECT_THROW(broken.add_ros2msg("int32 a\n=====\nnot a header\n", "p/msg/T", "s"), InputError);
  EXPECT_EQ(broken.missing("p/msg/T"), (std::vector<std::string>{"p/msg/T"}));
}

TEST(RosMsg, BuiltInStandardTypesAreComplete) {
  const Definitions& d = builtin_definitions();
  for (const char* t : {"std_msgs/msg/Header", "geometry_msgs/msg/PoseStamped", "geometry_msgs/msg/TwistStamped",
                        "geometry_msgs/msg/WrenchStamped", "geometry_msgs/msg/TransformStamped", "nav_msgs/msg/Odometry",
                        "sensor_msgs/msg/Imu", "sensor_msgs/msg/JointState", "tf2_msgs/msg/TFMessage"})
    EXPECT_TRUE(d.missing(t).empty()) << t;
  EXPECT_EQ(d.missing("px4_msgs/msg/SensorCombined"), (std::vector<std::string>{"px4_msgs/msg/SensorCombined"}));
}

// The .msg files of the real vehicle's bag (ros2/px4_msgs, 225 files) all parse; two layouts
// checked field by field against the files.
TEST(RosMsgReal, ThePx4MsgsFolderOfTheTuDelftBag) {
  SKIP_WITHOUT_REALFILES();
  Definitions defs;
  defs.add_folder(wallpush::fit::test::real("ros2/px4_msgs"));
  EXPECT_EQ(defs.names().size(), 225u);  // the folder's LICENSE is not a definition
  const MessageDef* s = defs.find("px4_msgs/msg/SensorCombined");
  ASSERT_NE(s, nullptr);
  std::vector<std::string> names;
  for (const auto& f : s->fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"timestamp", "gyro_rad", "gyro_integral_dt", "accelerometer_timestamp_relative",
                                             "accelerometer_m_s2", "accelerometer_integral_dt", "accelerometer_clipping",
                                             "gyro_clipping", "accel_calibration_count", "gyro_calibration_count"}));
  const MessageDef* t = defs.find("px4_msgs/msg/TrajectorySetpoint");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->fields.size(), 7u);
  EXPECT_EQ(t->fields[1].name, "position");
  EXPECT_EQ(t->fields[1].array_size, 3u);
  EXPECT_EQ(t->fields[1].type, FieldType::float32);
  for (const std::string& n : defs.names()) EXPECT_TRUE(defs.missing(n).empty()) << n << " needs a type the folder lacks";
}

/// A geometry_msgs/WrenchStamped as ROS 2 writes it, in the given byte order.
std::vector<std::uint8_t> wrench_stamped(bool little) {
  CdrWriter w(little);
  w.put<std::int32_t>(1726836632).put<std::uint32_t>(123456789).str("bota");
  for (double v : {4.5, -0.25, 1e-3, 0.0, -7.0, 3.125}) w.put<double>(v);
  return w.bytes();
}

TEST(Cdr, WrenchStampedInBothByteOrders) {
  for (bool little : {true, false}) {
    auto bytes = wrench_stamped(little);
    ASSERT_EQ(bytes.size(), 4u + 4 + 4 + 4 + 5 + 7 + 48);  // header, stamp, length, "bota\0", pad to 8, six float64
    const Leaves l = decode(bytes, "geometry_msgs/msg/WrenchStamped");
    EXPECT_EQ(l.numbers.at("header/stamp/sec"), 1726836632.0);
    EXPECT_EQ(l.numbers.at("header/stamp/nanosec"), 123456789.0);
    EXPECT_EQ(l.texts.at("header/frame_id"), "bota");
    EXPECT_EQ(l.numbers.at("wrench/force/x"), 4.5);
    EXPECT_EQ(l.numbers.at("wrench/force/y"), -0.25);
    EXPECT_EQ(l.numbers.at("wrench/force/z"), 1e-3);
    EXPECT_EQ(l.numbers.at("wrench/torque/x"), 0.0);
    EXPECT_EQ(l.numbers.at("wrench/torque/y"), -7.0);
    EXPECT_EQ(l.numbers.at("wrench/torque/z"), 3.125);
    EXPECT_EQ(l.order.front(), "header/stamp/sec");
    EXPECT_EQ(l.order.back(), "wrench/torque/z");
  }
}

TEST(Cdr, SequencesFixedArraysNestedAndEmptyStrings) {
  // sensor_msgs/JointState: header, string[] name, float64[] position, velocity, effort.
  CdrWriter w(true);
  w.put<std::int32_t>(5).put<std::uint32_t>(6).put<std::uint32_t>(0);  // empty frame_id written as length 0
  w.put<std::uint32_t>(2).str("shoulder").str("");
  w.put<std::uint32_t>(2).put<double>(0.5).put<double>(-1.5);
  w.put<std::uint32_t>(0);
  w.put<std::uint32_t>(1).put<double>(2.0);
  const Leaves l = decode(w.bytes(), "sensor_msgs/msg/JointState");
  EXPECT_EQ(l.texts.at("header/frame_id"), "");
  EXPECT_EQ(l.texts.at("name[0]"), "shoulder");
  EXPECT_EQ(l.texts.at("name[1]"), "");
  EXPECT_EQ(l.numbers.at("position[1]"), -1.5);
  EXPECT_EQ(l.numbers.count("velocity[0]"), 0u);
  EXPECT_EQ(l.numbers.at("effort[0]"), 2.0);
  // A fixed array of float32 and 64-bit integers (exact through integer()).
  Definitions d;
  d.add(parse_msg("uint64 timestamp\nfloat32[3] gyro\nint8 small\nint64 big\nbool ok", "px4_msgs/msg/Probe", "t"));
  CdrWriter p(false);
  p.put<std::uint64_t>(9007199254740993ull).put<float>(0.5f).put<float>(-2.0f).put<float>(1e-3f).put<std::int8_t>(-3);
  p.put<std::int64_t>(-5).put<std::uint8_t>(1);
  const Leaves q = decode(p.bytes(), "px4_msgs/msg/Probe", d);
  EXPECT_EQ(q.integers.at("timestamp"), 9007199254740993);  // 2^53 + 1: beyond a double
  EXPECT_EQ(q.numbers.at("gyro[2]"), static_cast<double>(1e-3f));
  EXPECT_EQ(q.numbers.at("small"), -3.0);
  EXPECT_EQ(q.integers.at("big"), -5);
  EXPECT_EQ(q.numbers.at("ok"), 1.0);
}

TEST(Cdr, DamageIsRefusedWithItsOffsetAndField) {
  const auto refusal = [](std::vector<std::uint8_t> b, const std::string& type) -> std::pair<std::size_t, std::string> {
    try {
      decode(b, type);
    } catch (const CdrError& e) {
      return {e.offset(), e.path()};
    }
    return {0, "accepted"};
  };
  auto good = wrench_stamped(true);
  // Cut anywhere inside: refused, never read past the end.
  for (std::size_t n = 0; n < good.size(); ++n) {
    std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_NE(refusal(cut, "geometry_msgs/msg/WrenchStamped").second, "accepted") << n << " bytes";
  }
  // A string length far past the end, and a string without its NUL.
  auto longer = good;
  longer[12] = 0xff;
  EXPECT_EQ(refusal(longer, "geometry_msgs/msg/WrenchStamped"), (std::pair<std::size_t, std::string>{12, "header/frame_id"}));
  auto no_nul = good;
  no_nul[20] = 'x';
  EXPECT_EQ(refusal(no_nul, "geometry_msgs/msg/WrenchStamped"), (std::pair<std::size_t, std::string>{20, "header/frame_id"}));
  // A sequence count beyond the bytes left.
  CdrWriter j(true);
  j.put<std::int32_t>(0).put<std::uint32_t>(0).str("").put<std::uint32_t>(0x40000000u);
  EXPECT_EQ(refusal(j.bytes(), "sensor_msgs/msg/JointState").second, "name");
  // Parameter-list and XCDR2 encapsulations.
  auto pl = good;
  pl[1] = 3;
  EXPECT_EQ(refusal(pl, "geometry_msgs/msg/WrenchStamped").first, 0u);
  // A nested type the definitions lack.
  Definitions d;
  d.add(parse_msg("px4_msgs/Missing m", "px4_msgs/msg/Outer", "t"));
  std::vector<std::uint8_t> b = {0, 1, 0, 0, 1};
  Leaves l;
  EXPECT_THROW(decode_cdr(b, *d.find("px4_msgs/msg/Outer"), d, l), CdrError);
}

TEST(Cdr, NestingDeeperThanTheLimitIsRefused) {
  Definitions d;
  for (int i = 0; i <= kMaxCdrDepth + 1; ++i)
    d.add(parse_msg("p/T" + std::to_string(i + 1) + " next", "p/msg/T" + std::to_string(i), "t"));
  std::vector<std::uint8_t> b(64, 0);
  b[1] = 1;
  Leaves l;
  try {
    decode_cdr(b, *d.find("p/msg/T0"), d, l);
    ADD_FAILURE() << "accepted";
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper"), std::string::npos) << e.what();
  }
}

}  // namespace
