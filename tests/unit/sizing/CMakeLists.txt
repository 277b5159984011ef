tetfront_add_test(sizing courant.cpp kd_tree.cpp inverse_power.cpp lattice.cpp sizing_field.cpp)
