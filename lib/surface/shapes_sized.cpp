// Shapes at a sizing field with exact geometry; the algorithm is in shapes_sized.hpp.
#include "surface/shapes_sized.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "surface/detail/format.hpp"
#include "surface/detail/shape_geometry.hpp"

namespace tetfront {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Appends `shell` to `all` with its ids shifted; tags and tag names kept.
void append_shell(SurfaceMesh& all, const SurfaceMesh& shell) {
  const auto shift = static_cast<Index>(all.points.size());
  all.points.insert(all.points.end(), shell.points.begin(), shell.points.end());
  for (const TriangleIds& f : shell.triangles) all.triangles.push_back({f[0] + shift, f[1] + shift, f[2] + shift});
  all.tags.insert(all.tags.end(), shell.tags.begin(), shell.tags.end());
  for (const auto& [tag, name] : shell.tag_names) all.tag_names[tag] = name;
}

}  // namespace

double shape_start_spacing(const ShapeSpec& shape) {
  double cap = 0.0;
  switch (shape.kind) {
    case ShapeKind::Box: {
      const Vec3 size = shape.max - shape.min;
      cap = std::max({size.x, size.y, size.z});
      break;
    }
    case ShapeKind::Sphere:
      cap = 1.0515 * shape.radius / 4.0;  // n = 4 per icosahedron edge (shapes.hpp)
      break;
    case ShapeKind::Cylinder:
      cap = 2.0 * kPi * shape.radius / 16.0;  // 16 points per rim
      break;
  }
  return shape.spacing > 0.0 ? std::min(shape.spacing, cap) : cap;
}

SurfaceMesh mesh_shape_sized(const ShapeSpec& shape, const SurfaceSpacing& spacing, const RemeshOptions& options,
                             Index shape_index, RemeshReport& report, double& max_distance_to_surface) {
  if (!spacing && !(shape.spacing > 0.0))
    throw InputError(detail::at_element(shape_index),
                     fmt::format("shape {}: no spacing (neither a sizing field nor the shape's own)", shape_index));
  // The start mesh validates the spec (InputError with the shape's index).
  const SurfaceMesh start = mesh_shape(shape, shape_start_spacing(shape), shape_index);
  const detail::ShapeGeometry geometry(shape);
  std::vector<int> piece(start.triangles.size());
  for (Index f = 0; f < start.triangles.size(); ++f) {
    const auto [a, b, c] = start.corners(f);
    piece[f] = geometry.piece_of(a, b, c);
  }
  RemeshOptions exact_options = options;
  exact_options.exact.onto_surface = [&](Index facet, const Vec3& q) { return geometry.onto_piece(piece[facet], q); };
  exact_options.exact.onto_feature = [&](Index facet_a, Index facet_b, const Vec3& q) {
    return geometry.onto_curve(piece[facet_a], piece[facet_b], q);
  };
  const double bound = shape.spacing > 0.0 ? shape.spacing : HUGE_VAL;
  const SurfaceSpacing bounded = [&](const Vec3& p) { return spacing ? std::min(spacing(p), bound) : bound; };
  SurfaceMesh out = remesh_surface(start, bounded, exact_options, std::nullopt, report);
  max_distance_to_surface = 0.0;
  for (const Vec3& p : out.points)
    max_distance_to_surface = std::max(max_distance_to_surface, geometry.distance_to_surface(p));
  return out;
}

SurfaceMesh mesh_shapes_sized(const std::vector<ShapeSpec>& shapes, const SurfaceSpacing& spacing,
                              const RemeshOptions& options, ShapeMeshReport& report) {
  const auto start = std::chrono::steady_clock::now();
  report = ShapeMeshReport{};
  report.shapes = shapes.size();
  SurfaceMesh all;
  double edges = 0.0, within = 0.0;
  for (Index i = 0; i < shapes.size(); ++i) {
    RemeshReport r;
    double distance = 0.0;
    const SurfaceMesh shell = mesh_shape_sized(shapes[i], spacing, options, i, r, distance);
    append_shell(all, shell);
    report.facets_start += r.facets_in;
    report.feature_edges += r.feature_edges;
    report.feature_corners += r.feature_corners;
    report.min_angle_deg = std::min(report.min_angle_deg, r.min_angle_deg);
    report.facets_below_25_deg += r.facets_below_25_deg;
    const double shell_edges = 1.5 * static_cast<double>(r.facets_out);  // closed: 3 F / 2
    edges += shell_edges;
    within += r.edges_within_1_5 * shell_edges;
    report.max_distance_to_surface = std::max(report.max_distance_to_surface, distance);
    report.max_distance_to_surface_rel =
        std::max(report.max_distance_to_surface_rel, distance / detail::ShapeGeometry(shapes[i]).size());
    report.operations += r.splits + r.collapses + r.flips + r.moves;
    report.rejected_operations += r.rejected_splits + r.rejected_collapses + r.rejected_flips + r.rejected_moves;
    report.per_shape.push_back(r);
  }
  report.facets = all.triangles.size();
  report.points = all.points.size();
  report.edges_within_1_5 = edges > 0.0 ? within / edges : 0.0;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return all;
}

}  // namespace tetfront
