# tests/sliding/: what the slipping plants share (test_sliding): the slip metrics' counting rules.
file(GLOB WALLPUSH_SLIDING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_sliding ${WALLPUSH_SLIDING_TESTS})
target_link_libraries(test_sliding PRIVATE wallpush::sliding GTest::gtest GTest::gtest_main)
wallpush_discover_tests(test_sliding LABELS sliding)
