#include "repair/repair.hpp"

#include <algorithm>
#include <map>

#include "geom/tet_measures.hpp"
#include "mesh/adjacency.hpp"
#include "repair/tet_quality.hpp"

namespace tetfront::repair {
namespace {

// Local edge k of a tet (tet_measures.hpp numbering).
constexpr int kEdgeVertices[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};


}  // namespace

std::vector<Sliver> find_slivers(const TetMesh& mesh, double min_dihedral_deg) {
  std::vector<Sliver> slivers;
  // A dihedral below the bound or above 180 minus it has a sine below the bound's: screen by
  // the cheap sine (no atan2), measure the angles of the few that fail.
  const double screen = sine_of_degrees(min_dihedral_deg) * (1.0 + 1e-9);
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(t);
    const TetShape shape = tet_shape(c[0], c[1], c[2], c[3]);
    if (shape.quality != kInvertedQuality && shape.min_sine > screen) continue;
    const TetMeasures m = measure_tet(c[0], c[1], c[2], c[3]);
    Sliver s;
    s.tet = t;
    s.centroid = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    s.min_dihedral_deg = *std::min_element(m.dihedral_deg.begin(), m.dihedral_deg.end());
    s.max_dihedral_deg = *std::max_element(m.dihedral_deg.begin(), m.dihedral_deg.end());
    if (s.min_dihedral_deg < min_dihedral_deg || s.max_dihedral_deg > 180.0 - min_dihedral_deg) slivers.push_back(s);
  }
  if (slivers.empty()) return slivers;

  // Forced by the surface: the small angle sits on a boundary edge where the domain itself is
  // that sharp, i.e. the dihedral angles of all the tets around the edge add up to less than
  // the bound. Those tets come from a point -> tets index, built only when there are slivers.
  std::vector<Index> offsets(mesh.points.size() + 1, 0), incident;
  for (const TetIds& tet : mesh.tets)
    for (Index v : tet) ++offsets[v + 1];
  for (std::size_t v = 0; v < mesh.points.size(); ++v) offsets[v + 1] += offsets[v];
  incident.resize(offsets.back());
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (Index t = 0; t < mesh.tets.size(); ++t)
    for (Index v : mesh.tets[t]) incident[fill[v]++] = t;
  std::map<EdgeKey, std::array<Index, 2>> boundary_edges;  // the boundary faces at each boundary edge
  std::map<FaceKey, Index> boundary_facets;
  for (Index b = 0; b < mesh.boundary.size(); ++b) {
    boundary_facets.emplace(face_key(mesh.boundary[b]), b);
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = boundary_edges.try_emplace(edge_key(mesh.boundary[b][k], mesh.boundary[b][(k + 1) % 3]),
                                                    std::array<Index, 2>{b, kNoIndex});
      if (!fresh) it->second[1] = b;
    }
  }
  for (Sliver& s : slivers) {
    const TetIds& tet = mesh.tets[s.tet];
    const auto c = mesh.corners(s.tet);
    const TetMeasures m = measure_tet(c[0], c[1], c[2], c[3]);
    for (int e = 0; e < 6 && !s.forced_by_surface; ++e) {
      if (m.dihedral_deg[e] >= min_dihedral_deg) continue;
      const Index u = tet[kEdgeVertices[e][0]], v = tet[kEdgeVertices[e][1]];
      const auto boundary = boundary_edges.find(edge_key(u, v));
      if (boundary == boundary_edges.end()) continue;
      double around = 0.0;
      for (Index k = offsets[u]; k < offsets[u + 1]; ++k) {
        const TetIds& other = mesh.tets[incident[k]];
        const auto at = [&](Index w) { return static_cast<int>(std::find(other.begin(), other.end(), w) - other.begin()); };
        const int iu = at(u), iv = at(v);
        if (iv == 4) continue;
        for (int f = 0; f < 6; ++f)
          if ((kEdgeVertices[f][0] == std::min(iu, iv)) && (kEdgeVertices[f][1] == std::max(iu, iv))) {
            const auto oc = mesh.corners(incident[k]);
            around += measure_tet(oc[0], oc[1], oc[2], oc[3]).dihedral_deg[f];
          }
      }
      s.boundary_edge_angle_deg = around;
      if (around < min_dihedral_deg) {
        s.forced_by_surface = true;
        s.facets = boundary->second;
      }
    }
    // Or a face of the sliver is a boundary facet with an angle under the bound.
    for (int f = 0; f < 4 && !s.forced_by_surface; ++f) {
      const auto facet = boundary_facets.find(face_key(tet_face(tet, f)));
      if (facet == boundary_facets.end()) continue;
      const TriangleIds& b = mesh.boundary[facet->second];
      if (triangle_min_angle_deg(mesh.points[b[0]], mesh.points[b[1]], mesh.points[b[2]]) < min_dihedral_deg) {
        s.forced_by_surface = true;
        s.facets = {facet->second, kNoIndex};
      }
    }
  }
  return slivers;
}

void repair_rounds(Improver& improver, const deck::RepairOptions& options, RoundsRecord& record) {
  const double target = options.target_quality;
  const double sliver_sine = sine_of_degrees(options.min_dihedral_deg);
  double worst = improver.worst().first;
  std::size_t slivers = improver.count_slivers(sliver_sine, target);
  // Runs one operation pass and credits it with the slivers that went.
  auto run = [&](OperationCounts counts, std::size_t& credit) {
    const std::size_t now = improver.count_slivers(sliver_sine, target);
    if (now < slivers) credit += slivers - now;
    slivers = now;
    return counts;
  };
  for (int round = 0; round < options.max_rounds; ++round) {
    OperationCounts done = run(improver.flip_pass(target), record.slivers_removed.flips);
    done += run(improver.smooth_pass(MoveRule::Optimize, target), record.slivers_removed.moves);
    done += run(improver.flip_pass(target), record.slivers_removed.flips);
    done += run(improver.remove_pass(target), record.slivers_removed.removals);
    if (options.insert_vertices) done += run(improver.insert_pass(target), record.slivers_removed.insertions);
    done += run(improver.flip_pass(target), record.slivers_removed.flips);
    ++record.rounds;
    record.operations += done;
    const double now = improver.worst().first;
    if (done.total() == 0 || (now <= worst && round > 0)) break;
    worst = now;
  }
}

TetMesh repair_mesh(TetMesh mesh, const deck::RepairOptions& options, RepairReport& report) {
  const std::size_t points_before = mesh.points.size();
  const double sliver_sine = sine_of_degrees(options.min_dihedral_deg);
  Improver improver(std::move(mesh), options.target_quality);
  report.slivers_before = improver.count_slivers(sliver_sine, options.target_quality);
  report.below_target_before = improver.tets_below(options.target_quality).size();
  report.worst_quality_before = improver.worst().first;
  repair_rounds(improver, options, report.rounds_record);
  report.slivers_after = improver.count_slivers(sliver_sine, options.target_quality);
  report.below_target_after = improver.tets_below(options.target_quality).size();
  report.worst_quality_after = improver.worst().first;
  TetMesh repaired = std::move(improver).finish();
  report.points_removed = points_before + report.rounds_record.operations.insertions - repaired.points.size();
  return repaired;
}

}  // namespace tetfront::repair
