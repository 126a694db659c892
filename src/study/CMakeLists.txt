# src/study/: the sweep engine wallpush::study (sweep files, designs, the worker pool, shards,
# resume and merge, classification and Wilson intervals, maps, and the lock-step SoA rigid
# Monte Carlo kernel). Depends on wallpush::core only; the program injects its plant dispatch.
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
  wallpush/study/lockstep_rigid.cpp
)
add_library(wallpush::study ALIAS wallpush_study)
set_target_properties(wallpush_study PROPERTIES EXPORT_NAME study POSITION_INDEPENDENT_CODE ON)
target_include_directories(wallpush_study PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallpush_study PUBLIC wallpush::core Threads::Threads)
wallpush_install_module(wallpush_study wallpushStudyTargets)

# The lock-step kernel alone: -O3 -fno-math-errno, vectorised over the lanes with glibc's
# libmvec (SIMD sin/cos/log declared in the kernel). No -ffast-math: the divergence test needs
# NaN and infinity. Its instruction set WALLPUSH_KERNEL_ARCH defaults to the best of this
# machine (x86-64-v4 with AVX-512, x86-64-v3 with AVX2 + FMA); the kernel checks the CPU at run
# time and the sweep falls back to the scalar loop without it. All shards of one sweep must run
# the same build on the same kind of CPU for byte-identical merged results.
if(NOT DEFINED WALLPUSH_KERNEL_ARCH)
  set(_arch "")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo _cpu LIMIT 8000)
    if(_cpu MATCHES "avx512f" AND _cpu MATCHES "avx512dq" AND _cpu MATCHES "avx512vl" AND _cpu MATCHES "avx512bw")
      set(_arch x86-64-v4)
    elseif(_cpu MATCHES " avx2" AND _cpu MATCHES " fma")
      set(_arch x86-64-v3)
    endif()
  endif()
  set(WALLPUSH_KERNEL_ARCH "${_arch}" CACHE STRING "-march of the lock-step kernel (x86-64-v4, x86-64-v3 or empty)")
endif()
set(_kernel_flags -O3 -fno-math-errno -fno-trapping-math)
if(WALLPUSH_KERNEL_ARCH STREQUAL "x86-64-v4")
  list(APPEND _kernel_flags -march=x86-64-v4 -mprefer-vector-width=512 -DWALLPUSH_KERNEL_AVX512=1)
elseif(WALLPUSH_KERNEL_ARCH STREQUAL "x86-64-v3")
  list(APPEND _kernel_flags -march=x86-64-v3 -DWALLPUSH_KERNEL_AVX2=1)
endif()
set_source_files_properties(wallpush/study/lockstep_rigid.cpp PROPERTIES COMPILE_OPTIONS "${_kernel_flags}")
