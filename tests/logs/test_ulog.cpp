// tests/fit/test_ulog.cpp: the raw ULog reader (logs/wallpush/logs/formats/ulog.*) on small files
// written here byte by byte: nested types, padding, arrays, multi-instance topics, remove and
// re-subscribe, a log cut at power-off, a stream mapping through `format: ulog`, and damaged files
// each refused in one line naming the file and the byte offset (the real logs: test_real_files).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "fit_test_util.hpp"
#include "wallpush/logs/formats/ulog.hpp"
#include "wallpush/logs/mapping.hpp"
#include "wallpush/logs/streams.hpp"

namespace wallpush::fit {
namespace {

using test::expect_input_error;
using test::TempDir;

/// Little-endian bytes of `v` (n bytes).
std::string le(std::uint64_t v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}
std::string f32(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  return le(u, 4);
}

/// A ULog file built message by message.
struct UlogBytes {
  std::string b = std::string("ULog\x01\x12\x35", 7) + '\x01' + le(1000000, 8);
  UlogBytes& msg(char type, const std::string& payload) {
    b += le(payload.size(), 2) + type + payload;
    return *this;
  }
  UlogBytes& format(const std::string& f) { return msg('F', f); }
  UlogBytes& info(const std::string& key, const std::string& value) {
    return msg('I', static_cast<char>(key.size()) + key + value);
  }
  UlogBytes& add(int multi, int id, const std::string& name) { return msg('A', static_cast<char>(multi) + le(id, 2) + name); }
  UlogBytes& data(int id, const std::string& fields) { return msg('D', le(id, 2) + fields); }
};

/// The formats of the tests: a nested vec3, an attitude with padding (trailing, not logged).
UlogBytes definitions() {
  UlogBytes u;
  u.info("char[3] sys_name", "PX4").format("vec3:float x;float y;float z;");
  u.format("vehicle_attitude:uint64_t timestamp;float[4] q;vec3[2] rate;uint8_t counter;uint8_t[3] _padding0;");
  return u;
}

/// One attitude sample: timestamp, q, rate[0..1], counter (the trailing padding left out).
std::string attitude(std::uint64_t t_us, float w, float z, float rx, std::uint8_t counter) {
  std::string s = le(t_us, 8) + f32(w) + f32(0) + f32(0) + f32(z);
  s += f32(rx) + f32(2) + f32(3) + f32(-rx) + f32(-2) + f32(-3);
  return s + static_cast<char>(counter);
}

/// A file with two attitude instances, a remove and a re-subscribe, a dropout and a string.
std::string good_log() {
  UlogBytes u = definitions();
  u.add(0, 3, "vehicle_attitude").add(1, 7, "vehicle_attitude");
  u.data(3, attitude(2000000, 1, 0, 0.5f, 1)).data(7, attitude(2000100, 0, 1, 9, 9));
  u.msg('O', le(120, 2)).msg('L', std::string("6") + le(2000200, 8) + "hello");
  u.data(3, attitude(2010000, 0.5f, 0.5f, 0.25f, 2) + std::string(3, '\0'));  // with its padding
  u.msg('R', le(3, 2)).add(0, 4, "vehicle_attitude");
  u.data(4, attitude(2020000, 0.25f, 0.75f, -1, 3));
  return u.b;
}

TEST(Ulog, NestedArraysPaddingInstancesAndResubscriptionAreRead) {
  TempDir d;
  const detail::UlogFile u = detail::read_ulog(d.write("a.ulg", good_log()));
  EXPECT_EQ(u.start_us, 1000000u);
  EXPECT_EQ(u.info.at("sys_name"), "PX4");
  ASSERT_EQ(u.topics.size(), 2u);  // instance 0 again after its remove: one topic
  const detail::UlogTopic& a = u.topics[0];
  EXPECT_EQ(a.key(), "vehicle_attitude_0");
  EXPECT_EQ(a.columns, (std::vector<std::string>{"timestamp", "q[0]", "q[1]", "q[2]", "q[3]", "rate[0].x", "rate[0].y",
                                                  "rate[0].z", "rate[1].x", "rate[1].y", "rate[1].z", "counter"}));
  ASSERT_EQ(a.samples, 3u);
  EXPECT_EQ(a.cols[0], (std::vector<double>{2000000, 2010000, 2020000}));
  EXPECT_EQ(a.cols[1], (std::vector<double>{1, 0.5, 0.25}));
  EXPECT_EQ(a.cols[5], (std::vector<double>{0.5, 0.25, -1}));
  EXPECT_EQ(a.cols[8], (std::vector<double>{-0.5, -0.25, 1}));
  EXPECT_EQ(a.cols[11], (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(u.topics[1].key(), "vehicle_attitude_1");
  EXPECT_EQ(u.topics[1].cols[11], (std::vector<double>{9}));
  EXPECT_EQ(u.dropouts, 1u);
  EXPECT_DOUBLE_EQ(u.dropout_s, 0.12);
  ASSERT_EQ(u.logged.size(), 1u);
  EXPECT_EQ(u.logged[0].text, "hello");
  EXPECT_EQ(u.logged[0].timestamp_us, 2000200u);
}

TEST(Ulog, AStreamMappedThroughTheUlogFormatHasItsTimeInSecondsAndItsColumns) {
  TempDir d;
  d.write("a.ulg", good_log());
  const std::string map = d.write("map.yaml",
                                  "streams:\n  att:\n    file: a.ulg\n    format: ulog\n    topic: vehicle_attitude_0\n"
                                  "    columns: {thrust: {column: \"rate[1].x\", scale: 2}, torque_roll: counter}\n");
  const Mapping m = load_mapping(map);
  const StreamData s = read_stream(m, m.streams[0]);
  ASSERT_EQ(s.t.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(s.t[i], 2.0 + 0.01 * static_cast<double>(i), 1e-12);  // us -> s
  EXPECT_EQ(s.values[0], (std::vector<double>{-1, -0.5, 2}));
  EXPECT_EQ(s.values[1], (std::vector<double>{1, 2, 3}));
  // A `topic` on another format, and a ulog stream without one, are refused in the mapping.
  const InputError e = expect_input_error([&] {
    load_mapping(d.write("m2.yaml", "streams:\n  att:\n    file: a.ulg\n    format: ulog\n    columns: {thrust: q}\n"));
  });
  EXPECT_EQ(e.key(), "streams.att.topic");
  expect_input_error([&] {
    load_mapping(d.write("m3.yaml", "streams:\n  att:\n    file: a.csv\n    topic: x_0\n    columns: {thrust: q}\n"));
  });
}

TEST(Ulog, ALogCutOffInItsDataSectionIsReadUpToTheCutWithANote) {
  TempDir d;
  const std::string full = good_log();
  const detail::UlogFile u = detail::read_ulog(d.write("cut.ulg", full.substr(0, full.size() - 5)));
  EXPECT_EQ(u.topics[0].samples, 2u);  // the last sample is cut
  ASSERT_EQ(u.notes.size(), 1u);
  // The last message: 3 header bytes, the msg_id and 49 bytes of fields.
  EXPECT_NE(u.notes[0].find("at byte " + std::to_string(full.size() - 54) + ": a 'D' message of 51 bytes with only 46 left"),
            std::string::npos)
      << u.notes[0];
}

TEST(Ulog, AMessageCutBeforeTheAppendedDataIsSkippedAndTheAppendedSamplesRead) {
  UlogBytes u;
  u.msg('B', std::string(8, '\0') + '\x01' + std::string(31, '\0'));  // incompat bit 0: data appended
  u.b += definitions().b.substr(16);
  u.add(0, 3, "vehicle_attitude").data(3, attitude(2000000, 1, 0, 0, 1));
  u.b += le(51, 2) + "D" + le(3, 2);  // a data message cut off when logging stopped
  const std::size_t offset = u.b.size();
  u.b.replace(16 + 3 + 16, 8, le(offset, 8));  // the first appended-data offset
  u.data(3, attitude(2010000, 1, 0, 0, 2));
  TempDir d;
  const detail::UlogFile f = detail::read_ulog(d.write("a.ulg", u.b));
  EXPECT_TRUE(f.appended);
  EXPECT_EQ(f.appended_offsets, (std::vector<std::uint64_t>{offset}));
  ASSERT_EQ(f.topics.size(), 1u);
  EXPECT_EQ(f.topics[0].cols[11], (std::vector<double>{1, 2}));
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("at byte " + std::to_string(offset - 5) + ": a 'D' message of 51 bytes with only 2 left before "
                            "the appended data at byte " + std::to_string(offset)),
            std::string::npos)
      << f.notes[0];
}

/// The one-line refusal of `bytes`: names the file and contains `part`.
void expect_refused(const std::string& bytes, const std::string& part) {
  TempDir d;
  const std::string file = d.write("bad.ulg", bytes);
  const InputError e = expect_input_error([&] { detail::read_ulog(file); });
  EXPECT_EQ(e.file(), file);
  EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
}

TEST(Ulog, DamagedFilesAreRefusedInOneLineWithTheByteOffset) {
  const std::string good = good_log();
  expect_refused(good.substr(0, 10), "at byte 0: the file is 10 bytes long, shorter than the 16-byte ULog header");
  std::string magic = good;
  magic[3] = 'X';
  expect_refused(magic, "at byte 0: not a ULog file");
  // A format message claiming 500 bytes of which 47 are in the file.
  expect_refused(UlogBytes().b + le(500, 2) + "Fvehicle_attitude:uint64_t timestamp;float[4] q;",
                 "at byte 16: a 'F' message of 500 bytes with only 47 left: the file is truncated in its definitions section");
  // A field of a type no format defines, found when the topic is subscribed.
  UlogBytes nested;
  nested.format("pos:uint64_t timestamp;vec3 p;");
  const std::size_t add_at = nested.b.size();
  nested.add(0, 0, "pos");
  expect_refused(nested.b, "at byte " + std::to_string(add_at) + ": unknown type 'vec3'");
  // Data for a msg_id no subscription names.
  UlogBytes orphan = definitions();
  orphan.add(0, 3, "vehicle_attitude");
  const std::size_t data_at = orphan.b.size();
  orphan.data(5, attitude(1, 1, 0, 0, 0));
  expect_refused(orphan.b, "at byte " + std::to_string(data_at) + ": a data message for msg_id 5, which no subscription");
  // ... and after its remove.
  UlogBytes removed = definitions();
  removed.add(0, 3, "vehicle_attitude").msg('R', le(3, 2)).data(3, attitude(1, 1, 0, 0, 0));
  expect_refused(removed.b, "a data message for msg_id 3");
  // A format containing itself, a data message shorter than its format, unknown incompat bits.
  UlogBytes loop;
  loop.format("a:uint64_t timestamp;b x;").format("b:a y;").add(0, 0, "a");
  expect_refused(loop.b, "nested more than 8 deep");
  UlogBytes shortdata = definitions();
  shortdata.add(0, 3, "vehicle_attitude").data(3, le(1, 8));
  expect_refused(shortdata.b, "a data message of 8 bytes for 'vehicle_attitude_0', whose format has 49 to 52");
  expect_refused(UlogBytes().msg('B', std::string(8, '\0') + '\x02' + std::string(31, '\0')).b,
                 "at byte 16: unknown incompatible flag bits");
  // Appended-data offsets past the end of the file.
  expect_refused(UlogBytes().msg('B', std::string(8, '\0') + '\x01' + std::string(7, '\0') + le(99999, 8) + std::string(16, '\0')).b,
                 "appended-data offset 99999");
  // An info key longer than its message, an array length that is not a number.
  expect_refused(UlogBytes().msg('I', std::string("\x30") + "char[3] k").b, "whose key (48 bytes) runs past its end");
  expect_refused(UlogBytes().format("t:float[4x] q;").b, "field 'float[4x] q': bad array length");
}

}  // namespace
}  // namespace wallpush::fit
