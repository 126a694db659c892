// wallpush/study/sweep_writers.cpp: the result files of a sweep, streamed from its blocks.
#include "wallpush/study/sweep_writers.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "wallpush/output.hpp"
#include "wallpush/study/boundary.hpp"
#include "wallpush/study/bounds.hpp"
#include "wallpush/study/maps.hpp"
#include "wallpush/version.hpp"

namespace wallpush::study::detail {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A streamed OutputFile (temporary name, renamed by commit(); removed by discard() or when
/// destroyed uncommitted) that counts the lines written: nothing of it is kept in memory.
class AtomicFile {
 public:
  explicit AtomicFile(const fs::path& file) : file_(std::make_unique<OutputFile>(file)) {}
  /// Removes the temporary file (nothing when committed).
  void discard() { file_.reset(); }
  /// Appends text (throws std::runtime_error with the reason when the write fails); counts its newlines.
  void write(const std::string& text) {
    file_->write(text);
    lines_ += static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n'));
  }
  std::uint64_t lines() const { return lines_; }
  /// Closes and renames into place; throws std::runtime_error when writing or renaming failed.
  void commit() { file_->commit(); }

 private:
  std::unique_ptr<OutputFile> file_;
  std::uint64_t lines_ = 0;
};

/// A design point read back from its block, with its aggregates.
struct PointRow {
  Point p;
  PointStats st;
};

/// What a sweep's blocks give: the points in the order read, the boundary lines' results and
/// the number of runs.
struct BlockResults {
  std::vector<PointRow> rows;
  std::vector<LineResult> results;
  std::uint64_t runs = 0;
};

/// Reads every point back from its block (the boundary lines bisected again over the blocks)
/// while streaming runs.csv block by block: its size grows with the runs, the memory does not.
/// An output folder created for it goes again when a block cannot be read.
BlockResults read_blocks(const SweepSpec& s, const std::vector<BlockStore>& stores, const fs::path& out,
                         const std::vector<std::string>& keys) {
  const auto points = design_points(s);
  const auto lines = boundary_lines(s);
  const int n_shards = static_cast<int>(stores.size());
  const bool out_existed = fs::exists(out);
  fs::create_directories(out);
  AtomicFile runs(out / "runs.csv");
  runs.write(runs_header(keys));
  BlockResults r;
  const auto read_point = [&](std::size_t unit, const Point& p) {
    const BlockStore& st = stores[unit % static_cast<std::size_t>(n_shards)];
    const fs::path f = block_file(st.dir, p.index);
    auto block = read_block(f, st.n_axes, st.seeds);
    if (!block) throw InputError(st.dir.string(), 0, "", "the part is incomplete: block " + f.filename().string() + " is missing (resume that shard with --resume)");
    runs.write(read_text(f));
    PointStats ps = aggregate(*block);
    r.rows.push_back({p, ps});
    return ps;
  };
  try {
    for (std::size_t u = 0; u < points.size(); ++u) read_point(u, points[u]);
    for (std::size_t l = 0; l < lines.size(); ++l)
      r.results.push_back(bisect(s, l, lines[l], [&](const Point& p, std::vector<RunRecord>*) {
        return read_point(points.size() + l, p);
      }));
  } catch (...) {
    runs.discard();
    std::error_code ec;
    if (!out_existed) fs::remove(out, ec);  // only if empty
    throw;
  }
  runs.commit();
  r.runs = runs.lines() - 1;
  return r;
}

/// points.csv's header line.
std::string points_header(const std::vector<std::string>& keys) {
  std::string pc = "point,kind";
  for (const auto& k : keys) pc += "," + k;
  pc += ",runs";
  for (const char* m : {"p_held", "p_stable", "p_slip", "p_saturated", "p_unstable"})
    pc += std::string(",") + m + "," + m + "_lo," + m + "_hi";
  pc += ",first_saturated,first_slipped,first_unstable,limit,mean_first_event_time,mean_max_abs_contact_yaw,"
        "max_max_abs_contact_yaw,mean_max_abs_roll,mean_force,min_force,mean_saturation_fraction,"
        "mean_max_slip_distance,actuator_margin,friction_margin,mean_first_slip_direction,lateral_margin,vertical_margin,"
        "mu_bound_lateral,mu_bound_vertical,first_slips_down,first_slips_sideways,first_slips_up\n";
  return pc;
}

/// One point's line of points.csv, sb being its static bounds.
std::string point_line(const Point& p, const PointStats& st, const StaticBounds& sb) {
  std::string pc = std::to_string(p.index) + (p.boundary ? ",boundary" : ",grid");
  for (double v : p.values) pc += ',', append_number(pc, v);
  // Appended piece by piece: g++ 12's -Wrestrict misfires on "," + std::to_string(...) here.
  pc += ',', pc += std::to_string(st.n);
  for (std::int64_t k : {st.held, st.stable, st.slipped, st.saturated, st.unstable}) {
    const Interval w = wilson95(k, st.n);
    pc += ',', append_number(pc, static_cast<double>(k) / static_cast<double>(std::max<std::int64_t>(st.n, 1)));
    pc += ',', append_number(pc, w.lo);
    pc += ',', append_number(pc, w.hi);
  }
  for (std::int64_t k : {st.first_saturated, st.first_slipped, st.first_unstable}) pc += ',', pc += std::to_string(k);
  pc += ',', pc += st.limit(), pc += ',';
  if (!std::isnan(st.mean_first_event_time)) append_number(pc, st.mean_first_event_time);
  for (double v : {st.mean_max_abs_contact_yaw, st.max_max_abs_contact_yaw, st.mean_max_abs_roll, st.mean_force,
                   st.min_force, st.mean_saturation_fraction, st.mean_max_slip_distance, sb.actuator_margin,
                   sb.friction_margin})
    pc += ',', append_number(pc, v);
  pc += ',';
  if (!std::isnan(st.mean_first_slip_direction)) append_number(pc, st.mean_first_slip_direction);
  for (double v : {sb.lateral_margin, sb.vertical_margin, sb.mu_lateral, sb.mu_vertical}) pc += ',', append_number(pc, v);
  for (std::int64_t k : {st.first_slips_down, st.first_slips_sideways, st.first_slips_up}) pc += ',', pc += std::to_string(k);
  pc += '\n';
  return pc;
}

/// Writes points.csv, streamed row by row as runs.csv; returns the grid points' cells for the maps.
std::vector<MapCell> write_points(const SweepSpec& s, const std::vector<PointRow>& rows, const std::vector<std::string>& keys,
                                  const fs::path& out) {
  AtomicFile points_csv(out / "points.csv");
  points_csv.write(points_header(keys));
  std::vector<MapCell> cells;
  for (const auto& [p, st] : rows) {
    const StaticBounds sb = static_bounds(point_scenario(s, p.values));
    points_csv.write(point_line(p, st, sb));
    if (!p.boundary) cells.push_back({p.values, st, sb.actuator_margin, sb.friction_margin, sb.lateral_margin, sb.vertical_margin});
  }
  points_csv.commit();
  return cells;
}

/// Writes boundary.csv, a row per boundary line; returns the lines for the maps.
std::vector<BoundaryLine> write_boundary(const SweepSpec& s, const std::vector<LineResult>& results,
                                         const std::vector<std::string>& keys, const fs::path& out) {
  std::vector<BoundaryLine> blines;
  std::string bc = "line";
  for (std::size_t a = 0; a < keys.size(); ++a)
    if (a != s.boundary.axis) bc += "," + keys[a];
  bc += ",axis,metric,threshold,status,value,bracket_lo,bracket_hi,metric_at_lo,metric_at_hi,evaluations,limit_at_lo,limit_at_hi\n";
  for (std::size_t l = 0; l < results.size(); ++l) {
    const auto& L = results[l];
    bc += std::to_string(l);
    for (std::size_t a = 0; a < keys.size(); ++a)
      if (a != s.boundary.axis) bc += ',', append_number(bc, L.values[a]);
    bc += "," + keys[s.boundary.axis] + "," + metric_name(s.boundary.metric) + ",";
    append_number(bc, s.boundary.threshold);
    bc += "," + L.status + ",";
    if (!std::isnan(L.value)) append_number(bc, L.value);
    for (double v : {L.lo, L.hi, L.m_lo, L.m_hi}) bc += ',', append_number(bc, v);
    for (const std::string& c : {std::to_string(L.evaluations), L.limit_lo, L.limit_hi}) bc += ',', bc += c;
    bc += '\n';  // (piece by piece, as in points.csv: g++ 12's -Wrestrict)
    blines.push_back({L.values, L.value, L.status});
  }
  write_file_atomic(out / "boundary.csv", bc);
  return blines;
}

/// sweep.json's boundary entries, one per line.
json boundary_json(const SweepSpec& s, const std::vector<LineResult>& results, const std::vector<std::string>& keys) {
  json lines = json::array();
  for (const auto& L : results) {
    json b;
    for (std::size_t a = 0; a < keys.size(); ++a)
      if (a != s.boundary.axis) b[keys[a]] = L.values[a];
    b["status"] = L.status;
    b["value"] = std::isnan(L.value) ? json(nullptr) : json(L.value);
    b["bracket"] = {L.lo, L.hi};
    b["limit_at_lo"] = L.limit_lo;
    b["limit_at_hi"] = L.limit_hi;
    lines.push_back(b);
  }
  return lines;
}

}  // namespace

/// The results of a whole sweep, from its blocks (read-only evaluation).
void finalise(const SweepSpec& s, const std::vector<BlockStore>& stores, const fs::path& out, bool plots,
              const json& timing, SweepReport& rep) {
  std::vector<std::string> keys;
  for (const auto& a : s.axes) keys.push_back(a.key);
  const BlockResults r = read_blocks(s, stores, out, keys);
  const std::vector<MapCell> cells = write_points(s, r.rows, keys, out);
  std::vector<BoundaryLine> blines;
  if (s.boundary.enabled) blines = write_boundary(s, r.results, keys, out);

  json j;
  j["name"] = s.name;
  j["inputs_hash"] = s.inputs_hash;
  j["version"] = WALLPUSH_VERSION;
  j["runs"] = rep.runs = r.runs;
  j["points"] = r.rows.size();
  j["seeds"] = s.seeds;
  j["seed"] = s.seed;
  for (const auto& [k, v] : timing.items()) j[k] = v;
  j["boundary"] = boundary_json(s, r.results, keys);
  const StaticBounds base = static_bounds(point_scenario(s, cells.empty() ? r.rows.front().p.values : cells.front().values));
  j["static_bounds"] = {{"max_pitch_rad", base.max_pitch}, {"actuator_force_N", base.actuator_force},
                        {"mu_static", base.mu_static},
                        {"note", "eq. 10 at the first grid point's vehicle; per point in points.csv (margins)"}};
  j["units"] = "SI; probabilities in [0, 1] with Wilson 95 % intervals in points.csv";
  if (plots && !cells.empty()) {
    const std::string why = draw_maps(out, s, cells, blines, base.actuator_force, base.max_pitch);
    if (!why.empty()) rep.warnings.push_back(why);
  }
  j["warnings"] = rep.warnings;
  write_json(out / "sweep.json", j);
  rep.finalised = true;
}

json timing_json(const SweepReport& r, int shards) {
  const double w = r.wall_time_s > 0 ? r.wall_time_s : 1e-9;
  return json{{"wall_time_s", r.wall_time_s},
              {"runs_per_second", static_cast<double>(r.runs_run) / w},
              {"run_steps_per_second", static_cast<double>(r.steps) / w},
              {"runs_simulated", r.runs_run},
              {"run_steps", r.steps},
              {"jobs", r.jobs},
              {"shards", shards}};
}

}  // namespace wallpush::study::detail
