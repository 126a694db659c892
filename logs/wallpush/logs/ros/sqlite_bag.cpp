// wallpush/logs/ros/sqlite_bag.cpp: the rosbag2 sqlite3 reader (sqlite_bag.hpp) on libsqlite3,
// the database opened read-only and immutable (no lock, no journal: a bag on a read-only
// medium is read as it is).
#include "wallpush/logs/ros/sqlite_bag.hpp"

#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "wallpush/error.hpp"

namespace wallpush::logs::ros {

namespace fs = std::filesystem;

struct SqliteBag::Db {
  sqlite3* handle = nullptr;
  std::string file;
  ~Db() {
    if (handle) sqlite3_close(handle);
  }
};

namespace {

/// One prepared statement of the bag's database; a failure is an InputError naming the file.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& file, const char* sql) : db_(db), file_(file) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) fail("cannot be queried");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int i, const std::string& text) {
    if (sqlite3_bind_text(s_, i, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT) != SQLITE_OK)
      fail("cannot be queried");
  }
  /// The next row (false at the end).
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("cannot be read");
  }
  std::int64_t integer(int c) const { return sqlite3_column_int64(s_, c); }
  std::string text(int c) const {
    const auto* t = sqlite3_column_text(s_, c);
    return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(s_, c))) : "";
  }
  std::span<const std::uint8_t> blob(int c) const {
    const void* p = sqlite3_column_blob(s_, c);
    const int n = sqlite3_column_bytes(s_, c);
    return p ? std::span<const std::uint8_t>(static_cast<const std::uint8_t*>(p), static_cast<std::size_t>(n))
             : std::span<const std::uint8_t>();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_, 0, "", what + " as a rosbag2 sqlite3 database: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  std::string file_;
  sqlite3_stmt* s_ = nullptr;
};

/// `file` as a URI path (RFC 3986: every byte outside the unreserved set and '/' as %XX).
std::string uri_of(const fs::path& file) {
  std::string out = "file:";
  for (unsigned char c : fs::absolute(file).string()) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' ||
                       c == '-' || c == '.' || c == '_' || c == '~';
    if (plain) {
      out.push_back(static_cast<char>(c));
    } else {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", c);
      out += b;
    }
  }
  return out + "?immutable=1";
}

/// What metadata.yaml says of the bag: into info; returns the database files it names.
std::vector<std::string> read_metadata(const fs::path& meta, BagInfo& info) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(meta.string());
  } catch (const YAML::Exception& e) {
    throw InputError(meta.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "does not parse: " + e.msg);
  }
  const YAML::Node b = root["rosbag2_bagfile_information"];
  if (!b || !b.IsMap())
    throw InputError(meta.string(), 0, "rosbag2_bagfile_information", "missing: this is not a rosbag2 metadata.yaml");
  std::vector<std::string> files;
  // A nested scalar of the block, or `fallback` when a level is absent.
  const auto at = [&b](const char* a, const char* c, auto fallback) {
    const YAML::Node n = b[a];
    if (!n || !n.IsMap() || !n[c]) return fallback;
    return n[c].template as<decltype(fallback)>();
  };
  try {
    info.version = b["version"] ? b["version"].as<int>() : 0;
    info.storage = b["storage_identifier"] ? b["storage_identifier"].as<std::string>() : "";
    if (info.version < 1 || info.version > 9)
      throw InputError(meta.string(), 0, "version", "bag format version " + std::to_string(info.version) +
                                                        " is not one of 1 to 9 (the versions of the rosbag2 specification)");
    if (!info.storage.empty() && info.storage != "sqlite3")
      throw InputError(meta.string(), 0, "storage_identifier",
                       "is '" + info.storage + "', not sqlite3: read this bag with its own storage's reader");
    info.start_ns = at("starting_time", "nanoseconds_since_epoch", std::int64_t{0});
    info.duration_ns = at("duration", "nanoseconds", std::int64_t{0});
    for (const auto& t : b["topics_with_message_count"]) {
      const YAML::Node m = t["topic_metadata"];
      if (!m || !m["name"]) continue;
      info.topics.push_back({m["name"].as<std::string>(), m["type"] ? m["type"].as<std::string>() : "",
                             m["serialization_format"] ? m["serialization_format"].as<std::string>() : "", 0, 0, 0,
                             t["message_count"] ? t["message_count"].as<std::int64_t>() : -1});
    }
    for (const auto& f : b["relative_file_paths"]) files.push_back(f.as<std::string>());
  } catch (const YAML::Exception& e) {
    throw InputError(meta.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0, "rosbag2_bagfile_information",
                     "has a value of the wrong type: " + e.msg);
  }
  return files;
}

/// The database of a bag folder: the one metadata.yaml names, or the folder's only .db3.
fs::path database_of(const fs::path& folder, const std::vector<std::string>& named, BagInfo& info) {
  if (named.size() > 1)
    throw InputError((folder / "metadata.yaml").string(), 0, "relative_file_paths",
                     "the bag is split into " + std::to_string(named.size()) +
                         " files; a split bag is not read: merge it (ros2 bag convert) into one file");
  if (named.size() == 1 && fs::exists(folder / named[0])) return folder / named[0];
  std::vector<fs::path> db3;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().extension() == ".db3") db3.push_back(it->path());
  if (db3.size() != 1)
    throw InputError(folder.string(), 0, "", db3.empty() ? "holds no .db3 file: not a sqlite3 bag"
                                                         : "holds several .db3 files and no metadata.yaml naming one");
  if (!named.empty())
    info.notes.push_back("metadata.yaml names " + named[0] + ", which is absent; read " + db3[0].filename().string() +
                         ", the folder's only .db3");
  return db3[0];
}

/// Counts, first and last receive times per topic, and the stored message definitions.
void read_database(sqlite3* db, const std::string& file, BagInfo& info) {
  std::vector<BagTopic> from_meta = std::move(info.topics);
  info.topics.clear();
  Statement topics(db, file, "SELECT id, name, type, serialization_format FROM topics ORDER BY id");
  std::vector<std::int64_t> ids;
  while (topics.step()) {
    ids.push_back(topics.integer(0));
    BagTopic t;
    t.name = topics.text(1);
    t.type = topics.text(2);
    t.serialization_format = topics.text(3);
    for (const BagTopic& m : from_meta)
      if (m.name == t.name) t.metadata_messages = m.metadata_messages;
    info.topics.push_back(std::move(t));
  }
  Statement counts(db, file, "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages GROUP BY topic_id");
  while (counts.step()) {
    const auto it = std::find(ids.begin(), ids.end(), counts.integer(0));
    if (it == ids.end()) {
      info.notes.push_back("messages of topic id " + std::to_string(counts.integer(0)) + " that the topics table lacks");
      continue;
    }
    BagTopic& t = info.topics[static_cast<std::size_t>(it - ids.begin())];
    t.messages = static_cast<std::uint64_t>(counts.integer(1));
    t.first_ns = counts.integer(2);
    t.last_ns = counts.integer(3);
    info.messages += t.messages;
  }
  Statement has_defs(db, file, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'message_definitions'");
  if (has_defs.step()) {
    Statement defs(db, file, "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions");
    while (defs.step())
      if (defs.text(1) == "ros2msg" && !defs.text(2).empty()) info.definitions[defs.text(0)] = defs.text(2);
  }
}

}  // namespace

const BagTopic* BagInfo::topic(const std::string& name) const {
  for (const BagTopic& t : topics)
    if (t.name == name) return &t;
  return nullptr;
}

SqliteBag::SqliteBag(const std::string& path) : db_(std::make_unique<Db>()) {
  std::error_code ec;
  const fs::path p(path);
  const bool folder = fs::is_directory(p, ec);
  if (!folder && !fs::is_regular_file(p, ec)) throw InputError(path, 0, "", "does not exist");
  const fs::path dir = folder ? p : p.parent_path();
  std::vector<std::string> named;
  if (fs::exists(dir / "metadata.yaml", ec)) named = read_metadata(dir / "metadata.yaml", info_);
  const fs::path db3 = folder ? database_of(p, named, info_) : p;
  info_.database = db3.string();
  db_->file = db3.string();
  if (sqlite3_open_v2(uri_of(db3).c_str(), &db_->handle, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) != SQLITE_OK)
    throw InputError(db_->file, 0, "", std::string("cannot be opened as a sqlite3 database: ") +
                                           (db_->handle ? sqlite3_errmsg(db_->handle) : "out of memory"));
  read_database(db_->handle, db_->file, info_);
}

SqliteBag::~SqliteBag() = default;

void SqliteBag::for_each(const std::string& topic,
                         const std::function<void(std::int64_t, std::span<const std::uint8_t>)>& f) const {
  if (!info_.topic(topic)) throw InputError(db_->file, 0, topic, "is not a topic of the bag");
  Statement s(db_->handle, db_->file,
              "SELECT m.timestamp, m.data FROM messages m JOIN topics t ON m.topic_id = t.id WHERE t.name = ?1 "
              "ORDER BY m.timestamp, m.id");
  s.bind(1, topic);
  while (s.step()) f(s.integer(0), s.blob(1));
}

}  // namespace wallpush::logs::ros
