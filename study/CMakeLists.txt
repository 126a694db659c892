# study/: the sweep engine wallpush::study (sweep files, designs, the worker pool, shards,
# resume and merge, classification and Wilson intervals, maps, and the use of the plants'
# lock-step kernels). Depends on wallpush::core only; the program registers the plants.
find_package(Threads REQUIRED)

add_library(wallpush_study
  wallpush/study/sweep_spec.cpp
  wallpush/study/records.cpp
  wallpush/study/block_store.cpp
  wallpush/study/boundary.cpp
  wallpush/study/bounds.cpp
  wallpush/study/sweep_writers.cpp
  wallpush/study/sweep.cpp
  wallpush/study/merge.cpp
  wallpush/study/maps.cpp
  wallpush/study/lockstep.cpp
)
add_library(wallpush::study ALIAS wallpush_study)
set_target_properties(wallpush_study PROPERTIES EXPORT_NAME study POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_study PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_study PUBLIC wallpush::core Threads::Threads)
wallpush_install_module(wallpush_study wallpushStudyTargets)
