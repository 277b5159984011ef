// Marching squares over the padded cell-centre lattice (contract in the header).
//
// Lattice nodes (I, J), 0 <= I < nx + 2, 0 <= J < ny + 2; node (I, J) is cell (I - 1, J - 1),
// the outermost ring of nodes is the land pad. Square (I, J) has the corners, counter-clockwise,
//     c3 (I,J+1) --e2-- c2 (I+1,J+1)
//      |                  |
//     e3                 e1
//      |                  |
//     c0 (I,J)   --e0-- c1 (I+1,J)
// Walking the square's edges counter-clockwise, an edge is crossed when its corners differ. An
// edge passed water -> land starts a segment, one passed land -> water ends one; joining each
// start to an end keeps the water on the segment's left. Each crossed lattice edge is a start
// in one of its two squares and an end in the other, so the segments chain into closed rings.
#include "coastal/detail/marching_squares.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"

namespace tetfront::coastal::detail {
namespace {

enum class Node : std::uint8_t { Pad, NoData, Land, Water };

constexpr double kMinCrossing = 1e-3;  // crossing parameter clamp, in units of the edge length

struct Segment {
  std::size_t from_edge = 0, to_edge = 0;
  Tag tag = 0;
};

class Lattice {
 public:
  Lattice(const Bathymetry& grid, double level) : grid_(grid), level_(level), NX_(grid.nx + 2), NY_(grid.ny + 2) {}

  std::size_t NX() const { return NX_; }
  std::size_t NY() const { return NY_; }
  std::size_t horizontal_edges() const { return (NX_ - 1) * NY_; }

  Node node(std::size_t I, std::size_t J) const {
    if (I == 0 || J == 0 || I == NX_ - 1 || J == NY_ - 1) return Node::Pad;
    const double z = grid_.at(I - 1, J - 1);
    if (std::isnan(z)) return Node::NoData;
    return z < level_ ? Node::Water : Node::Land;
  }
  double value(std::size_t I, std::size_t J) const { return grid_.at(I - 1, J - 1) - level_; }
  plan::Vec2 position(std::size_t I, std::size_t J) const {
    return {grid_.x0 + (static_cast<double>(I) - 1.0) * grid_.dx, grid_.y0 + (static_cast<double>(J) - 1.0) * grid_.dy};
  }

  // Edge ids: horizontal edge (I,J)-(I+1,J) is J (NX-1) + I; vertical edge (I,J)-(I,J+1) comes
  // after all horizontal ones, as horizontal_edges() + J NX + I.
  std::size_t horizontal(std::size_t I, std::size_t J) const { return J * (NX_ - 1) + I; }
  std::size_t vertical(std::size_t I, std::size_t J) const { return horizontal_edges() + J * NX_ + I; }

  // The crossing point on a crossed edge (one water end, one other).
  plan::Vec2 crossing(std::size_t edge) const {
    std::size_t Ia, Ja, Ib, Jb;
    if (edge < horizontal_edges()) {
      Ja = Jb = edge / (NX_ - 1), Ia = edge % (NX_ - 1), Ib = Ia + 1;
    } else {
      const std::size_t e = edge - horizontal_edges();
      Ia = Ib = e % NX_, Ja = e / NX_, Jb = Ja + 1;
    }
    if (node(Ia, Ja) != Node::Water) std::swap(Ia, Ib), std::swap(Ja, Jb);
    const plan::Vec2 w = position(Ia, Ja);
    const Node other = node(Ib, Jb);
    if (other == Node::Pad) return w;
    double t = 0.5;
    if (other == Node::Land) {
      const double fw = value(Ia, Ja), fo = value(Ib, Jb);
      t = std::clamp(fw / (fw - fo), kMinCrossing, 1.0 - kMinCrossing);
    }
    const plan::Vec2 o = position(Ib, Jb);
    // Along one axis only, so the other coordinate stays the lattice line's exactly.
    return Ia == Ib ? plan::Vec2{w.x, w.y + t * (o.y - w.y)} : plan::Vec2{w.x + t * (o.x - w.x), w.y};
  }

 private:
  const Bathymetry& grid_;
  double level_;
  std::size_t NX_, NY_;
};

// The segments of square (I, J), appended to `out`.
void square_segments(const Lattice& lattice, std::size_t I, std::size_t J, Tag tag, std::vector<Segment>& out) {
  const Node corner[4] = {lattice.node(I, J), lattice.node(I + 1, J), lattice.node(I + 1, J + 1), lattice.node(I, J + 1)};
  bool water[4];
  int water_count = 0;
  for (int k = 0; k < 4; ++k) water_count += (water[k] = corner[k] == Node::Water);
  if (water_count == 0 || water_count == 4) return;
  const std::size_t edge[4] = {lattice.horizontal(I, J), lattice.vertical(I + 1, J), lattice.horizontal(I, J + 1),
                               lattice.vertical(I, J)};
  const bool saddle = water_count == 2 && water[0] == water[2];
  if (!saddle) {
    int start = -1, end = -1;
    for (int k = 0; k < 4; ++k) {
      if (water[k] && !water[(k + 1) % 4]) start = k;
      if (!water[k] && water[(k + 1) % 4]) end = k;
    }
    out.push_back({edge[start], edge[end], tag});
    return;
  }
  // Saddle: decide by the square's mean elevation (land wins when a land corner has no value).
  bool connect_water = true;
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (corner[k] == Node::NoData || corner[k] == Node::Pad) connect_water = false;
    else sum += lattice.value(k == 0 || k == 3 ? I : I + 1, k < 2 ? J : J + 1);
  }
  connect_water = connect_water && sum < 0.0;
  for (int k = 0; k < 4; ++k) {
    if (!(water[k] && !water[(k + 1) % 4])) continue;  // edge k starts a segment
    // Connected water: the start pairs with the next end counter-clockwise (cutting off the
    // land corner in between); separated water: with the previous end (cutting off this
    // water corner).
    const int end = connect_water ? (k + 1) % 4 : (k + 3) % 4;
    out.push_back({edge[k], edge[end], tag});
  }
}

}  // namespace

std::vector<plan::Ring> contour_water(const Bathymetry& grid, double level, Tag land_tag, Tag open_tag) {
  std::vector<plan::Ring> rings;
  if (grid.nx == 0 || grid.ny == 0) return rings;
  const Lattice lattice(grid, level);
  std::vector<Segment> segments;
  for (std::size_t J = 0; J + 1 < lattice.NY(); ++J) {
    for (std::size_t I = 0; I + 1 < lattice.NX(); ++I) {
      const bool touches_pad = I == 0 || J == 0 || I + 2 == lattice.NX() || J + 2 == lattice.NY();
      square_segments(lattice, I, J, touches_pad ? open_tag : land_tag, segments);
    }
  }
  std::sort(segments.begin(), segments.end(), [](const Segment& a, const Segment& b) { return a.from_edge < b.from_edge; });
  const auto segment_from = [&](std::size_t edge) {
    const auto found = std::lower_bound(segments.begin(), segments.end(), edge,
                                        [](const Segment& s, std::size_t e) { return s.from_edge < e; });
    if (found == segments.end() || found->from_edge != edge) {
      throw InternalError("coastal: marching squares left a contour open (lattice edge without a successor)");
    }
    return static_cast<std::size_t>(found - segments.begin());
  };

  std::vector<bool> used(segments.size(), false);
  for (std::size_t first = 0; first < segments.size(); ++first) {
    if (used[first]) continue;
    plan::Ring ring;
    std::size_t s = first;
    do {
      used[s] = true;
      const plan::Vec2 p = lattice.crossing(segments[s].from_edge);
      if (!ring.points.empty() && ring.points.back() == p) {
        ring.segment_tags.back() = segments[s].tag;  // a zero-length segment at a grid corner
      } else {
        ring.points.push_back(p);
        ring.segment_tags.push_back(segments[s].tag);
      }
      s = segment_from(segments[s].to_edge);
    } while (s != first);
    while (ring.points.size() > 1 && ring.points.back() == ring.points.front()) {
      ring.points.pop_back();
      ring.segment_tags.pop_back();
    }
    if (ring.points.size() >= 3) rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace tetfront::coastal::detail
