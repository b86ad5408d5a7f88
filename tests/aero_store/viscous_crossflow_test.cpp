// Jorgensen's viscous crossflow (NASA TR R-474 eq. 2.12) for a body alone: the distributed model
// reproduces the closed form, side-on it is the crossflow drag alone, and at small incidence
// the slender-body slope remains.
#include <cmath>
#include <numbers>

#include "store_query.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using aero::slender_body_aero;
using aero::uniform_flowfield;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double ln = 0.45, R = 0.05, lc = 0.75;  // ogive-cylinder, l/d = 12

geometry::store_geometry ogive_cylinder() {
  geometry::store_geometry g;
  g.body.tangent_ogive_nose(ln, R).cylinder(lc);
  return g;  // S_ref = π R² = S_b
}
double planform_over_reference() {
  return (test::tangent_ogive_planform(ln, R) + 2 * R * lc) / (pi * R * R);
}
}  // namespace

TEST_CASE("Jorgensen's normal force at 90 degrees is the crossflow drag eta C_dc S_p/S_ref (NASA TR R-474 eq. 2.12)",
          "[aero_store][viscous_crossflow]") {
  const double M = 0.5, eta = aero::store::crossflow_drag_proportionality(12.0);
  // Fig. 4 at l/d = 12 and Fig. 1 at M_c = 0.5 as tabulated (readings of the figures).
  CHECK(eta == Approx(0.700).margin(1e-12));
  CHECK(aero::store::crossflow_drag_coefficient(0.5) == Approx(1.33).margin(1e-12));
  CHECK(aero::store::crossflow_drag_coefficient(0.1) == Approx(1.20).margin(1e-12));
  const double Sp = planform_over_reference();
  // Closed form: sin 2α = 0 at 90°, the crossflow term alone.
  CHECK(aero::store::jorgensen_normal_force(pi / 2, M, 1.0, Sp, eta) ==
        Approx(eta * 1.33 * Sp).epsilon(1e-12));
  // The distributed model side-on: U = 0 removes the slender-body term; every station sees
  // M_c = M. Gauss integrates the ogive's planform to ~1e-9 of the closed form.
  const auto f = test::flight_at_mach(M);
  const slender_body_aero<double, uniform_flowfield> m(ogive_cylinder(), 0.0, {}, uniform_flowfield(f.airspeed));
  REQUIRE(m.crossflow_eta() == Approx(eta).margin(1e-12));
  const auto c = test::coefficients_at(m, test::store_at(pi / 2), f, test::cg_at(0.6));
  CHECK(c.CN == Approx(eta * 1.33 * Sp).epsilon(1e-8));
}

TEST_CASE("The distributed viscous crossflow equals Jorgensen's closed form at any incidence in a uniform stream, and its slope at small incidence is the slender-body 2 S_b/S_ref (NASA TR R-474)",
          "[aero_store][viscous_crossflow]") {
  const double M = 0.8;
  const auto f = test::flight_at_mach(M);
  const auto mp = test::cg_at(0.6);
  const slender_body_aero<double, uniform_flowfield> m(ogive_cylinder(), 0.0, {}, uniform_flowfield(f.airspeed));
  const double eta = m.crossflow_eta(), Sp = planform_over_reference();
  for (double deg : {2.0, 10.0, 25.0, 40.0, 60.0, 80.0}) {
    const double a = deg * pi / 180;
    const auto c = test::coefficients_at(m, test::store_at(a), f, mp);
    INFO("alpha " << deg << " deg");
    // No boattail, so S_e = S_b: both terms agree exactly up to the ogive's planform quadrature.
    CHECK(c.CN == Approx(aero::store::jorgensen_normal_force(a, M, 1.0, Sp, eta)).epsilon(1e-8));
  }
  // Slope at α = 0: 2 S_b/S_ref. The crossflow term s|s| adds η C_dc (S_p/S_ref) h to the central
  // difference (≈ 15 h), so with h = 1e-7 the tolerance is 1e-6 relative.
  const double h = 1e-7;
  const double slope = (test::coefficients_at(m, test::store_at(h), f, mp).CN -
                        test::coefficients_at(m, test::store_at(-h), f, mp).CN) / (2 * h);
  CHECK(slope == Approx(2.0).epsilon(1e-6));
  // Viscous off: the same slope, and at 25° only the slender-body sin 2α remains.
  aero::slender_body_options off;
  off.viscous.enabled = false;
  const slender_body_aero<double, uniform_flowfield> p(ogive_cylinder(), 0.0, {}, uniform_flowfield(f.airspeed), off);
  CHECK(test::coefficients_at(p, test::store_at(25 * pi / 180), f, mp).CN ==
        Approx(std::sin(50 * pi / 180)).epsilon(1e-12));
}

TEST_CASE("The crossflow drag tables interpolate Jorgensen's figures and hold their end values (NASA TR R-474 Figs. 1 and 4)",
          "[aero_store][viscous_crossflow]") {
  using aero::store::crossflow_drag_coefficient;
  using aero::store::crossflow_drag_proportionality;
  CHECK(crossflow_drag_coefficient(0.0) == 1.20);
  CHECK(crossflow_drag_coefficient(-1.0) == 1.20);
  CHECK(crossflow_drag_coefficient(0.45) == Approx(0.5 * (1.27 + 1.33)).margin(1e-12));
  CHECK(crossflow_drag_coefficient(1.0) == Approx(1.99).margin(1e-12));
  CHECK(crossflow_drag_coefficient(10.0) == Approx(1.27).margin(1e-12));
  CHECK(crossflow_drag_proportionality(1.0) == Approx(0.573).margin(1e-12));
  CHECK(crossflow_drag_proportionality(50.0) == Approx(0.815).margin(1e-12));
  CHECK(crossflow_drag_proportionality(5.0) == Approx(0.5 * (0.609 + 0.641)).margin(1e-12));
}

}  // namespace STORESEP_UNITY_ID
