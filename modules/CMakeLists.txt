# modules/: the list of registered modules (wallpush::modules): one registration line per plant
# and controller module outside the core, below the program and the Python package, which both
# call register_modules(), as do the tests that run scenarios on every registered plant.
add_library(wallpush_modules STATIC wallpush/modules/modules.cpp)
add_library(wallpush::modules ALIAS wallpush_modules)
set_target_properties(wallpush_modules PROPERTIES EXPORT_NAME modules POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_modules PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_modules PUBLIC wallpush::sim2d wallpush::multibody wallpush::spring3d wallpush::sliding wallpush::core)
wallpush_install_module(wallpush_modules wallpushModulesTargets)
