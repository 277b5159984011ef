// Filtered exact predicates against the plain double determinant, on the same pre-generated
// inputs (kBatch tuples per family, results summed and consumed so that nothing is optimised
// away; time per call = reported time / kBatch, also shown as items/s):
//   random          4096 random tuples in [-1, 1]^3: the filter decides almost all.
//   near_coplanar   the fourth point a rounded affine combination of the first three: many
//                   reach the exact path, with non-zero difference tails.
//   grid_coplanar   integer points on z = 7: every call is exactly zero (always exact path).
//   lattice         orient3d: four points of one lattice plane of a seeding lattice
//                   origin + h (i, j, k), h = 0.1, computed in doubles (so only nearly on the
//                   plane), within a few steps of each other: the exact path with zero tails
//                   (Sterbenz), as in the interior seeding of `tetfront run`.
//   sphere_patch    insphere: five points of a small patch (about 0.2 rad) of the unit sphere,
//                   rounded to doubles: the surface of the sphere corpus case. Nearly all reach
//                   the exact path.
//   sphere_global   insphere: five points anywhere on the unit sphere, rounded: the exact path
//                   with non-zero difference tails (coordinates of both signs).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "geom/predicates.hpp"

namespace {

using tetfront::Vec3;

constexpr int kBatch = 4096;

struct Inputs {
  std::vector<std::array<Vec3, 5>> points;
};

enum class Kind { Random, NearCoplanar, GridCoplanar, Lattice, SpherePatch, SphereGlobal };

Inputs make_inputs(Kind kind) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> grid(-100, 100);
  std::uniform_int_distribution<int> step(-3, 3);
  auto point = [&] { return Vec3{u(rng), u(rng), u(rng)}; };
  auto on_sphere = [&](Vec3 around, double spread) {
    for (;;) {
      const Vec3 p = around + spread * point();
      if (tetfront::norm(p) > 1e-3) return tetfront::normalized(p);
    }
  };
  Inputs in;
  in.points.resize(kBatch);
  for (auto& p : in.points) {
    for (auto& q : p) q = point();
    if (kind == Kind::NearCoplanar) {
      p[3] = p[0] + u(rng) * (p[1] - p[0]) + u(rng) * (p[2] - p[0]);
    } else if (kind == Kind::GridCoplanar) {
      for (auto& q : p) q = Vec3{double(grid(rng)), double(grid(rng)), 7.0};
    } else if (kind == Kind::Lattice) {
      const Vec3 origin{1.3, -2.7, 0.4};
      constexpr double h = 0.1;
      const int i0 = grid(rng), j0 = grid(rng), k0 = grid(rng);
      const int plane = int(rng() % 3);  // k fixed, j fixed, or i + j + k fixed
      for (auto& q : p) {
        int i = i0 + step(rng), j = j0 + step(rng), k = k0 + step(rng);
        if (plane == 0) k = k0;
        if (plane == 1) j = j0;
        if (plane == 2) k = i0 + j0 + k0 - i - j;
        q = origin + Vec3{h * i, h * j, h * k};
      }
    } else if (kind == Kind::SpherePatch) {
      const Vec3 centre = on_sphere(Vec3{}, 1.0);
      for (auto& q : p) q = on_sphere(centre, 0.1);
    } else if (kind == Kind::SphereGlobal) {
      for (auto& q : p) q = on_sphere(Vec3{}, 1.0);
    }
  }
  return in;
}

void bench_orient3d(benchmark::State& state, Kind kind) {
  const Inputs in = make_inputs(kind);
  for (auto _ : state) {
    int sum = 0;
    for (const auto& p : in.points) sum += tetfront::sign_of(tetfront::orient3d(p[0], p[1], p[2], p[3]));
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}

void bench_orient3d_fast(benchmark::State& state, Kind kind) {
  const Inputs in = make_inputs(kind);
  for (auto _ : state) {
    int sum = 0;
    for (const auto& p : in.points) sum += tetfront::orient3d_fast(p[0], p[1], p[2], p[3]) > 0.0 ? 1 : -1;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}

void bench_insphere(benchmark::State& state, Kind kind) {
  const Inputs in = make_inputs(kind);
  for (auto _ : state) {
    int sum = 0;
    for (const auto& p : in.points) sum += tetfront::sign_of(tetfront::insphere(p[0], p[1], p[2], p[3], p[4]));
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}

}  // namespace

BENCHMARK_CAPTURE(bench_orient3d_fast, random, Kind::Random);
BENCHMARK_CAPTURE(bench_orient3d, random, Kind::Random);
BENCHMARK_CAPTURE(bench_orient3d, near_coplanar, Kind::NearCoplanar);
BENCHMARK_CAPTURE(bench_orient3d, grid_coplanar, Kind::GridCoplanar);
BENCHMARK_CAPTURE(bench_orient3d, lattice, Kind::Lattice);
BENCHMARK_CAPTURE(bench_insphere, random, Kind::Random);
BENCHMARK_CAPTURE(bench_insphere, grid_coplanar, Kind::GridCoplanar);
BENCHMARK_CAPTURE(bench_insphere, sphere_patch, Kind::SpherePatch);
BENCHMARK_CAPTURE(bench_insphere, sphere_global, Kind::SphereGlobal);
