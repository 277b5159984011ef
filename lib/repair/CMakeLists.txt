tetfront_add_library(repair
  SOURCES tet_complex.cpp vertex_move.cpp improver.cpp skew_pass.cpp repair.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh tetfront_deck)
# tet_quality.hpp's measures and the exact predicates' callers: no fused multiply-add, so that
# the same input gives the same bits on every machine (determinism).
target_compile_options(tetfront_repair PRIVATE -ffp-contract=off)
