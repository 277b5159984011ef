# Performance programs: plain executables, not ctest tests (run by hand or by scripts/bench).
# Built with TETFRONT_BUILD_BENCH (the default); scripts/bench runs the whole-mesher comparison.
add_executable(seed_bench seed_bench.cpp ../unit/seed/test_surfaces.cpp)
target_include_directories(seed_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/seed)
target_link_libraries(seed_bench PRIVATE tetfront_seed tetfront_sizing tetfront_warnings)
target_compile_definitions(seed_bench PRIVATE TETFRONT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

# sizing_bench: SizingField::build cost and accuracy on the corpus sphere and basin.
add_executable(sizing_bench sizing_bench.cpp ../unit/seed/test_surfaces.cpp)
target_include_directories(sizing_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/seed)
target_link_libraries(sizing_bench PRIVATE tetfront_sizing tetfront_warnings)
target_compile_definitions(sizing_bench PRIVATE TETFRONT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

# validate_bench: the validator on a ~1M-tet structured mesh.
add_executable(validate_bench validate_bench.cpp)
target_include_directories(validate_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/quality)
target_link_libraries(validate_bench PRIVATE tetfront_quality tetfront_warnings)

# front_bench: run_front alone (speed, memory, quality) on the corpus sphere and icospheres.
add_executable(front_bench front_bench.cpp ../unit/seed/test_surfaces.cpp)
target_include_directories(front_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/seed)
target_link_libraries(front_bench PRIVATE tetfront_front tetfront_seed tetfront_sizing tetfront_warnings)
target_compile_definitions(front_bench PRIVATE TETFRONT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

# refine_bench: refine::divide on a ~1M-tet structured mesh (one level everywhere, two in a ball).
add_executable(refine_bench refine_bench.cpp)
target_include_directories(refine_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit/quality)
target_link_libraries(refine_bench PRIVATE tetfront_refine tetfront_warnings)
