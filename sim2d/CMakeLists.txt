# sim2d/: the spring centre-of-mass/end-effector plant on Box2D (report section 10.2) and the
# wall-slide controller. Depends on wallpush::core only.
find_package(box2d REQUIRED GLOBAL)  # GLOBAL: bench/ links the bare world too

add_library(wallpush_sim2d
  wallpush/sim2d/spring_plant.cpp
)
add_library(wallpush::sim2d ALIAS wallpush_sim2d)
set_target_properties(wallpush_sim2d PROPERTIES EXPORT_NAME sim2d POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_sim2d PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_sim2d PUBLIC wallpush::sliding wallpush::core PRIVATE box2d::box2d)
wallpush_install_module(wallpush_sim2d wallpushSim2dTargets)
