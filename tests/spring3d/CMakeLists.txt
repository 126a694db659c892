# tests/spring3d/: the 3-D spring plant's suite (energy balance, convergence to the multibody
# plant, the friction cone in every direction, lift-off).
file(GLOB WALLPUSH_SPRING3D_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_spring3d ${WALLPUSH_SPRING3D_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_link_libraries(test_spring3d PRIVATE wallpush::modules wallpush::spring3d wallpush::core GTest::gtest GTest::gtest_main)
target_include_directories(test_spring3d PRIVATE ${PROJECT_SOURCE_DIR}/tests ${WALLPUSH_TEST_SUPPORT})
target_compile_definitions(test_spring3d PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
wallpush_discover_tests(test_spring3d LABELS spring3d)
