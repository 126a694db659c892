# tests/sim2d/: the spring plant's suite (physics, conformance, scenarios through the program).
file(GLOB WALLPUSH_SIM2D_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_sim2d ${WALLPUSH_SIM2D_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_link_libraries(test_sim2d PRIVATE wallpush_modules wallpush::sim2d wallpush::core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_sim2d PRIVATE
  WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
  WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(test_sim2d wallpush)
gtest_discover_tests(test_sim2d DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
