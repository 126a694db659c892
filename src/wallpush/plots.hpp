// wallpush/plots.hpp: PNG plots drawn by gnuplot (started without a shell) from a script that
// names files only by their names in the output folder and quotes every string safely.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wallpush {

/// A gnuplot string literal that shows `text` as it is: single-quoted, the only kind gnuplot
/// neither expands backquotes (`...` runs a shell command even inside double quotes) nor
/// interprets backslashes in; a quote is doubled, control characters (a line break would end
/// the command) become spaces. Everything but numbers that wallpush writes into a gnuplot
/// script goes through it.
std::string gnuplot_string(const std::string& text);
/// The gnuplot_string() of each line, concatenated with gnuplot's line break: a string
/// expression such as 'first' . "\n" . 'second' (a two-line title).
std::string gnuplot_lines(const std::vector<std::string>& lines);

/// Runs `gnuplot SCRIPT` (a file name in `dir`) with `dir` as its working folder, its output
/// in `dir`/LOG; no shell, so the folder's name is never parsed. True when gnuplot succeeded.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script, const std::string& log);

/// One plot of some columns of a CSV against its first column.
struct PlotSpec {
  std::string file;      ///< PNG name in the output directory
  std::string title;     ///< any text (it is written as a gnuplot_string())
  std::string ylabel;    ///< with unit, e.g. "angle (rad)"
  std::vector<std::pair<std::string, std::string>> series;  ///< (column, legend title)
  std::string xlabel = "time t (s)";
  std::string xcolumn = "t";
  std::string style = "lines";
  std::string shade_column{};  ///< if set: intervals where this column is 0 are shaded (e.g. "stick")
  std::string shade_title{};   ///< legend of the shading
};

/// Draws the plots with gnuplot from `csv` (a file name in `dir`; the script plots.gp refers to
/// files by name only and runs in `dir`). Returns "" on success, otherwise why
/// not (gnuplot missing or failed): plots are a convenience, their absence a warning. When
/// gnuplot fails, the PNGs it may have left cut off (a full disk) are removed.
std::string draw_plots(const std::filesystem::path& dir, const std::string& csv, const std::vector<std::string>& columns,
                       const std::vector<PlotSpec>& plots);

}  // namespace wallpush
