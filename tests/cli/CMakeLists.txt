# tests/cli/: the program's tests (tier `cli`): each runs the built `wallpush` from an argument
# vector (tests/support/cli_util.hpp) on the shipped scenarios. test_cli: run, design, fit and
# log inspect, bad files, errors and exit codes, output faults, interrupts, no shell, long runs;
# test_cli_sweep: sweep and merge, shards, resume, faults, Slurm (label study too).
set(WALLPUSH_CLI_SWEEP_TESTS test_sweep.cpp test_sweep_bad_files.cpp test_sweep_faults.cpp test_sweep_long_runs.cpp
  test_slurm.cpp)
file(GLOB WALLPUSH_CLI_TESTS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM WALLPUSH_CLI_TESTS ${WALLPUSH_CLI_SWEEP_TESTS})
add_executable(test_cli ${WALLPUSH_CLI_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
add_executable(test_cli_sweep ${WALLPUSH_CLI_SWEEP_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
foreach(target test_cli test_cli_sweep)
  target_include_directories(${target} PRIVATE ${WALLPUSH_TEST_SUPPORT} ${PROJECT_SOURCE_DIR}/tests/fit
    ${PROJECT_SOURCE_DIR}/tests/sim2d)
  target_link_libraries(${target} PRIVATE wallpush::modules wallpush::sensors wallpush::fit wallpush::study
    wallpush::logs wallpush::sim2d wallpush::core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
    WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
    WALLPUSH_SLURM_SCRIPT="${PROJECT_SOURCE_DIR}/study/slurm/sweep-array.sh"
    WALLPUSH_SLURM_TEST_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/slurm_local.sh")
  add_dependencies(${target} wallpush)
endforeach()
wallpush_discover_tests(test_cli TIER cli LABELS run SLOW "LongRuns.*" "SpringLongRuns.*" TIMEOUT 900)
wallpush_discover_tests(test_cli_sweep TIER cli LABELS study SLOW "SweepLongRuns.*" "Slurm.*" TIMEOUT 900)
