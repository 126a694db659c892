# modules/: the list of registered modules (wallpush::modules): one registration line per plant
# and controller module outside the core, below the program and the Python package, which both
# call register_modules(), as do the tests that run scenarios on every registered plant.
wallpush_add_module(modules STATIC
  SOURCES wallpush/modules/modules.cpp
  PUBLIC wallpush::sim2d wallpush::multibody wallpush::spring3d wallpush::sliding wallpush::core)
