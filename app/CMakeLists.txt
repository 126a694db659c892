# app/: the `wallpush` program, at the top of the dependency graph: each command parses its
# options (the schemas of commands/) and calls the command's library call, then prints.
add_executable(wallpush main.cpp commands.cpp cmd_run.cpp cmd_design.cpp cmd_fit.cpp cmd_sweep.cpp cmd_log.cpp)
target_link_libraries(wallpush PRIVATE wallpush::commands wallpush::modules wallpush::core CLI11::CLI11)
install(TARGETS wallpush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
