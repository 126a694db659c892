// app/main.cpp: the `wallpush` command-line program: run, design (and the modules' commands).
// Exit codes: 0 success (a diverged run is a result, still 0), 2 bad input (one line on
// stderr naming file, line and key), 1 an I/O or internal failure.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include <csignal>

#include "wallpush/error.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/version.hpp"

namespace {
/// SIGINT/SIGTERM: ask the running command to stop (it cleans up and exits 128 + signal); a
/// second signal ends the process at once.
extern "C" void on_signal(int sig) {
  if (wallpush::interrupt_requested().exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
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
    return rc;
  } catch (const wallpush::Interrupted&) {
    std::cerr << "wallpush: interrupted: nothing half-written was left behind\n";
    return 128 + wallpush::interrupt_signal().load();
  } catch (const wallpush::InputError& e) {
    std::cerr << "wallpush: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wallpush: failed: " << e.what() << "\n";
    return 1;
  }
}
