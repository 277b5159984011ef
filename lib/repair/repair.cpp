#include "repair/repair.hpp"

#include <algorithm>
#include <map>

#include "geom/tet_measures.hpp"
#include "mesh/adjacency.hpp"
#include "repair/tet_quality.hpp"

namespace tetfront::repair {
namespace {

// Local edge k of a tet (tet_measures.hpp numbering) and the two local faces that share it.
constexpr int kEdgeVertices[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

std::array<int, 2> faces_of_edge(int edge) {
  std::array<int, 2> faces{};
  int n = 0;
  for (int f = 0; f < 4; ++f)
    if (f != kEdgeVertices[edge][0] && f != kEdgeVertices[edge][1]) faces[n++] = f;
  return faces;
}

}  // namespace

std::vector<Sliver> find_slivers(const TetMesh& mesh, double min_dihedral_deg) {
  std::vector<Sliver> slivers;
  std::map<FaceKey, Index> boundary_ids;  // filled only when there is a sliver to explain
  // A dihedral below the bound or above 180 minus it has a sine below the bound's: screen by
  // the cheap sine (no atan2), measure the angles of the few that fail.
  const double screen = sine_of_degrees(min_dihedral_deg) * (1.0 + 1e-9);
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(t);
    const TetShape shape = tet_shape(c[0], c[1], c[2], c[3]);
    if (shape.quality != kInvertedQuality && shape.min_sine > screen) continue;
    const TetMeasures m = measure_tet(c[0], c[1], c[2], c[3]);
    int bad_edge = -1;
    double low = 180.0, high = 0.0;
    for (int e = 0; e < 6; ++e) {
      low = std::min(low, m.dihedral_deg[e]);
      high = std::max(high, m.dihedral_deg[e]);
      const bool bad = m.dihedral_deg[e] < min_dihedral_deg || m.dihedral_deg[e] > 180.0 - min_dihedral_deg;
      if (bad && bad_edge < 0) bad_edge = e;
    }
    if (bad_edge < 0) continue;
    if (boundary_ids.empty())
      for (Index b = 0; b < mesh.boundary.size(); ++b) boundary_ids.emplace(face_key(mesh.boundary[b]), b);
    Sliver s;
    s.tet = t;
    s.centroid = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    s.min_dihedral_deg = low;
    s.max_dihedral_deg = high;
    // Forced: some bad edge's two faces are both boundary faces.
    for (int e = 0; e < 6 && !s.forced_by_surface; ++e) {
      const bool bad = m.dihedral_deg[e] < min_dihedral_deg || m.dihedral_deg[e] > 180.0 - min_dihedral_deg;
      if (!bad) continue;
      const auto faces = faces_of_edge(e);
      const auto f0 = boundary_ids.find(face_key(tet_face(mesh.tets[t], faces[0])));
      const auto f1 = boundary_ids.find(face_key(tet_face(mesh.tets[t], faces[1])));
      if (f0 != boundary_ids.end() && f1 != boundary_ids.end()) {
        s.forced_by_surface = true;
        s.facets = {f0->second, f1->second};
      }
    }
    slivers.push_back(s);
  }
  return slivers;
}

OperationCounts repair_rounds(Improver& improver, const deck::RepairOptions& options, int& rounds) {
  OperationCounts total;
  const double target = options.target_quality;
  double worst = improver.worst().first;
  for (int round = 0; round < options.max_rounds; ++round) {
    OperationCounts done = improver.flip_pass(target);
    done += improver.smooth_pass(MoveRule::Optimize, target);
    done += improver.flip_pass(target);
    if (options.insert_vertices) {
      done += improver.insert_pass(target);
      done += improver.flip_pass(target);
    }
    ++rounds;
    total += done;
    const double now = improver.worst().first;
    if (done.total() == 0 || (now <= worst && round > 0)) break;
    worst = now;
  }
  return total;
}

TetMesh repair_mesh(TetMesh mesh, const deck::RepairOptions& options, RepairReport& report) {
  report.slivers_before = find_slivers(mesh, options.min_dihedral_deg).size();
  const std::size_t points_before = mesh.points.size();
  Improver improver(std::move(mesh));
  report.below_target_before = improver.tets_below(options.target_quality).size();
  report.worst_quality_before = improver.worst().first;
  report.operations += repair_rounds(improver, options, report.rounds);
  report.below_target_after = improver.tets_below(options.target_quality).size();
  report.worst_quality_after = improver.worst().first;
  TetMesh repaired = std::move(improver).finish();
  report.points_removed = points_before + report.operations.insertions - repaired.points.size();
  report.slivers_after = find_slivers(repaired, options.min_dihedral_deg).size();
  return repaired;
}

}  // namespace tetfront::repair
