# tests/: GoogleTest suites run by ctest. Core tests link wallpush::core; the CLI tests run
# the built `wallpush` program (its path and the scenarios folder are passed as definitions).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB WALLPUSH_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(test_core ${WALLPUSH_CORE_TESTS})
target_link_libraries(test_core PRIVATE wallpush::core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_core PRIVATE
  WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
  WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(test_core wallpush)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Module suites live in their own folders with their own CMakeLists.txt.
add_subdirectory(sim2d)
add_subdirectory(conformance)
add_subdirectory(multibody)
add_subdirectory(spring3d)
add_subdirectory(fit)
add_subdirectory(study)
add_subdirectory(fuzz)

# The examples (hello_wall: core; hello_spring: sim2d, fit, study), built against an installed
# wallpush (find_package) and run, with this build's compiler and flags (a sanitizer build's
# static libraries need the sanitizer runtime).
add_test(NAME example_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/example
          -DSCENARIOS=${PROJECT_SOURCE_DIR}/scenarios
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/example-check -P ${CMAKE_CURRENT_SOURCE_DIR}/example/check.cmake)
set_tests_properties(example_find_package PROPERTIES TIMEOUT 600)
