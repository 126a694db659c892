// app/cmd_sweep.cpp: `wallpush sweep SWEEP.yaml [-o DIR] [--jobs N] [--shard I/N] [--resume]`
// and `wallpush merge DIR... -o OUT`: parameter sweeps and Monte Carlo (wallpush::study) on the
// program's plants, with a progress bar on a terminal and plain periodic lines otherwise.
#include <unistd.h>

#include <cstdio>
#include <tuple>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "wallpush/study/merge.hpp"
#include "wallpush/study/sweep.hpp"

namespace wallpush::app {

namespace {

struct SweepCli {
  std::string sweep, out, shard;
  int jobs = 0;
  std::uint64_t max_memory = 0;  ///< bytes; 0 = the default budget
  bool resume = false, no_plots = false, no_lockstep = false, quiet = false;
};

struct MergeCli {
  std::vector<std::string> parts;
  std::string out;
  std::uint64_t max_memory = 0;
  bool no_plots = false, quiet = false;
};

std::string clock_text(double s) {
  if (!(s >= 0) || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  if (t >= 3600) std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}

/// Progress on stderr: a bar redrawn in place on a terminal, a line every 10 s otherwise.
study::ProgressFunction progress_printer(bool quiet) {
  if (quiet) return {};
  const bool tty = ::isatty(2) != 0;
  auto last = std::make_shared<double>(-1e9);
  return [tty, last](const study::Progress& p) {
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.runs_done) / p.elapsed_s : 0;
    const double eta = rate > 0 ? static_cast<double>(p.runs_total - p.runs_done) / rate : -1;
    char line[200];
    if (tty) {
      const int width = 30;
      const int fill = p.runs_total ? static_cast<int>(width * static_cast<double>(p.runs_done) / static_cast<double>(p.runs_total)) : 0;
      std::string bar(static_cast<std::size_t>(fill), '#');
      bar.resize(width, '.');
      std::snprintf(line, sizeof line, "\r[%s] %llu/%llu runs  %.1f runs/s  %.3g run-steps/s  ETA %s ", bar.c_str(),
                    static_cast<unsigned long long>(p.runs_done), static_cast<unsigned long long>(p.runs_total), rate,
                    p.elapsed_s > 0 ? static_cast<double>(p.steps) / p.elapsed_s : 0.0, clock_text(eta).c_str());
      std::cerr << line << (p.final ? "\n" : "") << std::flush;
    } else if (p.final || p.elapsed_s - *last >= 10.0) {
      *last = p.elapsed_s;
      std::snprintf(line, sizeof line, "wallpush sweep: %llu/%llu runs, %.1f runs/s, elapsed %s, ETA %s\n",
                    static_cast<unsigned long long>(p.runs_done), static_cast<unsigned long long>(p.runs_total), rate,
                    clock_text(p.elapsed_s).c_str(), p.final ? "0:00" : clock_text(eta).c_str());
      std::cerr << line << std::flush;
    }
  };
}

void print_report(const std::string& what, const study::SweepReport& r, const std::string& where) {
  for (const auto& w : r.warnings) std::cerr << "wallpush: warning: " << w << "\n";
  std::cout << what << ": " << r.runs << " runs (" << r.runs_run << " simulated) in " << r.wall_time_s << " s, "
            << (r.wall_time_s > 0 ? static_cast<double>(r.runs_run) / r.wall_time_s : 0) << " runs/s, "
            << (r.wall_time_s > 0 ? static_cast<double>(r.steps) / r.wall_time_s : 0) << " run-steps/s, " << r.jobs
            << " jobs; wrote " << where << "\n";
}

int do_sweep(const SweepCli& o) {
  study::SweepOptions opt;
  if (!o.shard.empty()) std::tie(opt.shard, opt.shards) = study::parse_shard(o.shard);
  const study::SweepSpec spec = study::load_sweep(o.sweep);
  opt.out = o.out.empty() ? std::filesystem::path("out") / spec.name : std::filesystem::path(o.out);
  opt.jobs = o.jobs;
  opt.resume = o.resume;
  opt.plots = !o.no_plots;
  opt.lockstep = !o.no_lockstep;
  opt.progress = progress_printer(o.quiet);
  opt.limits = study::sweep_limits(o.max_memory);
  const auto r = study::run_sweep(spec, study::registered_plants_run(), opt);
  if (!o.quiet)
    print_report(spec.name + (opt.shards > 1 ? " shard " + std::to_string(opt.shard) + "/" + std::to_string(opt.shards) : ""),
                 r, opt.out.string());
  return 0;
}

int do_merge(const MergeCli& o) {
  std::vector<std::filesystem::path> parts(o.parts.begin(), o.parts.end());
  const auto r = study::merge_parts(parts, o.out, !o.no_plots, study::sweep_limits(o.max_memory));
  if (!o.quiet) print_report("merge", r, o.out);
  return 0;
}

}  // namespace

const char* const kMaxMemoryHelp =
    "Memory budget, SIZE in bytes or e.g. 8G: a sweep whose runs would need more (about 400 bytes a run and 2000 a "
    "point, counted before anything runs) is refused; default: half of the machine's memory";

void register_sweep(CLI::App& app, Commands& cmds) {
  auto o = std::make_shared<SweepCli>();
  CLI::App* c = app.add_subcommand("sweep", "Parameter sweep / Monte Carlo of a sweep file; writes runs.csv, points.csv, "
                                            "boundary.csv, sweep.json and PNG maps to DIR.");
  c->add_option("sweep", o->sweep, "Sweep YAML file (see docs/reference/sweep.md)")->required();
  c->add_option("-o,--out", o->out, "Output folder (default out/<sweep name>)");
  c->add_option("-j,--jobs", o->jobs, "Worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  c->add_option("--shard", o->shard, "Run part I of N (0 <= I < N): leaves blocks and part.json for `wallpush merge`");
  c->add_flag("--resume", o->resume, "Keep the finished blocks already in DIR and run only the rest (after an "
                                     "interrupt, a kill or a write failure)");
  c->add_option("--max-memory", o->max_memory, kMaxMemoryHelp)->transform(CLI::AsSizeValue(true));
  c->add_flag("--no-lockstep", o->no_lockstep, "Run every repeat through the scalar loop (no SoA kernel)");
  c->add_flag("--no-plots", o->no_plots, "Do not draw the PNG maps");
  c->add_flag("-q,--quiet", o->quiet, "No progress and no summary line");
  c->callback([o, &cmds] { cmds.action = [o] { return do_sweep(*o); }; });

  auto m = std::make_shared<MergeCli>();
  CLI::App* g = app.add_subcommand("merge", "Merge the shard folders of one sweep into its results (refuses parts of different sweeps).");
  g->add_option("parts", m->parts, "Shard folders (written by sweep --shard I/N)")->required();
  g->add_option("-o,--out", m->out, "Output folder for the merged results")->required();
  g->add_option("--max-memory", m->max_memory, kMaxMemoryHelp)->transform(CLI::AsSizeValue(true));
  g->add_flag("--no-plots", m->no_plots, "Do not draw the PNG maps");
  g->add_flag("-q,--quiet", m->quiet, "No summary line");
  g->callback([m, &cmds] { cmds.action = [m] { return do_merge(*m); }; });
}

}  // namespace wallpush::app
