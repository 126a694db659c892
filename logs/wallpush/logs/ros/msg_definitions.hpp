// wallpush/logs/ros/msg_definitions.hpp: ROS 2 message definitions (the `.msg` language) as
// the CDR decoder reads them: a message is its fields in order (constants take no bytes), each
// a primitive, a string or a nested message, alone, in a fixed array (`T[N]`), or in a bounded
// (`T[<=N]`) or unbounded (`T[]`) sequence; strings may be bounded (`string<=N`).
//
// Type names are kept in the form rosbag2 writes them, `package/msg/Type`: `package/Type` and,
// inside a package's own files, a bare `Type` are read as that; `Header` alone is
// `std_msgs/msg/Header` (the ROS 1 spelling). An empty message has, as ROS 2 serialises it, one
// `uint8 structure_needs_at_least_one_member` field.
//
// Where definitions come from, in the order a bag reader consults them: the bag's own (an MCAP
// `ros2msg` schema: the message, then each dependency after a line of `=` and a line
// `MSG: package/Type`; or the `message_definitions` of a newer sqlite3 bag), a folder of `.msg`
// files (`msg_path:` of a mapping), and the built-in standard types (builtin_definitions()).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace wallpush::logs::ros {

/// The wire type of a field (XCDR1 sizes: bool, byte, char, int8, uint8 1 byte; int16, uint16 2;
/// int32, uint32, float32 4; int64, uint64, float64 8; string and wstring a uint32 length then
/// their characters; message: the nested message's fields).
enum class FieldType {
  bool_, byte, char_, int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64,
  string, wstring, message
};

/// How many values a field holds on the wire.
enum class ArrayKind {
  none,       ///< one value
  fixed,      ///< exactly `array_size` values, no count on the wire
  bounded,    ///< a uint32 count, at most `array_size`
  unbounded,  ///< a uint32 count
};

/// One field of a message definition.
struct FieldDef {
  std::string name;
  FieldType type = FieldType::float64;
  std::string message_type;        ///< FieldType::message: `package/msg/Type`
  ArrayKind array = ArrayKind::none;
  std::uint32_t array_size = 0;    ///< fixed: the length; bounded: the largest count
  std::uint32_t string_bound = 0;  ///< `string<=N`: N characters at most; 0: unbounded
};

/// A message definition: its full name and its fields in wire order.
struct MessageDef {
  std::string name;               ///< `package/msg/Type`
  std::vector<FieldDef> fields;
  std::string origin;             ///< where it was read ("built-in", a file path, "bag schema")
};

/// The size in bytes of one value of a primitive type (1, 2, 4 or 8); 0 for string, wstring and
/// message.
std::size_t primitive_size(FieldType t);

/// The `.msg` keyword of a type ("float64", "string", ...; "message" for a nested one).
std::string_view type_keyword(FieldType t);

/// `package/msg/Type` of a type name as a field or a bag writes it: `package/msg/Type`,
/// `package/Type`, `Header` (std_msgs), or a bare `Type` of `package`. Empty when the name is
/// malformed (empty parts, more than three parts, characters outside [A-Za-z0-9_]).
std::string full_type_name(std::string_view name, std::string_view package = {});

/// Parses the text of one `.msg` file of message `full_name` (`package/msg/Type`); origin names
/// the text in errors and in MessageDef::origin. Throws InputError (file = origin, line = the
/// line's number, key = the field's name) for a line that is not a field or a constant.
MessageDef parse_msg(std::string_view text, const std::string& full_name, const std::string& origin);

/// A set of message definitions by full name.
class Definitions {
 public:
  /// Adds (or replaces) one definition.
  void add(MessageDef def);
  /// Adds the message `full_name` and its dependencies from an MCAP `ros2msg` schema or a
  /// sqlite3 bag's message definition (the same text); nothing is added unless all of it
  /// parses. Throws InputError as parse_msg.
  void add_ros2msg(std::string_view text, const std::string& full_name, const std::string& origin);
  /// Adds every `*.msg` of `folder` as `package/msg/<file stem>` (package: the folder's name when
  /// empty). Throws InputError for an unreadable folder or file, or a file that does not parse.
  void add_folder(const std::filesystem::path& folder, std::string package = {});

  /// The definition of a type (any spelling full_type_name reads), or nullptr.
  const MessageDef* find(std::string_view type) const;
  /// The types `type` needs (itself and every nested type, transitively) that have no
  /// definition here, sorted; empty when it can be decoded.
  std::vector<std::string> missing(std::string_view type) const;
  /// Every definition's full name, sorted.
  std::vector<std::string> names() const;

 private:
  std::map<std::string, MessageDef, std::less<>> defs_;
};

/// The built-in definitions of the standard types: std_msgs/Header, builtin_interfaces/Time and
/// Duration, geometry_msgs Vector3, Point, Quaternion, Pose, PoseStamped, Twist, TwistStamped,
/// Wrench, WrenchStamped, Transform, TransformStamped, nav_msgs/Odometry (with
/// PoseWithCovariance, TwistWithCovariance), sensor_msgs/Imu and JointState, tf2_msgs/TFMessage,
/// std_msgs Int32, Float64, String and Bool.
const Definitions& builtin_definitions();

}  // namespace wallpush::logs::ros
