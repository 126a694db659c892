# cmake/wallpushKernel.cmake: the compile options of the lock-step kernels (one file per plant,
# wallpush/detail/lockstep_batch.hpp's loop on its model): -O3 -fno-math-errno, vectorised over the
# lanes. No -ffast-math: the divergence test needs NaN and infinity; no FMA contraction
# (-ffp-contract=off everywhere), so a lane computes the scalar loop's bits. The instruction
# set WALLPUSH_KERNEL_ARCH defaults to the best of this machine (x86-64-v4 with AVX-512,
# x86-64-v3 with AVX2 + FMA); the kernels check the CPU at run time (kernel::cpu_supported) and
# the sweep falls back to the scalar loop without it. All shards of one sweep must run the same
# build on the same kind of CPU for byte-identical merged results.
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
  set(WALLPUSH_KERNEL_ARCH "${_arch}" CACHE STRING "-march of the lock-step kernels (x86-64-v4, x86-64-v3 or empty)")
endif()
set(WALLPUSH_KERNEL_FLAGS -O3 -fno-math-errno -fno-trapping-math)
if(WALLPUSH_KERNEL_ARCH STREQUAL "x86-64-v4")
  list(APPEND WALLPUSH_KERNEL_FLAGS -march=x86-64-v4 -mprefer-vector-width=512 -DWALLPUSH_KERNEL_AVX512=1)
elseif(WALLPUSH_KERNEL_ARCH STREQUAL "x86-64-v3")
  list(APPEND WALLPUSH_KERNEL_FLAGS -march=x86-64-v3 -DWALLPUSH_KERNEL_AVX2=1)
endif()

# Marks a source file of the calling directory as a lock-step kernel.
function(wallpush_kernel_source file)
  set_source_files_properties(${file} PROPERTIES COMPILE_OPTIONS "${WALLPUSH_KERNEL_FLAGS}")
endfunction()
