// wallpush/study/maps.cpp: gnuplot heat maps and probability plots of a sweep (see maps.hpp).
#include "wallpush/study/maps.hpp"

#include <cmath>
#include <fstream>
#include <algorithm>
#include <map>

#include "wallpush/output.hpp"

namespace wallpush::study {

namespace fs = std::filesystem;

namespace {
std::string num(double v) { return number_text(v); }

/// Pooled counts over the axes beyond the first two.
struct Pool {
  std::int64_t n = 0, held = 0, stable = 0, slipped = 0, saturated = 0, unstable = 0;
  double act = INFINITY, fric = INFINITY, lat = INFINITY, vert = INFINITY;
  double dir_sin = 0, dir_cos = 0;  ///< sums over the first slips' directions
  std::int64_t dir_n = 0;
};

/// The spacing of an axis's values (0 for a single value).
double spacing(const Axis& a) {
  const auto [lo, hi] = std::minmax_element(a.values.begin(), a.values.end());
  return a.values.size() > 1 ? (*hi - *lo) / static_cast<double>(a.values.size() - 1) : 0.0;
}

/// True when the values are evenly spaced (gnuplot's `with image` assumes a regular grid).
bool even(const Axis& a) {
  if (a.log_scale) return false;
  std::vector<double> v = a.values;
  std::sort(v.begin(), v.end());
  for (std::size_t i = 2; i < v.size(); ++i)
    if (std::abs((v[i] - v[i - 1]) - (v[1] - v[0])) > 1e-9 * std::abs(v[1] - v[0])) return false;
  return true;
}

const char* kMaps[][2] = {{"p_held", "held (no slip, no saturation, stable)"},
                          {"p_stable", "stable"},
                          {"p_slip", "slipped"},
                          {"p_saturated", "motor saturation"}};

/// The cells pooled by the first two axes' values (the second 0 for a one-axis sweep).
using Pools = std::map<std::pair<double, double>, Pool>;

/// Pools the cells over the axes beyond the first two.
Pools pool_cells(const std::vector<MapCell>& cells, bool two) {
  Pools pool;
  for (const auto& c : cells) {
    Pool& p = pool[{c.values[0], two ? c.values[1] : 0.0}];
    p.n += c.stats.n, p.held += c.stats.held, p.stable += c.stats.stable, p.slipped += c.stats.slipped;
    p.saturated += c.stats.saturated, p.unstable += c.stats.unstable;
    p.act = std::min(p.act, c.actuator_margin), p.fric = std::min(p.fric, c.friction_margin);
    p.lat = std::min(p.lat, c.lateral_margin), p.vert = std::min(p.vert, c.vertical_margin);
    p.dir_sin += c.stats.first_slip_sin_sum, p.dir_cos += c.stats.first_slip_cos_sum;
    p.dir_n += c.stats.first_slips_down + c.stats.first_slips_sideways + c.stats.first_slips_up;
  }
  return pool;
}

/// Writes map.dat: per pooled point the shares of runs, the margins and the Wilson intervals
/// (a grid's rows of one x value apart from the next by a blank line, as gnuplot wants).
void write_map_dat(const fs::path& dir, const SweepSpec& s, const Pools& pool, const std::string& xk,
                   const std::string& yk, bool two) {
  std::ofstream m(dir / "map.dat");
  m << "# " << xk << " " << (two ? yk : "-")
    << " p_held p_stable p_slip p_saturated p_unstable actuator_margin_rad friction_margin_N"
       " held_lo held_hi stable_lo stable_hi slip_lo slip_hi saturated_lo saturated_hi lateral_margin_N"
       " vertical_margin_N\n";
  double last_x = NAN;
  for (const auto& [xy, p] : pool) {
    if (!std::isnan(last_x) && xy.first != last_x && two && !s.latin_hypercube) m << "\n";
    last_x = xy.first;
    const double n = static_cast<double>(std::max<std::int64_t>(p.n, 1));
    m << num(xy.first) << " " << num(xy.second) << " " << num(p.held / n) << " " << num(p.stable / n) << " "
      << num(p.slipped / n) << " " << num(p.saturated / n) << " " << num(p.unstable / n) << " " << num(p.act) << " "
      << num(p.fric);
    for (std::int64_t k : {p.held, p.stable, p.slipped, p.saturated}) {
      const Interval w = wilson95(k, p.n);
      m << " " << num(w.lo) << " " << num(w.hi);
    }
    m << " " << num(p.lat) << " " << num(p.vert) << "\n";
  }
}

/// Writes slip_direction.dat (two-axis sweeps): one arrow per point that slipped, 0.4 of the
/// grid spacing along the mean direction; returns whether there is any.
bool write_slip_directions(const fs::path& dir, const SweepSpec& s, const Pools& pool, const std::string& xk,
                           const std::string& yk) {
  bool arrows = false;
  std::ofstream d(dir / "slip_direction.dat");
  d << "# " << xk << " " << yk << " dx dy mean_first_slip_direction_rad (0 = +y, pi/2 = up) first_slips\n";
  const double sx = spacing(s.axes[0]), sy = spacing(s.axes[1]);
  for (const auto& [xy, p] : pool) {
    if (p.dir_n == 0 || s.axes[0].log_scale || s.axes[1].log_scale) continue;
    const double a = std::atan2(p.dir_sin, p.dir_cos);
    d << num(xy.first) << " " << num(xy.second) << " " << num(0.4 * sx * std::cos(a)) << " "
      << num(0.4 * sy * std::sin(a)) << " " << num(a) << " " << p.dir_n << "\n";
    arrows = true;
  }
  return arrows;
}

/// Writes boundary.dat: the boundary points the bisection found.
void write_boundary_dat(const fs::path& dir, const SweepSpec& s, const std::vector<BoundaryLine>& boundary,
                        const std::string& xk, const std::string& yk, bool two) {
  std::ofstream b(dir / "boundary.dat");
  b << "# boundary points: " << xk << " " << (two ? yk : "-") << "\n";
  for (const auto& l : boundary) {
    if (l.status != "found") continue;
    double x = l.values[0], y = two ? l.values[1] : 0.0;
    if (s.boundary.axis == 0) x = l.value;
    if (s.boundary.axis == 1) y = l.value;
    b << num(x) << " " << num(y) << "\n";
  }
}

/// maps.gp's heat maps over the first two axes, each with the static bounds' zero contours and
/// the simulated boundary (and on p_slip the slip arrows when there are any).
void heat_maps(std::ostream& g, const SweepSpec& s, const std::string& yk, const std::string& bounds, bool arrows) {
  g << "set ylabel " << gnuplot_string(yk) << "\n";
  // The analytic bounds: zero contours of the static margins.
  g << "set contour base\nset cntrparam levels discrete 0\nunset surface\nset view map\n"
    << "set table 'actuator_bound.dat'\nsplot 'map.dat' using 1:2:8 with lines\nunset table\n"
    << "set table 'friction_bound.dat'\nsplot 'map.dat' using 1:2:9 with lines\nunset table\n"
    << "set table 'lateral_bound.dat'\nsplot 'map.dat' using 1:2:18 with lines\nunset table\n"
    << "set table 'vertical_bound.dat'\nsplot 'map.dat' using 1:2:19 with lines\nunset table\n"
    << "unset contour\nset surface\n";
  g << "set cbrange [0:1]\n"
    << "set xrange [*:*] noextend\nset yrange [*:*] noextend\n";
  const bool image = !s.latin_hypercube && even(s.axes[0]) && even(s.axes[1]);
  int col = 3;
  for (const auto& m : kMaps) {
    g << "set output " << gnuplot_string(std::string("map_") + m[0] + ".png") << "\n";
    g << "set title " << gnuplot_lines({s.name + ": share of runs " + m[1] + " (" + std::to_string(s.seeds) + " per point)", bounds}) << "\n";
    g << "set cblabel " << gnuplot_string(m[0]) << "\n";
    // Blue where the vehicle holds, red where it does not, whichever way the metric runs.
    const bool good_high = col <= 4;
    g << "set palette defined (0 '" << (good_high ? "#b2182b" : "#2166ac") << "', 0.5 '#f7f7f7', 1 '"
      << (good_high ? "#2166ac" : "#b2182b") << "')\n";
    g << "plot 'map.dat' using 1:2:" << col << (image ? " with image pixels notitle" : " with points pt 5 ps 4 palette notitle");
    g << ", 'actuator_bound.dat' using 1:2 with lines lw 3 dt 2 lc rgb '#000000' title 'actuator bound (eq. 10)'";
    g << ", 'friction_bound.dat' using 1:2 with lines lw 3 dt 3 lc rgb '#7b3294' title 'static friction bound'";
    g << ", 'lateral_bound.dat' using 1:2 with lines lw 3 dt 4 lc rgb '#e66101' title 'lateral bound (B4)'";
    g << ", 'vertical_bound.dat' using 1:2 with lines lw 3 lc rgb '#018571' title 'vertical bound (B5)'";
    if (col == 5 && arrows)
      g << ", 'slip_direction.dat' using 1:2:3:4 with vectors head filled size screen 0.012,25 lw 2 lc rgb '#000000'"
           " title 'first slip: mean direction (right = +y, up = up)'";
    g << ", 'boundary.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#1b7837' title "
      << gnuplot_string("simulated boundary (" + std::string(metric_name(s.boundary.metric)) + " = " +
                        num(s.boundary.threshold) + ")")
      << "\n";
    g << "unset output\n";
    col = col == 3 ? 4 : col + 1;
  }
}

/// maps.gp's plot of a one-axis sweep: the probabilities against the axis with their Wilson
/// intervals, the actuator bound (of a force axis) and the boundary found.
void probability_plot(std::ostream& g, const SweepSpec& s, const std::string& xk, const std::vector<BoundaryLine>& boundary,
                      const std::string& bounds, double actuator_force) {
  g << "set output 'probabilities.png'\nset yrange [-0.02:1.02]\nset ylabel 'share of runs (Wilson 95 % bars)'\n"
    << "set title " << gnuplot_lines({s.name + " (" + std::to_string(s.seeds) + " runs per point)", bounds}) << "\n";
  if (xk == "setpoints.force") g << "set arrow from " << num(actuator_force) << ", graph 0 to " << num(actuator_force) << ", graph 1 nohead lw 2 dt 2 lc rgb '#000000'\n";
  for (const auto& l : boundary)
    if (l.status == "found") g << "set arrow from " << num(l.value) << ", graph 0 to " << num(l.value) << ", graph 1 nohead lw 2 lc rgb '#1b7837'\n";
  g << "plot 'map.dat' using 1:3:10:11 with yerrorlines lw 2 title 'held', '' using 1:4:12:13 with yerrorlines lw 2 title 'stable',"
    << " '' using 1:5:14:15 with yerrorlines lw 2 title 'slipped', '' using 1:6:16:17 with yerrorlines lw 2 title 'saturated',"
    << " NaN with lines lw 2 dt 2 lc rgb '#000000' title 'actuator bound (eq. 10)', NaN with lines lw 2 lc rgb '#1b7837' title 'simulated boundary'\n"
    << "unset output\n";
}

/// Runs gnuplot on maps.gp: "" when it drew the maps, else why not (and no map cut off by a
/// full disk is left).
std::string run_script(const fs::path& dir) {
  std::error_code ec;
  if (!run_gnuplot(dir, "maps.gp", "maps.log")) {
    for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
      if (const std::string n = it->path().filename().string(); n.rfind("map_", 0) == 0 || n == "probabilities.png")
        fs::remove(it->path(), ec);
    return "gnuplot failed or is not installed (see maps.log); no maps were drawn";
  }
  fs::remove(dir / "maps.log", ec);
  return "";
}

}  // namespace

std::string draw_maps(const fs::path& dir, const SweepSpec& s, const std::vector<MapCell>& cells,
                      const std::vector<BoundaryLine>& boundary, double actuator_force, double max_pitch) {
  const bool two = s.axes.size() >= 2;
  const std::string xk = s.axes[0].key, yk = two ? s.axes[1].key : "";
  const Pools pool = pool_cells(cells, two);
  write_map_dat(dir, s, pool, xk, yk, two);
  const bool arrows = two && write_slip_directions(dir, s, pool, xk, yk);
  write_boundary_dat(dir, s, boundary, xk, yk, two);
  const std::string bounds = "eq. 10: the motors carry the weight up to pitch " + num(std::round(max_pitch * 1000) / 1000) +
                             " rad, i.e. F = m g tan = " + num(std::round(actuator_force * 100) / 100) + " N";
  std::ofstream g(dir / "maps.gp");
  g << "# gnuplot script written by wallpush sweep: re-run with `gnuplot maps.gp` in this folder\n"
    << "set terminal pngcairo size 1000,720 noenhanced font 'sans,11'\n"
    << "set key outside bottom center horizontal\nset grid front\n";
  if (s.axes[0].log_scale) g << "set logscale x\n";
  if (two && s.axes[1].log_scale) g << "set logscale y\n";
  g << "set xlabel " << gnuplot_string(xk) << "\n";
  if (two) heat_maps(g, s, yk, bounds, arrows);
  else probability_plot(g, s, xk, boundary, bounds, actuator_force);
  g.close();
  return run_script(dir);
}

}  // namespace wallpush::study
