// wallpush/logs/ros/mcap.cpp: the MCAP reader (mcap.hpp, P1-P3): one scan of the records in
// file order, chunks decompressed through libzstd and liblz4 (LZ4 frame) and checked by zlib's
// CRC-32.
#include "wallpush/logs/ros/mcap.hpp"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "wallpush/error.hpp"

namespace wallpush::logs::ros {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kStatistics = 0x0B
};

/// Where a record lies, for errors: its file offset, or its chunk's and its offset inside the
/// chunk's records.
struct Where {
  const std::string& file;
  std::size_t chunk_offset = 0;  ///< 0: not in a chunk
  std::string at(std::size_t offset) const {
    return chunk_offset ? "byte " + std::to_string(offset) + " of the records of the chunk at byte " +
                              std::to_string(chunk_offset)
                        : "byte " + std::to_string(offset);
  }
  [[noreturn]] void fail(std::size_t offset, const std::string& problem) const {
    throw InputError(file, 0, "", at(offset) + ": " + problem);
  }
};

/// Little-endian fields of one record's content (P2), each checked against the content's end.
class Fields {
 public:
  Fields(std::span<const std::uint8_t> c, std::size_t offset, const Where& w) : c_(c), offset_(offset), w_(w) {}
  std::uint64_t integer(std::size_t n) {
    need(n);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= std::uint64_t{c_[pos_ + i]} << (8 * i);
    pos_ += n;
    return v;
  }
  std::uint16_t u16() { return static_cast<std::uint16_t>(integer(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(integer(4)); }
  std::uint64_t u64() { return integer(8); }
  std::span<const std::uint8_t> bytes(std::uint64_t n) {
    need(n);
    const auto s = c_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::string text() {
    const auto s = bytes(u32());
    return std::string(s.begin(), s.end());
  }
  std::span<const std::uint8_t> rest() { return bytes(c_.size() - pos_); }

 private:
  void need(std::uint64_t n) const {
    if (n > c_.size() - pos_)
      w_.fail(offset_, "a field of " + std::to_string(n) + " bytes runs past the record's end (" +
                           std::to_string(c_.size() - pos_) + " bytes left)");
  }
  std::span<const std::uint8_t> c_;
  std::size_t offset_;
  const Where& w_;
  std::size_t pos_ = 0;
};

using MessageFn = std::function<void(const McapChannel&, std::uint64_t, std::span<const std::uint8_t>)>;

/// One scan of a file's records into info, messages passed to `on_message` (may be empty).
class Scanner {
 public:
  Scanner(const std::string& file, McapInfo& info, const MessageFn& on_message)
      : file_(file), info_(info), on_message_(on_message) {}

  void file(std::span<const std::uint8_t> b) {
    const Where top{file_};
    if (b.size() < 8 || !std::equal(std::begin(kMagic), std::end(kMagic), b.begin()))
      throw InputError(file_, 0, "", "is not an MCAP file: it does not start with the MCAP magic");
    std::size_t pos = 8;
    bool first = true, footer = false;
    while (pos < b.size()) {
      if (b.size() - pos < 9 || b.size() - pos - 9 < le64(b, pos + 1)) {
        info_.notes.push_back("the file is cut short at byte " + std::to_string(pos) + " of " +
                              std::to_string(b.size()) + ": read up to its last whole record");
        return;
      }
      const std::uint8_t op = b[pos];
      const auto content = b.subspan(pos + 9, static_cast<std::size_t>(le64(b, pos + 1)));
      if (first && op != kHeader) top.fail(pos, "the first record is not a Header (opcode " + std::to_string(op) + ")");
      first = false;
      record(op, content, pos, top);
      pos += 9 + content.size();
      if (op == kFooter) {
        footer = true;
        break;
      }
    }
    if (!footer) {
      info_.notes.push_back("the file has no Footer record: it was cut short or not closed; read up to its end");
      return;
    }
    if (b.size() - pos < 8 || !std::equal(std::begin(kMagic), std::end(kMagic), b.begin() + static_cast<std::ptrdiff_t>(pos)))
      info_.notes.push_back("the closing magic after the Footer is missing or damaged");
  }

 private:
  static std::uint64_t le64(std::span<const std::uint8_t> b, std::size_t at) {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{b[at + static_cast<std::size_t>(i)]} << (8 * i);
    return v;
  }

  void record(std::uint8_t op, std::span<const std::uint8_t> content, std::size_t offset, const Where& w) {
    Fields f(content, offset, w);
    switch (op) {
      case kHeader:
        info_.profile = f.text();
        info_.library = f.text();
        return;
      case kSchema: {
        McapSchema s;
        s.id = f.u16();
        s.name = f.text();
        s.encoding = f.text();
        const auto data = f.bytes(f.u32());
        s.data.assign(data.begin(), data.end());
        if (s.id != 0) info_.schemas.try_emplace(s.id, std::move(s));  // id 0: no schema
        return;
      }
      case kChannel: {
        McapChannel c;
        c.id = f.u16();
        c.schema_id = f.u16();
        c.topic = f.text();
        c.message_encoding = f.text();
        f.bytes(f.u32());  // metadata
        if (std::none_of(info_.channels.begin(), info_.channels.end(), [&](const McapChannel& k) { return k.id == c.id; }))
          info_.channels.push_back(std::move(c));
        return;
      }
      case kMessage:
        message(f, offset, w);
        return;
      case kChunk:
        if (w.chunk_offset) w.fail(offset, "a Chunk inside a chunk");
        chunk(f, offset);
        return;
      case kStatistics:
        statistics(f);
        return;
      default:
        return;  // DataEnd, indexes, attachments, metadata, summary offsets, unknown opcodes: skipped
    }
  }

  void message(Fields& f, std::size_t offset, const Where& w) {
    const std::uint16_t id = f.u16();
    f.u32();  // sequence
    const std::uint64_t log_time = f.u64();
    f.u64();  // publish time
    const auto data = f.rest();
    const auto it = std::find_if(info_.channels.begin(), info_.channels.end(), [&](const McapChannel& c) { return c.id == id; });
    if (it == info_.channels.end()) w.fail(offset, "a Message of channel " + std::to_string(id) + ", which no Channel record defines");
    if (it->messages == 0 || log_time < it->first_ns) it->first_ns = log_time;
    if (it->messages == 0 || log_time > it->last_ns) it->last_ns = log_time;
    ++it->messages;
    ++info_.messages;
    if (on_message_) on_message_(*it, log_time, data);
  }

  void chunk(Fields& f, std::size_t offset) {
    const Where w{file_};
    f.u64();  // message start time
    f.u64();  // message end time
    const std::uint64_t size = f.u64();
    const std::uint32_t crc = f.u32();
    const std::string compression = f.text();
    const auto packed = f.bytes(f.u64());
    if (size > kMaxMcapChunk)
      w.fail(offset, "a chunk of " + std::to_string(size) + " uncompressed bytes, more than the reader's " +
                         std::to_string(kMaxMcapChunk));
    std::vector<std::uint8_t> unpacked;
    std::span<const std::uint8_t> records = packed;
    if (compression == "zstd") {
      unpacked.resize(static_cast<std::size_t>(size));
      const std::size_t r = ZSTD_decompress(unpacked.data(), unpacked.size(), packed.data(), packed.size());
      if (ZSTD_isError(r) || r != size)
        w.fail(offset, std::string("a zstd chunk that does not decompress to its size: ") +
                           (ZSTD_isError(r) ? ZSTD_getErrorName(r) : "a different size"));
      records = unpacked;
    } else if (compression == "lz4") {
      unpacked = lz4(packed, static_cast<std::size_t>(size), offset);
      records = unpacked;
    } else if (!compression.empty()) {
      w.fail(offset, "a chunk compressed with '" + compression + "' (the reader reads none, zstd and lz4)");
    } else if (packed.size() != size) {
      w.fail(offset, "an uncompressed chunk of " + std::to_string(packed.size()) + " bytes that says " + std::to_string(size));
    }
    if (crc != 0 && crc32(0L, records.data(), static_cast<uInt>(records.size())) != crc)
      w.fail(offset, "a chunk whose records fail their CRC-32: the file is damaged");
    ++info_.chunks;
    ++info_.compressions[compression];
    const Where inner{file_, offset};
    for (std::size_t pos = 0; pos < records.size();) {
      if (records.size() - pos < 9 || records.size() - pos - 9 < le64(records, pos + 1))
        inner.fail(pos, "a record that runs past the chunk's end");
      const auto content = records.subspan(pos + 9, static_cast<std::size_t>(le64(records, pos + 1)));
      const std::uint8_t op = records[pos];
      if (op == kSchema || op == kChannel || op == kMessage) record(op, content, pos, inner);
      pos += 9 + content.size();
    }
  }

  std::vector<std::uint8_t> lz4(std::span<const std::uint8_t> packed, std::size_t size, std::size_t offset) const {
    const Where w{file_};
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) w.fail(offset, "lz4 could not start");
    const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> guard(ctx, LZ4F_freeDecompressionContext);
    std::vector<std::uint8_t> out(size);
    std::size_t in_pos = 0, out_pos = 0;
    for (;;) {
      std::size_t in_n = packed.size() - in_pos, out_n = out.size() - out_pos;
      const std::size_t r = LZ4F_decompress(ctx, out.data() + out_pos, &out_n, packed.data() + in_pos, &in_n, nullptr);
      if (LZ4F_isError(r)) w.fail(offset, std::string("an lz4 chunk that does not decompress: ") + LZ4F_getErrorName(r));
      in_pos += in_n;
      out_pos += out_n;
      if (r == 0) break;  // the frame is complete
      if (in_n == 0 && out_n == 0) w.fail(offset, "an lz4 chunk whose frame ends early");
    }
    if (out_pos != size) w.fail(offset, "an lz4 chunk that does not decompress to its size");
    return out;
  }

  void statistics(Fields& f) {
    const std::uint64_t messages = f.u64();
    info_.summary = true;
    if (messages != info_.messages)
      info_.notes.push_back("the summary's Statistics count " + std::to_string(messages) + " messages, the file holds " +
                            std::to_string(info_.messages));
  }

  const std::string& file_;
  McapInfo& info_;
  const MessageFn& on_message_;
};

std::vector<std::uint8_t> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot be read");
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::vector<const McapChannel*> McapInfo::topic(const std::string& name) const {
  std::vector<const McapChannel*> out;
  for (const McapChannel& c : channels)
    if (c.topic == name) out.push_back(&c);
  return out;
}

McapFile::McapFile(const std::string& path) : bytes_(read_all(path)) {
  info_.file = path;
  const MessageFn none;
  Scanner(path, info_, none).file(bytes_);
}

void McapFile::for_each(const std::string& topic,
                        const std::function<void(std::uint64_t, std::span<const std::uint8_t>)>& f) const {
  if (info_.topic(topic).empty()) throw InputError(info_.file, 0, topic, "is not a topic of the file");
  McapInfo again;
  const MessageFn pick = [&](const McapChannel& c, std::uint64_t t, std::span<const std::uint8_t> d) {
    if (c.topic == topic) f(t, d);
  };
  Scanner(info_.file, again, pick).file(bytes_);
}

}  // namespace wallpush::logs::ros
