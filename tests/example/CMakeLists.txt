# tests/example/: a user's projects against an installed wallpush (built and run by the ctest
# `example_find_package`): hello_wall needs only the core, hello_spring the modules.
cmake_minimum_required(VERSION 3.25)
project(wallpush_examples LANGUAGES CXX)

find_package(wallpush REQUIRED)  # wallpush::core alone
add_executable(hello_wall hello_wall.cpp)
target_link_libraries(hello_wall PRIVATE wallpush::core)

find_package(wallpush REQUIRED COMPONENTS sim2d multibody spring3d logs sensors fit study modules commands)
add_executable(hello_spring hello_spring.cpp)
# fit and study are linked only to load and check their installed targets and dependencies;
# commands for its design call.
target_link_libraries(hello_spring PRIVATE wallpush::sim2d wallpush::multibody wallpush::spring3d wallpush::sensors
  wallpush::fit wallpush::study wallpush::commands)
