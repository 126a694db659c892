// wallpush/study/sweep_spec.hpp: a sweep file as plain data, parsed strictly (file, line and key
// in every error), and the design it describes: the points, their scenarios and their seeds.
//
//   scenario: PATH | {inline scenario map}      base scenario
//   seed: 1                                     sweep seed
//   seeds: 20                                   Monte Carlo repeats per point
//   design: grid | {latin_hypercube: n}
//   axes:   [{key: dotted.path, values: [...]} | {key, from, to, steps, scale: linear|log}]
//   boundary: {axis: dotted.path, metric: p_held|p_stable|p_slip|p_saturated|p_unstable,
//              threshold: 0.05, tolerance: 0.1}
//   classify: {saturation_fraction: 0}          a run "saturated" above this share of clipped updates
//
// Point indices: grid (or Latin hypercube) points 0..G-1 in row-major order of the axes (the
// last axis fastest), then boundary points G + line * (2 + iterations) + iteration.
// Run seed (point p, repeat k): splitmix64 mixing of (seed, p, k), see run_seed().
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "wallpush/scenario.hpp"

namespace wallpush::study {

/// One sweep axis over a scenario key.
struct Axis {
  std::string key;             ///< dotted scenario path (e.g. setpoints.force)
  std::vector<double> values;  ///< grid values, in the axis's unit
  double lo = 0, hi = 0;       ///< range (Latin hypercube, boundary search)
  bool log_scale = false;
  int line = 0;                ///< line of the axis in the sweep file
};

/// Probability metrics a boundary search can follow (columns of points.csv).
enum class Metric { p_held, p_stable, p_slip, p_saturated, p_unstable };
const char* metric_name(Metric m);

/// `boundary:`: bisection along one axis for each combination of the other axes' values.
struct BoundarySpec {
  bool enabled = false;
  std::size_t axis = 0;  ///< index into SweepSpec::axes
  Metric metric = Metric::p_slip;
  double threshold = 0.05;
  double tolerance = 0;  ///< final bracket width, axis unit
  int line = 0;
  int iterations = 0;    ///< bisections needed to reach the tolerance over [lo, hi]
};

/// A parsed sweep file.
struct SweepSpec {
  std::string file;         ///< sweep file path ("" when inline)
  std::string name;         ///< `name:` or file stem
  std::string description;
  YAML::Node scenario;      ///< base scenario map (loaded from its file when given as a path)
  std::string scenario_file;  ///< path of the base scenario ("" when inline)
  std::string scenario_base_dir;  ///< where the scenario's relative paths resolve
  std::uint64_t seed = 1;
  int seeds = 1;            ///< repeats per point
  bool latin_hypercube = false;
  int lhs_points = 0;
  std::vector<Axis> axes;
  BoundarySpec boundary;
  double saturation_fraction = 0;  ///< classify.saturation_fraction
  std::string canonical;    ///< canonical YAML of the whole sweep (scenario inlined)
  std::string inputs_hash;  ///< FNV-1a 64 of canonical and the program version, hex
};

/// Parses a sweep (checks structure and ranges; does not build scenarios).
SweepSpec parse_sweep(const YAML::Node& root, const std::string& file, const std::string& base_dir);
/// Loads a sweep file and validates every axis against the scenario (validate_axes).
SweepSpec load_sweep(const std::string& path);
/// Builds the scenario at each axis's extremes; a failure is an InputError naming the sweep
/// file, the axis's line and key.
void validate_axes(const SweepSpec& s);

/// Values of every axis at one point.
struct Point {
  std::uint64_t index = 0;
  std::vector<double> values;  ///< one per axis
  bool boundary = false;       ///< a boundary-search point
  std::size_t line = 0;        ///< boundary line
  int iteration = 0;           ///< boundary iteration
};

/// Number of design points G (grid product or Latin hypercube n), as a double so that no axis
/// product overflows.
double design_point_count(const SweepSpec& s);
/// All points: G plus the boundary lines at their longest (2 + iterations points each).
double sweep_point_count(const SweepSpec& s);
/// All runs: sweep_point_count x seeds.
double sweep_run_count(const SweepSpec& s);

/// The design's points (grid or Latin hypercube), indices 0..G-1.
std::vector<Point> design_points(const SweepSpec& s);
/// Boundary lines: the values of the non-boundary axes (the boundary axis entry is unset).
std::vector<std::vector<double>> boundary_lines(const SweepSpec& s);
/// Index of boundary point (line, iteration).
std::uint64_t boundary_point_index(const SweepSpec& s, std::size_t line, int iteration);

/// The point's scenario (axes applied with apply_overrides, then parse_scenario and resolve_gains).
/// An InputError names the sweep file and the axis when the scenario rejects an axis value.
Scenario point_scenario(const SweepSpec& s, const std::vector<double>& values);

/// The seed of run (point, repeat) of a sweep with seed `seed`.
std::uint64_t run_seed(std::uint64_t seed, std::uint64_t point, std::uint64_t repeat);

/// Shortest round-trip text of a number (as in the CSV files).
std::string number_text(double v);

}  // namespace wallpush::study
