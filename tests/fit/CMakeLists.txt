# tests/fit/: the identification suite (log input, lab-log writer, Ceres fits, CLI).
file(GLOB WALLPUSH_FIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_fit ${WALLPUSH_FIT_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_include_directories(test_fit PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(test_fit PRIVATE wallpush_modules wallpush::fit wallpush::sim2d wallpush::core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_fit PRIVATE
  WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
  WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  # Real instrument exports beside the project (never copied into it): test_real_files.cpp
  # skips its tests when the folder is absent.
  WALLPUSH_REALFILES="${CMAKE_SOURCE_DIR}/../shared/realfiles")
add_dependencies(test_fit wallpush)
gtest_discover_tests(test_fit DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
