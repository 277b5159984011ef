tetfront_add_library(mesh SOURCES surface_mesh.cpp tet_mesh.cpp adjacency.cpp DEPS tetfront_geom fmt::fmt)
