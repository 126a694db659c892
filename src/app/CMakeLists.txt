# src/app/: the `wallpush` program, at the top of the dependency graph (core, sim2d, fit, study).
add_executable(wallpush main.cpp commands.cpp plants.cpp cmd_run.cpp cmd_design.cpp cmd_fit.cpp cmd_sweep.cpp)
target_link_libraries(wallpush PRIVATE wallpush::core wallpush::sim2d wallpush::fit wallpush::study CLI11::CLI11)
install(TARGETS wallpush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
