#include "quality/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "geom/tet_measures.hpp"
#include "quality/quality_stats.hpp"
#include "sizing/kd_tree.hpp"

namespace tetfront {
namespace {

std::string signed_count(double difference, double golden) {
  if (difference == 0.0) return "0";
  return golden != 0.0 ? fmt::format("{:+g} ({:+.3g} %)", difference, 100.0 * difference / golden)
                       : fmt::format("{:+g}", difference);
}

void add_count(Comparison& c, std::string measure, double mesh, double golden, double rel) {
  const double difference = mesh - golden;
  c.lines.push_back({std::move(measure), fmt::format("{:g}", mesh), fmt::format("{:g}", golden),
                     signed_count(difference, golden), std::fabs(difference) <= rel * std::fabs(golden)});
}

void add_value(Comparison& c, std::string measure, double mesh, double golden, double tolerance, const char* unit) {
  const double difference = mesh - golden;
  c.lines.push_back({std::move(measure), fmt::format("{:.9g}{}", mesh, unit), fmt::format("{:.9g}{}", golden, unit),
                     difference == 0.0 ? "0" : fmt::format("{:+.3g}{}", difference, unit),
                     std::fabs(difference) <= tolerance});
}

// The points of the mesh that some element lists (its boundary faces, or its tets).
template <class Elements>
std::vector<Vec3> nodes_of(const TetMesh& mesh, const Elements& elements) {
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto& element : elements)
    for (Index v : element) used[v] = 1;
  std::vector<Vec3> nodes;
  for (Index v = 0; v < mesh.points.size(); ++v)
    if (used[v]) nodes.push_back(mesh.points[v]);
  return nodes;
}
std::vector<Vec3> boundary_nodes(const TetMesh& mesh) { return nodes_of(mesh, mesh.boundary); }
std::vector<Vec3> used_nodes(const TetMesh& mesh) { return nodes_of(mesh, mesh.tets); }

// The largest distance from a point of one set to the nearest point of the other, both ways.
double hausdorff(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty() ? 0.0 : HUGE_VAL;
  double worst = 0.0;
  std::vector<PointKdTree::Neighbour> found;
  for (int way = 0; way < 2; ++way) {
    const std::vector<Vec3>& from = way == 0 ? a : b;
    const PointKdTree to(way == 0 ? b : a);
    for (const Vec3& p : from) {
      to.nearest(p, 1, found);
      worst = std::max(worst, found.front().squared_distance);
    }
  }
  return std::sqrt(worst);
}

double diagonal_of(const TetMesh& mesh) {
  Box3 box;
  for (const Vec3& p : mesh.points) box.add(p);
  return mesh.points.empty() ? 0.0 : distance(box.lo, box.hi);
}

}  // namespace

Comparison compare_meshes(const TetMesh& mesh, const TetMesh& golden, const CompareTolerances& tol) {
  Comparison c;
  add_count(c, "points", static_cast<double>(used_nodes(mesh).size()), static_cast<double>(used_nodes(golden).size()),
            tol.count_rel);
  add_count(c, "tets", static_cast<double>(mesh.tets.size()), static_cast<double>(golden.tets.size()), tol.count_rel);
  add_count(c, "boundary faces", static_cast<double>(mesh.boundary.size()), static_cast<double>(golden.boundary.size()),
            tol.count_rel);
  // Per tag, by name where the file names it: the faces of each, and tags only one mesh has.
  std::map<std::string, std::pair<double, double>> per_tag;
  const auto tag_label = [](const TetMesh& m, Tag t) {
    const auto it = m.boundary_names.find(t);
    return it != m.boundary_names.end() ? fmt::format("{} \"{}\"", t, it->second) : fmt::format("{}", t);
  };
  for (Tag t : mesh.boundary_tags) per_tag[tag_label(mesh, t)].first += 1.0;
  for (Tag t : golden.boundary_tags) per_tag[tag_label(golden, t)].second += 1.0;
  for (const auto& [label, counts] : per_tag)
    add_count(c, "faces tagged " + label, counts.first, counts.second, tol.count_rel);

  const QualityStats q = compute_quality(mesh), g = compute_quality(golden);
  add_value(c, "mean radius ratio", q.rho_mean, g.rho_mean, tol.quality_abs, "");
  add_value(c, "min radius ratio", q.rho_min, g.rho_min, tol.quality_abs, "");
  add_value(c, "min dihedral", q.dihedral_min_deg, g.dihedral_min_deg, tol.angle_deg, " deg");
  add_value(c, "max dihedral", q.dihedral_max_deg, g.dihedral_max_deg, tol.angle_deg, " deg");
  add_count(c, "slivers", static_cast<double>(q.sliver_count), static_cast<double>(g.sliver_count), tol.count_rel);
  add_value(c, "volume", q.volume, g.volume, tol.volume_rel * std::fabs(g.volume), "");

  const double diagonal = diagonal_of(golden);
  const auto add_distance = [&](std::string measure, double d) {
    const double relative = diagonal > 0.0 ? d / diagonal : d;
    c.lines.push_back({std::move(measure), "", "", relative == 0.0 ? "0" : fmt::format("{:.3g} of the diagonal", relative),
                       relative <= tol.distance_rel});
  };
  add_distance("boundary nodes, farthest from the other's", hausdorff(boundary_nodes(mesh), boundary_nodes(golden)));
  add_distance("nodes, farthest from the other's", hausdorff(used_nodes(mesh), used_nodes(golden)));
  return c;
}

std::string format_comparison(const Comparison& comparison) {
  std::size_t width = 0;
  for (const CompareLine& l : comparison.lines) width = std::max(width, l.measure.size());
  std::string text = fmt::format("  {:<{}}  {:>16}  {:>16}  {}\n", "measure", width, "mesh", "golden", "difference");
  std::size_t outside = 0;
  for (const CompareLine& l : comparison.lines) {
    text += fmt::format("{} {:<{}}  {:>16}  {:>16}  {}{}\n", l.within ? ' ' : '!', l.measure, width, l.mesh, l.golden,
                        l.difference, l.within ? "" : "   <- outside the tolerance");
    outside += l.within ? 0 : 1;
  }
  text += outside == 0 ? "same within the tolerances\n"
                       : fmt::format("DIFFERENT: {} of {} measures outside their tolerance\n", outside,
                                     comparison.lines.size());
  return text;
}

}  // namespace tetfront
