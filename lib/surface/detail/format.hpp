// Formatting helpers shared by the surface stage's error messages.
#pragma once

#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront::detail {

// The location of an error about element `id` of the surface (no file: the pipeline adds it).
inline InputLocation at_element(Index id) {
  InputLocation where;
  where.element_id = id;
  return where;
}

// "(x, y, z)" with enough digits to find the point again.
inline std::string format_point(const Vec3& p) { return fmt::format("({:.10g}, {:.10g}, {:.10g})", p.x, p.y, p.z); }

// "facet 12 (3 7 9) at (..) (..) (..)"
inline std::string format_facet(const SurfaceMesh& m, Index t) {
  const TriangleIds& f = m.triangles[t];
  return fmt::format("facet {} (points {} {} {}) at {} {} {}", t, f[0], f[1], f[2], format_point(m.points[f[0]]),
                     format_point(m.points[f[1]]), format_point(m.points[f[2]]));
}

}  // namespace tetfront::detail
