// app/commands.hpp: the subcommands of the program, each registered on the CLI11 app and run
// after parsing. One file per command (cmd_*.cpp); the option checks they share.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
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

/// Refuses, before anything is written, a path given by option `key` (an output file such as
/// --lab-log, or an input folder) that is or lies inside the output folder `out` (-o): the
/// command writes `out` under a temporary name and replaces it when done, so whatever is in the
/// old folder goes. Throws InputError naming `key`, the path and why; `what` says which
/// command replaces the folder ("the run").
void refuse_inside_output(const std::filesystem::path& path, const std::string& key, const std::filesystem::path& out,
                          const std::string& what);

}  // namespace wallpush::app
