// mesh_shape_sized / mesh_shapes_sized: box, sphere and cylinder remeshed at a uniform and at a
// graded spacing (a point source 4x finer on one side) with the exact-geometry hook.
//
// What must hold, measured here independently of the mesher's own figures:
//   - closed, manifold, outward (check_surface, order_surface flips nothing, one shell, genus 0);
//   - every node on the exact surface to 1e-9 of the shape's size (closed-form tests below);
//   - features sharp and exact: every facet inside one smooth piece (box face / cap / side), the
//     box's 8 corners present bit for bit, rim nodes on the exact circle;
//   - volume within the discretization bound derived below;
//   - min angle >= 25 deg, >= 95 % of edges within [s/1.5, 1.5 s];
//   - same input twice -> identical output.
//
// Volume bounds. Let P be the output polyhedron, K the shape; every vertex of P is on the boundary
// of K and K is convex, so P is inside K (to rounding): V(K) - V(P) >= 0. For an upper bound take a
// point x = sum l_i v_i of a facet with corners v_i (l_i >= 0, sum 1) and a linear map A (identity
// for the sphere, the projection orthogonal to the axis for the cylinder, with the centre / axis
// at the origin). Then |A x|^2 = sum l_i |A v_i|^2 - 1/2 sum_ij l_i l_j |A (v_i - v_j)|^2, and with
// |A v_i| = R and edges <= L:  R^2 - |A x|^2 <= 1/2 L^2 (1 - sum l_i^2) <= L^2 / 3.
//   sphere:   V(K) - V(P) = int over directions (R^3 - rho^3) / 3 <= 4 pi / 3 (R^3 - d^3),
//             d = sqrt(R^2 - L^2 / 3)           (relative: ~ L^2 / (2 R^2));
//   cylinder: V(K) - V(P) = int over angle and height (r^2 - rho^2) / 2 <= pi H L^2 / 3
//             (the caps are exact planes)       (relative: ~ L^2 / (3 r^2));
//   box:      every facet in its face plane: V(P) = V(K) to rounding.
// (rho: where the ray from the centre / axis leaves P; P is star-shaped about it for meshes this
// fine.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "remesh_support.hpp"
#include "shape_specs.hpp"
#include "surface/shapes_sized.hpp"

using namespace tetfront;
using namespace tetfront::remesh_test;
using namespace tetfront::shape_test;

namespace {

double shape_size(const ShapeSpec& s) {
  switch (s.kind) {
    case ShapeKind::Box:
      return norm(s.max - s.min);
    case ShapeKind::Sphere:
      return 2 * s.radius;
    case ShapeKind::Cylinder:
      return std::max(norm(s.axis), 2 * s.radius);
  }
  return 1.0;
}

// The piece of the exact surface holding p (to tol), or -1: box faces 0..5 (2 axis + side),
// sphere 0, cylinder 0 bottom, 1 top, 2 side. A point on an edge / rim is reported with every
// piece holding it as a bit set.
unsigned pieces_holding(const ShapeSpec& s, const Vec3& p, double tol) {
  unsigned bits = 0;
  switch (s.kind) {
    case ShapeKind::Sphere:
      if (std::abs(norm(p - s.center) - s.radius) <= tol) bits = 1;
      break;
    case ShapeKind::Box:
      for (int a = 0; a < 3; ++a)
        if (p[a] < s.min[a] - tol || p[a] > s.max[a] + tol) return 0;
      for (int a = 0; a < 3; ++a) {
        if (std::abs(p[a] - s.min[a]) <= tol) bits |= 1u << (2 * a);
        if (std::abs(p[a] - s.max[a]) <= tol) bits |= 1u << (2 * a + 1);
      }
      break;
    case ShapeKind::Cylinder: {
      const double height = norm(s.axis);
      const Vec3 w = s.axis / height;
      const double t = dot(p - s.base, w);
      const double rho = norm((p - s.base) - t * w);
      if (t < -tol || t > height + tol || rho > s.radius + tol) return 0;
      if (std::abs(t) <= tol) bits |= 1;
      if (std::abs(t - height) <= tol) bits |= 2;
      if (std::abs(rho - s.radius) <= tol) bits |= 4;
      break;
    }
  }
  return bits;
}

double longest_edge(const SurfaceMesh& m) {
  const EdgeTriangles et = build_edge_triangles(m);
  double longest = 0.0;
  for (const EdgeKey& e : et.edges) longest = std::max(longest, distance(m.points[e[0]], m.points[e[1]]));
  return longest;
}

struct Run {
  SurfaceMesh mesh;
  ShapeFigures figures;
};

Run run(const ShapeSpec& shape, const SurfaceSpacing& spacing) {
  Run r;
  r.mesh = mesh_shape_sized(shape, spacing, ShapeMeshOptions{}, 0, r.figures);
  return r;
}

void check_shape(const ShapeSpec& shape, const SurfaceSpacing& spacing, bool uniform) {
  const Run r = run(shape, spacing);
  const RemeshReport& report = r.figures.remesh;
  const SurfaceMesh& m = r.mesh;
  const double tol = 1e-9 * shape_size(shape);
  INFO("kind " << static_cast<int>(shape.kind) << ": facets " << m.size() << " (from " << report.facets_in
               << "), min angle " << report.min_angle_deg << ", within 1.5 " << r.figures.edges_within_1_5
               << ", distance " << r.figures.max_distance_to_surface << ", seconds " << report.seconds);

  const OrderedSurface ordered = require_valid(m);
  REQUIRE(ordered.shells.size() == 1);
  CHECK(ordered.facets_flipped == 0);
  CHECK(ordered.shells[0].genus == 0);

  // Nodes on the exact surface; every facet inside one piece (no facet cuts an edge or a rim).
  std::vector<unsigned> held(m.points.size());
  for (Index v = 0; v < m.points.size(); ++v) {
    held[v] = pieces_holding(shape, m.points[v], tol);
    REQUIRE(held[v] != 0);
  }
  for (Index t = 0; t < m.size(); ++t) {
    const TriangleIds& f = m.triangles[t];
    REQUIRE((held[f[0]] & held[f[1]] & held[f[2]]) != 0);
  }
  CHECK(r.figures.max_distance_to_surface <= tol);

  const Measures q = measure(m, [&](const Vec3& p) { return std::min(spacing(p), shape.spacing > 0 ? shape.spacing : HUGE_VAL); });
  INFO("measured: min angle " << q.min_angle_deg << ", within 1.5 " << q.within_1_5);
  CHECK(q.min_angle_deg >= 25.0);
  CHECK(q.within_1_5 >= 0.95);
  CHECK(report.min_angle_deg == Approx(q.min_angle_deg).margin(1e-9));
  CHECK(r.figures.edges_within_1_5 == Approx(q.within_1_5).margin(1e-12));
  CHECK(r.figures.mean_edge_ratio == Approx(q.mean_ratio).epsilon(1e-12));
  // At a uniform spacing the mean length stays near s (shapes_sized.hpp: 1.01-1.09 measured on
  // its shapes, 1.2 for this sphere, whose start icosphere has n = round(8.4) = 8 per edge).
  if (uniform) {
    CHECK(q.mean_ratio >= 0.85);
    CHECK(q.mean_ratio <= 1.25);
  }

  const double volume = enclosed_volume(m);
  const double L = longest_edge(m);
  switch (shape.kind) {
    case ShapeKind::Box: {
      const Vec3 d = shape.max - shape.min;
      CHECK(volume == Approx(d.x * d.y * d.z).epsilon(1e-10));
      for (int k = 0; k < 8; ++k) {
        const Vec3 corner{(k & 1) ? shape.max.x : shape.min.x, (k & 2) ? shape.max.y : shape.min.y,
                          (k & 4) ? shape.max.z : shape.min.z};
        CHECK(std::count(m.points.begin(), m.points.end(), corner) == 1);
      }
      break;
    }
    case ShapeKind::Sphere: {
      const double R = shape.radius, exact = 4.0 / 3.0 * kPi * R * R * R;
      const double d = std::sqrt(R * R - L * L / 3.0);
      const double bound = 4.0 / 3.0 * kPi * (R * R * R - d * d * d);
      INFO("sphere volume deficit " << exact - volume << " bound " << bound << " (L " << L << ")");
      CHECK(exact - volume >= -1e-12 * exact);
      CHECK(exact - volume <= bound);
      break;
    }
    case ShapeKind::Cylinder: {
      const double H = norm(shape.axis), r0 = shape.radius, exact = kPi * r0 * r0 * H;
      const double bound = kPi * H * L * L / 3.0;
      INFO("cylinder volume deficit " << exact - volume << " bound " << bound << " (L " << L << ")");
      CHECK(exact - volume >= -1e-12 * exact);
      CHECK(exact - volume <= bound);
      // Rims: the nodes on a cap and on the side, as many as the rim's length asks for at least.
      std::size_t rim_nodes = 0;
      for (const unsigned bits : held)
        if ((bits & 4) && (bits & 3)) ++rim_nodes;
      double rim_spacing = 0.0;
      for (int k = 0; k < 64; ++k) {  // the largest target along the two rims
        const double angle = 2 * kPi * k / 64;
        const Vec3 w = normalized(shape.axis);
        const Vec3 u = normalized(cross(w, std::abs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
        const Vec3 radial = r0 * (std::cos(angle) * u + std::sin(angle) * cross(w, u));
        rim_spacing = std::max({rim_spacing, spacing(shape.base + radial), spacing(shape.base + shape.axis + radial)});
      }
      INFO("rim nodes " << rim_nodes);
      CHECK(static_cast<double>(rim_nodes) >= 2.0 * (2 * kPi * r0 / (1.5 * rim_spacing)));
      break;
    }
  }
}

// A point source at c, 4x finer there than the coarse spacing, growing linearly away from it.
SurfaceSpacing point_source(Vec3 c, double fine, double coarse, double growth) {
  return [=](const Vec3& p) { return std::min(coarse, fine + growth * distance(p, c)); };
}

double mean_edge_near(const SurfaceMesh& m, const Vec3& c, double within, bool near) {
  const EdgeTriangles et = build_edge_triangles(m);
  double sum = 0.0;
  std::size_t n = 0;
  for (const EdgeKey& e : et.edges) {
    const Vec3 a = m.points[e[0]], b = m.points[e[1]];
    if ((distance(0.5 * (a + b), c) < within) != near) continue;
    sum += distance(a, b);
    ++n;
  }
  REQUIRE(n > 0);
  return sum / static_cast<double>(n);
}

const ShapeSpec kBox = box({-1.0, -0.5, 0.0}, {1.0, 0.5, 0.6});
const ShapeSpec kSphere = sphere({0.2, -0.1, 0.3}, 0.8);
const ShapeSpec kCylinder = cylinder({0.1, 0.0, -0.2}, {0.3, -0.2, 1.2}, 0.45);

}  // namespace

TEST_CASE("mesh_shape_sized: box, sphere, cylinder at a uniform spacing", "[surface][shapes]") {
  const SurfaceSpacing uniform = [](const Vec3&) { return 0.1; };
  SECTION("box") { check_shape(kBox, uniform, true); }
  SECTION("sphere") { check_shape(kSphere, uniform, true); }
  SECTION("cylinder") { check_shape(kCylinder, uniform, true); }
}

TEST_CASE("mesh_shape_sized: a point source 4x finer on one side is followed", "[surface][shapes]") {
  struct Case {
    ShapeSpec shape;
    Vec3 source;
  };
  const Case cases[] = {{kBox, {1.1, 0.5, 0.6}}, {kSphere, {1.1, -0.1, 0.3}}, {kCylinder, {0.4, -0.2, 1.1}}};
  for (const Case& c : cases) {
    const SurfaceSpacing graded = point_source(c.source, 0.04, 0.16, 0.25);
    check_shape(c.shape, graded, false);
    const Run r = run(c.shape, graded);
    const double near = mean_edge_near(r.mesh, c.source, 0.3, true), far = mean_edge_near(r.mesh, c.source, 0.8, false);
    INFO("mean edge within 0.3 of the source " << near << ", beyond 0.8 " << far);
    // The targets there: 0.04 + 0.25 d, d in [0.1, 0.3] (0.065-0.115), and 0.16 beyond d = 0.48.
    CHECK(near < 0.7 * far);
    CHECK(far > 0.12);
  }
}

TEST_CASE("mesh_shape_sized: the shape's own spacing bounds the field", "[surface][shapes]") {
  ShapeSpec sphere = kSphere;
  sphere.spacing = 0.08;
  const SurfaceSpacing coarse = [](const Vec3&) { return 0.3; };
  check_shape(sphere, coarse, true);
  const Run r = run(sphere, coarse);
  CHECK(mean_edge_length(r.mesh) < 0.08 * 1.25);
  CHECK(mean_edge_length(r.mesh) > 0.08 / 1.25);
  // Without a field the shape's own spacing is used everywhere; without either, an input error.
  const Run alone = run(sphere, nullptr);
  CHECK(alone.mesh.points == r.mesh.points);
  sphere.spacing = 0.0;
  ShapeFigures figures;
  CHECK_THROWS_AS(mesh_shape_sized(sphere, nullptr, ShapeMeshOptions{}, 0, figures), InputError);
  ShapeMeshOptions too_long;
  too_long.target_scale = 2.0;
  CHECK_THROWS_AS(mesh_shape_sized(sphere, coarse, too_long, 0, figures), InputError);
}

TEST_CASE("mesh_shape_sized: same input twice, same mesh", "[surface][shapes]") {
  const SurfaceSpacing graded = point_source({0.4, -0.2, 1.1}, 0.04, 0.16, 0.25);
  const Run a = run(kCylinder, graded), b = run(kCylinder, graded);
  CHECK(a.mesh.points == b.mesh.points);
  CHECK(a.mesh.triangles == b.mesh.triangles);
  CHECK(a.mesh.tags == b.mesh.tags);
}

TEST_CASE("mesh_shapes_sized: a box with a sphere and a cylinder inside gives two cavities", "[surface][shapes]") {
  ShapeSpec walls = box({-1, -1, -1}, {1, 1, 1});
  walls.name = "walls";
  ShapeSpec ball = sphere({-0.45, 0, 0}, 0.35, 2);
  ball.spacing = 0.06;
  ShapeSpec post = cylinder({0.45, 0, -0.5}, {0, 0, 1}, 0.3, 2);
  post.name = "obstacle";
  ShapeMeshReport report;
  const SurfaceMesh all = mesh_shapes_sized({walls, ball, post}, [](const Vec3&) { return 0.12; }, ShapeMeshOptions{}, report);
  INFO("facets " << report.facets << " min angle " << report.min_angle_deg << " within " << report.edges_within_1_5
                 << " distance " << report.max_distance_to_surface);
  CHECK(report.shapes == 3);
  CHECK(report.facets == all.size());
  CHECK(report.per_shape.size() == 3);
  CHECK(report.min_angle_deg >= 25.0);
  CHECK(report.edges_within_1_5 >= 0.95);
  CHECK(report.max_distance_to_surface_rel <= 1e-9);
  CHECK(all.tag_names.at(1) == "walls");
  CHECK(all.tag_names.at(2) == "obstacle");
  check_surface(all);
  const OrderedSurface ordered = order_surface(all);
  REQUIRE(ordered.shells.size() == 3);
  std::size_t inner = 0;
  for (const auto& shell : ordered.shells) inner += shell.kind == ShellKind::Inner ? 1 : 0;
  CHECK(inner == 2);
  const double cavities = 4.0 / 3.0 * kPi * std::pow(0.35, 3) + kPi * 0.09 * 1.0;
  // The shells' discretization can only shrink the cavities (bounds above): the volume is at
  // least the exact one, and above it by at most the two deficit bounds.
  const double exact = 8.0 - cavities;
  const double volume = enclosed_volume(ordered);
  INFO("volume " << volume << " exact " << exact);
  CHECK(volume >= exact - 1e-12);
  CHECK(volume <= exact + 0.02 * cavities);
}

TEST_CASE("remesh_surface: the exact hook places nodes and names the pieces", "[surface][remesh][shapes]") {
  // Sphere: the facet given is one of the input's; every node ends on the unit sphere.
  const SurfaceMesh sphere = icosphere_320();
  std::size_t surface_calls = 0, bad_facets = 0;
  RemeshOptions o;
  o.exact.onto_surface = [&](Index facet, const Vec3& q) {
    ++surface_calls;
    if (facet >= sphere.size()) ++bad_facets;
    return normalized(q);
  };
  RemeshReport report;
  const SurfaceMesh out = remesh_surface(sphere, [](const Vec3&) { return 0.12; }, o, std::nullopt, report);
  CHECK(surface_calls > 0);
  CHECK(bad_facets == 0);
  double error = 0.0;
  for (const Vec3& p : out.points) error = std::max(error, std::abs(norm(p) - 1.0));
  CHECK(error <= 1e-14);
  // Without the hook the nodes are on the PN patches, off the sphere by far more than rounding.
  const SurfaceMesh pn = remesh_surface(sphere, [](const Vec3&) { return 0.12; }, RemeshOptions{}, std::nullopt, report);
  double pn_error = 0.0;
  for (const Vec3& p : pn.points) pn_error = std::max(pn_error, std::abs(norm(p) - 1.0));
  CHECK(pn_error > 1e-6);

  // Box: a feature node is placed by onto_feature with the two facets of a crease edge, which
  // lie in two different face planes; a node of a face by onto_surface only.
  const SurfaceMesh box = skinny_box(false);
  std::size_t feature_calls = 0, same_plane = 0;
  RemeshOptions b;
  b.exact.onto_feature = [&](Index fa, Index fb, const Vec3& q) {
    ++feature_calls;
    const auto ca = box.corners(fa), cb = box.corners(fb);
    const Vec3 na = normalized(cross(ca[1] - ca[0], ca[2] - ca[0])), nb = normalized(cross(cb[1] - cb[0], cb[2] - cb[0]));
    if (dot(na, nb) > 0.5) ++same_plane;
    // The box edge's line: the two coordinates both facets' planes fix.
    Vec3 p = q;
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(na[axis]) > 0.5 || std::abs(nb[axis]) > 0.5) p[axis] = (std::abs(na[axis]) > 0.5 ? ca : cb)[0][axis];
    return p;
  };
  const SurfaceMesh boxed = remesh_surface(box, [](const Vec3&) { return 0.2; }, b, std::nullopt, report);
  CHECK(feature_calls > 0);
  CHECK(same_plane == 0);
  require_valid(boxed);
  CHECK(enclosed_volume(boxed) == Approx(1.5).epsilon(1e-12));
}
