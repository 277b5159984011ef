tetfront_add_test(mesh adjacency.cpp)
