# study/: the sweep engine wallpush::study (sweep files, designs, the worker pool, shards,
# resume and merge, classification and Wilson intervals, maps, and the use of the plants'
# lock-step kernels). Depends on wallpush::core only; the program registers the plants.
find_package(Threads REQUIRED)

wallpush_add_module(study
  SOURCES wallpush/study/sweep_spec.cpp
    wallpush/study/records.cpp
    wallpush/study/block_store.cpp
    wallpush/study/boundary.cpp
    wallpush/study/bounds.cpp
    wallpush/study/sweep_writers.cpp
    wallpush/study/sweep.cpp
    wallpush/study/merge.cpp
    wallpush/study/maps.cpp
    wallpush/study/lockstep.cpp
  PUBLIC wallpush::core Threads::Threads)
