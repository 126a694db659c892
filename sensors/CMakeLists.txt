# sensors/: the simulator's sensor model (wallpush::sensors): a run's samples written as a lab
# log, three instrument streams at their own rates and clocks with noise, jitter, stalls and
# dropouts, in the canonical layout or the real instruments' layouts, with the mapping that reads
# them back (`wallpush run --lab-log`). Depends on the core and logs (the layouts and mapping).
wallpush_add_module(sensors
  SOURCES wallpush/sensors/lab_log_layouts.cpp
    wallpush/sensors/lab_log_writer.cpp
  PUBLIC wallpush::logs wallpush::core)
