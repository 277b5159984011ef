tetfront_add_library(sizing
  SOURCES courant.cpp spacing_nodes.cpp kd_tree.cpp inverse_power.cpp spacing_lattice.cpp lattice_layout.cpp
          cluster_lattices.cpp growth_cap.cpp sizing_field.cpp spacing_cap.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh
  PRIVATE_DEPS fmt::fmt spdlog::spdlog)
