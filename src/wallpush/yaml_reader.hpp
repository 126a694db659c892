// wallpush/yaml_reader.hpp: strict reading of YAML maps on top of yaml-cpp, shared by every
// input file (scenario, vehicle, sweep, fit mapping). Every key must be read exactly once;
// finish() rejects the rest. Errors are InputError with file, 1-based line and dotted key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "wallpush/error.hpp"

namespace wallpush {

/// Where a node came from, for error messages.
struct YamlOrigin {
  std::string file;               ///< path as given ("" for inline text)
  std::set<std::string> overrides;  ///< dotted keys set from the command line (--set)
};

/// A strict view of one YAML map at a dotted path.
class MapReader {
 public:
  /// Throws InputError unless `node` is a map.
  MapReader(const YAML::Node& node, const YamlOrigin& origin, std::string path);

  /// True when the key is present (does not mark it read).
  bool has(const std::string& key) const;
  /// The raw child node (marks the key read); throws if absent and required.
  YAML::Node node(const std::string& key) const;
  /// A child map (marks the key read).
  MapReader map(const std::string& key) const;

  /// A finite number in [lo, hi] (inclusive bounds; use infinities for none).
  double number(const std::string& key, double fallback, double lo, double hi) const;
  std::optional<double> optional_number(const std::string& key, double lo, double hi) const;
  /// A positive finite number.
  double positive(const std::string& key, double fallback) const;
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// One of `choices`.
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) const;
  /// A list of finite numbers.
  std::vector<double> numbers(const std::string& key) const;

  /// Throws for any key not read. Call once all keys are read.
  void finish() const;

  /// Throws an InputError for `key` (a child of this map) with the node's line.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  /// Throws an InputError about a node (a child at `key`, or this map when key is "").
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& key, const std::string& problem) const;

  std::string full_key(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const YamlOrigin& origin() const { return *origin_; }
  const std::string& path() const { return path_; }
  int line() const;

 private:
  YAML::Node node_;
  const YamlOrigin* origin_;
  std::string path_;
  mutable std::set<std::string> read_;
};

/// Parses a finite number from a scalar node, or fails through `r` naming `key`.
double scalar_number(const MapReader& r, const YAML::Node& n, const std::string& key);

/// 1-based line of a node (0 when unknown).
int yaml_line(const YAML::Node& n);

/// Loads a YAML file; a missing file, a file over kMaxYamlBytes (limits.hpp) or a syntax error is
/// an InputError with the line. A last line without a line break is read like any other.
YAML::Node load_yaml_file(const std::string& path);

/// Parses YAML text (e.g. a --set value); errors name `what`.
YAML::Node load_yaml_text(const std::string& text, const std::string& what);

/// Applies "a.b.c=value" overrides to a map node (creating intermediate maps); the value is
/// parsed as YAML. Records each key in origin->overrides. Throws InputError on bad syntax.
void apply_overrides(YAML::Node root, const std::vector<std::string>& sets, YamlOrigin* origin);

}  // namespace wallpush
