tetfront_add_test(repair tet_complex.cpp improver.cpp skew_pass.cpp)
target_link_libraries(test_repair PRIVATE tetfront_quality)
