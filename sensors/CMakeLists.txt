# sensors/: the simulator's sensor model (wallpush::sensors): a run's samples written as a lab
# log, three instrument streams at their own rates and clocks with noise, jitter, stalls and
# dropouts, in the canonical layout or the real instruments' layouts, with the mapping that reads
# them back (`wallpush run --lab-log`). Depends on the core and logs (the layouts and mapping).
add_library(wallpush_sensors
  wallpush/sensors/lab_log_layouts.cpp
  wallpush/sensors/lab_log_writer.cpp
)
add_library(wallpush::sensors ALIAS wallpush_sensors)
set_target_properties(wallpush_sensors PROPERTIES EXPORT_NAME sensors POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_sensors PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_sensors PUBLIC wallpush::logs wallpush::core)
wallpush_install_module(wallpush_sensors wallpushSensorsTargets)
