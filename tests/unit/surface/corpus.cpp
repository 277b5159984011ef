// The closed surfaces of the shared corpus (tests/data/corpus, copied from ../shared/corpus):
// each welds, passes every check and orders into the right shells with the README's volume.
// basin.stl's facets all point inward and boxcav.stl's cavities point into the material: the
// ordering must fix both.
#include <catch2/catch.hpp>

#ifdef TETFRONT_HAVE_IO

#include "io/read_surface.hpp"
#include "surface/check.hpp"
#include "surface/orient.hpp"
#include "surface/weld.hpp"

using namespace tetfront;

namespace {

OrderedSurface load_and_order(const std::string& name, WeldReport& weld) {
  const SurfaceMesh soup = read_surface(std::string(TETFRONT_TEST_DATA) + "/corpus/" + name);
  const SurfaceMesh welded = weld_surface(soup, weld_tolerance_from_relative(soup, 1e-9), weld);
  check_surface(welded);
  return order_surface(welded);
}

}  // namespace

TEST_CASE("corpus: sphere.stl is one outer shell of genus 0", "[surface][corpus]") {
  WeldReport weld;
  const OrderedSurface o = load_and_order("sphere.stl", weld);
  CHECK(weld.facets_out == 12180);
  CHECK(weld.points_out == 12180 / 2 + 2);  // Euler: closed genus 0
  REQUIRE(o.shells.size() == 1);
  CHECK(o.shells[0].kind == ShellKind::Outer);
  CHECK(o.shells[0].genus == 0);
  CHECK(enclosed_volume(o) == Approx(4.18498).epsilon(2e-6));
}

TEST_CASE("corpus: torus.stl is one shell of genus 1", "[surface][corpus]") {
  WeldReport weld;
  const OrderedSurface o = load_and_order("torus.stl", weld);
  REQUIRE(o.shells.size() == 1);
  CHECK(o.shells[0].genus == 1);
  CHECK(weld.points_out == 13262 / 2);  // Euler: closed genus 1
  CHECK(enclosed_volume(o) == Approx(2.4120).epsilon(5e-5));
}

TEST_CASE("corpus: boxcav.stl is one outer and two inner shells", "[surface][corpus]") {
  WeldReport weld;
  const OrderedSurface o = load_and_order("boxcav.stl", weld);
  REQUIRE(o.shells.size() == 3);
  int outer = 0, inner = 0;
  for (const ShellInfo& s : o.shells) {
    (s.kind == ShellKind::Outer ? outer : inner) += 1;
    CHECK(s.genus == 0);
    if (s.kind == ShellKind::Inner) {
      CHECK(s.nesting_depth == 1);
      CHECK(s.signed_volume == Approx(-0.2644).epsilon(1e-3));
    }
  }
  CHECK(outer == 1);
  CHECK(inner == 2);
  CHECK(o.facets_flipped > 0);
  CHECK(enclosed_volume(o) == Approx(7.47123).epsilon(2e-6));
  CHECK(enclosed_volume(o.mesh) == Approx(7.47123).epsilon(2e-6));
}

TEST_CASE("corpus: basin.stl (all facets inward) is turned outward", "[surface][corpus]") {
  WeldReport weld;
  const OrderedSurface o = load_and_order("basin.stl", weld);
  REQUIRE(o.shells.size() == 1);
  CHECK(o.shells[0].genus == 0);
  CHECK(o.facets_flipped > 29090 / 2);
  CHECK(enclosed_volume(o) == Approx(7025387.0).epsilon(2e-6));
}

#endif
