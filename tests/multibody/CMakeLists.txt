# tests/multibody/: the multibody plant against an independent MuJoCo model of the mechanism
# (mujoco_mechanism.{hpp,cpp}); MuJoCo is a test dependency only.
# Debian 12's mujocoConfig.cmake names /usr/include/libqhull_r/, which no package of its
# dependencies installs, so the imported target is refused: the library and header directly.
find_library(WALLPUSH_MUJOCO_LIBRARY mujoco REQUIRED)
find_path(WALLPUSH_MUJOCO_INCLUDE mujoco/mujoco.h REQUIRED)
file(GLOB WALLPUSH_MULTIBODY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_multibody ${WALLPUSH_MULTIBODY_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_link_libraries(test_multibody PRIVATE wallpush::modules wallpush::multibody wallpush::core ${WALLPUSH_MUJOCO_LIBRARY}
  GTest::gtest GTest::gtest_main)
target_compile_definitions(test_multibody PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
target_include_directories(test_multibody PRIVATE ${WALLPUSH_MUJOCO_INCLUDE} ${WALLPUSH_TEST_SUPPORT})
wallpush_discover_tests(test_multibody LABELS multibody)
