// app/commands.cpp: the list of subcommands.
#include "commands.hpp"

namespace wallpush::app {

void register_commands(CLI::App& app, Commands& cmds) {
  register_run(app, cmds);
  register_design(app, cmds);
  register_fit(app, cmds);
  register_sweep(app, cmds);
  register_log(app, cmds);
}

}  // namespace wallpush::app
