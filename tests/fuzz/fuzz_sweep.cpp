// tests/fuzz/fuzz_sweep.cpp: libFuzzer target for the sweep-file loader
// (study/wallpush/study/sweep_spec.hpp load_sweep: parse_sweep and validate_axes, which builds
// the scenario at each axis's extremes). For a small accepted design the points, boundary lines
// and point indices are built too. A path `scenario:` may name base.yaml beside the input.
#include "fuzz_yaml.hpp"
#include "wallpush/study/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  fuzz::write_yaml_companions();
  const std::string path = fuzz::write_file("sweep.yaml", data, size);
  study::SweepSpec s;
  if (!fuzz::accepts([&] { s = study::load_sweep(path); })) return 0;
  if (s.axes.empty()) fuzz::broken("an accepted sweep without axes");
  double points = s.latin_hypercube ? s.lhs_points : 1.0;
  for (const auto& a : s.axes) {
    if (a.values.empty()) fuzz::broken("an axis without values");
    if (!(a.lo <= a.hi)) fuzz::broken("an axis with lo > hi (or NaN)");
    if (!s.latin_hypercube) points *= static_cast<double>(a.values.size());
  }
  if (s.boundary.enabled && (s.boundary.iterations < 0 || s.boundary.iterations > 60 || s.boundary.axis >= s.axes.size()))
    fuzz::broken("boundary iterations or axis out of range");
  if (s.seeds < 1 || s.inputs_hash.size() != 16) fuzz::broken("seeds < 1 or a malformed inputs hash");
  if (points > 4096) return 0;  // building a large design is not the loader's business
  const auto pts = study::design_points(s);
  if (static_cast<double>(pts.size()) != points) fuzz::broken("design_points() size differs from the axes");
  for (const auto& p : pts)
    if (p.values.size() != s.axes.size()) fuzz::broken("a point without one value per axis");
  const auto lines = study::boundary_lines(s);
  if (!lines.empty()) (void)study::boundary_point_index(s, lines.size() - 1, s.boundary.iterations);
  return 0;
}
