tetfront_add_library(geom SOURCES predicates.cpp intersect.cpp tet_measures.cpp detail/expansion.cpp)
# The error bounds of the predicates' floating-point filters and the error-free transformations
# of the expansion arithmetic assume every product and sum is rounded on its own: a fused
# multiply-add would invalidate them.
set_source_files_properties(predicates.cpp intersect.cpp detail/expansion.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
