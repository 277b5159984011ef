#include "quality/section.hpp"

#include <catch2/catch.hpp>

#include "box_mesh.hpp"
#include "core/error.hpp"

using namespace tetfront;

TEST_CASE("cut_mesh: a plane through the box gives polygons that tile its cross-section", "[quality][section]") {
  const TetMesh box = test::box_mesh(3);  // [0, 3]^3, 162 tets
  for (const char* text : {"z=1.5", "x=0.25", "y=2.9", "z=1"}) {  // z=1: on a layer of vertices
    INFO(text);
    const Section s = cut_mesh(box, parse_section_plane(text));
    CHECK(s.area == Approx(9.0).epsilon(1e-12));
    for (const SectionPolygon& p : s.polygons) {
      CHECK((p.corners.size() == 3 || p.corners.size() == 4));
      double twice = 0.0;  // counter-clockwise: positive area
      for (std::size_t i = 0; i < p.corners.size(); ++i) {
        const auto& a = p.corners[i];
        const auto& b = p.corners[(i + 1) % p.corners.size()];
        twice += a[0] * b[1] - b[0] * a[1];
      }
      CHECK(twice > 0.0);
    }
    // The boundary's traces run around the square: perimeter 12.
    double perimeter = 0.0;
    for (const auto& t : s.boundary_traces) perimeter += std::hypot(t[1][0] - t[0][0], t[1][1] - t[0][1]);
    CHECK(perimeter == Approx(12.0).epsilon(1e-12));
  }
  CHECK(cut_mesh(box, parse_section_plane("z=4")).polygons.empty());
}

TEST_CASE("section_svg: one polygon per cut tet, a colour bar or a tag legend, a scale bar", "[quality][section]") {
  TetMesh box = test::box_mesh(2);
  box.region_names[1] = "water";
  box.boundary_names[5] = "seabed";
  const Section s = cut_mesh(box, parse_section_plane("y=0.5"));
  const std::string quality = section_svg(box, s, SectionColour::Quality, 1.0, "box");
  std::size_t polygons = 0;
  for (std::size_t at = quality.find("<polygon"); at != std::string::npos; at = quality.find("<polygon", at + 1))
    ++polygons;
  CHECK(polygons == s.polygons.size());
  CHECK(quality.find("radius ratio") != std::string::npos);
  CHECK(quality.find("box: cut at y = 0.5") != std::string::npos);
  const std::string tags = section_svg(box, s, SectionColour::Tag, 10.0, "box");
  CHECK(tags.find("region water") != std::string::npos);
  CHECK(tags.find("boundary seabed") != std::string::npos);
  CHECK(tags.find("z x 10") != std::string::npos);
  CHECK(tags == section_svg(box, s, SectionColour::Tag, 10.0, "box"));  // deterministic
}

TEST_CASE("parse_section_plane: x=, y=, z= and a number, or an error naming the text", "[quality][section]") {
  const SectionPlane p = parse_section_plane("x=-2.5");
  CHECK(p.axis == 0);
  CHECK(p.value == -2.5);
  for (const char* bad : {"w=1", "z", "z=", "z=abc", "z=1x", "xy=1", "z=nan"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_section_plane(bad), InputError);
  }
}
