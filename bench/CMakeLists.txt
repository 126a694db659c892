# bench/: Google Benchmark programs (speed lives here, never in timed tests).
find_package(benchmark REQUIRED)
add_executable(bench_rigid bench_rigid.cpp)
target_link_libraries(bench_rigid PRIVATE wallpush::core benchmark::benchmark)
