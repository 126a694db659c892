# bench/: Google Benchmark programs (speed lives here, never in timed tests).
find_package(benchmark REQUIRED)
add_executable(bench_rigid bench_rigid.cpp)
target_link_libraries(bench_rigid PRIVATE wallpush::core wallpush::multibody benchmark::benchmark)
add_executable(bench_spring bench_spring.cpp)
target_link_libraries(bench_spring PRIVATE wallpush::sim2d box2d::box2d benchmark::benchmark)
add_executable(bench_fit bench_fit.cpp)
target_link_libraries(bench_fit PRIVATE wallpush::sensors wallpush::fit benchmark::benchmark)
target_compile_definitions(bench_fit PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE wallpush::study wallpush::multibody benchmark::benchmark)
add_executable(bench_spring3d bench_spring3d.cpp)
target_link_libraries(bench_spring3d PRIVATE wallpush::spring3d wallpush::sim2d benchmark::benchmark)
# validation_tables: not a benchmark (and not a ctest test): prints docs/results.md's tables of
# "What the report's model misses" from the rows the multibody suite asserts on
# (tests/multibody/validation_rows.hpp, which needs only the libraries).
add_executable(validation_tables validation_tables.cpp)
target_link_libraries(validation_tables PRIVATE wallpush::modules wallpush::multibody wallpush::core)
target_include_directories(validation_tables PRIVATE ${PROJECT_SOURCE_DIR}/tests/multibody)
target_compile_definitions(validation_tables PRIVATE WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
