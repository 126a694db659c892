// wallpush/logs/ros/msg_definitions.cpp: the `.msg` parser, the definition set and the
// built-in standard types (msg_definitions.hpp).
#include "wallpush/logs/ros/msg_definitions.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "wallpush/error.hpp"

namespace wallpush::logs::ros {

namespace {

struct Keyword {
  std::string_view word;
  FieldType type;
};
constexpr Keyword kKeywords[] = {
    {"bool", FieldType::bool_},     {"byte", FieldType::byte},       {"char", FieldType::char_},
    {"int8", FieldType::int8},      {"uint8", FieldType::uint8},     {"int16", FieldType::int16},
    {"uint16", FieldType::uint16},  {"int32", FieldType::int32},     {"uint32", FieldType::uint32},
    {"int64", FieldType::int64},    {"uint64", FieldType::uint64},   {"float32", FieldType::float32},
    {"float64", FieldType::float64}, {"string", FieldType::string},  {"wstring", FieldType::wstring},
};

bool identifier_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool is_identifier(std::string_view s) {
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  return std::all_of(s.begin(), s.end(), identifier_char);
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

/// A decimal count of a type token ("3" of "float32[3]"); false when it is not one.
bool parse_count(std::string_view s, std::uint32_t& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string package_of(const std::string& full_name) { return full_name.substr(0, full_name.find('/')); }

/// Parses a type token (`float32[3]`, `string<=10`, `geometry_msgs/Point[]`) into f; returns the
/// problem ("" when it parses).
std::string parse_type(std::string_view token, std::string_view package, FieldDef& f) {
  std::string_view base = token;
  if (const auto open = token.find('['); open != std::string_view::npos) {
    if (token.back() != ']') return "an array type ends with ']'";
    const std::string_view inside = token.substr(open + 1, token.size() - open - 2);
    base = token.substr(0, open);
    if (inside.empty()) {
      f.array = ArrayKind::unbounded;
    } else if (inside.substr(0, 2) == "<=") {
      f.array = ArrayKind::bounded;
      if (!parse_count(inside.substr(2), f.array_size)) return "the bound of '" + std::string(token) + "' is not a count";
    } else {
      f.array = ArrayKind::fixed;
      if (!parse_count(inside, f.array_size) || f.array_size == 0)
        return "the length of '" + std::string(token) + "' is not a positive count";
    }
  }
  if (const auto le = base.find("<="); le != std::string_view::npos) {
    const std::string_view word = base.substr(0, le);
    if (word != "string" && word != "wstring") return "only string and wstring take a bound ('" + std::string(token) + "')";
    if (!parse_count(base.substr(le + 2), f.string_bound) || f.string_bound == 0)
      return "the bound of '" + std::string(token) + "' is not a positive count";
    base = word;
  }
  for (const Keyword& k : kKeywords)
    if (base == k.word) {
      f.type = k.type;
      return "";
    }
  f.type = FieldType::message;
  f.message_type = full_type_name(base, package);
  if (f.message_type.empty()) return "'" + std::string(base) + "' is neither a primitive type nor a message type";
  return "";
}

/// The text of `file` (throws InputError when it cannot be read).
std::string read_file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::size_t primitive_size(FieldType t) {
  switch (t) {
    case FieldType::bool_: case FieldType::byte: case FieldType::char_: case FieldType::int8: case FieldType::uint8:
      return 1;
    case FieldType::int16: case FieldType::uint16:
      return 2;
    case FieldType::int32: case FieldType::uint32: case FieldType::float32:
      return 4;
    case FieldType::int64: case FieldType::uint64: case FieldType::float64:
      return 8;
    default:
      return 0;
  }
}

std::string_view type_keyword(FieldType t) {
  for (const Keyword& k : kKeywords)
    if (k.type == t) return k.word;
  return "message";
}

std::string full_type_name(std::string_view name, std::string_view package) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const auto slash = name.find('/', start);
    parts.push_back(name.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start));
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  for (std::string_view p : parts)
    if (!is_identifier(p)) return "";
  if (parts.size() == 3) return parts[1] == "msg" ? std::string(name) : "";
  if (parts.size() == 2) return std::string(parts[0]) + "/msg/" + std::string(parts[1]);
  if (parts.size() != 1) return "";
  if (parts[0] == "Header") return "std_msgs/msg/Header";
  if (package.empty() || !is_identifier(package)) return "";
  return std::string(package) + "/msg/" + std::string(parts[0]);
}

MessageDef parse_msg(std::string_view text, const std::string& full_name, const std::string& origin) {
  MessageDef def;
  def.name = full_name;
  def.origin = origin;
  const std::string package = package_of(full_name);
  int line_no = 0;
  for (std::size_t start = 0; start <= text.size();) {
    const auto nl = text.find('\n', start);
    std::string_view line = text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
    start = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto sp = line.find_first_of(" \t");
    if (sp == std::string_view::npos) throw InputError(origin, line_no, "", "'" + std::string(line) + "' is a type without a field name");
    const std::string_view type_token = line.substr(0, sp);
    std::string_view rest = trim(line.substr(sp));
    std::size_t name_end = 0;
    while (name_end < rest.size() && identifier_char(rest[name_end])) ++name_end;
    const std::string_view name = rest.substr(0, name_end);
    const std::string_view after = trim(rest.substr(name_end));
    if (!is_identifier(name))
      throw InputError(origin, line_no, "", "'" + std::string(rest) + "' is not a field name");
    if (!after.empty() && after[0] == '=') continue;  // a constant: no bytes on the wire
    FieldDef f;
    f.name = std::string(name);
    if (const std::string why = parse_type(type_token, package, f); !why.empty())
      throw InputError(origin, line_no, f.name, why);
    def.fields.push_back(std::move(f));
  }
  if (def.fields.empty()) {
    FieldDef dummy;
    dummy.name = "structure_needs_at_least_one_member";
    dummy.type = FieldType::uint8;
    def.fields.push_back(dummy);
  }
  return def;
}

void Definitions::add(MessageDef def) {
  std::string name = def.name;
  defs_.insert_or_assign(std::move(name), std::move(def));
}

void Definitions::add_ros2msg(std::string_view text, const std::string& full_name, const std::string& origin) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start <= text.size();) {
    const auto nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  std::string name = full_name, block;
  std::vector<MessageDef> parsed;  // added together once the whole schema parses
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view t = trim(lines[i]);
    if (t.size() < 3 || t.find_first_not_of('=') != std::string_view::npos) {
      block.append(lines[i]).push_back('\n');
      continue;
    }
    // A line of '=' ends a definition; the next one names the dependency: "MSG: package/Type".
    parsed.push_back(parse_msg(block, name, origin));
    block.clear();
    const std::string_view head = i + 1 < lines.size() ? trim(lines[++i]) : std::string_view();
    if (head.substr(0, 4) != "MSG:")
      throw InputError(origin, static_cast<int>(i + 1), "",
                       "a line of '=' in the schema of " + full_name + " is not followed by 'MSG: package/Type'");
    name = full_type_name(trim(head.substr(4)));
    if (name.empty())
      throw InputError(origin, static_cast<int>(i + 1), "",
                       "'" + std::string(head) + "' in the schema of " + full_name + " names no message type");
  }
  parsed.push_back(parse_msg(block, name, origin));
  for (MessageDef& d : parsed) add(std::move(d));
}

void Definitions::add_folder(const std::filesystem::path& folder, std::string package) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw InputError(folder.string(), 0, "msg_path", "is not a folder of .msg files");
  if (package.empty()) package = folder.filename().string();
  if (package.empty()) package = folder.parent_path().filename().string();
  std::vector<std::filesystem::path> files;
  for (auto it = std::filesystem::directory_iterator(folder, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec))
    if (it->path().extension() == ".msg") files.push_back(it->path());
  if (ec) throw InputError(folder.string(), 0, "msg_path", "cannot be listed: " + ec.message());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const std::string name = full_type_name(f.stem().string(), package);
    if (name.empty()) throw InputError(f.string(), 0, "msg_path", "its name is not a message type name");
    add(parse_msg(read_file_text(f), name, f.string()));
  }
}

const MessageDef* Definitions::find(std::string_view type) const {
  const std::string name = full_type_name(type);
  const auto it = defs_.find(name.empty() ? std::string(type) : name);
  return it == defs_.end() ? nullptr : &it->second;
}

std::vector<std::string> Definitions::missing(std::string_view type) const {
  std::set<std::string> seen, absent;
  const std::string full = full_type_name(type);
  std::vector<std::string> todo{full.empty() ? std::string(type) : full};
  while (!todo.empty()) {
    std::string t = std::move(todo.back());
    todo.pop_back();
    if (!seen.insert(t).second) continue;
    const MessageDef* d = find(t);
    if (!d) {
      absent.insert(t);
      continue;
    }
    for (const FieldDef& f : d->fields)
      if (f.type == FieldType::message) todo.push_back(f.message_type);
  }
  return {absent.begin(), absent.end()};
}

std::vector<std::string> Definitions::names() const {
  std::vector<std::string> out;
  for (const auto& [name, def] : defs_) out.push_back(name);
  return out;
}

const Definitions& builtin_definitions() {
  static const Definitions defs = [] {
    struct Text {
      const char* name;
      const char* msg;
    };
    static const Text kTexts[] = {
        {"builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec"},
        {"builtin_interfaces/msg/Duration", "int32 sec\nuint32 nanosec"},
        {"std_msgs/msg/Header", "builtin_interfaces/Time stamp\nstring frame_id"},
        {"std_msgs/msg/Int32", "int32 data"},
        {"std_msgs/msg/Float64", "float64 data"},
        {"std_msgs/msg/String", "string data"},
        {"std_msgs/msg/Bool", "bool data"},
        {"geometry_msgs/msg/Vector3", "float64 x\nfloat64 y\nfloat64 z"},
        {"geometry_msgs/msg/Point", "float64 x\nfloat64 y\nfloat64 z"},
        {"geometry_msgs/msg/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1"},
        {"geometry_msgs/msg/Pose", "Point position\nQuaternion orientation"},
        {"geometry_msgs/msg/PoseStamped", "std_msgs/Header header\nPose pose"},
        {"geometry_msgs/msg/PoseWithCovariance", "Pose pose\nfloat64[36] covariance"},
        {"geometry_msgs/msg/Twist", "Vector3 linear\nVector3 angular"},
        {"geometry_msgs/msg/TwistStamped", "std_msgs/Header header\nTwist twist"},
        {"geometry_msgs/msg/TwistWithCovariance", "Twist twist\nfloat64[36] covariance"},
        {"geometry_msgs/msg/Wrench", "Vector3 force\nVector3 torque"},
        {"geometry_msgs/msg/WrenchStamped", "std_msgs/Header header\nWrench wrench"},
        {"geometry_msgs/msg/Transform", "Vector3 translation\nQuaternion rotation"},
        {"geometry_msgs/msg/TransformStamped", "std_msgs/Header header\nstring child_frame_id\nTransform transform"},
        {"nav_msgs/msg/Odometry",
         "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
         "geometry_msgs/TwistWithCovariance twist"},
        {"sensor_msgs/msg/Imu",
         "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance\n"
         "geometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n"
         "geometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance"},
        {"sensor_msgs/msg/JointState",
         "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort"},
        {"tf2_msgs/msg/TFMessage", "geometry_msgs/TransformStamped[] transforms"},
    };
    Definitions d;
    for (const Text& t : kTexts) d.add(parse_msg(t.msg, t.name, "built-in"));
    return d;
  }();
  return defs;
}

}  // namespace wallpush::logs::ros
