#include "mesh_checks.hpp"

#include <set>

#include "quality/validate.hpp"

namespace tetfront::test {

CheckedMesh check_front_output(const FrontResult& result, const SurfaceMesh& surface) {
  CheckedMesh out;
  const TetMesh& mesh = result.mesh;
  const ValidationReport report = validate_mesh(mesh, &surface);
  if (!report.valid()) out.problems += report.summary();
  if (mesh.boundary.size() != surface.triangles.size()) out.problems += "boundary size differs\n";
  for (std::size_t t = 0; t < mesh.boundary.size() && t < surface.triangles.size(); ++t) {
    for (int i = 0; i < 3; ++i)
      if (!(mesh.points[mesh.boundary[t][i]] == surface.points[surface.triangles[t][i]])) {
        out.problems += "boundary facet " + std::to_string(t) + " differs from the input\n";
        break;
      }
    if (mesh.boundary_tags[t] != surface.tags[t]) out.problems += "boundary tag differs\n";
  }
  if (mesh.boundary_names != surface.tag_names) out.problems += "boundary names differ\n";
  std::set<Tag> regions(mesh.tet_regions.begin(), mesh.tet_regions.end());
  out.regions = regions.size();
  if (!regions.empty() && (*regions.begin() != 1 || *regions.rbegin() != static_cast<Tag>(regions.size())))
    out.problems += "region tags are not 1..n\n";
  if (mesh.tet_regions.size() != mesh.tets.size()) out.problems += "tet_regions size differs\n";
  if (result.status != FrontStatus::Closed) out.problems += "status is Unclosed\n";
  out.valid = out.problems.empty();
  return out;
}

FrontResult run_simple(const SurfaceMesh& surface, const std::vector<Vec3>& nodes, double spacing,
                       StageReport* report, const FrontOptions& options) {
  StageReport local;
  return run_front(surface, nodes, [spacing](const Vec3&) { return spacing; }, options, report ? *report : local);
}

}  // namespace tetfront::test
