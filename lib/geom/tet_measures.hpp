// Shape measures of one tetrahedron, in floating point (they are measures, not predicates).
//
// Local numbering of a tet (a, b, c, d) = (0, 1, 2, 3):
//   edges    0:ab 1:ac 2:ad 3:bc 4:bd 5:cd
//   faces    i is the face opposite vertex i: 0:(b,c,d) 1:(a,d,c) 2:(a,b,d) 3:(a,c,b)
//            each listed so that its right-hand normal points out of a positive tet.
//   dihedral angle k is the angle at edge k between the two faces that share it.
#pragma once

#include <array>

#include "geom/vec3.hpp"

namespace tetfront {

struct TetMeasures {
  double volume = 0.0;        // signed: positive for a positively oriented tet
  double inradius = 0.0;      // radius of the inscribed sphere
  double circumradius = 0.0;  // radius of the circumscribed sphere (inf for a flat tet)
  double radius_ratio = 0.0;  // rho = 3 inradius / circumradius, 1 for the regular tet, 0 flat
  std::array<double, 6> dihedral_deg{};  // at edges 0..5, in degrees, in [0, 180]
  std::array<double, 6> edge_length{};   // edges 0..5
};

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// The smallest angle of triangle abc, in degrees (atan2 of |cross| and dot: accurate near 0).
double triangle_min_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c);
double tet_radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
TetMeasures measure_tet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace tetfront
