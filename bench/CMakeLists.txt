# Micro-benchmarks (Google Benchmark), built when TETFRONT_BUILD_BENCH=ON and benchmark is found.
add_executable(bench_predicates bench_predicates.cpp)
target_link_libraries(bench_predicates PRIVATE tetfront_geom benchmark::benchmark_main tetfront_warnings)
