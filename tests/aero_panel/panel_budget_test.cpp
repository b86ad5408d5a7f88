// The dense system's guard (panel_method_options::max_panels): a paneling above the budget is
// refused before any work, naming the key, the count and the memory it would take.
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <string>

#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/core/error.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;

TEST_CASE("panel_method refuses a paneling above max_panels before any work", "[aero_panel][budget]") {
  const revolution_profile p = spheroid_profile(1.0, 1.0, 8);
  const surface_mesh sphere = mesh_revolution("sphere", component_role::other, p.station, p.radius, 12,
                                              Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX());
  const std::size_t n = sphere.panel_count();
  panel_method_options o;
  o.max_panels = static_cast<int>(n) - 1;
  try {
    panel_method m(sphere, 0.0, o);
    FAIL("no error for " << n << " panels above max_panels " << o.max_panels);
  } catch (const invalid_input& e) {
    CHECK(e.field() == "mesh.panels");
    CHECK(e.value() == std::to_string(n));
    CHECK(std::string(e.what()).find("at most max_panels = " + std::to_string(n - 1)) != std::string::npos);
  }
  o.max_panels = static_cast<int>(n);
  CHECK_NOTHROW(panel_method(sphere, 0.0, o));
  o.max_panels = 0;
  CHECK_THROWS_AS(panel_method(sphere, 0.0, o), invalid_input);
}

}  // namespace STORESEP_UNITY_ID
