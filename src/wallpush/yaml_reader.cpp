// wallpush/yaml_reader.cpp: strict map reading with file/line/key errors.
#include "wallpush/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "wallpush/limits.hpp"

namespace wallpush {

int yaml_line(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const auto m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

MapReader::MapReader(const YAML::Node& node, const YamlOrigin& origin, std::string path)
    : node_(node), origin_(&origin), path_(std::move(path)) {
  // IsDefined() first: yaml-cpp throws YAML::InvalidNode for IsMap() on a missing key's node.
  if (!node_.IsDefined() || !node_.IsMap()) {
    const std::string what = !node_.IsDefined() ? "is missing" : node_.IsNull() ? "is empty" : "must be a map of keys";
    throw InputError(origin_->file, yaml_line(node_), path_, what);
  }
}

int MapReader::line() const { return yaml_line(node_); }

[[noreturn]] void MapReader::fail_at(const YAML::Node& n, const std::string& key, const std::string& problem) const {
  const std::string fk = key.empty() ? path_ : full_key(key);
  // A value from the command line has no line in the file.
  for (const auto& o : origin_->overrides)
    if (fk == o || fk.rfind(o + ".", 0) == 0) throw InputError("--set", 0, fk, problem);
  throw InputError(origin_->file, yaml_line(n.IsDefined() ? n : node_), fk, problem);
}

[[noreturn]] void MapReader::fail(const std::string& key, const std::string& problem) const {
  fail_at(node_[key], key, problem);
}

bool MapReader::has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }

YAML::Node MapReader::node(const std::string& key) const {
  read_.insert(key);
  return node_[key];
}

MapReader MapReader::map(const std::string& key) const {
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsDefined() || !n.IsMap()) fail(key, n.IsDefined() && !n.IsNull() ? "must be a map of keys" : "is missing or empty");
  return MapReader(n, *origin_, full_key(key));
}

double scalar_number(const MapReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) r.fail_at(n, key, "must be a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    r.fail_at(n, key, "must be a number, not '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) r.fail_at(n, key, "must be a finite number, not '" + n.Scalar() + "'");
  return v;
}

static std::string range_text(double lo, double hi) {
  std::ostringstream o;
  o.precision(10);
  if (std::isinf(lo) && std::isinf(hi)) return "any finite number";
  if (std::isinf(hi)) o << ">= " << lo;
  else if (std::isinf(lo)) o << "<= " << hi;
  else o << "in [" << lo << ", " << hi << "]";
  return o.str();
}

double MapReader::number(const std::string& key, double fallback, double lo, double hi) const {
  read_.insert(key);
  if (!has(key)) return fallback;
  const double v = scalar_number(*this, node_[key], key);
  if (v < lo || v > hi) fail(key, "must be " + range_text(lo, hi) + ", got " + node_[key].Scalar());
  return v;
}

std::optional<double> MapReader::optional_number(const std::string& key, double lo, double hi) const {
  if (!has(key)) {
    read_.insert(key);
    return std::nullopt;
  }
  return number(key, 0.0, lo, hi);
}

double MapReader::positive(const std::string& key, double fallback) const {
  read_.insert(key);
  if (!has(key)) return fallback;
  const double v = scalar_number(*this, node_[key], key);
  if (!(v > 0)) fail(key, "must be a positive number, got " + node_[key].Scalar());
  return v;
}

std::int64_t MapReader::integer(const std::string& key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) const {
  read_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  std::int64_t v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    v = n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a whole number" + (n.IsScalar() ? ", not '" + n.Scalar() + "'" : std::string()));
  }
  if (v < lo || v > hi)
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  return v;
}

bool MapReader::boolean(const std::string& key, bool fallback) const {
  read_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "must be true or false");
  }
}

std::string MapReader::string(const std::string& key, const std::string& fallback) const {
  read_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "must be a text value");
  return n.Scalar();
}

std::string MapReader::choice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& choices) const {
  const std::string v = string(key, fallback);
  for (const auto& c : choices)
    if (v == c) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + list + ", not '" + v + "'");
}

std::vector<double> MapReader::numbers(const std::string& key) const {
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "must be a list of numbers");
  std::vector<double> v;
  for (const auto& e : n) v.push_back(scalar_number(*this, e, key));
  return v;
}

void MapReader::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!read_.count(k)) fail_at(kv.first, k, "unknown key");
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, 0, "", std::filesystem::exists(path, ec) ? "is not a regular file" : "no such file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxYamlBytes)
    throw InputError(path, 0, "", "is " + bytes_text(size) + ", larger than the " + bytes_text(kMaxYamlBytes) +
                                      " limit on YAML inputs: not a wallpush YAML file");
  std::ifstream in(path, std::ios::binary);
  std::string text;
  if (in) {
    std::ostringstream buf;
    buf << in.rdbuf();
    text = buf.str();
  }
  if (!in) throw InputError(path, 0, "", "cannot be read");
  try {
    // A last line without a line break is accepted: a YAML file cut at a
    // line end cannot be told from a complete one anyway, and editors write such files.
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML error: " + e.msg);
  }
}

YAML::Node load_yaml_text(const std::string& text, const std::string& what) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(what, 0, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(what, 0, "", "YAML error: " + e.msg);
  }
}

void apply_overrides(YAML::Node root, const std::vector<std::string>& sets, YamlOrigin* origin) {
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set", 0, s, "must be written key=value (a dotted key, e.g. controller.rate=25)");
    const std::string key = s.substr(0, eq);
    const YAML::Node value = load_yaml_text(s.substr(eq + 1), "--set " + key);
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string p; std::getline(ss, p, '.');) {
      if (p.empty()) throw InputError("--set", 0, key, "has an empty part in its dotted path");
      parts.push_back(p);
    }
    // Walk with explicit node copies: yaml-cpp's operator[] on a copy edits the shared tree.
    std::vector<YAML::Node> chain{root};
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = chain.back()[parts[i]];
      if (!next.IsDefined() || next.IsNull()) {
        chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next = chain.back()[parts[i]];
      } else if (!next.IsMap()) {
        throw InputError("--set", 0, key, "'" + parts[i] + "' is not a map, so it has no key '" + parts[i + 1] + "'");
      }
      chain.push_back(next);
    }
    chain.back()[parts.back()] = value;
    origin->overrides.insert(key);
  }
}

}  // namespace wallpush
