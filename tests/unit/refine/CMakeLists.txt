tetfront_add_test(refine divide.cpp snap.cpp split_patterns.cpp targets.cpp)
target_link_libraries(test_refine PRIVATE tetfront_quality)
target_compile_options(test_refine PRIVATE -ffp-contract=off)
