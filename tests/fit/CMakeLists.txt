# tests/fit/: the identification suite (log input, lab-log writer, Ceres fits, CLI) in test_fit,
# and the calibration of the fits' intervals over many seeds in test_fit_calibration (ctest
# label `calibration`: about 12 CPU minutes; the sanitizer presets leave it out).
file(GLOB WALLPUSH_FIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER WALLPUSH_FIT_TESTS EXCLUDE REGEX "/test_fit_calibration\\.cpp$")
set(WALLPUSH_FIT_TEST_DEFINITIONS
  WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
  WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  # Real instrument exports beside the project (never copied into it): test_real_files.cpp
  # skips its tests when the folder is absent.
  WALLPUSH_REALFILES="${CMAKE_SOURCE_DIR}/../shared/realfiles")
foreach(target test_fit test_fit_calibration)
  if(target STREQUAL test_fit)
    add_executable(${target} ${WALLPUSH_FIT_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
  else()
    add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/test_fit_calibration.cpp ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
  target_link_libraries(${target} PRIVATE wallpush_modules wallpush::fit wallpush::sim2d wallpush::core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE ${WALLPUSH_FIT_TEST_DEFINITIONS})
  add_dependencies(${target} wallpush)
endforeach()
gtest_discover_tests(test_fit DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
gtest_discover_tests(test_fit_calibration DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800 LABELS calibration)
