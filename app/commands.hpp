// app/commands.hpp: the subcommands of the program, each registered on the CLI11 app and run
// after parsing. One file per command (cmd_*.cpp).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace wallpush::app {

/// Holds the selected command's action; run() executes it and returns the exit code.
struct Commands {
  std::function<int()> action;
  int run() const { return action ? action() : 2; }
};

void register_commands(CLI::App& app, Commands& cmds);
void register_run(CLI::App& app, Commands& cmds);
void register_design(CLI::App& app, Commands& cmds);
void register_fit(CLI::App& app, Commands& cmds);
void register_sweep(CLI::App& app, Commands& cmds);
void register_log(CLI::App& app, Commands& cmds);

}  // namespace wallpush::app
