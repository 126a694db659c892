// tests/fuzz/fuzz_ros.hpp: what the ROS 2 readers' fuzz targets share: a message decoded with
// its definition, where a refusal must name a byte inside the message.
#pragma once

#include <span>

#include "fuzz_input.hpp"
#include "wallpush/logs/ros/cdr.hpp"

namespace wallpush::fuzz {

/// Decodes `bytes` as `def` (nothing when def is null); a CdrError is an expected outcome, one
/// that names a byte past the message is a finding.
inline void decode_checked(std::span<const std::uint8_t> bytes, const logs::ros::MessageDef* def,
                           const logs::ros::Definitions& defs) {
  struct Ignore : logs::ros::CdrVisitor {
    void number(std::string_view, double) override {}
  };
  if (!def) return;
  Ignore v;
  try {
    logs::ros::decode_cdr(bytes, *def, defs, v);
  } catch (const logs::ros::CdrError& e) {
    if (e.offset() > bytes.size()) broken("a CdrError names a byte past the message");
  }
}

}  // namespace wallpush::fuzz
