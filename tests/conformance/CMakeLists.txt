# tests/conformance/: the same checks over every registered plant x every registered controller
# (the program's module list, modules/wallpush/modules/modules.cpp), through the built program.
add_executable(test_conformance test_conformance.cpp ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_include_directories(test_conformance PRIVATE ${WALLPUSH_TEST_SUPPORT})
target_link_libraries(test_conformance PRIVATE wallpush::modules wallpush::core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_conformance PRIVATE WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
  WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(test_conformance wallpush)
wallpush_discover_tests(test_conformance TIER cli LABELS conformance)
