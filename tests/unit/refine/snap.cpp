// snap_boundary_points (refine/snap.hpp) with synthetic projectors on a divided box: the moves
// it takes, the ones it halves or refuses, the tags it leaves alone, and the volume it reports.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "refine/snap.hpp"
#include "refine_checks.hpp"
#include "repair/tet_quality.hpp"

using namespace tetfront;
using namespace tetfront::refine;

namespace {

// Tag 6 is the box's top (z = n); this projector sends a point of the top to z = n + lift(x, y)
// (a dome, 0 on the top's rim) or to a fixed offset, and counts its calls.
class TopProjector : public BoundaryProjector {
 public:
  TopProjector(double top, double offset, bool dome) : top_(top), offset_(offset), dome_(dome) {}
  std::optional<Vec3> onto_surface(Tag tag, const Vec3& p, std::span<const BoundaryFaceView> faces) override {
    for (const BoundaryFaceView& f : faces) CHECK(f.tag == tag);
    if (tag != 6) return std::nullopt;
    ++calls;
    const double lift = dome_ ? offset_ * std::sin(M_PI * p.x / top_) * std::sin(M_PI * p.y / top_) : offset_;
    return Vec3{p.x, p.y, top_ + lift};
  }
  std::optional<Vec3> onto_border(const Vec3&, std::span<const BoundaryFaceView>) override {
    ++border_calls;
    return std::nullopt;
  }
  int calls = 0, border_calls = 0;

 private:
  double top_, offset_;
  bool dome_;
};

TetMesh divided_box(int n, int levels) {
  const TetMesh box = test::box_mesh(n);
  DivideReport report;
  return divide(box, [levels](const LeafView&) { return levels; }, DivideOptions{}, report);
}

void require_valid(const TetMesh& mesh) {
  const SurfaceMesh surface = boundary_surface(mesh);
  const ValidationReport report = validate_mesh(mesh, &surface);
  INFO(report.summary());
  REQUIRE(report.valid());
}

// New points on the top face only (tag 6 alone), and new points on the top's rim (tag 6 and a side).
std::pair<std::set<Index>, std::set<Index>> top_points(const TetMesh& mesh, std::size_t first_new) {
  std::map<Index, std::set<Tag>> tags;
  for (std::size_t f = 0; f < mesh.boundary.size(); ++f)
    for (Index v : mesh.boundary[f]) tags[v].insert(mesh.boundary_tags[f]);
  std::set<Index> inner, rim;
  for (const auto& [v, t] : tags) {
    if (v < first_new || !t.count(6)) continue;
    (t.size() == 1 ? inner : rim).insert(v);
  }
  return {inner, rim};
}

}  // namespace

TEST_CASE("snap: new points of one tag moved onto a dome, the others untouched, volume as reported", "[refine]") {
  const std::size_t first_new = test::box_mesh(2).points.size();
  const TetMesh divided = divided_box(2, 1);
  TetMesh mesh = divided;
  auto projector = std::make_shared<TopProjector>(2.0, 0.15, true);
  SnapReport report;
  snap_boundary_points(mesh, first_new, {{6, projector}}, SnapOptions{}, report);
  require_valid(mesh);
  const auto [inner, rim] = top_points(divided, first_new);
  REQUIRE(!inner.empty());
  REQUIRE(!rim.empty());
  // The rim's points have a side's tag too, which has no projector: not candidates.
  CHECK(report.candidates == inner.size());
  CHECK(projector->calls == static_cast<int>(inner.size()));
  CHECK(projector->border_calls == 0);
  CHECK(report.moved == inner.size());
  CHECK(report.moved_partly == 0);
  CHECK(report.left == 0);
  for (Index v = 0; v < mesh.points.size(); ++v) {
    if (inner.count(v)) {
      const Vec3 p = divided.points[v];
      CHECK(mesh.points[v] == Vec3{p.x, p.y, 2.0 + 0.15 * std::sin(M_PI * p.x / 2) * std::sin(M_PI * p.y / 2)});
    } else {
      CHECK(mesh.points[v] == divided.points[v]);  // input points, interior points, rim, other tags
    }
  }
  CHECK(mesh.tets == divided.tets);
  CHECK(mesh.boundary == divided.boundary);
  CHECK(mesh.boundary_tags == divided.boundary_tags);
  CHECK(report.volume_change > 0.0);
  CHECK(test::mesh_volume(mesh) - test::mesh_volume(divided) == Approx(report.volume_change).epsilon(1e-12));
  CHECK(report.largest_move == Approx(0.15 * std::sqrt(0.5)).epsilon(1e-12));  // at (0.5, 1) and the like

  // The same projector serving every tag: the rim's points are borders it declines.
  TetMesh again = divided;
  auto every = std::make_shared<TopProjector>(2.0, 0.15, true);
  BoundaryProjectors all;
  for (Tag t = 1; t <= 6; ++t) all[t] = every;
  snap_boundary_points(again, first_new, all, SnapOptions{}, report);
  CHECK(again.points == mesh.points);
  CHECK(every->border_calls > 0);
  CHECK(report.left_no_target >= rim.size());  // the rim, and the other sides' own points (tag != 6)
  CHECK(report.moved == inner.size());
}

TEST_CASE("snap: no projector for a tag, or none at all, leaves the mesh bit for bit", "[refine]") {
  const std::size_t first_new = test::box_mesh(2).points.size();
  const TetMesh divided = divided_box(2, 1);
  TetMesh mesh = divided;
  SnapReport report;
  snap_boundary_points(mesh, first_new, {}, SnapOptions{}, report);
  CHECK(report.candidates == 0);
  auto projector = std::make_shared<TopProjector>(2.0, 0.15, true);
  snap_boundary_points(mesh, first_new, {{7, projector}}, SnapOptions{}, report);  // a tag the mesh lacks
  CHECK(report.candidates == 0);
  CHECK(projector->calls == 0);
  CHECK(mesh.points == divided.points);
}

TEST_CASE("snap: a move that would invert a tet is halved, one that would collapse the star refused", "[refine]") {
  const std::size_t first_new = test::box_mesh(2).points.size();
  const TetMesh divided = divided_box(2, 1);
  const auto [inner, rim] = top_points(divided, first_new);
  // Down by 0.75: the tets under a top point are 0.5 high, so the full move (z = 1.25) inverts
  // them; half of it (z = 1.625) keeps them positive but flat (binary fractions: exact).
  SECTION("orientation alone (the quality rule made permissive): halved") {
    TetMesh mesh = divided;
    SnapOptions options;
    options.target_quality = 1.0;
    options.keep_fraction = 1e-6;
    options.rounds = 1;  // one trial per point (further rounds go on from where it got to)
    SnapReport report;
    snap_boundary_points(mesh, first_new, {{6, std::make_shared<TopProjector>(2.0, -0.75, false)}}, options, report);
    require_valid(mesh);
    CHECK(report.moved == 0);
    CHECK(report.moved_partly > 0);
    std::size_t halved = 0;
    for (Index v : inner) {
      const double z = mesh.points[v].z;
      CHECK((z == 1.625 || z == 1.8125 || z == 2.0));
      halved += z == 1.625;
    }
    // The first top point in id order has its whole neighbourhood at z = 2: it goes half way.
    CHECK(halved > 0);
    CHECK(test::mesh_volume(mesh) - test::mesh_volume(divided) == Approx(report.volume_change).epsilon(1e-12));
    CHECK(report.volume_change < 0.0);
  }
  SECTION("the default rule: no tet flattened below half the star's worst quality") {
    TetMesh mesh = divided;
    SnapOptions options;
    options.rounds = 1;
    SnapReport report;
    snap_boundary_points(mesh, first_new, {{6, std::make_shared<TopProjector>(2.0, -0.75, false)}}, options, report);
    require_valid(mesh);
    CHECK(report.moved == 0);
    // Whatever it took keeps every star above the floor; a quarter of the way at most.
    for (Index v : inner) CHECK(mesh.points[v].z >= 1.8125);
    double worst_before = HUGE_VAL, worst_after = HUGE_VAL;
    for (Index t = 0; t < mesh.tets.size(); ++t) {
      const auto a = divided.corners(t), b = mesh.corners(t);
      worst_before = std::min(worst_before, repair::tet_quality(a[0], a[1], a[2], a[3]));
      worst_after = std::min(worst_after, repair::tet_quality(b[0], b[1], b[2], b[3]));
    }
    CHECK(worst_after >= 0.5 * worst_before * 0.5);  // each point keeps half of its star's; stars overlap

    // More rounds go on from there: never past the target, valid, the volume as reported.
    TetMesh more = divided;
    snap_boundary_points(more, first_new, {{6, std::make_shared<TopProjector>(2.0, -0.75, false)}}, SnapOptions{}, report);
    require_valid(more);
    for (Index v : inner) CHECK((more.points[v].z >= 1.25 && more.points[v].z <= mesh.points[v].z));
    CHECK(test::mesh_volume(more) - test::mesh_volume(divided) == Approx(report.volume_change).epsilon(1e-12));
  }
}

TEST_CASE("snap: a target outside the mesh's reach of validity is refused outright, the point stays", "[refine]") {
  const std::size_t first_new = test::box_mesh(2).points.size();
  const TetMesh divided = divided_box(2, 1);
  TetMesh mesh = divided;
  SnapOptions options;
  options.target_quality = 1.0;
  options.keep_fraction = 1e-6;
  SnapReport report;
  // Down by 4: even a quarter of the way (z = 1) goes through the layer under the top.
  snap_boundary_points(mesh, first_new, {{6, std::make_shared<TopProjector>(2.0, -4.0, false)}}, options, report);
  require_valid(mesh);
  const auto [inner, rim] = top_points(divided, first_new);
  CHECK(report.moved == 0);
  CHECK(report.moved_partly == 0);
  CHECK(report.left == inner.size());
  CHECK(mesh.points == divided.points);
  CHECK(report.volume_change == 0.0);
}
