// commands/sweep_command.cpp: `wallpush sweep` and `wallpush merge` as library calls
// (sweep_command.hpp).
#include "wallpush/commands/sweep_command.hpp"

#include <tuple>

#include "wallpush/study/merge.hpp"

namespace wallpush::commands {

namespace {
/// What --max-memory refuses, the same for both commands.
constexpr const char* kMaxMemoryRefuses =
    "a sweep whose runs would need more (about 400 bytes a run and 2000 a point, counted before anything runs) is "
    "refused";
}  // namespace

const Schema<SweepRequest>& sweep_options() {
  static const Schema<SweepRequest> s{
      {.name = "sweep", .field = &SweepRequest::sweep, .help = "Sweep YAML file (see docs/reference/sweep.md)",
       .positional = true, .required = true},
      {.name = "out", .field = &SweepRequest::out, .help = "Output folder", .short_name = "o",
       .default_text = "out/<sweep name>"},
      {.name = "jobs", .field = &SweepRequest::jobs, .help = "Worker threads (the results are the same for any number)",
       .short_name = "j", .min = 0, .default_text = "all cores"},
      {.name = "shard", .field = &SweepRequest::shard,
       .help = "Run part I of N (0 <= I < N): leaves blocks and part.json for `wallpush merge`"},
      {.name = "resume", .field = &SweepRequest::resume,
       .help = "Keep the finished blocks already in DIR and run only the rest (after an interrupt, a kill or a write "
               "failure)"},
      max_memory_option(&SweepRequest::max_memory, kMaxMemoryRefuses),
      {.name = "lockstep", .field = &SweepRequest::lockstep,
       .help = "Run every repeat through the scalar loop (no SoA kernel; the same files, byte for byte)", .negated = true},
      plots_option(&SweepRequest::plots, "the PNG maps"),
  };
  return s;
}

const Schema<MergeRequest>& merge_options() {
  static const Schema<MergeRequest> s{
      {.name = "parts", .field = &MergeRequest::parts, .help = "Shard folders (written by sweep --shard I/N)",
       .positional = true, .required = true},
      {.name = "out", .field = &MergeRequest::out, .help = "Output folder for the merged results", .short_name = "o",
       .required = true},
      max_memory_option(&MergeRequest::max_memory, kMaxMemoryRefuses),
      plots_option(&MergeRequest::plots, "the PNG maps"),
  };
  return s;
}

study::SweepOptions sweep_study_options(const SweepRequest& r, const study::SweepSpec& spec) {
  study::SweepOptions opt;
  if (!r.shard.empty()) std::tie(opt.shard, opt.shards) = study::parse_shard(r.shard);
  opt.out = r.out.empty() ? std::filesystem::path("out") / spec.name : std::filesystem::path(r.out);
  opt.jobs = r.jobs;
  opt.resume = r.resume;
  opt.plots = r.plots;
  opt.lockstep = r.lockstep;
  opt.limits = study::sweep_limits(r.max_memory);
  return opt;
}

namespace {
/// Runs `spec` with the options of `r`, already checked.
study::SweepReport run_checked(const SweepRequest& r, const study::SweepSpec& spec, study::ProgressFunction progress) {
  study::SweepOptions opt = sweep_study_options(r, spec);
  opt.progress = std::move(progress);
  return study::run_sweep(spec, study::registered_plants_run(), opt);
}
}  // namespace

study::SweepReport sweep_command(const SweepRequest& r, const study::SweepSpec& spec, study::ProgressFunction progress) {
  check_options(r, sweep_options());
  return run_checked(r, spec, std::move(progress));
}

study::SweepReport sweep_command(const SweepRequest& r, study::ProgressFunction progress) {
  check_options(r, sweep_options());  // before the file is read
  return run_checked(r, study::load_sweep(r.sweep), std::move(progress));
}

study::SweepReport merge_command(const MergeRequest& r) {
  check_options(r, merge_options());
  const std::vector<std::filesystem::path> parts(r.parts.begin(), r.parts.end());
  return study::merge_parts(parts, r.out, r.plots, study::sweep_limits(r.max_memory));
}

}  // namespace wallpush::commands
