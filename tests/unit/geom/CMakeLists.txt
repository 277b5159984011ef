tetfront_add_test(geom test_predicates.cpp test_predicates_adaptive.cpp test_tet_measures.cpp test_intersect.cpp test_grid.cpp)
# GMP rationals are the exact oracle (doubles convert to mpq_class exactly); tests only.
target_link_libraries(test_geom PRIVATE gmpxx gmp)
# The tests call the expansion primitives directly: same rounding rules as the library.
target_compile_options(test_geom PRIVATE -ffp-contract=off)
