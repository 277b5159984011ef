// sizing_bench: cost and accuracy of SizingField::build (the coarse pass) on the corpus.
//
// Table 1 times build() on the corpus sphere and basin (binary STL, identical coordinates
// welded) with the automatic coarse interval and with the pipeline's default interval
// (2 x the smallest node spacing), and times spacing_at() (ns per query, 1e6 random points).
// Table 2 measures accuracy on graded fields (a clustering node inside a box and inside the
// basin): spacing_at() against the paper's interpolation evaluated directly at the same point
// with an unlimited search budget (no lattice, no fallback shortcut), as |field / direct - 1|,
// over random points of the box and over points within 5 clustering spacings of the node.
//
// Usage: sizing_bench   (plain text tables to stdout; a few seconds in a Release build).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sizing/courant.hpp"
#include "sizing/sizing_field.hpp"
#include "test_surfaces.hpp"

using namespace tetfront;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Box3 bounds_of(const SurfaceMesh& s) {
  Box3 box;
  for (const Vec3& p : s.points) box.add(p);
  return box;
}

Vec3 random_in(const Box3& box, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return {box.lo.x + u(rng) * (box.hi.x - box.lo.x), box.lo.y + u(rng) * (box.hi.y - box.lo.y),
          box.lo.z + u(rng) * (box.hi.z - box.lo.z)};
}

double smallest_spacing(const SurfaceMesh& s) {
  double smallest = HUGE_VAL;
  for (const SpacingNode& n : surface_spacing_nodes(s)) smallest = std::min(smallest, n.spacing);
  return smallest;
}

void time_build(const char* name, const SurfaceMesh& surface, double interval) {
  SizingOptions options;
  options.coarse_interval = interval;
  StageReport report;
  const auto start = std::chrono::steady_clock::now();
  const SizingField field = SizingField::build(surface, {}, {}, options, report);
  const double build_seconds = seconds_since(start);
  std::mt19937 rng(7);
  const Box3 box = bounds_of(surface);
  std::vector<Vec3> queries(1'000'000);
  for (Vec3& q : queries) q = random_in(box, rng);
  double sink = 0.0;
  const auto query_start = std::chrono::steady_clock::now();
  for (const Vec3& q : queries) sink += field.spacing_at(q);
  const double ns_per_query = seconds_since(query_start) * 1e9 / static_cast<double>(queries.size());
  // Accuracy against the paper's interpolation evaluated directly (unlimited budget, exact).
  InversePowerOptions unlimited;
  unlimited.search_budget = 1 << 30;
  const InversePowerInterpolator direct(surface_spacing_nodes(surface), unlimited);
  double err_sum = 0.0, err_max = 0.0;
  const int samples = 300;
  for (int i = 0; i < samples; ++i) {
    const Vec3 p = queries[static_cast<std::size_t>(i)];
    const double err = std::fabs(field.spacing_at(p) / direct.evaluate(p) - 1.0);
    err_sum += err;
    err_max = std::max(err_max, err);
  }
  const SizingStats& st = field.stats();
  std::printf("%-7s %10.4g %9zu %11zu %10zu %9.4f %11.1f %10.4g %10.4g %9.4f %9.4f (sink %.3g)\n", name,
              st.coarse_interval, st.surface_nodes, st.lattice_points, st.fallbacks, build_seconds, ns_per_query,
              field.minimum(), field.maximum(), err_sum / samples, err_max, sink);
}

struct Errors {
  double mean = 0.0, max = 0.0;
};

Errors compare(const SizingField& field, const InversePowerInterpolator& direct, const std::vector<Vec3>& points) {
  Errors e;
  for (const Vec3& p : points) {
    const double err = std::fabs(field.spacing_at(p) / direct.evaluate(p) - 1.0);
    e.mean += err;
    e.max = std::max(e.max, err);
  }
  e.mean /= static_cast<double>(points.size());
  return e;
}

void graded_row(const char* name, const SurfaceMesh& surface, const SpacingNode& node, int samples) {
  std::vector<SpacingNode> nodes = surface_spacing_nodes(surface);
  nodes.push_back(node);
  InversePowerOptions unlimited;
  unlimited.search_budget = 1 << 30;
  const InversePowerInterpolator direct(nodes, unlimited);
  StageReport report;
  const std::vector<SpacingNode> clustering = {node};
  const auto start = std::chrono::steady_clock::now();
  const SizingField field = SizingField::build(surface, clustering, {}, {}, report);
  const double build_seconds = seconds_since(start);

  std::mt19937 rng(11);
  const Box3 box = bounds_of(surface);
  std::vector<Vec3> anywhere(static_cast<std::size_t>(samples)), near(static_cast<std::size_t>(samples));
  for (Vec3& p : anywhere) p = random_in(box, rng);
  std::normal_distribution<double> g(0.0, 1.0);
  const double reach = 5.0 * node.spacing;
  for (Vec3& p : near) {
    do {
      p = node.position + Vec3{g(rng), g(rng), g(rng)} * (reach / 2.0);
    } while (distance(p, node.position) > reach || !(p.x >= box.lo.x && p.y >= box.lo.y && p.z >= box.lo.z &&
                                                     p.x <= box.hi.x && p.y <= box.hi.y && p.z <= box.hi.z));
  }
  const Errors all = compare(field, direct, anywhere), close = compare(field, direct, near);
  const double at_node = field.spacing_at(node.position) / node.spacing - 1.0;
  std::printf("%-9s %9zu %9zu %9.4f %9.4f %9.4f %9.4f %9.4f %+9.4f\n", name, field.stats().lattice_points,
              field.stats().fallbacks, build_seconds, all.mean, all.max, close.mean, close.max, at_node);
}


}  // namespace

int main() {
  const SurfaceMesh sphere = test::read_corpus_stl("sphere");
  const SurfaceMesh basin = test::read_corpus_stl("basin");
  std::printf("size: SizingField::build on the corpus (no clustering nodes); spacing_at over the bbox\n");
  std::printf("%-7s %10s %9s %11s %10s %9s %11s %10s %10s %9s %9s\n", "surface", "interval", "nodes",
              "lattice_pts", "fallbacks", "build_s", "query_ns", "min", "max", "err_mean", "err_max");
  time_build("sphere", sphere, 0.0);
  time_build("sphere", sphere, 2.0 * smallest_spacing(sphere));
  time_build("basin", basin, 0.0);
  time_build("basin", basin, 2.0 * smallest_spacing(basin));

  std::printf("\naccuracy: |spacing_at / direct interpolation - 1| with one clustering node (automatic interval)\n");
  std::printf("%-9s %9s %9s %9s %9s %9s %9s %9s %9s\n", "case", "lattice", "fallback", "build_s", "all_mean",
              "all_max", "near_mean", "near_max", "at_node");
  const double courant = courant_spacing(1.0, 9.81, 10.0, 1.0);  // 9.90 m
  graded_row("box400", test::box_surface({0, 0, 0}, {400, 400, 400}, 8), {{200, 200, 200}, courant}, 2000);
  const Box3 b = bounds_of(basin);
  const Vec3 middle = 0.5 * (b.lo + b.hi);
  graded_row("basin", basin, {middle, 2.0}, 400);
  return 0;
}
