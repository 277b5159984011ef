tetfront_add_test(quality validate.cpp quality_stats.cpp section.cpp skewness.cpp)
