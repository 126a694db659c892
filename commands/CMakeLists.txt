# commands/: the program's commands as library calls (wallpush::commands): run, design, fit,
# sweep, merge and log inspect, each one call with its option schema (names, defaults, help
# with units, checks), below the program and the Python package, which both call them.
wallpush_add_module(commands STATIC
  SOURCES wallpush/commands/design_command.cpp
    wallpush/commands/fit_command.cpp
    wallpush/commands/inspect_command.cpp
    wallpush/commands/run_command.cpp
    wallpush/commands/sweep_command.cpp
  PUBLIC wallpush::modules wallpush::sensors wallpush::fit wallpush::study wallpush::logs wallpush::core)
