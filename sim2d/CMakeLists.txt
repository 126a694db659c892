# sim2d/: the spring centre-of-mass/end-effector plant on Box2D (report section 10.2) and the
# wall-slide controller. Depends on wallpush::core only.
find_package(box2d REQUIRED GLOBAL)  # GLOBAL: bench/ links the bare world too

wallpush_add_module(sim2d
  SOURCES wallpush/sim2d/spring_plant.cpp
  PUBLIC wallpush::sliding wallpush::core
  PRIVATE box2d::box2d)
