// SurfaceMesh: a triangulated surface as flat arrays.
//   points     #P list of positions
//   triangles  #T by 3 list of point ids; the right-hand normal (p1-p0) x (p2-p0) is the
//              facet's normal (after the order stage: pointing out of the material)
//   tags       #T list, the boundary tag of each triangle (>= 1)
//   tag_names  tag -> name, for every tag used (names come from the deck or the file)
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "geom/vec3.hpp"
#include "mesh/ids.hpp"

namespace tetfront {

using TriangleIds = std::array<Index, 3>;
using TetIds = std::array<Index, 4>;
using TagNames = std::map<Tag, std::string>;

struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<TriangleIds> triangles;
  std::vector<Tag> tags;
  TagNames tag_names;

  std::size_t size() const { return triangles.size(); }
  std::array<Vec3, 3> corners(Index t) const {
    const TriangleIds& f = triangles[t];
    return {points[f[0]], points[f[1]], points[f[2]]};
  }
};

// Volume enclosed by a closed, consistently oriented surface (divergence theorem), positive
// when the normals point outward. Summed in a fixed order, so the result is deterministic.
double enclosed_volume(const SurfaceMesh& surface);

// Name of a tag, or "tag<N>" when it has none.
std::string tag_name(const TagNames& names, Tag tag);

}  // namespace tetfront
