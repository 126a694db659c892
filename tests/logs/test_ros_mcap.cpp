// tests/logs/test_ros_mcap.cpp: MCAP files (mcap.hpp, P1-P3): the TU Delft manipulator's
// rosbag2 MCAP (version 9) against its metadata.yaml, its /rosout strings decoded with the
// schemas the file embeds; files written here from the specification, record by record, with
// chunks uncompressed, zstd and lz4 (compressed by libzstd and liblz4 themselves), without a
// summary, cut short at every byte, and damaged.
#include <gtest/gtest.h>
#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "real_files.hpp"
#include "wallpush/error.hpp"
#include "wallpush/logs/ros/cdr.hpp"
#include "wallpush/logs/ros/mcap.hpp"

namespace {

using namespace wallpush::logs::ros;
using wallpush::InputError;
using wallpush::fit::test::real;

using Bytes = std::vector<std::uint8_t>;

/// Little-endian MCAP fields and records, written from P1-P3.
struct Out {
  Bytes b;
  Out& n(std::uint64_t v, int size) {
    for (int i = 0; i < size; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    return *this;
  }
  Out& s(const std::string& t) {
    n(t.size(), 4);
    b.insert(b.end(), t.begin(), t.end());
    return *this;
  }
  Out& raw(const Bytes& r) {
    b.insert(b.end(), r.begin(), r.end());
    return *this;
  }
};
Bytes record(std::uint8_t op, const Bytes& content) {
  Out o;
  o.n(op, 1).n(content.size(), 8).raw(content);
  return o.b;
}
const Bytes kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

/// A geometry_msgs/Wrench in CDR (little endian): force (fx, 0, 0), torque (0, 0, tz).
Bytes wrench(double fx, double tz) {
  Out o;
  o.n(0x00000100, 4);  // encapsulation 00 01 00 00
  for (double v : {fx, 0.0, 0.0, 0.0, 0.0, tz}) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    o.n(u, 8);
  }
  return o.b;
}

Bytes schema_and_channel() {
  Out sc, ch;
  sc.n(1, 2).s("geometry_msgs/msg/Wrench").s("ros2msg").s("geometry_msgs/Vector3 force\ngeometry_msgs/Vector3 torque\n"
                                                           "================================================================================\n"
                                                           "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n");
  ch.n(7, 2).n(1, 2).s("/ft").s("cdr").n(0, 4);
  Bytes r = record(0x03, sc.b);
  const Bytes c = record(0x04, ch.b);
  r.insert(r.end(), c.begin(), c.end());
  return r;
}

Bytes message(std::uint64_t t, const Bytes& data) {
  Out m;
  m.n(7, 2).n(0, 4).n(t, 8).n(t, 8).raw(data);
  return record(0x05, m.b);
}

/// A file of three wrench messages in one chunk compressed with `compression`, optionally
/// with a summary (Statistics) and its DataEnd.
Bytes mcap_file(const std::string& compression, bool summary, bool good_crc = true) {
  Bytes inner = schema_and_channel();
  for (int i = 0; i < 3; ++i) {
    const Bytes m = message(1000 + static_cast<std::uint64_t>(i), wrench(1.5 * i, -0.25 * i));
    inner.insert(inner.end(), m.begin(), m.end());
  }
  Bytes packed = inner;
  if (compression == "zstd") {
    packed.resize(ZSTD_compressBound(inner.size()));
    packed.resize(ZSTD_compress(packed.data(), packed.size(), inner.data(), inner.size(), 3));
  } else if (compression == "lz4") {
    packed.resize(LZ4F_compressFrameBound(inner.size(), nullptr));
    packed.resize(LZ4F_compressFrame(packed.data(), packed.size(), inner.data(), inner.size(), nullptr));
  }
  const auto crc = static_cast<std::uint32_t>(crc32(0L, inner.data(), static_cast<uInt>(inner.size())));
  Out chunk;
  chunk.n(1000, 8).n(1002, 8).n(inner.size(), 8).n(good_crc ? crc : crc ^ 1u, 4).s(compression).n(packed.size(), 8).raw(packed);
  Out header;
  header.s("ros2").s("wallpush test");
  Out f;
  f.raw(kMagic).raw(record(0x01, header.b)).raw(record(0x06, chunk.b));
  if (summary) {
    Out stats;
    stats.n(3, 8).n(1, 2).n(1, 4).n(0, 4).n(0, 4).n(1, 4).n(1000, 8).n(1002, 8).n(0, 4);
    f.raw(record(0x0F, Bytes(4, 0))).raw(record(0x0B, stats.b));
  }
  Out footer;
  footer.n(0, 8).n(0, 8).n(0, 4);
  f.raw(record(0x02, footer.b)).raw(kMagic);
  return f.b;
}

std::string write(const Bytes& b, const std::string& name) {
  static const auto dir = wallpush::test::scratch("ros-mcap");
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return path;
}

struct Numbers : CdrVisitor {
  std::vector<std::pair<std::string, double>> v;
  void number(std::string_view p, double x) override { v.emplace_back(std::string(p), x); }
};

TEST(Mcap, ChunksUncompressedZstdAndLz4GiveTheSameMessages) {
  for (const std::string c : {"", "zstd", "lz4"}) {
    SCOPED_TRACE("compression '" + c + "'");
    const McapFile f(write(mcap_file(c, true), "w-" + c + ".mcap"));
    const McapInfo& i = f.info();
    EXPECT_EQ(i.profile, "ros2");
    EXPECT_EQ(i.messages, 3u);
    EXPECT_EQ(i.chunks, 1u);
    EXPECT_EQ(i.compressions.at(c), 1u);
    EXPECT_TRUE(i.summary);
    EXPECT_TRUE(i.notes.empty()) << i.notes.front();
    ASSERT_EQ(i.topic("/ft").size(), 1u);
    EXPECT_EQ(i.topic("/ft")[0]->first_ns, 1000u);
    EXPECT_EQ(i.topic("/ft")[0]->last_ns, 1002u);
    Definitions defs;
    defs.add_ros2msg(i.schemas.at(1).data, i.schemas.at(1).name, "schema");
    std::vector<double> fx, tz, times;
    f.for_each("/ft", [&](std::uint64_t t, std::span<const std::uint8_t> d) {
      Numbers n;
      decode_cdr(d, *defs.find("geometry_msgs/msg/Wrench"), defs, n);
      ASSERT_EQ(n.v.size(), 6u);
      fx.push_back(n.v[0].second);
      tz.push_back(n.v[5].second);
      times.push_back(static_cast<double>(t));
    });
    EXPECT_EQ(fx, (std::vector<double>{0.0, 1.5, 3.0}));
    EXPECT_EQ(tz, (std::vector<double>{0.0, -0.25, -0.5}));
    EXPECT_EQ(times, (std::vector<double>{1000, 1001, 1002}));
  }
}

TEST(Mcap, AFileWithoutSummaryIsReadByItsRecords) {
  const McapFile f(write(mcap_file("zstd", false), "nosummary.mcap"));
  EXPECT_EQ(f.info().messages, 3u);
  EXPECT_FALSE(f.info().summary);
  EXPECT_TRUE(f.info().notes.empty());
}

// Cut at every byte: refused (a damaged magic or chunk) or read up to the last whole record
// with a note; never more messages than the file has.
TEST(Mcap, AFileCutShortIsReadUpToItsLastWholeRecord) {
  const Bytes whole = mcap_file("", true);
  std::size_t noted = 0;
  for (std::size_t n = 0; n < whole.size(); ++n) {
    const std::string path = write(Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(n)), "cut.mcap");
    try {
      const McapFile f(path);
      EXPECT_LE(f.info().messages, 3u);
      if (!f.info().notes.empty()) ++noted;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.mcap"), std::string::npos);
    }
  }
  EXPECT_GT(noted, whole.size() / 2);
  // Cut inside the summary: every message is there, and the note says where the file ends.
  const McapFile f(write(Bytes(whole.begin(), whole.end() - 30), "cut-summary.mcap"));
  EXPECT_EQ(f.info().messages, 3u);
  ASSERT_FALSE(f.info().notes.empty());
  EXPECT_NE(f.info().notes[0].find("cut short at byte"), std::string::npos) << f.info().notes[0];
}

TEST(Mcap, DamageIsRefusedWithItsByte) {
  const auto refusal = [](const Bytes& b, const std::string& name) -> std::string {
    try {
      McapFile f(write(b, name));
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(refusal(mcap_file("", true, false), "crc.mcap").find("CRC-32"), std::string::npos);
  EXPECT_NE(refusal(mcap_file("lz4", true, false), "crc-lz4.mcap").find("CRC-32"), std::string::npos);
  Bytes magic = mcap_file("", true);
  magic[1] = 'X';
  EXPECT_NE(refusal(magic, "magic.mcap").find("MCAP magic"), std::string::npos);
  // A message whose channel no Channel record defines.
  Out header;
  header.s("ros2").s("t");
  Out f;
  f.raw(kMagic).raw(record(0x01, header.b)).raw(message(5, wrench(1, 1)));
  EXPECT_NE(refusal(f.b, "channel.mcap").find("channel 7"), std::string::npos);
  // A zstd chunk whose data is not zstd.
  Bytes z = mcap_file("zstd", true);
  for (std::size_t i = z.size() / 2; i < z.size() / 2 + 8; ++i) z[i] ^= 0x5A;
  EXPECT_NE(refusal(z, "zstd.mcap"), "accepted");
}

// The TU Delft bag in MCAP storage: its 22 messages counted per topic as metadata.yaml says,
// its /rosout strings decoded with the ros2msg schemas it embeds.
TEST(McapReal, TheTuDelftMcapBagAndItsRosoutStrings) {
  SKIP_WITHOUT_REALFILES();
  const McapFile f(real("ros2/ats_mcap/ros2bag_ats_2025-12-15_15-03-44_0.mcap"));
  const McapInfo& i = f.info();
  EXPECT_EQ(i.profile, "ros2");
  EXPECT_EQ(i.messages, 22u);
  EXPECT_TRUE(i.summary);
  EXPECT_TRUE(i.notes.empty());
  EXPECT_EQ(i.compressions.at(""), i.chunks);  // uncompressed chunks
  const std::pair<const char*, std::uint64_t> counts[] = {{"/rosout", 12}, {"/parameter_events", 10},
                                                          {"/servo/out/state", 0}, {"/events/write_split", 0},
                                                          {"/md/state", 0}, {"/references/sensor_in_contact", 0}};
  for (const auto& [topic, n] : counts) {
    ASSERT_EQ(i.topic(topic).size(), 1u) << topic;
    EXPECT_EQ(i.topic(topic)[0]->messages, n) << topic;
  }
  Definitions defs;
  for (const auto& [id, s] : i.schemas) {
    EXPECT_EQ(s.encoding, "ros2msg");
    defs.add_ros2msg(s.data, s.name, "schema " + std::to_string(id));
  }
  EXPECT_TRUE(defs.missing("rcl_interfaces/msg/Log").empty());
  struct Texts : CdrVisitor {
    std::vector<std::string> msg, name;
    void number(std::string_view, double) override {}
    void text(std::string_view p, std::string_view v) override {
      if (p == "msg") msg.emplace_back(v);
      if (p == "name") name.emplace_back(v);
    }
  } t;
  f.for_each("/rosout", [&](std::uint64_t, std::span<const std::uint8_t> d) {
    decode_cdr(d, *defs.find("rcl_interfaces/msg/Log"), defs, t);
  });
  ASSERT_EQ(t.msg.size(), 12u);
  EXPECT_EQ(t.msg[0], "Press SPACE for pausing/resuming");
  EXPECT_EQ(t.msg[7], "Recording...");
  EXPECT_EQ(t.name[0], "rosbag2_recorder");
}

}  // namespace
