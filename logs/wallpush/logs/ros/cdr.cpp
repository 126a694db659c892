// wallpush/logs/ros/cdr.cpp: the XCDR1 decoder of ROS 2 messages (cdr.hpp, C1-C4).
#include "wallpush/logs/ros/cdr.hpp"

#include <cstdio>
#include <cstring>
#include <limits>

namespace wallpush::logs::ros {

CdrError::CdrError(std::size_t offset, std::string path, const std::string& problem)
    : std::runtime_error("byte " + std::to_string(offset) + (path.empty() ? "" : ", field " + path) + ": " + problem),
      offset_(offset),
      path_(std::move(path)) {}

namespace {

/// The reading position in one message and its byte order.
class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, bool little) : b_(bytes), little_(little) {}

  std::size_t offset() const { return pos_; }
  std::size_t left() const { return b_.size() - pos_; }

  /// (C2): skips to the next multiple of n after the header.
  void align(std::size_t n, const std::string& path) {
    const std::size_t rel = pos_ - 4;
    const std::size_t pad = (n - rel % n) % n;
    need(pad, path);
    pos_ += pad;
  }
  /// Throws unless n more bytes are there.
  void need(std::size_t n, const std::string& path) const {
    if (n > left())
      throw CdrError(pos_, path, "the message ends after " + std::to_string(b_.size()) + " bytes, " +
                                     std::to_string(n) + " more are needed");
  }
  /// An unsigned integer of n bytes (aligned), in the message's byte order.
  std::uint64_t unsigned_of(std::size_t n, const std::string& path) {
    align(n, path);
    need(n, path);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t byte = b_[pos_ + (little_ ? n - 1 - i : i)];
      v = (v << 8) | byte;
    }
    pos_ += n;
    return v;
  }
  /// n raw bytes (no alignment).
  std::span<const std::uint8_t> bytes(std::size_t n, const std::string& path) {
    need(n, path);
    const auto s = b_.subspan(pos_, n);
    pos_ += n;
    return s;
  }

 private:
  std::span<const std::uint8_t> b_;
  bool little_;
  std::size_t pos_ = 4;
};

/// The decoder of one message: the definitions, the visitor and the reading position.
class Decoder {
 public:
  Decoder(const Definitions& defs, CdrVisitor& v, Reader& r) : defs_(defs), v_(v), r_(r) {}

  void message(const MessageDef& def, const std::string& prefix, int depth) {
    if (depth > kMaxCdrDepth)
      throw CdrError(r_.offset(), prefix, "messages nested deeper than " + std::to_string(kMaxCdrDepth));
    for (const FieldDef& f : def.fields) field(f, prefix.empty() ? f.name : prefix + "/" + f.name, depth);
  }

 private:
  void field(const FieldDef& f, const std::string& path, int depth) {
    const MessageDef* nested = nullptr;
    if (f.type == FieldType::message) {
      nested = defs_.find(f.message_type);
      if (!nested) throw CdrError(r_.offset(), path, "no definition of " + f.message_type);
    }
    if (f.array == ArrayKind::none) {
      value(f, nested, path, depth);
      return;
    }
    std::uint64_t count = f.array_size;
    if (f.array != ArrayKind::fixed) {
      count = r_.unsigned_of(4, path);
      if (f.array == ArrayKind::bounded && count > f.array_size)
        throw CdrError(r_.offset() - 4, path, "a sequence of " + std::to_string(count) + " elements, more than its bound " +
                                                  std::to_string(f.array_size));
    }
    // Each element takes at least one byte: a count beyond the bytes left is damage.
    if (count > r_.left())
      throw CdrError(r_.offset(), path, "a count of " + std::to_string(count) + " elements with " +
                                            std::to_string(r_.left()) + " bytes left");
    for (std::uint64_t i = 0; i < count; ++i) value(f, nested, path + "[" + std::to_string(i) + "]", depth);
  }

  void value(const FieldDef& f, const MessageDef* nested, const std::string& path, int depth) {
    switch (f.type) {
      case FieldType::message:
        message(*nested, path, depth + 1);
        return;
      case FieldType::string:
        string(f, path);
        return;
      case FieldType::wstring: {
        const std::uint64_t n = r_.unsigned_of(4, path);
        if (n > r_.left() / 4) throw CdrError(r_.offset() - 4, path, "a wstring of " + std::to_string(n) + " characters past the end");
        if (f.string_bound && n > f.string_bound) throw CdrError(r_.offset() - 4, path, "a wstring longer than its bound");
        r_.bytes(4 * n, path);
        return;
      }
      default:
        primitive(f.type, path);
    }
  }

  void string(const FieldDef& f, const std::string& path) {
    const std::uint64_t n = r_.unsigned_of(4, path);
    if (n > r_.left())
      throw CdrError(r_.offset() - 4, path, "a string of " + std::to_string(n) + " bytes with " + std::to_string(r_.left()) + " left");
    const auto s = r_.bytes(static_cast<std::size_t>(n), path);
    std::size_t len = s.size();
    if (len > 0) {
      if (s[len - 1] != 0) throw CdrError(r_.offset() - 1, path, "a string without its terminating NUL");
      --len;
    }
    if (f.string_bound && len > f.string_bound)
      throw CdrError(r_.offset() - s.size(), path, "a string of " + std::to_string(len) + " characters, more than its bound " +
                                                      std::to_string(f.string_bound));
    v_.text(path, std::string_view(reinterpret_cast<const char*>(s.data()), len));
  }

  void primitive(FieldType t, const std::string& path) {
    const std::size_t n = primitive_size(t);
    const std::uint64_t u = r_.unsigned_of(n, path);
    switch (t) {
      case FieldType::bool_: v_.number(path, u != 0 ? 1.0 : 0.0); return;
      case FieldType::byte: case FieldType::char_: case FieldType::uint8: case FieldType::uint16: case FieldType::uint32:
        v_.number(path, static_cast<double>(u));
        return;
      case FieldType::int8: v_.number(path, static_cast<std::int8_t>(u)); return;
      case FieldType::int16: v_.number(path, static_cast<std::int16_t>(u)); return;
      case FieldType::int32: v_.number(path, static_cast<std::int32_t>(u)); return;
      case FieldType::int64: v_.integer(path, static_cast<std::int64_t>(u)); return;
      case FieldType::uint64:
        if (u <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
          v_.integer(path, static_cast<std::int64_t>(u));
        else
          v_.number(path, static_cast<double>(u));
        return;
      case FieldType::float32: {
        const auto bits = static_cast<std::uint32_t>(u);
        float x;
        std::memcpy(&x, &bits, sizeof x);
        v_.number(path, x);
        return;
      }
      case FieldType::float64: {
        double x;
        std::memcpy(&x, &u, sizeof x);
        v_.number(path, x);
        return;
      }
      default:
        throw CdrError(r_.offset(), path, "not a primitive type");
    }
  }

  const Definitions& defs_;
  CdrVisitor& v_;
  Reader& r_;
};

}  // namespace

void decode_cdr(std::span<const std::uint8_t> bytes, const MessageDef& def, const Definitions& defs, CdrVisitor& visitor) {
  if (bytes.size() < 4) throw CdrError(0, "", "a message of " + std::to_string(bytes.size()) + " bytes has no CDR header");
  if (bytes[0] != 0 || bytes[1] > 1) {
    char kind[8];
    std::snprintf(kind, sizeof kind, "%02x%02x", bytes[0], bytes[1]);
    throw CdrError(0, "", std::string("encapsulation 0x") + kind +
                              " is not plain CDR (0x0000 big endian, 0x0001 little endian): parameter lists and "
                              "XCDR2 are not read");
  }
  Reader r(bytes, bytes[1] == 1);
  Decoder(defs, visitor, r).message(def, "", 0);
}

}  // namespace wallpush::logs::ros
