tetfront_add_library(surface
  SOURCES
    weld.cpp
    orient.cpp
    check.cpp
    self_intersect.cpp
    repair.cpp
    shapes.cpp
    shapes_cylinder.cpp
    shapes_sized.cpp
    detail/shape_geometry.cpp
    exact_shape.cpp
    smooth_surface.cpp
    stats.cpp
    prepare.cpp
    remesh.cpp
    detail/remesh_features.cpp
    detail/remesh_locator.cpp
    detail/remesh_mesh.cpp
    detail/remesh_passes.cpp
    detail/bezier_patches.cpp
  DEPS tetfront_core tetfront_geom tetfront_mesh
  PRIVATE_DEPS fmt::fmt)
