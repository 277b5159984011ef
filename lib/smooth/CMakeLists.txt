tetfront_add_library(smooth
  SOURCES smooth.cpp improve_within.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh tetfront_deck tetfront_repair)
target_compile_options(tetfront_smooth PRIVATE -ffp-contract=off)
