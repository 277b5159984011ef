// Filtered exact predicates against the plain double determinant, on the same pre-generated
// inputs: 4096 random quadruples (the filter decides almost all), nearly coplanar quadruples
// (rounded points of a plane: many reach the exact path) and integer-grid coplanar quadruples
// (every call is exactly zero: always the exact path). Results are summed and consumed so that
// nothing is optimised away. Time per call = reported time / kBatch.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "geom/predicates.hpp"

namespace {

using tetfront::Vec3;

constexpr int kBatch = 4096;

struct Inputs {
  std::vector<std::array<Vec3, 5>> points;
};

enum class Kind { Random, NearCoplanar, GridCoplanar };

Inputs make_inputs(Kind kind) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> grid(-100, 100);
  auto point = [&] { return Vec3{u(rng), u(rng), u(rng)}; };
  Inputs in;
  in.points.resize(kBatch);
  for (auto& p : in.points) {
    for (auto& q : p) q = point();
    if (kind == Kind::NearCoplanar) {
      p[3] = p[0] + u(rng) * (p[1] - p[0]) + u(rng) * (p[2] - p[0]);
    } else if (kind == Kind::GridCoplanar) {
      for (auto& q : p) q = Vec3{double(grid(rng)), double(grid(rng)), 7.0};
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
BENCHMARK_CAPTURE(bench_insphere, random, Kind::Random);
BENCHMARK_CAPTURE(bench_insphere, grid_coplanar, Kind::GridCoplanar);
