// A cut through a tet mesh by an axis-aligned plane, as polygons and as an SVG picture: the
// paper's Figures 9(d) and 10(b), for looking at a mesh instead of reading its statistics.
//
// Each tet the plane crosses gives one polygon (a triangle or a quadrilateral: the plane meets
// 3 or 4 of its edges), coloured by the tet's radius ratio (a colour bar from 0 to 1) or by its
// region tag (a legend of names); the traces of the boundary faces are drawn over them, and a
// scale bar gives the length. `stretch` multiplies the picture's vertical axis (z for x= and
// y= cuts), as coastal sections are drawn. A vertex exactly on the plane counts as above it: a
// tet with a face on the plane gives that face from the side below, one with only an edge or a
// vertex there gives nothing, so the polygons tile the cut once.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace tetfront {

struct SectionPlane {
  int axis = 2;        // 0 x, 1 y, 2 z: the plane is {p[axis] = value}
  double value = 0.0;
};
// "x=1.5", "y=-2", "z=0" (InputError naming the text otherwise).
SectionPlane parse_section_plane(const std::string& text);

struct SectionPolygon {
  Index tet = 0;
  std::vector<std::array<double, 2>> corners;  // in the plane's (u, v) axes, counter-clockwise
};

struct Section {
  SectionPlane plane;
  std::vector<SectionPolygon> polygons;                            // in tet order
  std::vector<std::array<std::array<double, 2>, 2>> boundary_traces;  // segments, boundary face order
  std::vector<Tag> trace_tags;
  double area = 0.0;  // of the polygons together
};

// The plane's in-plane axes: (y, z) for x=, (x, z) for y=, (x, y) for z=.
Section cut_mesh(const TetMesh& mesh, const SectionPlane& plane);

enum class SectionColour { Quality, Tag };

// The boundary seen from above (+z): the faces whose outward normal points up, each filled by
// its tag's colour, the lower drawn first (a coastal domain's free surface shows its plan
// triangulation); with `hide_top_tag` >= 0 every face but that tag's, to see the bed beneath.
// Legend of the tags by name, scale bar.
std::string plan_svg(const TetMesh& mesh, const std::string& title, long hide_top_tag = -1);
std::string section_svg(const TetMesh& mesh, const Section& section, SectionColour colour, double stretch,
                        const std::string& title);

}  // namespace tetfront
