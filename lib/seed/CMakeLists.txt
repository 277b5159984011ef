tetfront_add_library(seed
  SOURCES column_inside.cpp point_grid.cpp facet_grid.cpp seed_interior.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh tetfront_sizing
  PRIVATE_DEPS fmt::fmt)
