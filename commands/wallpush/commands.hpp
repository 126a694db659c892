// wallpush/commands.hpp: the commands as library calls (run, design, fit, sweep, merge, log
// inspect) and their option schemas: find_package(wallpush COMPONENTS commands).
#pragma once

#include "wallpush/commands/design_command.hpp"
#include "wallpush/commands/fit_command.hpp"
#include "wallpush/commands/inspect_command.hpp"
#include "wallpush/commands/options.hpp"
#include "wallpush/commands/run_command.hpp"
#include "wallpush/commands/sweep_command.hpp"
