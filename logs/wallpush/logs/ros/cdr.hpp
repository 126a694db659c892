// wallpush/logs/ros/cdr.hpp: the decoder of ROS 2 messages as rosbag2 stores them, CDR as
// ROS 2's default middleware writes it (XCDR1, "plain CDR"):
//   (C1) a 4-byte encapsulation header: byte 0 = 0, byte 1 = 0 (big endian) or 1 (little
//        endian), bytes 2-3 options (ignored); parameter lists (byte 1 = 2, 3) and XCDR2
//        (6 to 11) are refused;
//   (C2) every primitive of n bytes starts at a multiple of n (n = 1, 2, 4, 8) counted from the
//        first byte after the header;
//   (C3) a string: a uint32 length L that counts its terminating NUL, then L bytes (L = 0 is
//        read as the empty string); a wstring: a uint32 count, then 4 bytes a character;
//   (C4) an unbounded or bounded sequence: a uint32 count, then its elements; a fixed array: its
//        elements only; a nested message: its fields in order, nothing around them.
// Every count and length is checked against the bytes left (and a bounded type's bound) before
// anything is read, nesting is at most kMaxCdrDepth deep: a damaged message is refused with the
// byte offset and the field, never read past its end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "wallpush/logs/ros/msg_definitions.hpp"

namespace wallpush::logs::ros {

/// Nesting depth of messages (and sequences of them) the decoder follows at most.
inline constexpr int kMaxCdrDepth = 32;

/// A message that does not decode: where (byte offset from the start of the serialised message,
/// header included, and the field's path) and why.
class CdrError : public std::runtime_error {
 public:
  CdrError(std::size_t offset, std::string path, const std::string& problem);
  std::size_t offset() const { return offset_; }
  const std::string& path() const { return path_; }

 private:
  std::size_t offset_;
  std::string path_;
};

/// Receives the leaves of a decoded message, in wire order, by path: fields joined by '/',
/// array elements as `[i]` (`header/stamp/sec`, `position[2]`, `transforms[0]/transform/rotation/w`).
class CdrVisitor {
 public:
  virtual ~CdrVisitor() = default;
  /// A number (bool as 0 or 1; char and byte as their unsigned value).
  virtual void number(std::string_view path, double value) = 0;
  /// An integer of 64 bits exactly (before number() gets it rounded to a double); by default
  /// passed on to number().
  virtual void integer(std::string_view path, std::int64_t value) { number(path, static_cast<double>(value)); }
  /// A string field's characters (without the terminating NUL).
  virtual void text(std::string_view path, std::string_view value) { (void)path, (void)value; }
};

/// Decodes one serialised message (its encapsulation header first) of type `def`, the nested
/// types found in `defs`; throws CdrError for a malformed message or a nested type `defs` lacks.
/// Bytes after the last field (padding) are allowed.
void decode_cdr(std::span<const std::uint8_t> bytes, const MessageDef& def, const Definitions& defs, CdrVisitor& visitor);

}  // namespace wallpush::logs::ros
