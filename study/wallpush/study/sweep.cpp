// wallpush/study/sweep.cpp: the sweep engine: one point's repeats, the worker pool over a
// shard's units, resume from the blocks, and the results of an unsharded sweep.
#include "wallpush/study/sweep.hpp"

#include <algorithm>
#include <optional>
#include <span>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "wallpush/interrupt.hpp"
#include "wallpush/limits.hpp"
#include "wallpush/output.hpp"
#include "wallpush/registry.hpp"
#include "wallpush/study/block_store.hpp"
#include "wallpush/study/boundary.hpp"
#include "wallpush/study/lockstep.hpp"
#include "wallpush/study/sweep_writers.hpp"
#include "wallpush/version.hpp"

namespace wallpush::study {

namespace fs = std::filesystem;
using nlohmann::json;
using detail::bisect;
using detail::block_file;
using detail::block_text;
using detail::BlockStore;
using detail::finalise;
using detail::read_block;
using detail::read_text;
using detail::timing_json;

namespace {

/// Records the first saturated controller update and the first slipping sample of a run (the
/// first 0 of the plant's column with role stick, when it has one).
class EventSink : public SampleSink {
 public:
  void plant_columns(std::span<const OutputSpec> extra) override { stick_spec_ = find_role(extra, OutputRole::stick); }
  void columns(const std::vector<std::string>& names) override {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "t") t_ = static_cast<int>(i);
      if (names[i] == "saturated") sat_ = static_cast<int>(i);
      if (stick_spec_ && names[i] == stick_spec_->name) stick_ = static_cast<int>(i);
    }
  }
  void row(std::span<const double> v) override {
    const double t = v[static_cast<std::size_t>(t_)];
    if (sat_ >= 0 && !first_saturation && v[static_cast<std::size_t>(sat_)] != 0) first_saturation = t;
    if (stick_ >= 0 && !first_slip && v[static_cast<std::size_t>(stick_)] == 0) first_slip = t;
  }
  std::optional<double> first_saturation, first_slip;

 private:
  const OutputSpec* stick_spec_ = nullptr;
  int t_ = 0, sat_ = -1, stick_ = -1;
};

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  int index = 0, count = 0;
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    index = std::stoi(text.substr(0, slash), &a);
    count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::logic_error&) {
    throw InputError("", 0, "--shard", "must be I/N (shard I of N, 0 <= I < N), not '" + text + "'");
  }
  if (count < 1) throw InputError("", 0, "--shard", "the number of shards N must be >= 1 in '" + text + "'");
  if (index < 0 || index >= count)
    throw InputError("", 0, "--shard", "shard index " + std::to_string(index) + " is out of range 0.." +
                                           std::to_string(count - 1) + " in '" + text + "'");
  return {index, count};
}

SweepLimits sweep_limits(std::uint64_t max_memory) {
  SweepLimits l;
  l.memory_budget = max_memory > 0 ? max_memory : default_memory_budget();
  l.from_option = max_memory > 0;
  return l;
}

RunFunction registered_plants_run() {
  return [](const Scenario& s, SampleSink* sink) { return run_on_plant(s, sink); };
}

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

namespace {

/// Refuses a shard I of N outside 0 <= I < N.
void check_shard(const SweepOptions& opt) {
  if (opt.shards < 1) throw InputError("", 0, "--shard", "the number of shards must be >= 1");
  if (opt.shard < 0 || opt.shard >= opt.shards)
    throw InputError("", 0, "--shard", "shard index " + std::to_string(opt.shard) + " is out of range 0.." +
                                           std::to_string(opt.shards - 1) + " (write --shard I/N with 0 <= I < N)");
}

/// Makes the output folder ready: on --resume checks that its part.json is this sweep's and
/// this shard's, else clears its blocks; writes part.json (complete: false) and returns it.
json prepare_folder(const SweepSpec& spec, const SweepOptions& opt) {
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
  return pj;
}

/// The work of one shard: its units (design points, then boundary lines; unit u belongs to
/// shard u mod N) and the runs they take (a boundary line at most 2 + iterations points).
struct ShardWork {
  std::vector<Point> points;
  std::vector<std::vector<double>> lines;  ///< the boundary lines (boundary_lines)
  std::vector<std::size_t> units;
  std::uint64_t runs = 0;
};

ShardWork shard_work(const SweepSpec& spec, const SweepOptions& opt) {
  ShardWork w{design_points(spec), boundary_lines(spec), {}, 0};
  for (std::size_t u = 0; u < w.points.size() + w.lines.size(); ++u)
    if (u % static_cast<std::size_t>(opt.shards) == static_cast<std::size_t>(opt.shard)) w.units.push_back(u);
  for (std::size_t u : w.units)
    w.runs += static_cast<std::uint64_t>(spec.seeds) * (u < w.points.size() ? 1u : 2u + static_cast<unsigned>(spec.boundary.iterations));
  return w;
}

/// What an interrupted sweep kept, and how to continue it.
std::string kept_text(const SweepOptions& opt, std::uint64_t done) {
  return std::to_string(done) + " finished runs are kept in '" + (opt.out / "blocks").string() +
         "': run the same command with --resume to continue";
}

/// What the workers did.
struct WorkCounts {
  std::uint64_t done = 0, simulated = 0;  ///< runs finished (read back or simulated), simulated
  std::int64_t steps = 0;                 ///< plant steps simulated
};

/// One design point's evaluation by the workers: its block read back on --resume, else its
/// repeats run and their block written (not when an interrupt cut a run short), counted.
struct PointEvaluator {
  const SweepSpec& spec;
  const RunFunction& run;
  const SweepOptions& opt;
  const BlockStore& store;
  std::atomic<std::uint64_t> done{0}, simulated{0};
  std::atomic<std::int64_t> steps{0};

  PointStats operator()(const Point& p) {
    const fs::path f = block_file(opt.out, p.index);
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
  }
};

/// Runs the shard's units on `jobs` threads (PointEvaluator), reporting progress every 0.5 s;
/// rethrows the first worker's exception (an interrupt as Interrupted saying what was kept).
WorkCounts run_units(const SweepSpec& spec, const RunFunction& run, const SweepOptions& opt, const BlockStore& store,
                     const ShardWork& w, int jobs, std::chrono::steady_clock::time_point t0) {
  PointEvaluator evaluate{spec, run, opt, store};
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::condition_variable cv;
  std::exception_ptr failure;
  int running = jobs;
  const auto worker = [&] {
    try {
      for (std::size_t i; (i = next++) < w.units.size();) {
        {
          std::lock_guard<std::mutex> lk(mu);
          if (failure) break;
        }
        const std::size_t u = w.units[i];
        if (u < w.points.size()) evaluate(w.points[u]);
        else {
          const std::size_t l = u - w.points.size();
          bisect(spec, l, w.lines[l], [&](const Point& p, std::vector<RunRecord>*) { return evaluate(p); });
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
  const auto report = [&](bool final, std::uint64_t total) {
    if (!opt.progress) return;
    Progress p;
    p.runs_done = evaluate.done;
    p.runs_total = std::max<std::uint64_t>(total, evaluate.done);
    p.steps = evaluate.steps;
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.final = final;
    opt.progress(p);
  };
  {
    std::unique_lock<std::mutex> lk(mu);
    while (running > 0) {
      cv.wait_for(lk, std::chrono::milliseconds(500));
      lk.unlock();
      report(false, w.runs);
      lk.lock();
    }
  }
  for (auto& t : pool) t.join();
  const auto kept = [&] { return kept_text(opt, evaluate.done.load()); };
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const Interrupted&) {
      throw Interrupted(kept());
    }
  }
  if (interrupt_requested()) throw Interrupted(kept());
  // A boundary line that ended early ran fewer points than counted: the total is what ran.
  report(true, evaluate.done);
  return {evaluate.done.load(), evaluate.simulated.load(), evaluate.steps.load()};
}

/// The results of an unsharded sweep from its blocks (runs.csv, points.csv, boundary.csv,
/// sweep.json, the maps); on any failure the files written so far go and the blocks and
/// part.json stay (complete: false), so `--resume` finishes it without running anything again.
void write_results(const SweepSpec& spec, const SweepOptions& opt, const BlockStore& store, SweepReport& rep) {
  const fs::path dir = opt.out;
  std::error_code ec;
  json timing = timing_json(rep, opt.shards);
  timing["lockstep"] = opt.lockstep;
  try {
    finalise(spec, {store}, dir, opt.plots, timing, rep);
    if (interrupt_requested()) throw Interrupted(kept_text(opt, rep.runs));
  } catch (...) {
    for (const char* f : {"runs.csv", "points.csv", "boundary.csv", "sweep.json", "maps.gp", "maps.log"})
      fs::remove(dir / f, ec);
    for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
      if (it->path().filename().string().rfind("map_", 0) == 0) fs::remove(it->path(), ec);
    throw;
  }
  fs::remove_all(dir / "blocks", ec);
  fs::remove(dir / "part.json", ec);
}

}  // namespace

SweepReport run_sweep(const SweepSpec& spec, const RunFunction& run, const SweepOptions& opt) {
  check_shard(opt);
  check_sweep_size(spec, opt.limits);
  const auto t0 = std::chrono::steady_clock::now();
  json pj = prepare_folder(spec, opt);
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const ShardWork work = shard_work(spec, opt);
  const BlockStore store{opt.out, spec.axes.size(), spec.seeds};
  const WorkCounts counts = run_units(spec, run, opt, store, work, jobs, t0);
  SweepReport rep;
  rep.name = spec.name;
  rep.out = opt.out;
  rep.shard = opt.shard;
  rep.shards = opt.shards;
  rep.runs = counts.done;
  rep.runs_run = counts.simulated;
  rep.steps = counts.steps;
  rep.jobs = jobs;
  rep.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.shards == 1) {
    write_results(spec, opt, store, rep);
  } else {
    pj["complete"] = true;
    pj["runs"] = rep.runs;
    pj["runs_run"] = rep.runs_run;
    pj["steps"] = rep.steps;
    pj["wall_time_s"] = rep.wall_time_s;
    pj["jobs"] = jobs;
    write_json(opt.out / "part.json", pj);
  }
  return rep;
}

}  // namespace wallpush::study
