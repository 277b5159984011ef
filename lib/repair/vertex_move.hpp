// Moving one vertex to a better place: the paper's sliver repairs of types (b) and (c) (move a
// vertex to open the sliver), and the per-vertex step of every smoothing method.
//
// A vertex v is seen through its link: the faces opposite v in the tets around it, each listed
// (f0, f1, f2) so that (v, f0, f1, f2) is a positive tet (for tet t with v at local index i,
// the link face is tet_face(t, i)). Moving v to p changes exactly the tets (p, f0, f1, f2); a
// position is valid when every one of them is positive by exact orient3d, which also means the
// star still tiles the same region (it is star-shaped from p).
//
// optimize_point() maximises the star's worst quality (tet_quality.hpp) by non-smooth ascent
// (Freitag, Jones & Plassmann 1995): the gradient of the worst tet's quality (the two worst when
// they are close, which is where the maximum of a minimum usually sits), a line search that
// halves the step until the worst quality rises. Cost: O(#link x iterations), about 10 x 24
// quality evaluations for an interior vertex.
#pragma once

#include <array>
#include <vector>

#include "geom/vec3.hpp"
#include "repair/tet_quality.hpp"

namespace tetfront::repair {

using LinkFace = std::array<Vec3, 3>;

// The smallest quality of (p, f0, f1, f2) over the link (kInvertedQuality if any is inverted).
double link_min_quality(const std::vector<LinkFace>& link, const Vec3& p);
// The same and the sum of the radius ratios (for "mean rises" rules: the mean rho is what a
// user measures, and summing rho instead of q lifts it by 0.002-0.003 on the corpus at the same
// worst). Stops early, with min below `floor`, at the first tet under `floor`: the caller
// rejects such a position anyway.
struct LinkQuality {
  double min = 0.0;
  double sum = 0.0;
};
LinkQuality link_quality(const std::vector<LinkFace>& link, const Vec3& p, double floor = kInvertedQuality);

// Every (p, f0, f1, f2) positive by exact orient3d.
bool link_valid_exact(const std::vector<LinkFace>& link, const Vec3& p);

struct PointSearch {
  int max_iterations = 12;  // ascent steps
  int max_halvings = 10;    // step halvings in one line search
};

struct PointResult {
  Vec3 position;
  double min_quality = 0.0;  // the star's worst quality at `position`
};

// The position near `start` that the ascent reaches, never worse than `start` (returns `start`
// when no step raises the worst quality). The result is float-valid; the caller checks it exactly.
PointResult optimize_point(const std::vector<LinkFace>& link, const Vec3& start, const PointSearch& search = {});


// Optimal-Delaunay-triangulation target (Chen & Holst 2004): the volume-weighted mean of the
// circumcentres of the star's tets with v at p. Moves v to where the star's interpolation
// error is smallest; it is what lifts CGAL's mean radius ratio.
Vec3 link_odt_target(const std::vector<LinkFace>& link, const Vec3& p);

}  // namespace tetfront::repair
