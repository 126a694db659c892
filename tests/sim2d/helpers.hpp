// tests/sim2d/helpers.hpp: small shared pieces of the sim2d suite (row capture, scenarios).
#pragma once

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "wallpush/run.hpp"
#include "wallpush/scenario.hpp"

namespace wallpush::sim2d::test {

/// Keeps every time-series row of a run in memory.
struct Capture : SampleSink {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  void columns(const std::vector<std::string>& n) override { names = n; }
  void row(std::span<const double> v) override { rows.emplace_back(v.begin(), v.end()); }
  int col(const std::string& name) const {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  }
  std::vector<double> column(const std::string& name) const {
    std::vector<double> c;
    const int k = col(name);
    for (const auto& r : rows) c.push_back(r[k]);
    return c;
  }
};

/// Path of a shipped scenario.
inline std::string scenario_path(const std::string& name) { return std::string(WALLPUSH_SCENARIOS) + "/" + name; }

/// A shipped scenario with --set overrides, gains resolved, ready to run.
inline Scenario shipped(const std::string& name, const std::vector<std::string>& sets = {}) {
  Scenario s = load_scenario(scenario_path(name), sets);
  resolve_gains(s);
  return s;
}

}  // namespace wallpush::sim2d::test
