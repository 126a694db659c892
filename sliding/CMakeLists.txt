# sliding/: what the plants whose tip slips share (wallpush::sliding): their `friction:` block and
# the wall-slide (wall-traversal) controller, registered as `controller.type: wall-slide`, and
# the options and plots their modules share.
# Depends on the core only; sim2d and spring3d link it.
wallpush_add_module(sliding
  SOURCES wallpush/sliding/friction.cpp
    wallpush/sliding/slip_plant.cpp
    wallpush/sliding/wall_slide.cpp
  PUBLIC wallpush::core)
