// wallpush/logs/ros/sqlite_bag.hpp: rosbag2 bags in sqlite3 storage (a folder with
// metadata.yaml and its .db3 files, or one .db3), read through Debian's libsqlite3, read-only:
// the bag's topics (name, type, serialisation format), per topic its message count and first
// and last receive time (ns since the epoch) counted in the database, what metadata.yaml says
// (bag format version 1-9, storage, start, duration, per-topic counts), the message
// definitions a newer bag stores, and each topic's messages in receive order.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace wallpush::logs::ros {

/// One topic of a bag.
struct BagTopic {
  std::string name;                  ///< e.g. /bota_serial/wrench_stamped
  std::string type;                  ///< e.g. geometry_msgs/msg/WrenchStamped
  std::string serialization_format;  ///< cdr for ROS 2's default middleware
  std::uint64_t messages = 0;        ///< counted in the database
  std::int64_t first_ns = 0, last_ns = 0;  ///< receive times of the first and last message, ns since the epoch
  std::int64_t metadata_messages = -1;     ///< the count metadata.yaml gives (-1: none)
};

/// What a sqlite3 bag holds.
struct BagInfo {
  std::string database;              ///< the .db3 read
  int version = 0;                   ///< bag format version of metadata.yaml (0: no metadata.yaml)
  std::string storage;               ///< storage_identifier (sqlite3)
  std::int64_t start_ns = 0, duration_ns = 0;  ///< metadata.yaml's starting_time and duration, ns
  std::uint64_t messages = 0;        ///< messages in the database
  std::vector<BagTopic> topics;      ///< the database's topics, by id
  std::map<std::string, std::string> definitions;  ///< type -> ros2msg text (bags that store them)
  std::vector<std::string> notes;    ///< remarks (a metadata.yaml naming another file, ...)

  /// The topic of that name, or nullptr.
  const BagTopic* topic(const std::string& name) const;
};

/// An open sqlite3 bag.
class SqliteBag {
 public:
  /// Opens `path`: a bag folder (its metadata.yaml and the .db3 it names, or the folder's only
  /// .db3 when that name is absent) or a .db3 file (its folder's metadata.yaml read when there
  /// is one). Throws InputError naming the file for a missing, unreadable or damaged database,
  /// a metadata.yaml that does not parse, or a bag of another storage.
  explicit SqliteBag(const std::string& path);
  ~SqliteBag();
  SqliteBag(const SqliteBag&) = delete;
  SqliteBag& operator=(const SqliteBag&) = delete;

  const BagInfo& info() const { return info_; }

  /// Calls f(receive time in ns since the epoch, serialised message) for every message of
  /// `topic` in receive order. Throws InputError for an unknown topic or a damaged database.
  void for_each(const std::string& topic,
                const std::function<void(std::int64_t, std::span<const std::uint8_t>)>& f) const;

 private:
  struct Db;
  std::unique_ptr<Db> db_;
  BagInfo info_;
};

}  // namespace wallpush::logs::ros
