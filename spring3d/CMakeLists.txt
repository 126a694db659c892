# spring3d/: the 3-D spring plant: the exact multibody vehicle on a stiff axial
# spring-damper arm, a point-mass tip on the wall plane with static and kinetic friction in any
# direction and lift-off. Depends on wallpush::multibody (its equations) and wallpush::core.
add_library(wallpush_spring3d wallpush/spring3d/spring3d_plant.cpp)
add_library(wallpush::spring3d ALIAS wallpush_spring3d)
set_target_properties(wallpush_spring3d PROPERTIES EXPORT_NAME spring3d POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_spring3d PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_spring3d PUBLIC wallpush::multibody wallpush::sliding wallpush::core)
wallpush_install_module(wallpush_spring3d wallpushSpring3dTargets)
