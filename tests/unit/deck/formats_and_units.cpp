// Output format names and extensions, length units, and the Courant spacing rule.
#include <catch2/catch.hpp>

#include <cmath>

#include "deck/deck.hpp"

using namespace tetfront;
using namespace tetfront::deck;

TEST_CASE("format_from_extension: .msh is MSH 2.2, TetGen from .node or .ele", "[deck]") {
  CHECK(format_from_extension("a.msh") == MeshFormat::Msh22);
  CHECK(format_from_extension("dir/a.vtu") == MeshFormat::Vtu);
  CHECK(format_from_extension("a.mesh") == MeshFormat::Medit);
  CHECK(format_from_extension("a.node") == MeshFormat::TetGen);
  CHECK(format_from_extension("a.ele") == MeshFormat::TetGen);
  CHECK_FALSE(format_from_extension("a.stl").has_value());
  CHECK_FALSE(format_from_extension("msh").has_value());
}

TEST_CASE("format_from_name: aliases, and names round-trip", "[deck]") {
  CHECK(format_from_name("msh2") == MeshFormat::Msh22);
  CHECK(format_from_name("msh4") == MeshFormat::Msh41);
  CHECK_FALSE(format_from_name("msh3").has_value());
  for (MeshFormat f : {MeshFormat::Msh22, MeshFormat::Msh41, MeshFormat::Vtu, MeshFormat::Medit, MeshFormat::TetGen})
    CHECK(format_from_name(format_name(f)) == f);
}

TEST_CASE("courant_spacing: dl = sqrt(g h) dt / C, in metres", "[deck]") {
  const CourantSpec courant{0.9, 2.0, 9.81, std::nullopt};
  // 10 m of water: wave speed sqrt(98.1) = 9.90 m/s; in 2 s a wave crosses 19.8 m; C = 0.9.
  CHECK(courant_spacing(courant, 10.0) == Approx(std::sqrt(9.81 * 10.0) * 2.0 / 0.9));
  // Deeper water, faster waves, larger cells; a smaller Courant number, larger cells too.
  CHECK(courant_spacing(courant, 40.0) == Approx(2.0 * courant_spacing(courant, 10.0)));
  CHECK(courant_spacing(CourantSpec{0.45, 2.0, 9.81, std::nullopt}, 10.0) ==
        Approx(2.0 * courant_spacing(courant, 10.0)));
}

TEST_CASE("metres_per_unit: the accepted units", "[deck]") {
  CHECK(metres_per_unit("m") == 1.0);
  CHECK(metres_per_unit("km") == 1000.0);
  CHECK(metres_per_unit("ft") == 0.3048);
  CHECK_THROWS_AS(metres_per_unit("furlong"), InternalError);
}
