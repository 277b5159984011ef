#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "geom/predicates.hpp"
#include "seed/column_inside.hpp"
#include "test_surfaces.hpp"

using namespace tetfront;

namespace {

// The independent check: an exact ray cast in +x (not +z), with its own facet buckets over
// (y, z) and its own tie rule (the ray origin moved to (y + e^2, z + e)). Shares only the
// exact predicates with the code under test.
class XRayOracle {
 public:
  explicit XRayOracle(const SurfaceMesh& s) : s_(s) {
    for (const Vec3& p : s.points) box_.add(p);
    cell_ = std::max(box_.hi.y - box_.lo.y, box_.hi.z - box_.lo.z) / 100.0;
    n_ = 101;
    cells_.resize(n_ * n_);
    for (Index t = 0; t < s.size(); ++t) {
      const auto c = s.corners(t);
      const auto [ylo, yhi] = std::minmax({c[0].y, c[1].y, c[2].y});
      const auto [zlo, zhi] = std::minmax({c[0].z, c[1].z, c[2].z});
      for (std::size_t j = index(zlo, box_.lo.z); j <= index(zhi, box_.lo.z); ++j)
        for (std::size_t i = index(ylo, box_.lo.y); i <= index(yhi, box_.lo.y); ++i) cells_[j * n_ + i].push_back(t);
    }
  }

  Side classify(const Vec3& p) const {
    if (p.y < box_.lo.y || p.y > box_.hi.y || p.z < box_.lo.z || p.z > box_.hi.z) return Side::Outside;
    int ahead = 0;
    for (Index t : cells_[index(p.z, box_.lo.z) * n_ + index(p.y, box_.lo.y)]) {
      const auto [a, b, c] = s_.corners(t);
      const int area = sign_of(orient2d_projected(a, b, c, 0));  // (y, z) plane
      if (area == 0) continue;
      if (edge(a, b, p) != area || edge(b, c, p) != area || edge(c, a, p) != area) continue;
      const int side = area * sign_of(orient3d(a, b, c, p));  // sign of (p.x - plane x)
      if (side == 0) return Side::Boundary;
      if (side < 0) ++ahead;
    }
    return ahead % 2 ? Side::Inside : Side::Outside;
  }

 private:
  std::size_t index(double v, double lo) const {
    return std::min(n_ - 1, static_cast<std::size_t>(std::max(0.0, std::floor((v - lo) / cell_))));
  }
  // orient2d in (y, z) of (u, v, q) with q moved to (q.y + e^2, q.z + e):
  // expansion O + e (v.y - u.y) - e^2 (v.z - u.z).
  static int edge(const Vec3& u, const Vec3& v, const Vec3& q) {
    const int exact = sign_of(orient2d_projected(u, v, q, 0));
    if (exact != 0) return exact;
    if (v.y != u.y) return v.y > u.y ? 1 : -1;
    if (u.z != v.z) return u.z > v.z ? 1 : -1;
    return 0;
  }

  const SurfaceMesh& s_;
  Box3 box_;
  double cell_ = 1.0;
  std::size_t n_ = 1;
  std::vector<std::vector<Index>> cells_;
};

struct CorpusCase {
  const char* name;
  double volume;  // enclosed volume from the corpus README
};

}  // namespace

TEST_CASE("ColumnInsideTest: agrees with an exact +x ray cast on 1e5 points per corpus shape", "[seed]") {
  const CorpusCase cases[] = {{"sphere", 4.18498}, {"torus", 2.4120}, {"boxcav", 7.47123}, {"basin", 7025387.0}};
  for (const CorpusCase& shape : cases) {
    SECTION(shape.name) {
      const SurfaceMesh s = test::read_corpus_stl(shape.name);
      const ColumnInsideTest inside(s);
      const XRayOracle oracle(s);
      Box3 box;
      for (const Vec3& p : s.points) box.add(p);
      const Vec3 pad = 0.05 * (box.hi - box.lo);
      const Vec3 lo = box.lo - pad, hi = box.hi + pad;
      std::mt19937_64 rng(42);
      std::uniform_real_distribution<double> u(0.0, 1.0), offset(-1e-12, 1e-12);
      std::uniform_int_distribution<Index> facet(0, static_cast<Index>(s.size() - 1));
      std::size_t uniform_inside = 0, disagree = 0, boundary = 0;
      const int uniform_count = 70000, near_count = 30000;
      for (int n = 0; n < uniform_count + near_count; ++n) {
        Vec3 p;
        if (n < uniform_count) {
          p = {lo.x + u(rng) * (hi.x - lo.x), lo.y + u(rng) * (hi.y - lo.y), lo.z + u(rng) * (hi.z - lo.z)};
        } else {
          // A point within 1e-12 of a facet, on either side, anywhere on it (edges included).
          const auto [a, b, c] = s.corners(facet(rng));
          double r1 = u(rng), r2 = u(rng);
          if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
          p = a + r1 * (b - a) + r2 * (c - a) + offset(rng) * normalized(cross(b - a, c - a));
        }
        const Side expected = oracle.classify(p);
        const Side got = inside.classify(p);
        if (expected == Side::Boundary || got == Side::Boundary) {
          ++boundary;
          continue;
        }
        if (got != expected) ++disagree;
        if (n < uniform_count && got == Side::Inside) ++uniform_inside;
      }
      CHECK(disagree == 0);
      CHECK(boundary < 100);  // only points that round onto a facet plane
      const double box_volume = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
      const double estimate = box_volume * static_cast<double>(uniform_inside) / uniform_count;
      CHECK(estimate == Approx(shape.volume).epsilon(0.03));
    }
  }
}

TEST_CASE("ColumnInsideTest: a column through vertices and edges counts each crossing once", "[seed]") {
  // The unit octahedron: the z axis passes through its top and bottom vertices, where four
  // facets meet, and the plane x = 0 holds edges.
  SurfaceMesh octa;
  octa.points = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (Index k = 0; k < 4; ++k) {
    octa.triangles.push_back({k, (k + 1) % 4, 4});
    octa.triangles.push_back({(k + 1) % 4, k, 5});
  }
  octa.tags.assign(8, 1);
  const ColumnInsideTest inside(octa);
  CHECK(inside.crossing_facets(0.0, 0.0).size() == 2);
  CHECK(inside.crossing_facets(0.0, 0.5).size() == 2);
  CHECK(inside.crossing_facets(0.5, 0.0).size() == 2);
  CHECK(inside.crossing_facets(1.0, 0.0).empty());  // the perturbed column passes outside
  const double z[] = {-2.0, -1.0, -0.5, 0.0, 0.5, 0.999, 1.0, 2.0};
  Side out[8];
  inside.classify_column(0.0, 0.0, z, out);
  const Side expected[] = {Side::Outside, Side::Boundary, Side::Inside, Side::Inside,
                           Side::Inside,  Side::Inside,   Side::Boundary, Side::Outside};
  for (int k = 0; k < 8; ++k) CHECK(out[k] == expected[k]);
  // On a facet's plane, off the axis: 0.25 + 0.25 + z = 1.
  CHECK(inside.classify({0.25, 0.25, 0.5}) == Side::Boundary);
  CHECK(inside.classify({0.25, 0.25, 0.5 - 1e-15}) == Side::Inside);
  CHECK(inside.classify({0.25, 0.25, 0.5 + 1e-15}) == Side::Outside);
}
