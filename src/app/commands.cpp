// app/commands.cpp: the list of subcommands.
#include "commands.hpp"

namespace wallpush::app {

void register_commands(CLI::App& app, Commands& cmds) {
  register_run(app, cmds);
  register_design(app, cmds);
#ifdef WALLPUSH_HAVE_FIT
  register_fit(app, cmds);
#endif
}

}  // namespace wallpush::app
