# spring3d/: the 3-D spring plant: the exact multibody vehicle on a stiff axial
# spring-damper arm, a point-mass tip on the wall plane with static and kinetic friction in any
# direction and lift-off. Depends on wallpush::multibody (its equations) and wallpush::core.
wallpush_add_module(spring3d
  SOURCES wallpush/spring3d/spring3d_plant.cpp
  PUBLIC wallpush::multibody wallpush::sliding wallpush::core)
