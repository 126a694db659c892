# tests/study/: the sweep engine (test_study): records, Wilson intervals, seeds, byte-identical
# results across jobs, shards, resume and merge, the lock-step kernels, the slip study's bounds.
# The sweep's program tests are in tests/cli (label study too, for the ThreadSanitizer preset).
file(GLOB WALLPUSH_STUDY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_study ${WALLPUSH_STUDY_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_include_directories(test_study PRIVATE ${WALLPUSH_TEST_SUPPORT})
target_link_libraries(test_study PRIVATE wallpush::modules wallpush::study GTest::gtest GTest::gtest_main)
target_compile_definitions(test_study PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
wallpush_discover_tests(test_study LABELS study TIMEOUT 900)
