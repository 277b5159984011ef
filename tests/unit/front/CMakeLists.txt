tetfront_add_test(front chebyshev.cpp shapes.cpp mesh_checks.cpp front_components.cpp front_convex.cpp front_topology.cpp
                  front_closure.cpp front_jagged_slab.cpp)
# The independent validator of lib/quality checks every output (a test dependency only).
target_link_libraries(test_front PRIVATE tetfront_quality)
