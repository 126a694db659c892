# src/app/: the `wallpush` program, at the top of the dependency graph (core, sim2d, fit).
add_executable(wallpush main.cpp commands.cpp plants.cpp cmd_run.cpp cmd_design.cpp)
target_link_libraries(wallpush PRIVATE wallpush::core CLI11::CLI11)
# The modules, when built (WALLPUSH_MODULES): linked and announced to plants.cpp/commands.cpp.
if(TARGET wallpush::sim2d)
  target_link_libraries(wallpush PRIVATE wallpush::sim2d)
  target_compile_definitions(wallpush PRIVATE WALLPUSH_HAVE_SIM2D=1)
endif()
if(TARGET wallpush::fit)
  target_sources(wallpush PRIVATE cmd_fit.cpp)
  target_link_libraries(wallpush PRIVATE wallpush::fit)
  target_compile_definitions(wallpush PRIVATE WALLPUSH_HAVE_FIT=1)
endif()
install(TARGETS wallpush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
