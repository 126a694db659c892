// wallpush/plots.cpp: gnuplot string literals, running gnuplot, and the plots.gp script (see plots.hpp).
#include "wallpush/plots.hpp"

#include <fstream>

#include "wallpush/process.hpp"

namespace wallpush {

namespace fs = std::filesystem;

std::string gnuplot_lines(const std::vector<std::string>& lines) {
  std::string q = "'";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i) q += "' . \"\\n\" . '";  // concatenated with gnuplot's line break "\n"
    for (const char c : lines[i]) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7f)
        q += ' ';  // a raw line break would end the literal and the command
      else if (c == '\'')
        q += "''";
      else
        q += c;
    }
  }
  return q + "'";
}

std::string gnuplot_string(const std::string& text) { return gnuplot_lines({text}); }

bool run_gnuplot(const fs::path& dir, const std::string& script, const std::string& log) {
  return run_program({"gnuplot", script}, dir, dir / log).ok();
}

std::string draw_plots(const fs::path& dir, const std::string& csv, const std::vector<std::string>& columns,
                       const std::vector<PlotSpec>& plots) {
  const auto col = [&](const std::string& name) -> int {
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i) + 1;
    return 0;
  };
  const fs::path script = dir / "plots.gp";
  {
    std::ofstream g(script);
    g << "# gnuplot script written by wallpush: re-run with `gnuplot plots.gp` in this folder\n";
    g << "set datafile separator ','\nset terminal pngcairo size 1000,600 enhanced font 'sans,11'\n";
    g << "set grid\nset key outside right top\n";
    for (const auto& p : plots) {
      g << "set output " << gnuplot_string(p.file) << "\n";
      g << "set title " << gnuplot_string(p.title) << "\nset xlabel " << gnuplot_string(p.xlabel) << "\nset ylabel " << gnuplot_string(p.ylabel)
        << "\n";
      if (col(p.shade_column)) g << "set y2range [0:1]\nunset y2tics\n";
      g << "plot ";
      bool first = true;
      if (const int k = col(p.shade_column), x = col(p.xcolumn); k && x) {
        g << gnuplot_string(csv) << " using " << x << ":($" << k << " == 0 ? 1 : 0) skip 1 axes x1y2 with fillsteps"
          << " fs solid 0.25 noborder lc rgb '#d95f02' title " << gnuplot_string(p.shade_title);
        first = false;
      }
      for (const auto& [c, legend] : p.series) {
        const int k = col(c), x = col(p.xcolumn);
        if (!k || !x) continue;
        g << (first ? "" : ", ") << gnuplot_string(csv) << " using " << x << ":" << k << " skip 1 with " << p.style
          << " title " << gnuplot_string(legend);
        first = false;
      }
      if (first) g << "0 notitle";
      g << "\nunset output\n";
      if (col(p.shade_column)) g << "set y2range [*:*]\n";
    }
  }
  std::error_code ec;
  if (!run_gnuplot(dir, "plots.gp", "plots.log")) {
    for (const auto& p : plots) fs::remove(dir / p.file, ec);  // a PNG cut off by a full disk
    return "gnuplot failed or is not installed (see plots.log); no plots were drawn";
  }
  fs::remove(dir / "plots.log", ec);
  return "";
}

}  // namespace wallpush
