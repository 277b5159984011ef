tetfront_add_test(smooth smooth.cpp)
target_link_libraries(test_smooth PRIVATE tetfront_quality)
