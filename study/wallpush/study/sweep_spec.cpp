// wallpush/study/sweep_spec.cpp: strict parsing of sweep files, designs and run seeds.
#include "wallpush/study/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "wallpush/noise.hpp"  // splitmix64
#include "wallpush/output.hpp"
#include "wallpush/version.hpp"

namespace wallpush::study {

namespace fs = std::filesystem;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

Axis parse_axis(const YAML::Node& n, const YamlOrigin& origin, std::size_t i) {
  const MapReader r(n, origin, "axes[" + std::to_string(i) + "]");
  Axis a;
  a.line = r.line();
  a.key = r.string("key", "");
  if (a.key.empty()) r.fail("key", "is missing: name a scenario key by its dotted path (e.g. setpoints.force)");
  const std::string scale = r.choice("scale", "linear", {"linear", "log"});
  a.log_scale = scale == "log";
  if (r.has("values")) {
    if (r.has("from") || r.has("to") || r.has("steps")) r.fail("values", "give either values or from/to/steps, not both");
    r.node("from"), r.node("to"), r.node("steps");
    a.values = r.numbers("values");
    if (a.values.empty()) r.fail("values", "is an empty list: give at least one value");
  } else {
    r.node("values");
    if (!r.has("from") || !r.has("to")) r.fail(r.has("from") ? "to" : "from", "is missing: give values, or from, to and steps");
    const double from = r.number("from", 0, -kInf, kInf), to = r.number("to", 0, -kInf, kInf);
    if (!r.has("steps")) r.fail("steps", "is missing: the number of values from `from` to `to` (>= 1)");
    const auto steps = r.integer("steps", 1, std::numeric_limits<std::int64_t>::min(), 1000000);
    if (steps < 1) r.fail("steps", "must be >= 1 (the number of values), not " + std::to_string(steps));
    if (steps > 1 && from == to) r.fail("to", "empty range: from and to are both " + number_text(from));
    if (!std::isfinite(to - from)) r.fail("to", "the range from " + number_text(from) + " to " + number_text(to) + " overflows");
    if (a.log_scale && (from <= 0 || to <= 0)) r.fail("scale", "log scale needs from and to > 0");
    for (std::int64_t k = 0; k < steps; ++k) {
      const double f = steps == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(steps - 1);
      a.values.push_back(a.log_scale ? std::exp(std::log(from) + f * (std::log(to) - std::log(from)))
                                     : from + f * (to - from));
    }
    a.values.back() = steps == 1 ? from : to;  // exact end point
  }
  if (a.log_scale)
    for (double v : a.values)
      if (v <= 0) r.fail("values", "log scale needs values > 0");
  a.lo = *std::min_element(a.values.begin(), a.values.end());
  a.hi = *std::max_element(a.values.begin(), a.values.end());
  r.finish();
  return a;
}

/// Fisher-Yates shuffle driven by splitmix64 (portable, unlike std::shuffle).
void shuffle(std::vector<int>& v, std::uint64_t& state) {
  for (std::size_t i = v.size(); i > 1; --i) {
    state = splitmix64(state);
    std::swap(v[i - 1], v[state % i]);
  }
}
}  // namespace

const char* metric_name(Metric m) {
  switch (m) {
    case Metric::p_held: return "p_held";
    case Metric::p_stable: return "p_stable";
    case Metric::p_slip: return "p_slip";
    case Metric::p_saturated: return "p_saturated";
    case Metric::p_unstable: return "p_unstable";
  }
  return "?";
}

std::string number_text(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

std::uint64_t run_seed(std::uint64_t seed, std::uint64_t point, std::uint64_t repeat) {
  return splitmix64(splitmix64(splitmix64(seed) ^ point) ^ (repeat * 0xD1B54A32D192ED03ULL));
}

namespace {

/// The base scenario: a path (relative to the sweep file) or an inline map.
void parse_scenario(const MapReader& r, const std::string& base_dir, SweepSpec& s) {
  const YAML::Node sc = r.node("scenario");
  if (!sc.IsDefined() || sc.IsNull()) r.fail("scenario", "is missing: a scenario file path or an inline scenario map");
  if (sc.IsScalar()) {
    fs::path p = sc.Scalar();
    if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
    std::error_code ec;  // a name the file system refuses (too long, ...) does not exist either
    if (!fs::exists(p, ec)) r.fail("scenario", "file '" + p.string() + "' does not exist");
    s.scenario_file = p.string();
    s.scenario = load_yaml_file(s.scenario_file);
    s.scenario_base_dir = p.parent_path().string();
  } else if (sc.IsMap()) {
    s.scenario = YAML::Clone(sc);
    s.scenario_base_dir = base_dir;
  } else {
    r.fail("scenario", "must be a scenario file path or an inline scenario map");
  }
  if (!s.scenario.IsMap()) {
    const std::string what = s.scenario.IsNull() ? "is empty" : "a scenario must be a map of keys";
    if (!s.scenario_file.empty()) throw InputError(s.scenario_file, yaml_line(s.scenario), "", what);
    r.fail("scenario", "the scenario must be a map of keys");
  }
}

/// The design: `grid` (the default) or {latin_hypercube: n}.
void parse_design(const MapReader& r, SweepSpec& s) {
  if (!r.has("design")) {
    r.node("design");
    return;
  }
  const YAML::Node d = r.node("design");
  if (d.IsScalar() && d.Scalar() == "grid") {
  } else if (d.IsMap()) {
    const MapReader dm = r.map("design");
    s.latin_hypercube = true;
    s.lhs_points = static_cast<int>(dm.integer("latin_hypercube", 0, 1, 10000000));
    dm.finish();
  } else {
    r.fail("design", "must be `grid` or {latin_hypercube: n}");
  }
}

/// The axes, a non-empty list with each key once.
void parse_axes(const MapReader& r, const YamlOrigin& origin, const std::string& file, SweepSpec& s) {
  const YAML::Node axes = r.node("axes");
  if (!axes.IsDefined() || !axes.IsSequence() || axes.size() == 0)
    r.fail("axes", "must be a non-empty list of axes ({key, values} or {key, from, to, steps, scale})");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    Axis a = parse_axis(axes[i], origin, i);
    for (const auto& b : s.axes)
      if (b.key == a.key) throw InputError(file, a.line, "axes[" + std::to_string(i) + "].key", "axis '" + a.key + "' is given twice");
    s.axes.push_back(std::move(a));
  }
}

/// The boundary search (when given): its axis, metric, threshold and bisections.
void parse_boundary(const MapReader& r, SweepSpec& s) {
  if (!r.has("boundary")) {
    r.node("boundary");
    return;
  }
  const MapReader b = r.map("boundary");
  auto& bs = s.boundary;
  bs.enabled = true;
  bs.line = b.line();
  const std::string axis = b.string("axis", "");
  const auto it = std::find_if(s.axes.begin(), s.axes.end(), [&](const Axis& a) { return a.key == axis; });
  if (it == s.axes.end()) b.fail("axis", "must name one of the sweep's axes, not '" + axis + "'");
  bs.axis = static_cast<std::size_t>(it - s.axes.begin());
  const std::string m = b.choice("metric", "p_slip", {"p_held", "p_stable", "p_slip", "p_saturated", "p_unstable"});
  for (Metric k : {Metric::p_held, Metric::p_stable, Metric::p_slip, Metric::p_saturated, Metric::p_unstable})
    if (m == metric_name(k)) bs.metric = k;
  bs.threshold = b.number("threshold", 0.05, 0, 1);
  const Axis& a = s.axes[bs.axis];
  if (!(a.hi > a.lo)) b.fail("axis", "the boundary axis needs a range (from < to)");
  bs.tolerance = b.number("tolerance", (a.hi - a.lo) / 64, 0, kInf);
  if (!(bs.tolerance > 0)) b.fail("tolerance", "must be > 0");
  // Clamped as a double, then cast: a tiny tolerance makes the ratio infinite (UB in the cast).
  const double bisections = std::ceil(std::log2((a.hi - a.lo) / bs.tolerance));
  bs.iterations = bisections > 0 ? static_cast<int>(std::min(bisections, 60.0)) : 0;
  if (s.latin_hypercube) b.fail("axis", "a boundary search needs design: grid (it bisects for each grid value of the other axes)");
  b.finish();
}

/// The canonical text, the sweep with its scenario inlined (so a changed scenario file changes
/// the hash), and its hash with the program's version.
void set_inputs_hash(const YAML::Node& root, SweepSpec& s) {
  YAML::Node canon = YAML::Clone(root);
  canon["scenario"] = s.scenario;
  YAML::Emitter e;
  e << canon;
  s.canonical = e.c_str();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(fnv1a(s.canonical + "\nwallpush " WALLPUSH_VERSION)));
  s.inputs_hash = hex;
}

}  // namespace

SweepSpec parse_sweep(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  const YamlOrigin origin{file, {}};
  const MapReader r(root, origin, "");
  SweepSpec s;
  s.file = file;
  s.name = r.string("name", file.empty() ? "sweep" : fs::path(file).stem().string());
  s.description = r.string("description", "");
  parse_scenario(r, base_dir, s);
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  s.seeds = static_cast<int>(r.integer("seeds", 1, 1, 1000000));
  parse_design(r, s);
  parse_axes(r, origin, file, s);
  parse_boundary(r, s);
  if (r.has("classify")) {
    const MapReader c = r.map("classify");
    s.saturation_fraction = c.number("saturation_fraction", 0, 0, 1);
    c.finish();
  } else r.node("classify");
  r.finish();
  set_inputs_hash(root, s);
  return s;
}

SweepSpec load_sweep(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap())
    throw InputError(path, yaml_line(root), "",
                     root.IsNull() ? "is empty: a sweep file is a map of keys" : "a sweep file must be a map of keys");
  SweepSpec s = parse_sweep(root, path, fs::path(path).parent_path().string());
  validate_axes(s);
  return s;
}

std::vector<Point> design_points(const SweepSpec& s) {
  std::vector<Point> pts;
  const std::size_t na = s.axes.size();
  if (s.latin_hypercube) {
    const int n = s.lhs_points;
    std::uint64_t state = splitmix64(s.seed ^ 0x4C48535F44455349ULL);  // "LHS_DESI"
    std::vector<std::vector<double>> cols(na);
    for (std::size_t a = 0; a < na; ++a) {
      std::vector<int> perm(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = i;
      shuffle(perm, state);
      const Axis& ax = s.axes[a];
      for (int i = 0; i < n; ++i) {
        state = splitmix64(state);
        const double u = (static_cast<double>(perm[static_cast<std::size_t>(i)]) +
                          static_cast<double>(state >> 11) * 0x1.0p-53) / n;
        cols[a].push_back(ax.log_scale ? std::exp(std::log(ax.lo) + u * (std::log(ax.hi) - std::log(ax.lo)))
                                       : ax.lo + u * (ax.hi - ax.lo));
      }
    }
    for (int i = 0; i < n; ++i) {
      Point p;
      p.index = static_cast<std::uint64_t>(i);
      for (std::size_t a = 0; a < na; ++a) p.values.push_back(cols[a][static_cast<std::size_t>(i)]);
      pts.push_back(std::move(p));
    }
    return pts;
  }
  std::size_t total = 1;
  for (const auto& a : s.axes) total *= a.values.size();
  for (std::size_t i = 0; i < total; ++i) {
    Point p;
    p.index = i;
    p.values.resize(na);
    std::size_t rest = i;
    for (std::size_t a = na; a-- > 0;) {
      p.values[a] = s.axes[a].values[rest % s.axes[a].values.size()];
      rest /= s.axes[a].values.size();
    }
    pts.push_back(std::move(p));
  }
  return pts;
}

std::vector<std::vector<double>> boundary_lines(const SweepSpec& s) {
  if (!s.boundary.enabled) return {};
  std::vector<std::vector<double>> lines{{}};
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    std::vector<std::vector<double>> next;
    for (const auto& l : lines) {
      if (a == s.boundary.axis) {
        auto m = l;
        m.push_back(std::numeric_limits<double>::quiet_NaN());
        next.push_back(std::move(m));
        continue;
      }
      for (double v : s.axes[a].values) {
        auto m = l;
        m.push_back(v);
        next.push_back(std::move(m));
      }
    }
    lines = std::move(next);
  }
  return lines;
}

double design_point_count(const SweepSpec& s) {
  if (s.latin_hypercube) return s.lhs_points;
  double g = 1;
  for (const auto& a : s.axes) g *= static_cast<double>(a.values.size());
  return g;
}

double sweep_point_count(const SweepSpec& s) {
  double lines = 0;
  if (s.boundary.enabled) {
    lines = 1;
    for (std::size_t a = 0; a < s.axes.size(); ++a)
      if (a != s.boundary.axis) lines *= static_cast<double>(s.axes[a].values.size());
  }
  return design_point_count(s) + lines * (2 + s.boundary.iterations);
}

double sweep_run_count(const SweepSpec& s) { return sweep_point_count(s) * s.seeds; }

std::uint64_t boundary_point_index(const SweepSpec& s, std::size_t line, int iteration) {
  const auto g = static_cast<std::uint64_t>(design_point_count(s));
  return g + line * static_cast<std::uint64_t>(2 + s.boundary.iterations) + static_cast<std::uint64_t>(iteration);
}

Scenario point_scenario(const SweepSpec& s, const std::vector<double>& values) {
  YAML::Node root = YAML::Clone(s.scenario);
  YamlOrigin origin{s.scenario_file.empty() ? s.file : s.scenario_file, {}};
  std::vector<std::string> sets;
  for (std::size_t a = 0; a < s.axes.size(); ++a) sets.push_back(s.axes[a].key + "=" + number_text(values[a]));
  std::size_t axis = 0;
  try {
    for (axis = 0; axis < s.axes.size(); ++axis) apply_overrides(root, {sets[axis]}, &origin);
    axis = s.axes.size();
    return parse_scenario(root, origin, s.scenario_base_dir);  // gains resolved by the parser
  } catch (const InputError& e) {
    // Name the axis whose key the error concerns (or the first whose key is a prefix of it).
    std::size_t which = axis;
    if (which >= s.axes.size())
      for (std::size_t a = 0; a < s.axes.size(); ++a)
        if (e.key() == s.axes[a].key || e.key().rfind(s.axes[a].key + ".", 0) == 0 ||
            (!e.key().empty() && s.axes[a].key.rfind(e.key() + ".", 0) == 0))
          which = a;
    if (which >= s.axes.size()) throw;  // a problem of the base scenario itself
    const Axis& a = s.axes[which];
    throw InputError(s.file, a.line, "axes[" + std::to_string(which) + "].key",
                     "the scenario rejects " + a.key + " = " + number_text(values[which]) + ": " + e.problem() +
                         (e.key().empty() || e.key() == a.key ? "" : " (key '" + e.key() + "')"));
  }
}

void validate_axes(const SweepSpec& s) {
  // The base scenario on its own first: its errors name its own file.
  {
    YamlOrigin origin{s.scenario_file.empty() ? s.file : s.scenario_file, {}};
    parse_scenario(YAML::Clone(s.scenario), origin, s.scenario_base_dir);
  }
  std::vector<double> lo, hi;
  for (const auto& a : s.axes) lo.push_back(a.lo), hi.push_back(a.hi);
  point_scenario(s, lo);
  point_scenario(s, hi);
}

}  // namespace wallpush::study
