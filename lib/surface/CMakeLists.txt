tetfront_add_library(surface
  SOURCES weld.cpp orient.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh
  PRIVATE_DEPS fmt::fmt)
