// Critical-Mach estimate (Korn equation with simple sweep theory) and the validity warning for
// the transonic WL/AD case (report 003: M 0.95).
#include <catch2/catch.hpp>
#include <cmath>

#include "lattice_cases.hpp"
#include "storesep/aero/aircraft/critical_mach.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;
using namespace storesep::aero::aircraft;

TEST_CASE("Korn's equation gives the textbook drag-divergence and critical Mach numbers (Mason, Configuration Aerodynamics ch. 7)",
          "[aero_aircraft][critical_mach]") {
  // unswept, t/c 0.10, c_l 0.5, κ_A 0.87: M_dd = 0.87 − 0.10 − 0.05 = 0.72; M_crit = M_dd − 0.1077
  CHECK(korn_drag_divergence_mach(0.0, 0.10, 0.5) == Approx(0.72).epsilon(1e-14));
  CHECK(critical_mach_from_drag_divergence(0.72) == Approx(0.72 - std::cbrt(0.1 / 80.0)).epsilon(1e-14));
  CHECK(std::cbrt(0.1 / 80.0) == Approx(0.1077).margin(1e-4));
  // sweep raises it: 30°, same section
  const double c = std::cos(30.0 * units::degree);
  CHECK(korn_drag_divergence_mach(30.0 * units::degree, 0.10, 0.5) ==
        Approx(0.87 / c - 0.10 / (c * c) - 0.05 / (c * c * c)).epsilon(1e-14));
  CHECK(korn_drag_divergence_mach(30.0 * units::degree, 0.10, 0.5) > 0.72);
}

TEST_CASE("The WL/AD wing's critical Mach number is about 0.82 and M 0.95 is flagged as outside the method (report 002 validity)",
          "[aero_aircraft][critical_mach][wlad]") {
  // Wing alone, c_l = 0: quarter-chord sweep tan Λ = 1 − (7.62 − 1.016)/(4·6.604) = 0.75,
  // cos Λ = 0.8: M_dd = 0.87/0.8 − 0.10/0.64 = 0.93125, M_crit = 0.8236.
  wlad_options wing_only;
  wing_only.pylon = false;
  const critical_mach_estimate wing = estimate_critical_mach(wlad_wing_pylon(wing_only), 0.0);
  CHECK(wing.mach_critical == Approx(0.93125 - std::cbrt(0.1 / 80.0)).epsilon(1e-9));
  CHECK(wing.governing_surface == "wing");
  // with the pylon (unswept, t/c 0.10) and the lift of the flight condition, the pylon governs
  const aircraft_model m(wlad_wing_pylon(), 0.95);
  const auto f = m.flowfield(293.0, 0.0);
  const critical_mach_estimate all = estimate_critical_mach(f);
  CHECK(all.mach_critical < wing.mach_critical);
  CHECK(all.governing_surface == "pylon");
  const auto warning = compressibility_warning(all, 0.95);
  REQUIRE(warning.has_value());
  CHECK_THAT(*warning, Catch::Contains("outside its validity") && Catch::Contains("0.95"));
  CHECK_FALSE(compressibility_warning(all, 0.5).has_value());
  // lift lowers the estimate (the c_l/(10 cos³Λ) term)
  const auto lifting = estimate_critical_mach(m.flowfield(293.0, 4.0 * units::degree));
  double wing_min_0 = 1.0, wing_min_4 = 1.0;
  for (const auto& s : all.strips) if (s.surface_name == "wing") wing_min_0 = std::min(wing_min_0, s.mach_critical);
  for (const auto& s : lifting.strips) if (s.surface_name == "wing") wing_min_4 = std::min(wing_min_4, s.mach_critical);
  CHECK(wing_min_4 < wing_min_0);
}

}  // namespace STORESEP_UNITY_ID
