#include "pipeline/surface_files.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.hpp"

namespace tetfront::stages {

void SharedFacetCheck::add(const SurfaceMesh& piece, const deck::SurfaceSpec& spec) {
  const std::string file = spec.file.string();
  std::map<Key, Owner> added;
  for (std::size_t f = 0; f < piece.triangles.size(); ++f) {
    Key key;
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = piece.points[piece.triangles[f][static_cast<std::size_t>(c)]];
      key[static_cast<std::size_t>(c)] = {p.x, p.y, p.z};
    }
    std::sort(key.begin(), key.end());
    const auto earlier = owners_.find(key);
    if (earlier != owners_.end() && earlier->second.tag != spec.tag) {
      InputLocation where = location_in(file);
      where.element_id = static_cast<std::int64_t>(f);
      throw InputError(
          where,
          fmt::format("facet {} (corner at {}, {}, {}) is also facet {} of {}, tagged '{}' there and '{}' here: a "
                      "facet has one tag, and the weld would drop one of the two",
                      f, key[0][0], key[0][1], key[0][2], earlier->second.facet, earlier->second.file,
                      earlier->second.tag, spec.tag),
          "remove the shared facets from one of the files, or give both files one tag");
    }
    added.try_emplace(key, Owner{file, spec.tag, f});
  }
  owners_.merge(added);  // facets within one file may repeat: the weld's business
}

}  // namespace tetfront::stages
