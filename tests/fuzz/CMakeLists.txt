# tests/fuzz/: fuzz targets for every input reader (scenario, vehicle, sweep, the lab-log sensor
# model, the fit's parameter file, fit mapping, the four lab-log formats, ROS 2 message
# definitions and CDR, rosbag2 sqlite3, MCAP), one .cpp each
# (README.md). Normal build: each target is also a plain program (replay_main.cpp) and ctest
# replays its corpus/ and regressions/ inputs (label fuzz).
# WALLPUSH_LIBFUZZER=ON (the `fuzz` preset, clang): libFuzzer programs; ctest runs each over its
# corpus and regressions (every input executed once: -runs=0, deterministic, what CI does) or,
# with WALLPUSH_FUZZ_SECONDS > 0, then fuzzes for that many seconds (by hand; README.md).
option(WALLPUSH_LIBFUZZER "Build the fuzz targets as libFuzzer programs (clang, -fsanitize=fuzzer)" OFF)
set(WALLPUSH_FUZZ_SECONDS 0 CACHE STRING
  "Seconds of live fuzzing per target in the libFuzzer ctest run, after the replay (0: replay only)")

set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
foreach(name IN ITEMS scenario vehicle sweep sensor_model params mapping canonical_log ati motive ulog2csv ulog ros_cdr sqlite_bag mcap)
  set(t fuzz_${name})
  if(WALLPUSH_LIBFUZZER)
    add_executable(${t} ${t}.cpp ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${t} ${t}.cpp replay_main.cpp ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
  endif()
  target_link_libraries(${t} PRIVATE wallpush::modules wallpush::sensors wallpush::fit wallpush::study)
  target_compile_definitions(${t} PRIVATE
    WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
    WALLPUSH_FUZZ_FIXTURES="${_fuzz_dir}/fixtures")

  set(inputs ${_fuzz_dir}/corpus/${name})
  if(EXISTS ${_fuzz_dir}/regressions/${name})
    list(APPEND inputs ${_fuzz_dir}/regressions/${name})
  endif()
  if(WALLPUSH_LIBFUZZER)
    # New inputs go to the first folder (in the build tree), crash files to artifacts/.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${name})
    file(MAKE_DIRECTORY ${found} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    if(WALLPUSH_FUZZ_SECONDS GREATER 0)
      set(budget -max_total_time=${WALLPUSH_FUZZ_SECONDS})
    else()
      set(budget -runs=0)
    endif()
    add_test(NAME ${t} COMMAND ${t} ${budget} -timeout=10 -rss_limit_mb=2048
      -dict=${_fuzz_dir}/dict/${name}.dict -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
      -print_final_stats=1 ${found} ${inputs})
  else()
    add_test(NAME ${t} COMMAND ${t} ${inputs})
  endif()
  set_tests_properties(${t} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
