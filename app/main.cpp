// app/main.cpp: the `wallpush` command-line program: run, design, fit, sweep, merge, log (and the
// modules' commands).
// Exit codes: 0 success (a diverged run is a result, still 0), 2 bad input (one line on
// stderr naming file, line and key), 1 an I/O or internal failure.
#include <time.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "wallpush/modules/modules.hpp"

#include "wallpush/error.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/version.hpp"

namespace {
/// Monotonic time in ns (clock_gettime is async-signal-safe).
long long now_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

/// When the first signal came (ns), 0 before.
std::atomic<long long> first_signal_ns{0};

/// SIGINT/SIGTERM: ask the running command to stop (it cleans up and exits 128 + signal); a
/// second signal more than a second later ends the process at once. One within the second is
/// the same request delivered twice (`timeout` signals the process and then its group, a
/// terminal or a scheduler may signal a whole job): it must not cut the clean-up short.
extern "C" void on_signal(int sig) {
  long long none = 0;
  first_signal_ns.compare_exchange_strong(none, now_ns());
  if (wallpush::interrupt_requested().exchange(true)) {
    if (now_ns() - first_signal_ns.load() < 1000000000LL) return;
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  wallpush::interrupt_signal() = sig;
}
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  CLI::App app{"wallpush " WALLPUSH_VERSION
               ": simulator and identification toolkit for multirotors pushing against walls.\n"
               "Units are SI throughout: s, m, kg, N, N m, rad, rad/s."};
  app.require_subcommand(1);
  app.set_version_flag("--version", WALLPUSH_VERSION);
  wallpush::modules::register_modules();
  wallpush::app::Commands cmds;
  wallpush::app::register_commands(app, cmds);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "wallpush: error: " << e.what() << " (see wallpush --help)\n";
    return 2;
  }
  try {
    const int rc = cmds.run();
    if (wallpush::interrupt_requested()) {
      std::cerr << "wallpush: interrupted: nothing half-written was left behind\n";
      return 128 + wallpush::interrupt_signal().load();
    }
    // What went to the standard output (design --json, the summary lines) must have arrived:
    // `wallpush design --json > file` on a full disk is a failure, not a success.
    errno = 0;
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      std::cout.clear();
      std::cerr << "wallpush: failed: writing the standard output failed: "
                << (errno ? std::strerror(errno) : "write error") << "\n";
      return 1;
    }
    return rc;
  } catch (const wallpush::Interrupted& e) {
    std::cerr << "wallpush: interrupted: " << e.what() << "\n";
    return 128 + wallpush::interrupt_signal().load();
  } catch (const wallpush::InputError& e) {
    std::cerr << "wallpush: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wallpush: failed: " << e.what() << "\n";
    return 1;
  }
}
