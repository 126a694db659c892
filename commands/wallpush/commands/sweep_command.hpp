// wallpush/commands/sweep_command.hpp: `wallpush sweep` and `wallpush merge` as library calls
// on the registered plants (study::run_sweep, study::merge_parts), with their option schemas.
// The program (app/cmd_sweep.cpp) and the Python package (wallpush.sweep, wallpush.merge) both
// call them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wallpush/commands/options.hpp"
#include "wallpush/study/sweep.hpp"

namespace wallpush::commands {

/// What `wallpush sweep` takes, by its options.
struct SweepRequest {
  std::string sweep;              ///< sweep YAML file
  std::string out;                ///< -o: results folder; empty: out/<sweep name>
  int jobs = 0;                   ///< --jobs: worker threads; 0: all cores
  std::string shard;              ///< --shard I/N: run part I of N; empty: the whole sweep
  bool resume = false;            ///< --resume: keep the finished blocks in `out`
  std::uint64_t max_memory = 0;   ///< --max-memory, bytes; 0: half of the machine's memory
  bool lockstep = true;           ///< the lock-step kernel where it applies (no --no-lockstep)
  bool plots = true;              ///< PNG maps (no --no-plots)
};

/// What `wallpush merge` takes, by its options.
struct MergeRequest {
  std::vector<std::string> parts;  ///< shard folders (written by sweep --shard I/N)
  std::string out;                 ///< -o: results folder
  std::uint64_t max_memory = 0;    ///< --max-memory, bytes; 0: half of the machine's memory
  bool plots = true;               ///< PNG maps (no --no-plots)
};

/// `wallpush sweep`'s and `wallpush merge`'s options (names, fields, help with units, checks).
const Schema<SweepRequest>& sweep_options();
const Schema<MergeRequest>& merge_options();

/// The study options of a request check_options accepted (shard parsed, memory limits, output
/// folder for `spec`).
study::SweepOptions sweep_study_options(const SweepRequest& r, const study::SweepSpec& spec);

/// Runs the sweep `spec` (study::run_sweep on the registered plants) with the options of `r`
/// (its `sweep` file is not read: the caller's spec, e.g. Python's dict, is run), reporting
/// progress to `progress` (may be empty).
study::SweepReport sweep_command(const SweepRequest& r, const study::SweepSpec& spec, study::ProgressFunction progress = {});
/// Checks the options, loads r.sweep and runs it: `wallpush sweep` itself (the report names the
/// sweep, its folder and shard).
study::SweepReport sweep_command(const SweepRequest& r, study::ProgressFunction progress = {});

/// Merges the parts of `r` into r.out (study::merge_parts): `wallpush merge` itself.
study::SweepReport merge_command(const MergeRequest& r);

}  // namespace wallpush::commands
