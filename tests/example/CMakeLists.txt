# tests/example/: a user's project that finds an installed wallpush and links its own
# controller (built and run by the ctest `example_find_package`).
cmake_minimum_required(VERSION 3.25)
project(hello_wall LANGUAGES CXX)
find_package(wallpush REQUIRED)
add_executable(hello_wall hello_wall.cpp)
target_link_libraries(hello_wall PRIVATE wallpush::core)
