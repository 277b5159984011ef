#include "smooth/improve_within.hpp"

#include <algorithm>
#include <span>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"
#include "repair/repair.hpp"

namespace tetfront::smooth {

std::vector<bool> tets_around_points(const TetMesh& mesh, const std::vector<bool>& points) {
  std::vector<bool> near(mesh.points.size(), false);
  for (const TetIds& t : mesh.tets)
    if (points[t[0]] || points[t[1]] || points[t[2]] || points[t[3]])
      for (Index v : t) near[v] = true;
  std::vector<bool> part(mesh.tets.size(), false);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (Index v : mesh.tets[t]) part[t] = part[t] || near[v];
  return part;
}

TetMesh improve_within(TetMesh mesh, const std::vector<bool>& part, const deck::RepairOptions& repair_options,
                       const deck::SmoothOptions& smooth_options, ImproveWithinReport& report) {
  // The part as a mesh of its own: its points renumbered in order of first use.
  TetMesh sub;
  sub.region_names = mesh.region_names;
  sub.boundary_names = mesh.boundary_names;
  std::vector<Index> local(mesh.points.size(), kNoIndex);
  std::vector<Index> global;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (!part[t]) continue;
    TetIds ids = mesh.tets[t];
    for (Index& v : ids) {
      if (local[v] == kNoIndex) {
        local[v] = static_cast<Index>(global.size());
        global.push_back(v);
        sub.points.push_back(mesh.points[v]);
      }
      v = local[v];
    }
    sub.tets.push_back(ids);
    sub.tet_regions.push_back(mesh.tet_regions[t]);
  }
  report.tets_chosen = sub.tets.size();
  if (sub.tets.empty()) return mesh;

  // Its boundary: the faces its tets use once (for_each_face), in the order of the part's tets
  // and their local faces, tagged as in the mesh or as the interface.
  std::vector<Index> once;  // 4 * tet + local face
  for_each_face(sub, [&](const FaceKey&, std::span<const Index> entries) {
    if (entries.size() == 1) once.push_back(entries[0]);
  });
  std::sort(once.begin(), once.end());
  std::vector<std::pair<FaceKey, Index>> outer;  // the mesh's boundary faces by key, sorted
  outer.reserve(mesh.boundary.size());
  for (std::size_t f = 0; f < mesh.boundary.size(); ++f) outer.emplace_back(face_key(mesh.boundary[f]), static_cast<Index>(f));
  std::sort(outer.begin(), outer.end());
  Tag interface_tag = 1;
  for (const auto& [tag, name] : mesh.boundary_names) interface_tag = std::max(interface_tag, tag + 1);
  for (Tag tag : mesh.boundary_tags) interface_tag = std::max(interface_tag, tag + 1);
  sub.boundary_names[interface_tag] = "interface";
  for (Index entry : once) {
    const TriangleIds face = tet_face(sub.tets[entry / 4], static_cast<int>(entry % 4));
    const FaceKey in_mesh = face_key({global[face[0]], global[face[1]], global[face[2]]});
    const auto found = std::lower_bound(outer.begin(), outer.end(), std::pair<FaceKey, Index>{in_mesh, 0});
    sub.boundary.push_back(face);
    if (found != outer.end() && found->first == in_mesh) {
      sub.boundary_tags.push_back(mesh.boundary_tags[found->second]);
    } else {
      sub.boundary_tags.push_back(interface_tag);
      ++report.interface_faces;
    }
  }

  const std::vector<TriangleIds> sub_boundary_in = sub.boundary;
  if (repair_options.enabled) sub = repair::repair_mesh(std::move(sub), repair_options, report.repair);
  if (smooth_options.iterations > 0) sub = smooth_mesh(std::move(sub), smooth_options, repair_options, report.smooth);

  // Back in place. The part's boundary faces come back in their order with their points
  // renumbered at most (repair drops the points a removal or cavity took, smoothing moves only
  // free ones), so face k's corners name the same points before and after: those keep their ids.
  // Every other point of the result is a free point of the part (possibly moved, possibly new)
  // and is appended; the part's old free points are no longer used and are dropped below.
  if (sub.boundary.size() != sub_boundary_in.size())
    throw InternalError("improve_within: the part's boundary changed size");
  std::vector<Index> to_global(sub.points.size(), kNoIndex);
  for (std::size_t f = 0; f < sub.boundary.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      const Index before = global[sub_boundary_in[f][static_cast<std::size_t>(j)]];
      const Index after = sub.boundary[f][static_cast<std::size_t>(j)];
      if (!(sub.points[after] == mesh.points[before]))
        throw InternalError("improve_within: a point of the part's boundary moved");
      to_global[after] = before;
    }
  for (std::size_t i = 0; i < sub.points.size(); ++i)
    if (to_global[i] == kNoIndex) {
      to_global[i] = static_cast<Index>(mesh.points.size());
      mesh.points.push_back(sub.points[i]);
    }
  std::vector<TetIds> tets;
  std::vector<Tag> regions;
  tets.reserve(mesh.tets.size() - report.tets_chosen + sub.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    if (!part[t]) tets.push_back(mesh.tets[t]), regions.push_back(mesh.tet_regions[t]);
  for (std::size_t t = 0; t < sub.tets.size(); ++t) {
    TetIds ids = sub.tets[t];
    for (Index& v : ids) v = to_global[v];
    tets.push_back(ids);
    regions.push_back(sub.tet_regions[t]);
  }
  mesh.tets = std::move(tets);
  mesh.tet_regions = std::move(regions);

  std::vector<Index> renumber(mesh.points.size(), kNoIndex);
  for (const TetIds& t : mesh.tets)
    for (Index v : t) renumber[v] = 0;
  std::vector<Vec3> points;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (renumber[v] == 0) renumber[v] = static_cast<Index>(points.size()), points.push_back(mesh.points[v]);
  mesh.points = std::move(points);
  for (TetIds& t : mesh.tets)
    for (Index& v : t) v = renumber[v];
  for (TriangleIds& f : mesh.boundary)
    for (Index& v : f) v = renumber[v];
  return mesh;
}

}  // namespace tetfront::smooth
