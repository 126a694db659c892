// app/cmd_sweep.cpp: `wallpush sweep SWEEP.yaml [-o DIR] [--jobs N] [--shard I/N] [--resume]`
// and `wallpush merge DIR... -o OUT`: parameter sweeps and Monte Carlo on the registered plants
// (commands/sweep_command.hpp), with a progress bar on a terminal and plain periodic lines otherwise.
#include <unistd.h>

#include <cstdio>
#include <tuple>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "options_cli.hpp"
#include "wallpush/commands/sweep_command.hpp"

namespace wallpush::app {

namespace {

/// The command line's options: the library's requests and the printing.
struct SweepCli : commands::SweepRequest {
  bool quiet = false;
};
struct MergeCli : commands::MergeRequest {
  bool quiet = false;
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
  const auto r = commands::sweep_command(o, progress_printer(o.quiet));
  if (!o.quiet)
    print_report(r.name + (r.shards > 1 ? " shard " + std::to_string(r.shard) + "/" + std::to_string(r.shards) : ""), r,
                 r.out.string());
  return 0;
}

int do_merge(const MergeCli& o) {
  const auto r = commands::merge_command(o);
  if (!o.quiet) print_report("merge", r, r.out.string());
  return 0;
}

}  // namespace

void register_sweep(CLI::App& app, Commands& cmds) {
  auto o = std::make_shared<SweepCli>();
  CLI::App* c = app.add_subcommand("sweep", "Parameter sweep / Monte Carlo of a sweep file; writes runs.csv, points.csv, "
                                            "boundary.csv, sweep.json and PNG maps to DIR.");
  add_options(c, std::static_pointer_cast<commands::SweepRequest>(o), commands::sweep_options());
  c->add_flag("-q,--quiet", o->quiet, "No progress and no summary line");
  c->callback([o, &cmds] { cmds.action = [o] { return do_sweep(*o); }; });

  auto m = std::make_shared<MergeCli>();
  CLI::App* g = app.add_subcommand("merge", "Merge the shard folders of one sweep into its results (refuses parts of different sweeps).");
  add_options(g, std::static_pointer_cast<commands::MergeRequest>(m), commands::merge_options());
  g->add_flag("-q,--quiet", m->quiet, "No summary line");
  g->callback([m, &cmds] { cmds.action = [m] { return do_merge(*m); }; });
}

}  // namespace wallpush::app
