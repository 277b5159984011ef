# Performance programs: plain executables, not ctest tests (run by hand or by scripts/bench).
# Wire-up (top level or tests/CMakeLists.txt): add_subdirectory(perf) when TETFRONT_BUILD_BENCH.
add_executable(seed_bench seed_bench.cpp ../unit/seed/test_surfaces.cpp)
target_include_directories(seed_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/seed)
target_link_libraries(seed_bench PRIVATE tetfront_seed tetfront_sizing tetfront_warnings)
target_compile_definitions(seed_bench PRIVATE TETFRONT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

# sizing_bench: SizingField::build cost and accuracy on the corpus sphere and basin.
add_executable(sizing_bench sizing_bench.cpp ../unit/seed/test_surfaces.cpp)
target_include_directories(sizing_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/seed)
target_link_libraries(sizing_bench PRIVATE tetfront_sizing tetfront_warnings)
target_compile_definitions(sizing_bench PRIVATE TETFRONT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
