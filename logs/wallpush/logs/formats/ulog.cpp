// wallpush/logs/formats/ulog.cpp: the raw PX4 ULog reader, written from the published "ULog File
// Format" specification (docs.px4.io, dev_log/ulog_file_format). It implements:
//   - Data types: the fixed-size little-endian C types, `type[n]` arrays, nested formats.
//   - Header Section: the 7-byte magic 55 4c 6f 67 01 12 35, the version byte, the uint64
//     start timestamp (us).
//   - Definitions Section: message header {uint16 msg_size, uint8 msg_type}; Flag Bits 'B'
//     (must follow the header; unknown incompat bits refuse the file; the "data appended" bit
//     with its three appended-data offsets); Format 'F' ("name:type field;..."), fields named
//     `_padding*` skipped and trailing padding not logged; Information 'I'; Multi Information
//     'M' (continued values joined); Parameter 'P' (int32_t or float); Default Parameter 'Q'.
//   - Data Section: Subscription 'A' (multi_id, msg_id, format name), Remove 'R', Data 'D'
//     (msg_id then the fields in format order), Logged String 'L' and Tagged Logged String 'C',
//     Synchronization 'S' (its 8-byte magic), Dropout 'O' (duration in ms). Other types are
//     skipped as the specification asks (counted in a note).
// Appended data: the file is read in segments [end of flags, offset 1), [offset 1, offset 2), ...,
// [last offset, end of file); a message running past a segment's end is one cut off when logging
// stopped, skipped. A message cut off at the end of the file is refused while no data has been
// read (a truncated definitions section) and noted after (a log cut at power-off).
// Bounds: every length is checked against the bytes left; a format is at most 65535 bytes,
// nested at most 8 deep, with at most 16384 fields; names at most 255 characters; the decoded
// values of the chosen topics are the only allocation that grows with the file.
#include "wallpush/logs/formats/ulog.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wallpush::logs::detail {

namespace {

constexpr std::array<unsigned char, 7> kMagic{0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35};
constexpr std::array<unsigned char, 8> kSyncMagic{0x2f, 0x73, 0x13, 0x20, 0x25, 0x0c, 0xbb, 0x12};
constexpr std::size_t kMaxFormatBytes = 65535;  // a data message's payload cannot be larger
constexpr int kMaxDepth = 8;
constexpr std::size_t kMaxFields = 16384;
constexpr std::size_t kMaxName = 255;
constexpr std::size_t kMaxNameBytes = std::size_t{64} << 20;  // all flattened names together

/// The basic types of the specification, their sizes.
enum class Kind { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64, boolean, character };
struct BasicType {
  const char* name;
  Kind kind;
  std::size_t size;
};
constexpr std::array<BasicType, 12> kTypes{{{"int8_t", Kind::i8, 1},    {"uint8_t", Kind::u8, 1},
                                            {"int16_t", Kind::i16, 2},  {"uint16_t", Kind::u16, 2},
                                            {"int32_t", Kind::i32, 4},  {"uint32_t", Kind::u32, 4},
                                            {"int64_t", Kind::i64, 8},  {"uint64_t", Kind::u64, 8},
                                            {"float", Kind::f32, 4},    {"double", Kind::f64, 8},
                                            {"bool", Kind::boolean, 1}, {"char", Kind::character, 1}}};

const BasicType* basic(const std::string& t) {
  for (const auto& b : kTypes)
    if (t == b.name) return &b;
  return nullptr;
}

std::uint64_t le(const unsigned char* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = n; i-- > 0;) v = (v << 8) | p[i];
  return v;
}

/// A basic value at p as a double (64-bit integers above 2^53 round).
double value(const unsigned char* p, Kind k) {
  switch (k) {
    case Kind::i8: return static_cast<std::int8_t>(p[0]);
    case Kind::u8: case Kind::boolean: case Kind::character: return p[0];
    case Kind::i16: return static_cast<std::int16_t>(le(p, 2));
    case Kind::u16: return static_cast<double>(le(p, 2));
    case Kind::i32: return static_cast<std::int32_t>(le(p, 4));
    case Kind::u32: return static_cast<double>(le(p, 4));
    case Kind::i64: return static_cast<double>(static_cast<std::int64_t>(le(p, 8)));
    case Kind::u64: return static_cast<double>(le(p, 8));
    case Kind::f32: return std::bit_cast<float>(static_cast<std::uint32_t>(le(p, 4)));
    case Kind::f64: return std::bit_cast<double>(le(p, 8));
  }
  return 0;
}

/// A field of a format: `type[count] name` (count 1 and array false for a scalar).
struct Field {
  std::string type, name;
  std::size_t count = 1;
  bool array = false;
};

/// A decodable message layout: one leaf per basic value (padding left out).
struct Layout {
  std::vector<std::string> names;
  std::vector<std::size_t> offsets;
  std::vector<Kind> kinds;
  std::vector<std::size_t> sizes;
  std::size_t size = 0;      ///< bytes with all padding
  std::size_t min_size = 0;  ///< bytes without the trailing padding (not logged)
  int timestamp = -1;        ///< leaf of the top-level `timestamp` field
};

/// One active subscription (msg_id).
struct Subscription {
  bool active = false;
  std::size_t topic = 0;
  const Layout* layout = nullptr;
  bool decode = false;
};

class Reader {
 public:
  Reader(const std::string& file, const std::vector<std::string>& decode) : file_(file), decode_(decode) {}

  UlogFile read() {
    std::error_code ec;
    if (std::filesystem::is_directory(file_, ec)) throw InputError(file_, 0, "", "is a folder, not a ULog file");
    in_.open(file_, std::ios::binary);
    if (!in_) throw InputError(file_, 0, "", "cannot open the file");
    in_.seekg(0, std::ios::end);
    const auto size = in_.tellg();
    if (!in_ || size < 0) throw InputError(file_, 0, "", "cannot read the file (is it a folder?)");
    size_ = static_cast<std::uint64_t>(size);
    in_.seekg(0);
    unsigned char h[16];
    if (size_ < 16 || !read_bytes(h, 16))
      fail(0, "the file is " + std::to_string(size_) + " bytes long, shorter than the 16-byte ULog header (truncated, or not a ULog file)");
    if (!std::equal(kMagic.begin(), kMagic.end(), h))
      fail(0, "not a ULog file: the first 7 bytes are not the ULog magic 55 4c 6f 67 01 12 35");
    out_.version = h[7];
    out_.start_us = le(h + 8, 8);
    std::vector<std::uint64_t> ends{size_};
    std::uint64_t pos = 16;
    for (std::size_t seg = 0; seg < ends.size(); ++seg) {
      read_segment(pos, seg, &ends);
      pos = ends[seg];
    }
    if (out_.unknown_messages)
      out_.notes.push_back(std::to_string(out_.unknown_messages) + " messages of unknown type skipped");
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw InputError(file_, 0, "", "at byte " + std::to_string(at) + ": " + what);
  }

  bool read_bytes(unsigned char* p, std::size_t n) {
    in_.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n));
    return static_cast<std::size_t>(in_.gcount()) == n;
  }

  /// Reads the messages of segment `seg`, [pos, (*ends)[seg]); the flag bits message (in the
  /// first) may split it at the appended-data offsets.
  void read_segment(std::uint64_t pos, std::size_t seg, std::vector<std::uint64_t>* ends) {
    std::uint64_t end = (*ends)[seg];
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(pos));
    while (pos < end) {
      unsigned char h[3] = {0, 0, 0};
      const std::uint64_t left = end - pos;
      std::size_t n = 0;
      char type = '?';
      if (left >= 3) {
        if (!read_bytes(h, 3)) fail(pos, "cannot read the message header");
        n = static_cast<std::size_t>(le(h, 2));
        type = static_cast<char>(h[2]);
      }
      if (left < 3 || left - 3 < n) {
        const std::string what = left < 3 ? "a message header cut off (" + std::to_string(left) + " of 3 bytes)"
                                          : std::string("a '") + printable(type) + "' message of " + std::to_string(n) +
                                                " bytes with only " + std::to_string(left - 3) + " left";
        if (seg + 1 < ends->size()) {
          out_.notes.push_back("at byte " + std::to_string(pos) + ": " + what + " before the appended data at byte " +
                               std::to_string(end) + " (cut off when logging stopped): skipped");
          return;
        }
        if (!data_started_) fail(pos, what + ": the file is truncated in its definitions section");
        out_.notes.push_back("at byte " + std::to_string(pos) + ": " + what + ": the log is cut off there (read up to it)");
        return;
      }
      buf_.resize(n);
      if (n && !read_bytes(buf_.data(), n)) fail(pos, "cannot read the message body");
      message(pos, type, ends);
      pos += 3 + n;
      if (type == 'B') end = ends->front();  // the first appended-data offset ends this segment
    }
  }

  static char printable(char c) { return c >= 32 && c < 127 ? c : '?'; }

  /// Checks a message is at least `n` bytes long.
  void need(std::uint64_t pos, char type, std::size_t n) const {
    if (buf_.size() < n)
      fail(pos, std::string("a '") + type + "' message of " + std::to_string(buf_.size()) + " bytes, shorter than its " +
                    std::to_string(n) + "-byte fixed part");
  }

  std::string text(std::size_t from, std::size_t to) const {
    return std::string(reinterpret_cast<const char*>(buf_.data()) + from, to - from);
  }

  void message(std::uint64_t pos, char type, std::vector<std::uint64_t>* ends) {
    const bool first = pos == 16;
    switch (type) {
      case 'B': flag_bits(pos, first, ends); break;
      case 'F': format(pos); break;
      case 'I': {
        need(pos, 'I', 1);
        auto [name, value] = key_value(pos, 'I', 0);
        out_.info[name] = value;
        break;
      }
      case 'M': {
        need(pos, 'M', 2);
        auto [name, value] = key_value(pos, 'M', 1);
        auto& values = out_.multi_info[name];
        if (buf_[0] && !values.empty()) values.back() += value;
        else values.push_back(value);
        break;
      }
      case 'P': parameter(pos); break;
      case 'Q': need(pos, 'Q', 2); key_value(pos, 'Q', 1); break;
      case 'A': subscribe(pos); break;
      case 'R': {
        need(pos, 'R', 2);
        const auto id = static_cast<std::size_t>(le(buf_.data(), 2));
        if (id >= subs_.size() || !subs_[id].active) fail(pos, "a remove message for msg_id " + std::to_string(id) + ", which is not subscribed");
        subs_[id].active = false;
        break;
      }
      case 'D': data(pos); break;
      case 'L': logged(pos, 'L', 0); break;
      case 'C': logged(pos, 'C', 2); break;
      case 'S':
        need(pos, 'S', 8);
        if (!std::equal(kSyncMagic.begin(), kSyncMagic.end(), buf_.begin())) fail(pos, "a sync message without the sync magic");
        ++out_.syncs;
        break;
      case 'O':
        need(pos, 'O', 2);
        ++out_.dropouts;
        out_.dropout_s += static_cast<double>(le(buf_.data(), 2)) * 1e-3;
        break;
      default: ++out_.unknown_messages;
    }
  }

  /// A logged string: level, `tag` bytes of tag ('C'), uint64 timestamp, text.
  void logged(std::uint64_t pos, char type, std::size_t tag) {
    need(pos, type, 9 + tag);
    out_.logged.push_back({buf_[0], le(buf_.data() + 1 + tag, 8), text(9 + tag, buf_.size())});
  }

  void flag_bits(std::uint64_t pos, bool first, std::vector<std::uint64_t>* ends) {
    if (!first) fail(pos, "a flag bits message not right after the header");
    need(pos, 'B', 40);
    const unsigned char* incompat = buf_.data() + 8;
    if ((incompat[0] & ~1u) || std::any_of(incompat + 1, incompat + 8, [](unsigned char b) { return b != 0; }))
      fail(pos, "unknown incompatible flag bits are set: this ULog version cannot be read");
    if (!(incompat[0] & 1u)) return;
    out_.appended = true;
    std::uint64_t prev = pos + 3 + buf_.size();
    std::vector<std::uint64_t> offsets;
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t o = le(buf_.data() + 16 + 8 * i, 8);
      if (o == 0) continue;
      if (o < prev || o > size_)
        fail(pos, "appended-data offset " + std::to_string(o) + " is not between " + std::to_string(prev) + " and the file size " +
                      std::to_string(size_) + " in increasing order");
      offsets.push_back(o);
      prev = o;
    }
    out_.appended_offsets = offsets;
    offsets.push_back(size_);
    *ends = offsets;
  }

  static bool valid_name(const std::string& s) {
    return !s.empty() && s.size() <= kMaxName &&
           std::none_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == ';' || c == ':' || c < 32 || c == 127; });
  }

  /// "type[n] name" into a Field.
  Field field(std::uint64_t pos, const std::string& s) const {
    Field f;
    const auto sp = s.find(' ');
    if (sp == std::string::npos) fail(pos, "field '" + s + "' is not 'type name'");
    f.type = s.substr(0, sp);
    f.name = s.substr(sp + 1);
    if (const auto br = f.type.find('['); br != std::string::npos) {
      if (f.type.back() != ']' || br + 2 >= f.type.size()) fail(pos, "field '" + s + "': bad array type");
      const std::string digits = f.type.substr(br + 1, f.type.size() - br - 2);
      if (digits.size() > 5 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        fail(pos, "field '" + s + "': bad array length");
      f.count = std::stoul(digits);
      if (f.count > kMaxFormatBytes) fail(pos, "field '" + s + "': array length over 65535");
      f.array = true;
      f.type.resize(br);
    }
    if (!valid_name(f.type) || !valid_name(f.name)) fail(pos, "field '" + s + "': bad type or name");
    return f;
  }

  void format(std::uint64_t pos) {
    const std::string s = text(0, buf_.size());
    const auto colon = s.find(':');
    if (colon == std::string::npos) fail(pos, "a format message without 'name:'");
    const std::string name = s.substr(0, colon);
    if (!valid_name(name)) fail(pos, "a format with a bad name");
    if (formats_.count(name)) fail(pos, "format '" + name + "' is defined twice");
    std::vector<Field> fields;
    std::size_t from = colon + 1;
    while (from < s.size()) {
      auto semi = s.find(';', from);
      if (semi == std::string::npos) semi = s.size();
      if (semi > from) fields.push_back(field(pos, s.substr(from, semi - from)));
      if (fields.size() > kMaxFields) fail(pos, "format '" + name + "' has more than 16384 fields");
      from = semi + 1;
    }
    formats_[name] = {pos, std::move(fields)};
    out_.formats.push_back(name);
  }

  /// The key ("type name") and value of an 'I', 'M', 'P' or 'Q' message whose key length byte
  /// is at `at`; the value as text (char arrays as strings, numbers in full precision).
  std::pair<std::string, std::string> key_value(std::uint64_t pos, char type, std::size_t at, Field* out = nullptr) const {
    const std::size_t len = buf_[at];
    if (at + 1 + len > buf_.size())
      fail(pos, std::string("an '") + type + "' message whose key (" + std::to_string(len) + " bytes) runs past its end");
    const Field f = field(pos, text(at + 1, at + 1 + len));
    if (out) *out = f;
    const std::size_t v0 = at + 1 + len;
    const BasicType* b = basic(f.type);
    if (b && b->kind == Kind::character) return {f.name, text(v0, buf_.size())};
    if (!b || buf_.size() - v0 != b->size * f.count)
      fail(pos, std::string("'") + type + "' value of '" + f.name + "' is " + std::to_string(buf_.size() - v0) +
                    " bytes, not one " + f.type + (f.array ? "[" + std::to_string(f.count) + "]" : ""));
    std::ostringstream o;
    o.precision(17);
    for (std::size_t i = 0; i < f.count; ++i) o << (i ? "," : "") << value(buf_.data() + v0 + i * b->size, b->kind);
    return {f.name, o.str()};
  }

  void parameter(std::uint64_t pos) {
    need(pos, 'P', 1);
    Field f;
    const std::string name = key_value(pos, 'P', 0, &f).first;  // checks the value's size
    if (f.array || (f.type != "int32_t" && f.type != "float")) fail(pos, "parameter '" + name + "' is a " + f.type + ", not int32_t or float");
    out_.parameters[name] = value(buf_.data() + 1 + buf_[0], basic(f.type)->kind);
  }

  /// Flattens format `name` at `base` into `l` (names ulog2csv style); returns its size.
  std::size_t flatten(std::uint64_t pos, const std::string& name, const std::string& prefix, std::size_t base, int depth, Layout& l) {
    if (depth > kMaxDepth) fail(pos, "format '" + name + "' is nested more than 8 deep (or contains itself)");
    const auto it = formats_.find(name);
    if (it == formats_.end()) fail(pos, "unknown type '" + name + "' (no format message defines it)");
    if (it->second.second.empty()) fail(pos, "format '" + name + "' has no fields");
    std::size_t off = base;
    for (const Field& f : it->second.second) {
      const bool padding = f.name.rfind("_padding", 0) == 0;
      const std::string stem = prefix + f.name;
      if (const BasicType* b = basic(f.type)) {
        for (std::size_t i = 0; i < f.count && !padding; ++i) {
          if (l.names.size() >= kMaxFields) fail(pos, "format '" + name + "' flattens to more than 16384 fields");
          l.names.push_back(f.array ? stem + "[" + std::to_string(i) + "]" : stem);
          name_bytes_ += l.names.back().size();
          l.offsets.push_back(off + i * b->size);
          l.kinds.push_back(b->kind);
          l.sizes.push_back(b->size);
          if (depth == 0 && f.name == "timestamp" && !f.array && b->kind <= Kind::u64)  // an integer field
            l.timestamp = static_cast<int>(l.names.size() - 1);
          l.min_size = off + (i + 1) * b->size;
        }
        off += b->size * f.count;
      } else {
        for (std::size_t i = 0; i < f.count && off <= kMaxFormatBytes; ++i)
          off += flatten(pos, f.type, f.array ? stem + "[" + std::to_string(i) + "]." : stem + ".", off, depth + 1, l) ;
      }
      if (off > kMaxFormatBytes || name_bytes_ > kMaxNameBytes)
        fail(pos, "format '" + name + "' is larger than a ULog message can be (65535 bytes)");
    }
    return off - base;
  }

  void subscribe(std::uint64_t pos) {
    need(pos, 'A', 3);
    data_started_ = true;
    const int multi = buf_[0];
    const auto id = static_cast<std::size_t>(le(buf_.data() + 1, 2));
    const std::string name = text(3, buf_.size());
    if (id < subs_.size() && subs_[id].active) fail(pos, "msg_id " + std::to_string(id) + " is subscribed twice");
    auto& layout = layouts_[name];
    if (!layout.size) layout.size = flatten(pos, name, "", 0, 0, layout);
    if (subs_.size() <= id) subs_.resize(id + 1);
    Subscription& s = subs_[id];
    const std::string key = name + "_" + std::to_string(multi);
    s = {true, out_.topics.size(), &layout, false};
    s.decode = std::find(decode_.begin(), decode_.end(), key) != decode_.end() || (decode_.size() == 1 && decode_[0] == "*");
    // Subscribed again after a remove: the same topic goes on.
    for (std::size_t i = 0; i < out_.topics.size(); ++i)
      if (out_.topics[i].key() == key) {
        if (out_.topics[i].columns != layout.names) fail(pos, "topic '" + key + "' subscribed again with another format");
        s.topic = i;
        return;
      }
    UlogTopic t;
    t.name = name;
    t.multi_id = multi;
    t.columns = layout.names;
    if (s.decode) t.cols.resize(layout.names.size());
    out_.topics.push_back(std::move(t));
  }

  void data(std::uint64_t pos) {
    need(pos, 'D', 2);
    const auto id = static_cast<std::size_t>(le(buf_.data(), 2));
    if (id >= subs_.size() || !subs_[id].active)
      fail(pos, "a data message for msg_id " + std::to_string(id) + ", which no subscription ('A' message) names");
    const Subscription& s = subs_[id];
    const Layout& l = *s.layout;
    UlogTopic& t = out_.topics[s.topic];
    const std::size_t n = buf_.size() - 2;
    if (n < l.min_size || n > l.size)
      fail(pos, "a data message of " + std::to_string(n) + " bytes for '" + t.key() + "', whose format has " +
                    std::to_string(l.min_size) + (l.min_size == l.size ? "" : " to " + std::to_string(l.size)));
    const unsigned char* p = buf_.data() + 2;
    if (l.timestamp >= 0) {
      const auto ts = le(p + l.offsets[l.timestamp], l.sizes[l.timestamp]);  // the integer's bits
      if (t.samples == 0) t.first_us = ts;
      t.last_us = ts;
    }
    ++t.samples;
    if (s.decode)
      for (std::size_t i = 0; i < l.names.size(); ++i) t.cols[i].push_back(value(p + l.offsets[i], l.kinds[i]));
  }

  const std::string& file_;
  const std::vector<std::string>& decode_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::vector<unsigned char> buf_;
  UlogFile out_;
  std::map<std::string, std::pair<std::uint64_t, std::vector<Field>>> formats_;
  std::map<std::string, Layout> layouts_;  // node-based: Subscription pointers stay valid
  std::vector<Subscription> subs_;
  std::size_t name_bytes_ = 0;
  bool data_started_ = false;
};

}  // namespace

const UlogTopic* UlogFile::topic(const std::string& key) const {
  for (const auto& t : topics)
    if (t.key() == key) return &t;
  return nullptr;
}

UlogFile read_ulog(const std::string& file, const std::vector<std::string>& decode) {
  return Reader(file, decode).read();
}

RawTable read_ulog_topic(const std::string& file, const std::string& topic) {
  UlogFile u = read_ulog(file, {topic});
  auto it = std::find_if(u.topics.begin(), u.topics.end(), [&](const UlogTopic& t) { return t.key() == topic; });
  if (it == u.topics.end()) {
    std::string have;
    for (std::size_t i = 0; i < u.topics.size() && i < 40; ++i) have += (i ? ", " : "") + u.topics[i].key();
    if (u.topics.size() > 40) have += ", ...";
    throw InputError(file, 0, topic, "no such topic in the log (topics are named <topic>_<multi_id>, as ulog2csv names its files; "
                                     "the log has: " + (have.empty() ? std::string("none") : have) + ")");
  }
  if (it->samples == 0) throw InputError(file, 0, topic, "the topic is subscribed but has no data messages in the log");
  return ulog_topic_table(u, std::move(*it));
}

RawTable ulog_topic_table(const UlogFile& u, UlogTopic&& topic) {
  RawTable t;
  t.keys = std::move(topic.columns);
  t.cols = std::move(topic.cols);
  t.lines.assign(topic.samples, 0);  // a binary file has no lines
  t.time_key = "timestamp";
  t.time_unit = 1e-6;
  t.version = std::to_string(u.version);
  t.notes = u.notes;
  if (u.dropouts)
    t.notes.push_back(std::to_string(u.dropouts) + " logging dropouts ('O' messages) totalling " + num(u.dropout_s) + " s");
  t.size_columns();
  if (const int i = t.index("timestamp"); i >= 0) t.units[static_cast<std::size_t>(i)] = "us";
  return t;
}

}  // namespace wallpush::logs::detail
