# tests/sim2d/: the Box2D spring plant (test_sim2d): force balance, stick and slip, Box2D
# iterations, convergence to the rigid model, the brake, determinism, the stiffness limit, failures.
file(GLOB WALLPUSH_SIM2D_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_sim2d ${WALLPUSH_SIM2D_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_include_directories(test_sim2d PRIVATE ${WALLPUSH_TEST_SUPPORT})
target_link_libraries(test_sim2d PRIVATE wallpush::modules wallpush::sim2d wallpush::core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_sim2d PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
wallpush_discover_tests(test_sim2d LABELS sim2d TIMEOUT 300)
