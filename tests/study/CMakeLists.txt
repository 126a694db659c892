# tests/study/: the sweep engine's suite (wallpush::study) and the CLI tests of `wallpush sweep`
# and `wallpush merge`, including the one-node Slurm round trip (skipped without Slurm/root).
file(GLOB WALLPUSH_STUDY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_study ${WALLPUSH_STUDY_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_include_directories(test_study PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(test_study PRIVATE wallpush_modules wallpush::study GTest::gtest GTest::gtest_main)
target_compile_definitions(test_study PRIVATE
  WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
  WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  WALLPUSH_SLURM_SCRIPT="${PROJECT_SOURCE_DIR}/src/study/slurm/sweep-array.sh"
  WALLPUSH_SLURM_TEST_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/slurm_local.sh")
add_dependencies(test_study wallpush)
gtest_discover_tests(test_study DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS study)
