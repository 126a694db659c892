# tests/commands/: the commands as library calls (test_commands): the option schemas (names,
# defaults read from the requests, checks), run_command's folder and its refusals, the design,
# inspection and sweep options, the CLI reference against the schemas, without the program.
file(GLOB WALLPUSH_COMMANDS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_commands ${WALLPUSH_COMMANDS_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_include_directories(test_commands PRIVATE ${WALLPUSH_TEST_SUPPORT})
target_link_libraries(test_commands PRIVATE wallpush::commands GTest::gtest GTest::gtest_main)
target_compile_definitions(test_commands PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  WALLPUSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wallpush_discover_tests(test_commands LABELS commands)
