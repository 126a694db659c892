# src/app/: the `wallpush` program, at the top of the dependency graph (core, sim2d, fit, study).
# wallpush_modules: the program's module list (modules.cpp), shared with the tests that run
# scenarios on every registered plant.
add_library(wallpush_modules STATIC modules.cpp)
set_target_properties(wallpush_modules PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module too
target_include_directories(wallpush_modules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wallpush_modules PUBLIC wallpush::core wallpush::sim2d wallpush::multibody wallpush::spring3d)

add_executable(wallpush main.cpp commands.cpp cmd_run.cpp cmd_design.cpp cmd_fit.cpp cmd_sweep.cpp cmd_log.cpp)
target_link_libraries(wallpush PRIVATE wallpush_modules wallpush::core wallpush::sim2d wallpush::fit wallpush::study CLI11::CLI11)
install(TARGETS wallpush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
