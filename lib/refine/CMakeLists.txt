tetfront_add_library(refine
  SOURCES divide.cpp detail/split_patterns.cpp snap.cpp targets.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh tetfront_deck tetfront_sizing tetfront_repair
  PRIVATE_DEPS fmt::fmt)
# Midpoints, centroids and the diagonal choice must give the same bits on every machine
# (determinism, and the two sides of a face choosing the same triangulation): no fused
# multiply-add.
target_compile_options(tetfront_refine PRIVATE -ffp-contract=off)
