tetfront_add_test(sizing courant.cpp growth_cap.cpp kd_tree.cpp inverse_power.cpp lattice.cpp sizing_field.cpp spacing_cap.cpp
                  ../seed/test_surfaces.cpp)
target_include_directories(test_sizing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../seed)
