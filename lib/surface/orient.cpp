#include "surface/orient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include <fmt/format.h>

#include "core/error.hpp"
#include "geom/predicates.hpp"
#include "mesh/adjacency.hpp"
#include "surface/detail/format.hpp"

namespace tetfront {

namespace {

// Position of edge (a, b) as a directed edge of f: +1 when f runs a -> b, -1 when b -> a.
int edge_direction(const TriangleIds& f, Index a, Index b) {
  for (int i = 0; i < 3; ++i) {
    if (f[i] == a && f[(i + 1) % 3] == b) return 1;
    if (f[i] == b && f[(i + 1) % 3] == a) return -1;
  }
  return 0;
}

// The other facet of edge k (closed manifold: exactly two).
Index other_facet(const EdgeTriangles& et, std::size_t k, Index t) {
  const Index a = et.triangles[et.offsets[k]], b = et.triangles[et.offsets[k] + 1];
  return a == t ? b : a;
}

std::size_t find_edge(const EdgeTriangles& et, Index a, Index b) {
  const EdgeKey key = edge_key(a, b);
  return static_cast<std::size_t>(std::lower_bound(et.edges.begin(), et.edges.end(), key) - et.edges.begin());
}

// Signed volume of the facets, and a bound on its rounding error.
std::pair<double, double> shell_volume(const SurfaceMesh& m, const std::vector<Index>& facets) {
  Box3 box;
  for (Index t : facets)
    for (Index v : m.triangles[t]) box.add(m.points[v]);
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  double six = 0.0, magnitude = 0.0;
  for (Index t : facets) {
    const TriangleIds& f = m.triangles[t];
    const Vec3 a = m.points[f[0]] - centre, b = m.points[f[1]] - centre, c = m.points[f[2]] - centre;
    six += dot(a, cross(b, c));
    magnitude += norm(a) * norm(b) * norm(c);
  }
  // Each term carries a relative error of a few ulps of |a||b||c| (centring included); the
  // recursive sum adds at most n ulps of the running magnitude.
  const double eps = std::numeric_limits<double>::epsilon();
  const double bound = 8.0 * eps * (static_cast<double>(facets.size()) + 8.0) * magnitude;
  return {six / 6.0, bound / 6.0};
}

// Closed point-in-triangle test for a point known to be in the triangle's plane.
bool coplanar_point_in_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  for (int axis = 0; axis < 3; ++axis) {
    const int s1 = sign_of(orient2d_projected(a, b, p, axis));
    const int s2 = sign_of(orient2d_projected(b, c, p, axis));
    const int s3 = sign_of(orient2d_projected(c, a, p, axis));
    if ((s1 < 0 || s2 < 0 || s3 < 0) && (s1 > 0 || s2 > 0 || s3 > 0)) return false;
  }
  return true;
}

}  // namespace

const char* to_string(ShellKind kind) { return kind == ShellKind::Outer ? "outer" : "inner"; }

bool point_inside_shell(const SurfaceMesh& mesh, const std::vector<Index>& shell_facets, const Vec3& p) {
  Box3 box;
  for (Index t : shell_facets)
    for (Index v : mesh.triangles[t]) box.add(mesh.points[v]);
  if (p.x < box.lo.x || p.x > box.hi.x || p.y < box.lo.y || p.y > box.hi.y || p.z < box.lo.z || p.z > box.hi.z)
    return false;
  // Fixed, "generic" directions: none is parallel to a coordinate plane, so the axis-aligned
  // faces common in inputs are never grazed.
  static constexpr double kDirections[][3] = {
      {1.0, 0.5377, 0.2971},  {-0.3119, 1.0, 0.6703}, {0.4441, -0.7219, 1.0}, {-1.0, -0.2357, 0.8123},
      {0.6131, 0.9377, -1.0}, {-0.7771, 0.3307, -1.0}, {1.0, -0.9127, -0.4463}, {-0.1913, -1.0, -0.5521}};
  const double reach = 4.0 * (box.diagonal() + distance(p, box.lo)) + 1.0;
  for (const auto& d : kDirections) {
    Vec3 q = p + reach * Vec3{d[0], d[1], d[2]};
    bool degenerate = false;
    int crossings = 0;
    for (Index t : shell_facets) {
      const auto [a, b, c] = mesh.corners(t);
      const Orientation sp = orient3d(a, b, c, p);
      if (sp == Orientation::Zero) {
        if (coplanar_point_in_triangle(p, a, b, c))
          throw InputError(detail::at_element(t),
                           fmt::format("point {} of one shell lies on {} of another: shells must not touch",
                                       detail::format_point(p), detail::format_facet(mesh, t)));
        continue;  // the segment meets the plane only at p, outside the facet
      }
      const Orientation sq = orient3d(a, b, c, q);
      if (sq == sp || sq == Orientation::Zero) continue;  // q is outside the box: never on a facet
      const int e1 = sign_of(orient3d(p, q, a, b));
      const int e2 = sign_of(orient3d(p, q, b, c));
      const int e3 = sign_of(orient3d(p, q, c, a));
      if ((e1 > 0 || e2 > 0 || e3 > 0) && (e1 < 0 || e2 < 0 || e3 < 0)) continue;  // misses
      if (e1 == 0 || e2 == 0 || e3 == 0) {
        degenerate = true;  // through an edge or a vertex: parity undefined for this ray
        break;
      }
      ++crossings;
    }
    if (!degenerate) return crossings % 2 == 1;
  }
  throw InternalError(fmt::format("point_inside_shell: every ray from {} meets an edge or a vertex",
                                  detail::format_point(p)));
}

OrderedSurface order_surface(const SurfaceMesh& welded) {
  OrderedSurface out;
  out.mesh = welded;
  SurfaceMesh& m = out.mesh;
  const std::size_t nt = m.triangles.size();
  const EdgeTriangles et = build_edge_triangles(m);
  for (std::size_t k = 0; k < et.edge_count(); ++k)
    if (et.degree(k) != 2) {
      const EdgeKey e = et.edges[k];
      throw InputError(detail::at_element(et.triangles[et.offsets[k]]),
                       fmt::format("edge {}-{} from {} to {} has {} facets; ordering needs a closed 2-manifold "
                                   "surface",
                                   e[0], e[1], detail::format_point(m.points[e[0]]),
                                   detail::format_point(m.points[e[1]]), et.degree(k)),
                       "run check_surface first for the full diagnosis");
    }

  // Steps 1-2: components and consistent orientation, breadth-first from the lowest free id.
  out.shell_of_facet.assign(nt, kNoIndex);
  std::vector<std::vector<Index>> shell_facets;
  std::vector<char> flip(nt, 0);
  for (Index seed = 0; seed < nt; ++seed) {
    if (out.shell_of_facet[seed] != kNoIndex) continue;
    const Index shell = static_cast<Index>(shell_facets.size());
    shell_facets.emplace_back();
    std::queue<Index> queue;
    out.shell_of_facet[seed] = shell;
    queue.push(seed);
    while (!queue.empty()) {
      const Index t = queue.front();
      queue.pop();
      shell_facets[shell].push_back(t);
      const TriangleIds& f = m.triangles[t];
      for (int i = 0; i < 3; ++i) {
        // Directed edge of t in its decided orientation.
        Index a = f[i], b = f[(i + 1) % 3];
        if (flip[t]) std::swap(a, b);
        const Index g = other_facet(et, find_edge(et, a, b), t);
        // g must run b -> a once its own flip is applied.
        const bool g_needs_flip = edge_direction(m.triangles[g], a, b) == 1;
        if (out.shell_of_facet[g] == kNoIndex) {
          out.shell_of_facet[g] = shell;
          flip[g] = g_needs_flip;
          queue.push(g);
        } else if (static_cast<bool>(flip[g]) != g_needs_flip) {
          throw InputError(detail::at_element(g),
                           fmt::format("the shell of facet {} is not orientable: {} cannot be oriented "
                                       "consistently with facet {}",
                                       seed, detail::format_facet(m, g), t));
        }
      }
    }
    std::sort(shell_facets[shell].begin(), shell_facets[shell].end());
  }
  for (Index t = 0; t < nt; ++t)
    if (flip[t]) std::swap(m.triangles[t][1], m.triangles[t][2]);

  // Per-shell counts, genus, volume in the BFS orientation.
  const std::size_t ns = shell_facets.size();
  out.shells.resize(ns);
  std::vector<Index> test_point(ns, kNoPoint);
  {
    std::vector<Index> shell_of_point(m.points.size(), kNoIndex);
    for (Index s = 0; s < ns; ++s) {
      ShellInfo& info = out.shells[s];
      info.first_facet = shell_facets[s].front();
      info.facet_count = shell_facets[s].size();
      info.edge_count = 3 * info.facet_count / 2;
      for (Index t : shell_facets[s])
        for (Index v : m.triangles[t]) {
          if (shell_of_point[v] != s) {
            shell_of_point[v] = s;
            ++info.point_count;
          }
          test_point[s] = std::min(test_point[s], v);
        }
      const long euler = static_cast<long>(info.point_count) - static_cast<long>(info.edge_count) +
                         static_cast<long>(info.facet_count);
      info.genus = static_cast<int>((2 - euler) / 2);
    }
  }

  // Step 3: nesting.
  std::vector<std::vector<char>> inside(ns, std::vector<char>(ns, 0));  // inside[a][b]: a in b
  for (Index a = 0; a < ns; ++a)
    for (Index b = 0; b < ns; ++b)
      if (a != b) inside[a][b] = point_inside_shell(m, shell_facets[b], m.points[test_point[a]]);
  for (Index a = 0; a < ns; ++a) {
    ShellInfo& info = out.shells[a];
    for (Index b = 0; b < ns; ++b)
      if (inside[a][b]) ++info.nesting_depth;
    info.kind = info.nesting_depth % 2 == 0 ? ShellKind::Outer : ShellKind::Inner;
  }
  for (Index a = 0; a < ns; ++a)
    for (Index b = 0; b < ns; ++b)
      if (inside[a][b] && out.shells[b].nesting_depth == out.shells[a].nesting_depth - 1)
        out.shells[a].enclosing_shell = b;

  // Step 4: orientation of each shell from its kind.
  for (Index s = 0; s < ns; ++s) {
    ShellInfo& info = out.shells[s];
    auto [volume, bound] = shell_volume(m, shell_facets[s]);
    if (std::fabs(volume) <= bound)
      throw InputError(detail::at_element(info.first_facet),
                       fmt::format("the shell of facet {} encloses no volume ({:.3g}, within rounding {:.3g})",
                                   info.first_facet, volume, bound));
    const bool want_positive = info.kind == ShellKind::Outer;
    if ((volume > 0.0) != want_positive) {
      for (Index t : shell_facets[s]) {
        std::swap(m.triangles[t][1], m.triangles[t][2]);
        flip[t] = !flip[t];
      }
      volume = -volume;
    }
    info.signed_volume = volume;
  }
  for (Index t = 0; t < nt; ++t)
    if (flip[t]) ++out.facets_flipped;
  return out;
}

double enclosed_volume(const OrderedSurface& ordered) {
  double v = 0.0;
  for (const ShellInfo& s : ordered.shells) v += s.signed_volume;
  return v;
}

}  // namespace tetfront
