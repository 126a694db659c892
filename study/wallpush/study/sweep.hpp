// wallpush/study/sweep.hpp: the sweep engine: a pool of workers runs the sweep's points (each
// point's Monte Carlo repeats as one block), bisects boundary lines, and writes the results.
//
// Work units: the design points (one block each), then the boundary lines (a chain of blocks,
// one per bisection point). Shard I of N takes the units u with u mod N == I. Each finished
// block is written atomically (temporary file, then rename) to DIR/blocks/p<point>.csv, so an
// interrupted shard resumes (--resume) by reading the blocks it has and running the rest.
// An unsharded sweep (N = 1) ends with its results in DIR: runs.csv, points.csv, boundary.csv
// (if searched), sweep.json and the maps (sweep_writers); a shard leaves its blocks
// (block_store) and part.json for merge_parts() (merge.hpp). Boundary lines: boundary.hpp.
// The run function is injected (the program passes its plant dispatch); printing belongs to
// the caller (progress callback). Nothing here prints or exits.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "wallpush/simulation.hpp"
#include "wallpush/study/bounds.hpp"
#include "wallpush/study/records.hpp"
#include "wallpush/study/sweep_spec.hpp"

namespace wallpush::study {

/// Runs one scenario (its seed set) on the plant it names; rows go to the sink when given.
using RunFunction = std::function<RunSummary(const Scenario&, SampleSink*)>;

/// Progress of a sweep, reported from the calling thread about twice a second and at the end.
struct Progress {
  std::uint64_t runs_done = 0;   ///< runs finished (including blocks read back on resume)
  std::uint64_t runs_total = 0;  ///< expected (boundary lines counted at their longest)
  std::int64_t steps = 0;        ///< plant steps simulated in this invocation
  double elapsed_s = 0;
  bool final = false;
};
using ProgressFunction = std::function<void(const Progress&)>;

/// Bytes the engine keeps per run and per point until the results are written (runs.csv text,
/// per-point records and statistics): measured 246 B a run (40,000 runs of 1,000 points) and
/// 1,240 B a point (20,000 points of one run), with margin.
inline constexpr double kSweepBytesPerRun = 400, kSweepBytesPerPoint = 2000;

/// The memory a sweep or merge may use (docs/reference/cli.md, "Faults and limits"); 0 = unchecked.
struct SweepLimits {
  std::uint64_t memory_budget = 0;  ///< bytes
  bool from_option = false;         ///< given with --max-memory (for messages)
};

/// The limits of `--max-memory max_memory` (bytes; 0: the default budget, half of the machine's
/// memory), as the program and the Python package set them.
SweepLimits sweep_limits(std::uint64_t max_memory);

/// The run function of the registered plants (run_on_plant, registry.hpp): what the program's
/// `wallpush sweep` and the Python package's wallpush.sweep run every point with.
RunFunction registered_plants_run();

/// Refuses (InputError naming the sweep file, the run count and the budget) a sweep whose runs
/// and points would need more memory than the budget, before anything is created.
void check_sweep_size(const SweepSpec& s, const SweepLimits& limits);

struct SweepOptions {
  std::filesystem::path out;  ///< output folder
  int jobs = 0;               ///< worker threads; 0 = all cores
  int shard = 0, shards = 1;  ///< run part `shard` of `shards`
  bool resume = false;        ///< reuse the blocks already in `out`
  bool lockstep = true;       ///< lock-step SoA kernel for the rigid plant where supported
  bool plots = true;          ///< draw the PNG maps (gnuplot)
  SweepLimits limits;         ///< checked before the output folder is created
  ProgressFunction progress;
};

/// The shard `I/N` of the text "I/N" (`--shard`, Python's shard="I/N"): part I of N, 0 <= I < N.
/// Throws InputError naming --shard when the text is not I/N or I is out of range.
std::pair<int, int> parse_shard(const std::string& text);

/// What a sweep or merge did.
struct SweepReport {
  std::string name;              ///< the sweep's name
  std::filesystem::path out;     ///< the folder written
  int shard = 0, shards = 1;     ///< the part run (merge: 0 of 1)
  std::uint64_t runs = 0;        ///< rows of runs.csv (or of this shard)
  std::uint64_t runs_run = 0;    ///< runs simulated in this invocation (the rest read back)
  std::int64_t steps = 0;        ///< plant steps of the runs simulated here
  double wall_time_s = 0;
  int jobs = 1;
  bool finalised = false;        ///< results written (unsharded sweep or merge)
  std::vector<std::string> warnings;  ///< e.g. gnuplot missing
};

/// Runs (part of) a sweep into opt.out. Throws InputError for bad options (shard out of range,
/// a resumed folder of another sweep) or a sweep beyond opt.limits, std::runtime_error for I/O
/// failures, Interrupted on SIGINT/SIGTERM (interrupt_requested()): the finished blocks stay,
/// no block of a cut-short run is written, and no results are (the results written when a
/// failure hits the final files are removed again), so `--resume` continues either way.
SweepReport run_sweep(const SweepSpec& spec, const RunFunction& run, const SweepOptions& opt);

/// Runs one point's repeats (the block of runs.csv rows for it), lock-step where possible.
std::vector<RunRecord> run_point(const SweepSpec& spec, const Point& p, const RunFunction& run, bool lockstep);

}  // namespace wallpush::study
