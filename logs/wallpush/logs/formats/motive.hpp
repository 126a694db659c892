// wallpush/logs/formats/motive.hpp: the OptiTrack Motive CSV export (`format: motive`).
#pragma once

#include <string>

#include "wallpush/logs/formats/raw_table.hpp"
#include "wallpush/logs/mapping.hpp"

namespace wallpush::logs::detail {

/// OptiTrack Motive (formats 1.2x): line 1 key/value pairs, line 2 empty (or commas), then the
/// Type, Name, ID (labelled or not), quantity and component rows; data rows "frame, time,
/// values...". Keys are "Type/Name/Quantity/Component", alternative keys "Type/ID/Quantity/
/// Component"; positions in m (from Length Units, or inferred from the magnitudes and noted);
/// Euler angles in rad; blank cells stay NaN (occlusions). The legacy row-typed 1.1 is refused.
RawTable read_motive(const std::string& file);

/// The rigid body `b` names (by name, else by ID); an InputError naming `mapping_file`, b.line
/// and `key` when none matches (listing the bodies) or a name is shared (listing their IDs).
const RigidBody& find_rigid_body(const RawTable& t, const RigidBodyMap& b, const std::string& mapping_file,
                                 const std::string& key);

/// The rigid body with Euler-angle columns that a quaternion mapping's x, y or z names, or nullptr.
const RigidBody* euler_body(const RawTable& t, const QuaternionMap& q);

}  // namespace wallpush::logs::detail
