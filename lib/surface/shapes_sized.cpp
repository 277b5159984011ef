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

SurfaceMesh mesh_shape_sized(const ShapeSpec& shape, const SurfaceSpacing& spacing, const ShapeMeshOptions& options,
                             Index shape_index, ShapeFigures& figures) {
  const auto fail = [&](const std::string& what) {
    throw InputError(detail::at_element(shape_index), fmt::format("shape {}: {}", shape_index, what));
  };
  if (!spacing && !(shape.spacing > 0.0)) fail("no spacing (neither a sizing field nor the shape's own)");
  if (!(options.target_scale >= 1.0 && options.target_scale <= 1.5))
    fail(fmt::format("target_scale {} is outside [1, 1.5]", options.target_scale));
  const double bound = shape.spacing > 0.0 ? shape.spacing : HUGE_VAL;
  const SurfaceSpacing target = [&](const Vec3& p) { return spacing ? std::min(spacing(p), bound) : bound; };
  // The start mesh validates the spec (InputError with the shape's index). Coarser than the
  // largest target on the shape would only be split again: start there when it is finer.
  SurfaceMesh start = mesh_shape(shape, shape_start_spacing(shape), shape_index);
  double largest = 0.0;
  for (const Vec3& p : start.points) largest = std::max(largest, target(p));
  if (std::isfinite(largest) && largest > 0.0 && largest < shape_start_spacing(shape))
    start = mesh_shape(shape, largest, shape_index);
  const detail::ShapeGeometry geometry(shape);
  std::vector<int> piece(start.triangles.size());
  for (Index f = 0; f < start.triangles.size(); ++f) {
    const auto [a, b, c] = start.corners(f);
    piece[f] = geometry.piece_of(a, b, c);
  }
  RemeshOptions remesh = options.remesh;
  remesh.exact.onto_surface = [&](Index facet, const Vec3& q) { return geometry.onto_piece(piece[facet], q); };
  remesh.exact.onto_feature = [&](Index facet_a, Index facet_b, const Vec3& q) {
    return geometry.onto_curve(piece[facet_a], piece[facet_b], q);
  };
  const double scale = options.target_scale;
  const SurfaceSpacing scaled = [&](const Vec3& p) { return scale * target(p); };
  figures = ShapeFigures{};
  SurfaceMesh out = remesh_surface(start, scaled, remesh, std::nullopt, figures.remesh);

  // Each edge once: closed and oriented, so (a, b) runs a -> b in exactly one of its facets.
  std::size_t within = 0;
  double ratio_sum = 0.0;
  for (const TriangleIds& f : out.triangles)
    for (int i = 0; i < 3; ++i) {
      const Index a = f[i], b = f[(i + 1) % 3];
      if (a > b) continue;
      const Vec3 pa = out.points[a], pb = out.points[b];
      const double ratio = distance(pa, pb) / target(0.5 * (pa + pb));
      ++figures.edges;
      ratio_sum += ratio;
      if (ratio >= 1.0 / 1.5 && ratio <= 1.5) ++within;
    }
  if (figures.edges) {
    figures.edges_within_1_5 = static_cast<double>(within) / static_cast<double>(figures.edges);
    figures.mean_edge_ratio = ratio_sum / static_cast<double>(figures.edges);
  }
  for (const Vec3& p : out.points)
    figures.max_distance_to_surface = std::max(figures.max_distance_to_surface, geometry.distance_to_surface(p));
  return out;
}

SurfaceMesh mesh_shapes_sized(const std::vector<ShapeSpec>& shapes, const SurfaceSpacing& spacing,
                              const ShapeMeshOptions& options, ShapeMeshReport& report) {
  const auto start = std::chrono::steady_clock::now();
  report = ShapeMeshReport{};
  report.shapes = shapes.size();
  SurfaceMesh all;
  std::size_t edges = 0;
  double within = 0.0, ratio_sum = 0.0;
  for (Index i = 0; i < shapes.size(); ++i) {
    ShapeFigures f;
    const SurfaceMesh shell = mesh_shape_sized(shapes[i], spacing, options, i, f);
    append_shell(all, shell);
    const RemeshReport& r = f.remesh;
    report.facets_start += r.facets_in;
    report.feature_edges += r.feature_edges;
    report.feature_corners += r.feature_corners;
    report.min_angle_deg = std::min(report.min_angle_deg, r.min_angle_deg);
    report.facets_below_25_deg += r.facets_below_25_deg;
    edges += f.edges;
    within += f.edges_within_1_5 * static_cast<double>(f.edges);
    ratio_sum += f.mean_edge_ratio * static_cast<double>(f.edges);
    report.max_distance_to_surface = std::max(report.max_distance_to_surface, f.max_distance_to_surface);
    report.max_distance_to_surface_rel = std::max(report.max_distance_to_surface_rel,
                                                  f.max_distance_to_surface / detail::ShapeGeometry(shapes[i]).size());
    report.operations += r.splits + r.collapses + r.flips + r.moves;
    report.rejected_operations += r.rejected_splits + r.rejected_collapses + r.rejected_flips + r.rejected_moves;
    report.per_shape.push_back(f);
  }
  report.facets = all.triangles.size();
  report.points = all.points.size();
  if (edges) {
    report.edges_within_1_5 = within / static_cast<double>(edges);
    report.mean_edge_ratio = ratio_sum / static_cast<double>(edges);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return all;
}

}  // namespace tetfront
