#include "refine/detail/split_patterns.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "geom/predicates.hpp"
#include "geom/tet_measures.hpp"

using namespace tetfront;
using namespace tetfront::refine::detail;

namespace {

// splitmix64 in [0, 1): the same tets on every run and machine.
struct Random {
  std::uint64_t state;
  double operator()() {
    state += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) / 9007199254740992.0;
  }
};

// A positive tet with corners in the unit cube and radius ratio above `min_rho`.
std::array<Vec3, 4> random_tet(Random& random, double min_rho) {
  for (;;) {
    std::array<Vec3, 4> c{};
    for (Vec3& p : c) p = {random(), random(), random()};
    if (orient3d(c[0], c[1], c[2], c[3]) == Orientation::Negative) std::swap(c[2], c[3]);
    if (tet_radius_ratio(c[0], c[1], c[2], c[3]) > min_rho) return c;
  }
}

double worst_child_ratio(const std::array<Vec3, 4>& corners, int diagonal) {
  double worst = 1.0;
  for (const auto& t : regular_children_corners(corners, diagonal)) worst = std::min(worst, tet_radius_ratio(t[0], t[1], t[2], t[3]));
  return worst;
}

}  // namespace

TEST_CASE("split patterns: the 1:8 children are positive and fill the parent, for each diagonal", "[refine]") {
  Random random{7};
  for (int n = 0; n < 200; ++n) {
    const auto corners = random_tet(random, 0.05);
    const double volume = tet_volume(corners[0], corners[1], corners[2], corners[3]);
    for (int d = 0; d < 3; ++d) {
      double sum = 0.0;
      for (const auto& t : regular_children_corners(corners, d)) {
        REQUIRE(orient3d(t[0], t[1], t[2], t[3]) == Orientation::Positive);
        sum += tet_volume(t[0], t[1], t[2], t[3]);
      }
      CHECK(sum == Approx(volume).epsilon(1e-12));
    }
  }
}

// The brief asked for "the shortest diagonal's worst child is at least as good as either other
// diagonal's" on every tet. That is false: on these 1000 random tets it holds for 802 (and on
// 57 the shortest is strictly the worst of the three; the 4 corner children are the same for
// every diagonal, only the octahedron's 4 differ). What holds, and is tested here, is
// (a) it is the best choice for most tets, and (b) the reason to use it: over repeated 1:8
// splits it degrades quality far less than any fixed diagonal (Zhang 1995, Bey 1995: the
// shortest-diagonal rule makes the 1:8 refinement non-degenerate).
TEST_CASE("split patterns: the shortest octahedron diagonal is the usual best and degrades least", "[refine]") {
  Random random{2024};
  int best = 0;
  constexpr int kTets = 1000;
  std::vector<std::array<Vec3, 4>> tets;
  for (int n = 0; n < kTets; ++n) {
    const auto corners = random_tet(random, 0.02);
    tets.push_back(corners);
    const double mine = worst_child_ratio(corners, shortest_diagonal(corners));
    double others = 0.0;
    for (int d = 0; d < 3; ++d) others = std::max(others, worst_child_ratio(corners, d));
    if (mine >= others) ++best;
  }
  CHECK(best >= 780);  // 802 measured; a fixed or random diagonal is best for about a third

  // Three levels of 1:8 under each rule (-1: shortest diagonal, else always diagonal d): the
  // worst child ratio over the input's, its minimum and mean over the tets.
  const auto degradation = [&tets](int rule) {
    double minimum = HUGE_VAL, sum = 0.0;
    for (const auto& corners : tets) {
      std::vector<std::array<Vec3, 4>> level{corners}, next;
      for (int l = 0; l < 3; ++l) {
        next.clear();
        for (const auto& t : level)
          for (const auto& child : regular_children_corners(t, rule < 0 ? shortest_diagonal(t) : rule)) next.push_back(child);
        level.swap(next);
      }
      double worst = 1.0;
      for (const auto& t : level) worst = std::min(worst, tet_radius_ratio(t[0], t[1], t[2], t[3]));
      const double ratio = worst / tet_radius_ratio(corners[0], corners[1], corners[2], corners[3]);
      minimum = std::min(minimum, ratio);
      sum += ratio;
    }
    return std::pair{minimum, sum / static_cast<double>(tets.size())};
  };
  const auto [shortest_min, shortest_mean] = degradation(-1);
  CHECK(shortest_min > 0.05);  // 0.064 measured
  CHECK(shortest_mean > 0.8);  // 0.864 measured
  for (int d = 0; d < 3; ++d) {
    const auto [fixed_min, fixed_mean] = degradation(d);
    INFO("fixed diagonal " << d << ": min " << fixed_min << " mean " << fixed_mean);
    CHECK(shortest_min > 1.5 * fixed_min);
    CHECK(shortest_mean > fixed_mean + 0.1);
  }
}

TEST_CASE("split patterns: closure kinds by mark pattern", "[refine]") {
  CHECK(classify_marks(0) == SplitKind::None);
  CHECK(classify_marks(0x3f) == SplitKind::Regular);
  for (int e = 0; e < 6; ++e) CHECK(classify_marks(1u << e) == SplitKind::Half);
  // Face 3 = (0, 1, 2): edges 01, 02, 12 = 0, 1, 3.
  CHECK(classify_marks(0b001011) == SplitKind::Quarter);
  CHECK(classify_marks(0b111000) == SplitKind::Quarter);
  CHECK(classify_marks(0b000011) == SplitKind::Centroidal);  // two marks
  CHECK(classify_marks(0b000111) == SplitKind::Centroidal);  // three at corner 0, not a face
  CHECK(classify_marks(0b100001) == SplitKind::Centroidal);  // opposite edges
  CHECK(classify_marks(0b011111) == SplitKind::Centroidal);
}
