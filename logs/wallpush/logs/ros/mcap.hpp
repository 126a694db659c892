// wallpush/logs/ros/mcap.hpp: MCAP files (rosbag2's default storage), written from the MCAP
// format specification (major version 0):
//   (P1) file = magic, Header record, data section, [summary section], [summary offsets],
//        Footer record, magic; magic = 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n';
//   (P2) record = opcode (uint8), content length (uint64), content; integers little endian,
//        a string is a uint32 length and its bytes, a map a uint32 byte length and its pairs;
//   (P3) Schema 0x03 (id u16, name, encoding, data: u32 length + bytes), Channel 0x04 (id u16,
//        schema id u16, topic, message encoding, metadata map), Message 0x05 (channel id u16,
//        sequence u32, log time u64 ns, publish time u64 ns, the rest its data), Chunk 0x06
//        (start and end time u64, uncompressed size u64, uncompressed CRC-32 u32 (0: none),
//        compression: "", "zstd" or "lz4" (LZ4 frame), records: u64 length + bytes holding
//        Schema, Channel and Message records), Statistics 0x0B (message count u64, schema
//        count u16, channel count u32, attachment, metadata and chunk counts u32, start and
//        end time u64, per-channel message counts map<u16, u64>), DataEnd 0x0F, Footer 0x02;
//        every other record (Message Index, Chunk Index, Attachment and its index, Metadata and
//        its index, Summary Offset, records of opcodes the reader does not know) is skipped by
//        its length.
// The reader scans the records in file order (it needs no summary, and checks the counts
// against the summary's Statistics when there is one); a file cut short is read up to its last
// whole record with a note saying where; every length is checked against the bytes left and a
// chunk's uncompressed size against kMaxMcapChunk before anything is allocated.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace wallpush::logs::ros {

/// Largest uncompressed chunk the reader accepts, bytes.
inline constexpr std::uint64_t kMaxMcapChunk = std::uint64_t{1} << 31;

/// A schema record: for ROS 2, name = the type (`pkg/msg/T`), encoding `ros2msg`, data its text.
struct McapSchema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

/// A channel record with what the scan counted of it.
struct McapChannel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;  ///< message_encoding `cdr` for ROS 2
  std::uint64_t messages = 0;
  std::uint64_t first_ns = 0, last_ns = 0;  ///< log times of the first and last message, ns
};

/// What an MCAP file holds.
struct McapInfo {
  std::string file;
  std::string profile, library;                ///< the Header record's (profile `ros2` for rosbag2)
  std::map<std::uint16_t, McapSchema> schemas;
  std::vector<McapChannel> channels;           ///< by first appearance
  std::uint64_t messages = 0, chunks = 0;
  std::map<std::string, std::uint64_t> compressions;  ///< chunks per compression ("" = none)
  bool summary = false;                        ///< a summary section with Statistics was read
  std::vector<std::string> notes;              ///< a cut-off end, counts that disagree, ...

  /// The channels of a topic (one per publisher).
  std::vector<const McapChannel*> topic(const std::string& name) const;
};

/// An MCAP file read into memory.
class McapFile {
 public:
  /// Reads and scans `path`. Throws InputError naming the file and the byte offset of a bad
  /// magic, a record that does not fit its length, a chunk that does not decompress or fails
  /// its CRC, a message of an unknown channel.
  explicit McapFile(const std::string& path);

  const McapInfo& info() const { return info_; }

  /// Calls f(log time in ns, serialised message) for every message of `topic`, file order.
  void for_each(const std::string& topic,
                const std::function<void(std::uint64_t, std::span<const std::uint8_t>)>& f) const;

 private:
  std::vector<std::uint8_t> bytes_;
  McapInfo info_;
};

}  // namespace wallpush::logs::ros
