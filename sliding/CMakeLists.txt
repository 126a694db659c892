# sliding/: what the plants whose tip slips share (wallpush::sliding): their `friction:` block and
# the wall-slide (wall-traversal) controller, registered as `controller.type: wall-slide`.
# Depends on the core only; sim2d and spring3d link it.
add_library(wallpush_sliding wallpush/sliding/friction.cpp wallpush/sliding/wall_slide.cpp)
add_library(wallpush::sliding ALIAS wallpush_sliding)
set_target_properties(wallpush_sliding PROPERTIES EXPORT_NAME sliding POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_sliding PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_sliding PUBLIC wallpush::core)
wallpush_install_module(wallpush_sliding wallpushSlidingTargets)
