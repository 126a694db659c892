// wallpush/study/sweep.cpp: worker pool, blocks, shards, resume, boundary bisection, outputs.
#include "wallpush/study/sweep.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <memory>
#include <thread>

#include "wallpush/interrupt.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/output.hpp"
#include "wallpush/rigid_model.hpp"
#include "wallpush/study/lockstep.hpp"
#include "wallpush/study/maps.hpp"
#include "wallpush/version.hpp"

namespace wallpush::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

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

fs::path block_file(const fs::path& dir, std::uint64_t point) {
  char name[40];
  std::snprintf(name, sizeof name, "p%08llu.csv", static_cast<unsigned long long>(point));
  return dir / "blocks" / name;
}

/// Reads a block back; nullopt when it is absent or not a complete block of `seeds` rows.
std::optional<std::vector<RunRecord>> read_block(const fs::path& file, std::size_t n_axes, int seeds) {
  std::ifstream f(file, std::ios::binary);
  if (!f) return std::nullopt;
  std::vector<RunRecord> rows;
  try {
    for (std::string line; std::getline(f, line);)
      if (!line.empty()) rows.push_back(parse_run_row(line, n_axes));
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
  if (rows.size() != static_cast<std::size_t>(seeds)) return std::nullopt;
  return rows;
}

std::string block_text(const std::vector<RunRecord>& rows) {
  std::string t;
  for (const auto& r : rows) append_run_row(t, r);
  return t;
}

/// Records the first saturated controller update and the first slipping sample of a run.
class EventSink : public SampleSink {
 public:
  void columns(const std::vector<std::string>& names) override {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "t") t_ = static_cast<int>(i);
      if (names[i] == "saturated") sat_ = static_cast<int>(i);
      if (names[i] == "stick") stick_ = static_cast<int>(i);
    }
  }
  void row(std::span<const double> v) override {
    const double t = v[static_cast<std::size_t>(t_)];
    if (sat_ >= 0 && !first_saturation && v[static_cast<std::size_t>(sat_)] != 0) first_saturation = t;
    if (stick_ >= 0 && !first_slip && v[static_cast<std::size_t>(stick_)] == 0) first_slip = t;
  }
  std::optional<double> first_saturation, first_slip;

 private:
  int t_ = 0, sat_ = -1, stick_ = -1;
};

/// One bisection line's outcome.
struct LineResult {
  std::vector<double> values;  ///< the other axes (boundary axis NaN)
  double lo = kNaN, hi = kNaN, m_lo = kNaN, m_hi = kNaN, value = kNaN;
  int evaluations = 0;
  std::string status;  ///< found | above | below (metric above/below the threshold over the whole range)
  std::string limit_lo, limit_hi;  ///< what limits the runs at the bracket's ends (PointStats::limit)
};

/// Evaluates (or reads back) the point of a bisection.
using Evaluate = std::function<PointStats(const Point&, std::vector<RunRecord>*)>;

LineResult bisect(const SweepSpec& s, std::size_t line, const std::vector<double>& values, const Evaluate& eval) {
  const auto& B = s.boundary;
  const Axis& ax = s.axes[B.axis];
  LineResult L;
  L.values = values;
  int it = 0;
  const auto at = [&](double v, std::string* limit) {
    Point p;
    p.values = values;
    p.values[B.axis] = v;
    p.boundary = true;
    p.line = line;
    p.iteration = it;
    p.index = boundary_point_index(s, line, it);
    ++it;
    const PointStats st = eval(p, nullptr);
    if (limit) *limit = st.limit();
    return metric_value(st, B.metric);
  };
  double a = ax.lo, b = ax.hi;
  std::string lim_a, lim_b;
  const double ma = at(a, &lim_a), mb = at(b, &lim_b);
  L.m_lo = ma, L.m_hi = mb;
  const bool sa = ma > B.threshold, sb = mb > B.threshold;
  if (sa == sb) {
    L.status = sa ? "above" : "below";
  } else {
    while (b - a > B.tolerance && it < 2 + B.iterations) {
      const double mid = 0.5 * (a + b);
      std::string lim;
      if ((at(mid, &lim) > B.threshold) == sa) a = mid, lim_a = lim;
      else b = mid, lim_b = lim;
    }
    L.value = 0.5 * (a + b);
    L.status = "found";
  }
  L.lo = a, L.hi = b;
  L.limit_lo = lim_a, L.limit_hi = lim_b;
  L.evaluations = it;
  return L;
}

/// Where a unit's blocks are read from and written to.
struct BlockStore {
  fs::path dir;
  std::size_t n_axes = 0;
  int seeds = 1;
};

/// The results of a whole sweep, from its blocks (read-only evaluation).
void finalise(const SweepSpec& s, const std::vector<BlockStore>& stores, const fs::path& out, bool plots,
              const json& timing, SweepReport& rep) {
  const auto points = design_points(s);
  const auto lines = boundary_lines(s);
  const std::size_t n_units = points.size() + lines.size();
  const int n_shards = static_cast<int>(stores.size());
  std::vector<std::string> keys;
  for (const auto& a : s.axes) keys.push_back(a.key);
  // runs.csv is streamed block by block: its size grows with the runs, the memory does not. An
  // output folder created for it goes again when a block cannot be read.
  const bool out_existed = fs::exists(out);
  fs::create_directories(out);
  AtomicFile runs(out / "runs.csv");
  runs.write(runs_header(keys));
  struct PointRow {
    Point p;
    PointStats st;
  };
  std::vector<PointRow> rows;
  const auto read_point = [&](std::size_t unit, const Point& p) {
    const BlockStore& st = stores[unit % static_cast<std::size_t>(n_shards)];
    const fs::path f = block_file(st.dir, p.index);
    auto block = read_block(f, st.n_axes, st.seeds);
    if (!block) throw InputError(st.dir.string(), 0, "", "the part is incomplete: block " + f.filename().string() + " is missing (resume that shard with --resume)");
    runs.write(read_text(f));
    PointStats ps = aggregate(*block);
    rows.push_back({p, ps});
    return ps;
  };
  std::vector<LineResult> results;
  try {
    for (std::size_t u = 0; u < points.size(); ++u) read_point(u, points[u]);
    for (std::size_t l = 0; l < lines.size(); ++l)
      results.push_back(bisect(s, l, lines[l], [&](const Point& p, std::vector<RunRecord>*) {
        return read_point(points.size() + l, p);
      }));
  } catch (...) {
    runs.discard();
    std::error_code ec;
    if (!out_existed) fs::remove(out, ec);  // only if empty
    throw;
  }
  (void)n_units;
  runs.commit();

  // points.csv
  std::string pc = "point,kind";
  for (const auto& k : keys) pc += "," + k;
  pc += ",runs";
  for (const char* m : {"p_held", "p_stable", "p_slip", "p_saturated", "p_unstable"})
    pc += std::string(",") + m + "," + m + "_lo," + m + "_hi";
  pc += ",first_saturated,first_slipped,first_unstable,limit,mean_first_event_time,mean_max_abs_contact_yaw,"
        "max_max_abs_contact_yaw,mean_max_abs_roll,mean_force,min_force,mean_saturation_fraction,"
        "mean_max_slip_distance,actuator_margin,friction_margin\n";
  AtomicFile points_csv(out / "points.csv");  // streamed row by row, as runs.csv
  points_csv.write(pc);
  std::vector<MapCell> cells;
  for (const auto& [p, st] : rows) {
    pc = std::to_string(p.index) + (p.boundary ? ",boundary" : ",grid");
    for (double v : p.values) pc += ',', append_number(pc, v);
    pc += "," + std::to_string(st.n);
    for (std::int64_t k : {st.held, st.stable, st.slipped, st.saturated, st.unstable}) {
      const Interval w = wilson95(k, st.n);
      pc += ',', append_number(pc, static_cast<double>(k) / static_cast<double>(std::max<std::int64_t>(st.n, 1)));
      pc += ',', append_number(pc, w.lo);
      pc += ',', append_number(pc, w.hi);
    }
    pc += "," + std::to_string(st.first_saturated) + "," + std::to_string(st.first_slipped) + "," +
          std::to_string(st.first_unstable) + "," + st.limit() + ",";
    if (!std::isnan(st.mean_first_event_time)) append_number(pc, st.mean_first_event_time);
    const StaticBounds sb = static_bounds(point_scenario(s, p.values));
    for (double v : {st.mean_max_abs_contact_yaw, st.max_max_abs_contact_yaw, st.mean_max_abs_roll, st.mean_force,
                     st.min_force, st.mean_saturation_fraction, st.mean_max_slip_distance, sb.actuator_margin,
                     sb.friction_margin})
      pc += ',', append_number(pc, v);
    pc += '\n';
    points_csv.write(pc);
    if (!p.boundary) cells.push_back({p.values, st, sb.actuator_margin, sb.friction_margin});
  }
  points_csv.commit();

  std::vector<BoundaryLine> blines;
  if (s.boundary.enabled) {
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
      bc += "," + std::to_string(L.evaluations) + "," + L.limit_lo + "," + L.limit_hi + "\n";
      blines.push_back({L.values, L.value, L.status});
    }
    write_file_atomic(out / "boundary.csv", bc);
  }

  json j;
  j["name"] = s.name;
  j["inputs_hash"] = s.inputs_hash;
  j["version"] = WALLPUSH_VERSION;
  j["runs"] = rep.runs = runs.lines() - 1;
  j["points"] = rows.size();
  j["seeds"] = s.seeds;
  j["seed"] = s.seed;
  for (const auto& [k, v] : timing.items()) j[k] = v;
  j["boundary"] = json::array();
  for (const auto& L : results) {
    json b;
    for (std::size_t a = 0; a < keys.size(); ++a)
      if (a != s.boundary.axis) b[keys[a]] = L.values[a];
    b["status"] = L.status;
    b["value"] = std::isnan(L.value) ? json(nullptr) : json(L.value);
    b["bracket"] = {L.lo, L.hi};
    b["limit_at_lo"] = L.limit_lo;
    b["limit_at_hi"] = L.limit_hi;
    j["boundary"].push_back(b);
  }
  const StaticBounds base = static_bounds(point_scenario(s, cells.empty() ? rows.front().p.values : cells.front().values));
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

}  // namespace

void check_sweep_size(const SweepSpec& s, const SweepLimits& limits) {
  if (limits.memory_budget == 0) return;
  const double runs = sweep_run_count(s), points = sweep_point_count(s);
  const double need = runs * kSweepBytesPerRun + points * kSweepBytesPerPoint;
  if (need <= static_cast<double>(limits.memory_budget)) return;
  throw InputError(s.file, 0, "axes",
                   "the sweep has " + count_text(runs) + " runs (" + count_text(points) + " points x " + std::to_string(s.seeds) +
                       " seeds" + (s.boundary.enabled ? ", boundary searches at their longest" : "") +
                       "); the engine keeps about " + count_text(kSweepBytesPerRun) + " B a run and " + count_text(kSweepBytesPerPoint) +
                       " B a point in memory: " + bytes_text(need) +
                       ", more than the memory budget of " + budget_text(limits.memory_budget, limits.from_option) +
                       "; use fewer axis values or seeds");
}

StaticBounds static_bounds(const Scenario& s) {
  StaticBounds b;
  const VehicleParams& v = s.vehicle;
  b.max_pitch = max_pitch(v);
  b.actuator_force = v.mass * kGravity * std::tan(b.max_pitch);
  const double f_sp = s.setpoints.force.max();
  const double theta = pitch_for_force(s.controller.model, f_sp);
  b.actuator_margin = b.max_pitch - theta;
  const auto c = rigid_coefficients(v);
  const double psi = s.setpoints.contact_yaw(s.setpoints.contact_yaw.last_change_time());
  const double thrust = v.mass * kGravity / std::cos(theta);
  double f[3];
  rigid_wall_force(psi, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, theta, thrust, c, f);
  b.mu_static = s.spring2d.friction_static.min();
  b.friction_margin = b.mu_static * f[0] - std::hypot(f[1], f[2]);
  return b;
}

std::vector<RunRecord> run_point(const SweepSpec& spec, const Point& p, const RunFunction& run, bool lockstep) {
  Scenario sc = point_scenario(spec, p.values);
  sc.output.plots = false;
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < spec.seeds; ++k) seeds.push_back(run_seed(spec.seed, p.index, static_cast<std::uint64_t>(k)));
  std::vector<RunEvents> ev;
  if (lockstep && lockstep_supported(sc)) {
    ev = run_lockstep(sc, seeds);
  } else {
    sc.output.rate = sc.controller.rate;  // rows at every controller update: the events' times
    for (std::uint64_t seed : seeds) {
      sc.seed = seed;
      EventSink sink;
      RunEvents e;
      e.summary = run(sc, &sink);
      e.first_saturation = sink.first_saturation;
      e.first_slip = sink.first_slip;
      ev.push_back(std::move(e));
    }
  }
  std::vector<RunRecord> rows;
  for (std::size_t k = 0; k < ev.size(); ++k) {
    RunRecord r = classify(ev[k], spec.saturation_fraction);
    r.point = p.index;
    r.repeat = k;
    r.seed = seeds[k];
    r.values = p.values;
    rows.push_back(std::move(r));
  }
  return rows;
}

SweepReport run_sweep(const SweepSpec& spec, const RunFunction& run, const SweepOptions& opt) {
  if (opt.shards < 1) throw InputError("", 0, "--shard", "the number of shards must be >= 1");
  if (opt.shard < 0 || opt.shard >= opt.shards)
    throw InputError("", 0, "--shard", "shard index " + std::to_string(opt.shard) + " is out of range 0.." +
                                           std::to_string(opt.shards - 1) + " (write --shard I/N with 0 <= I < N)");
  check_sweep_size(spec, opt.limits);
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir = opt.out;
  const fs::path part = dir / "part.json";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("", 0, "-o", "cannot create the output folder '" + dir.string() + "': " + ec.message());
  if (opt.resume && fs::exists(part)) {
    json old;
    try {
      old = json::parse(read_text(part));
    } catch (const json::exception&) {
    }
    const std::string h = old.value("inputs_hash", std::string());
    if (h != spec.inputs_hash)
      throw InputError(part.string(), 0, "inputs_hash", "this folder holds a part of another sweep (inputs hash " + h +
                                                            ", this sweep " + spec.inputs_hash + "): cannot resume");
    if (old.value("shard", -1) != opt.shard || old.value("shards", -1) != opt.shards)
      throw InputError(part.string(), 0, "shard", "this folder holds shard " + std::to_string(old.value("shard", -1)) +
                                                       "/" + std::to_string(old.value("shards", -1)) + ", not " +
                                                       std::to_string(opt.shard) + "/" + std::to_string(opt.shards));
  } else {
    fs::remove_all(dir / "blocks", ec);
  }
  fs::create_directories(dir / "blocks");
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  json pj;
  pj["inputs_hash"] = spec.inputs_hash;
  pj["version"] = WALLPUSH_VERSION;
  pj["name"] = spec.name;
  pj["shard"] = opt.shard;
  pj["shards"] = opt.shards;
  pj["sweep"] = spec.canonical;
  pj["scenario_base_dir"] = fs::absolute(spec.scenario_base_dir.empty() ? "." : spec.scenario_base_dir).string();
  pj["complete"] = false;
  write_json(part, pj);

  const auto points = design_points(spec);
  const auto lines = boundary_lines(spec);
  std::vector<std::size_t> units;
  for (std::size_t u = 0; u < points.size() + lines.size(); ++u)
    if (u % static_cast<std::size_t>(opt.shards) == static_cast<std::size_t>(opt.shard)) units.push_back(u);
  std::uint64_t total = 0;
  for (std::size_t u : units)
    total += static_cast<std::uint64_t>(spec.seeds) * (u < points.size() ? 1u : 2u + static_cast<unsigned>(spec.boundary.iterations));

  std::atomic<std::uint64_t> done{0}, simulated{0};
  std::atomic<std::int64_t> steps{0};
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::condition_variable cv;
  std::exception_ptr failure;
  int running = jobs;
  const BlockStore store{dir, spec.axes.size(), spec.seeds};
  const auto evaluate = [&](const Point& p) {
    const fs::path f = block_file(dir, p.index);
    if (opt.resume)
      if (auto b = read_block(f, store.n_axes, store.seeds)) {
        done += b->size();
        return aggregate(*b);
      }
    if (interrupt_requested()) throw Interrupted();
    const auto rows = run_point(spec, p, run, opt.lockstep);
    // A run cut short by SIGINT/SIGTERM is not a result: its block is not written.
    if (interrupt_requested()) throw Interrupted();
    write_file_atomic(f, block_text(rows));
    std::int64_t st = 0;
    for (const auto& r : rows) st += r.steps;
    steps += st;
    done += rows.size();
    simulated += rows.size();
    return aggregate(rows);
  };
  const auto worker = [&] {
    try {
      for (std::size_t i; (i = next++) < units.size();) {
        {
          std::lock_guard<std::mutex> lk(mu);
          if (failure) break;
        }
        const std::size_t u = units[i];
        if (u < points.size()) evaluate(points[u]);
        else {
          const std::size_t l = u - points.size();
          bisect(spec, l, lines[l], [&](const Point& p, std::vector<RunRecord>*) { return evaluate(p); });
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(mu);
      if (!failure) failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lk(mu);
    --running;
    cv.notify_all();
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < jobs; ++k) pool.emplace_back(worker);
  const auto report = [&](bool final) {
    if (!opt.progress) return;
    Progress p;
    p.runs_done = done;
    p.runs_total = std::max<std::uint64_t>(total, done);
    p.steps = steps;
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.final = final;
    opt.progress(p);
  };
  {
    std::unique_lock<std::mutex> lk(mu);
    while (running > 0) {
      cv.wait_for(lk, std::chrono::milliseconds(500));
      lk.unlock();
      report(false);
      lk.lock();
    }
  }
  for (auto& t : pool) t.join();
  const auto kept = [&] {
    return std::to_string(done.load()) + " finished runs are kept in '" + (dir / "blocks").string() +
           "': run the same command with --resume to continue";
  };
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const Interrupted&) {
      throw Interrupted(kept());
    }
  }
  if (interrupt_requested()) throw Interrupted(kept());
  // A boundary line that ended early ran fewer points than counted: the total is what ran.
  total = done;
  report(true);

  SweepReport rep;
  rep.runs = done;
  rep.runs_run = simulated;
  rep.steps = steps;
  rep.jobs = jobs;
  rep.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  pj["complete"] = true;
  pj["runs"] = rep.runs;
  pj["runs_run"] = rep.runs_run;
  pj["steps"] = rep.steps;
  pj["wall_time_s"] = rep.wall_time_s;
  pj["jobs"] = jobs;
  const auto timing = [&](const SweepReport& r) {
    const double w = r.wall_time_s > 0 ? r.wall_time_s : 1e-9;
    return json{{"wall_time_s", r.wall_time_s},
                {"runs_per_second", static_cast<double>(r.runs_run) / w},
                {"run_steps_per_second", static_cast<double>(r.steps) / w},
                {"runs_simulated", r.runs_run},
                {"run_steps", r.steps},
                {"jobs", r.jobs},
                {"shards", opt.shards},
                {"lockstep", opt.lockstep}};
  };
  if (opt.shards == 1) {
    try {
      finalise(spec, {store}, dir, opt.plots, timing(rep), rep);
      if (interrupt_requested()) throw Interrupted(kept());
    } catch (...) {
      // No partial results: the files written so far go; the blocks and part.json (complete:
      // false) stay, so `--resume` finishes the sweep without running anything again.
      for (const char* f : {"runs.csv", "points.csv", "boundary.csv", "sweep.json", "maps.gp", "maps.log"})
        fs::remove(dir / f, ec);
      for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
        if (it->path().filename().string().rfind("map_", 0) == 0) fs::remove(it->path(), ec);
      throw;
    }
    fs::remove_all(dir / "blocks", ec);
    fs::remove(part, ec);
  } else {
    write_json(part, pj);
  }
  return rep;
}

SweepReport merge_parts(const std::vector<fs::path>& parts, const fs::path& out, bool plots, const SweepLimits& limits) {
  if (parts.empty()) throw InputError("", 0, "DIR", "give the shard folders to merge");
  std::vector<json> pj;
  for (const auto& d : parts) {
    const fs::path f = d / "part.json";
    std::error_code ec;  // a name the file system refuses is no part either
    if (!fs::exists(f, ec)) throw InputError(d.string(), 0, "", "is not a sweep part (no part.json)");
    try {
      pj.push_back(json::parse(read_text(f)));
    } catch (const json::exception& e) {
      throw InputError(f.string(), 0, "", std::string("unreadable: ") + e.what());
    }
  }
  const std::string hash = pj[0].value("inputs_hash", std::string());
  const int n = pj[0].value("shards", 0);
  std::vector<BlockStore> stores(static_cast<std::size_t>(std::max(n, 1)));
  std::vector<bool> seen(stores.size(), false);
  SweepReport rep;
  double wall = 0;
  int jobs = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const fs::path f = parts[i] / "part.json";
    const std::string h = pj[i].value("inputs_hash", std::string());
    if (h != hash)
      throw InputError(f.string(), 0, "inputs_hash", "belongs to another sweep (inputs hash " + h + ", " +
                                                         (parts[0] / "part.json").string() + " has " + hash + "): refusing to merge");
    if (pj[i].value("shards", 0) != n) throw InputError(f.string(), 0, "shards", "parts were split into different numbers of shards");
    const int k = pj[i].value("shard", -1);
    if (k < 0 || k >= n) throw InputError(f.string(), 0, "shard", "shard index out of range");
    if (seen[static_cast<std::size_t>(k)]) throw InputError(f.string(), 0, "shard", "shard " + std::to_string(k) + " is given twice");
    if (!pj[i].value("complete", false))
      throw InputError(f.string(), 0, "complete", "shard " + std::to_string(k) + " did not finish: run it again with --resume");
    seen[static_cast<std::size_t>(k)] = true;
    stores[static_cast<std::size_t>(k)].dir = parts[i];
    rep.runs_run += pj[i].value("runs_run", std::uint64_t{0});
    rep.steps += pj[i].value("steps", std::int64_t{0});
    wall = std::max(wall, pj[i].value("wall_time_s", 0.0));
    jobs += pj[i].value("jobs", 1);
  }
  for (int k = 0; k < n; ++k)
    if (!seen[static_cast<std::size_t>(k)]) throw InputError("", 0, "DIR", "shard " + std::to_string(k) + " of " + std::to_string(n) + " is missing");
  const YAML::Node root = YAML::Load(pj[0].value("sweep", std::string()));
  SweepSpec spec = parse_sweep(root, "", "");
  spec.scenario_base_dir = pj[0].value("scenario_base_dir", std::string());
  spec.inputs_hash = hash;
  for (auto& st : stores) st.n_axes = spec.axes.size(), st.seeds = spec.seeds;
  rep.wall_time_s = wall;
  rep.jobs = jobs;
  const double w = wall > 0 ? wall : 1e-9;
  const json timing{{"wall_time_s", wall},
                    {"runs_per_second", static_cast<double>(rep.runs_run) / w},
                    {"run_steps_per_second", static_cast<double>(rep.steps) / w},
                    {"runs_simulated", rep.runs_run},
                    {"run_steps", rep.steps},
                    {"jobs", jobs},
                    {"shards", n},
                    {"merged_from", parts.size()}};
  check_sweep_size(spec, limits);
  OutputDirectory dir(out, "sweep.json");  // published whole, or not at all
  finalise(spec, stores, dir.path(), plots, timing, rep);
  dir.commit();
  return rep;
}

}  // namespace wallpush::study
