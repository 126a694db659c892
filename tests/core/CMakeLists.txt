# tests/core/: the core's unit tests (test_core): the rigid model, LQR, design, controllers, the
# report's figures and sections, where its assumptions break, loaders, numerical failures, the
# noise stream. Links the core only; never runs the program.
file(GLOB WALLPUSH_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_core ${WALLPUSH_CORE_TESTS})
target_include_directories(test_core PRIVATE ${WALLPUSH_TEST_SUPPORT})
target_link_libraries(test_core PRIVATE wallpush::core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_core PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
wallpush_discover_tests(test_core LABELS core)
