# tests/fit/: identification (test_fit): the report's and the exact model's inertia fits, the
# friction fit, the GMM pieces, the lab-log writer's real layouts fitted end to end; and the
# calibration experiments (test_fit_calibration, tier `calibration`): do the 95 % intervals hold
# the truth 95 % of the time over 346 seeds. The fit's program tests are in tests/cli.
file(GLOB WALLPUSH_FIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER WALLPUSH_FIT_TESTS EXCLUDE REGEX "/test_fit_calibration\\.cpp$")
foreach(target test_fit test_fit_calibration)
  if(target STREQUAL test_fit)
    add_executable(${target} ${WALLPUSH_FIT_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
  else()
    add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/test_fit_calibration.cpp ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${WALLPUSH_TEST_SUPPORT})
  target_link_libraries(${target} PRIVATE wallpush::modules wallpush::sensors wallpush::fit wallpush::sim2d wallpush::core
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
    WALLPUSH_REALFILES="${PROJECT_SOURCE_DIR}/../shared/realfiles")
endforeach()
# The program's `fit --model` is checked here beside the exact model's fits.
target_compile_definitions(test_fit PRIVATE WALLPUSH_EXE="$<TARGET_FILE:wallpush>")
add_dependencies(test_fit wallpush)
wallpush_discover_tests(test_fit LABELS fit CLI "MultibodyFitCli.*"
  SLOW "MultibodyFit.RigidPlantLogsAcceptTheReportsModelAndRejectTheExactOne")
wallpush_discover_tests(test_fit_calibration TIER calibration LABELS fit TIMEOUT 1800)
