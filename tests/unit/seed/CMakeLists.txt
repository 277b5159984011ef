tetfront_add_test(seed test_surfaces.cpp column_inside.cpp point_grid.cpp seed_interior.cpp)
