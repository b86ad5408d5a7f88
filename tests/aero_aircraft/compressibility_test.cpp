// Prandtl–Glauert compressibility in Göthert's form: the lift slope's Mach dependence against
// the DATCOM compressible formula, and the 2-D limit 1/β.
#include <catch2/catch.hpp>
#include <cmath>

#include "lattice_cases.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

TEST_CASE("The lift-slope ratio C_La(M)/C_La(0) follows the DATCOM compressible formula (Prandtl-Glauert, DATCOM 4.1.3.2)",
          "[aero_aircraft][compressibility]") {
  // DATCOM's β-dependence is the Göthert rule applied to Helmbold's formula; the lattice applies
  // the same rule exactly, so the ratios differ only by how well Helmbold tracks the lattice
  // between the aspect ratios A and βA: measured 0.1–1.2 %, tolerance 1.5 %.
  for (double A : {6.0, 20.0}) {
    const aircraft_configuration c = single_surface(flat_wing(1.0, 1.0, 0.5 * A, 0.0, 4, 24));
    const double incompressible = lift_slope(aircraft_model(c, 0.0));
    for (double M : {0.3, 0.6, 0.8}) {
      const double beta = std::sqrt(1.0 - M * M);
      const double ratio = lift_slope(aircraft_model(c, M)) / incompressible;
      const double datcom = helmbold_lift_slope(A, beta, 0.0) / helmbold_lift_slope(A, 1.0, 0.0);
      INFO("A " << A << ", M " << M << ": lattice ratio " << ratio << ", DATCOM " << datcom << ", 1/beta " << 1.0 / beta);
      CHECK(ratio == Approx(datcom).epsilon(0.015));
      CHECK(ratio > 1.0);
      CHECK(ratio < 1.0 / beta);  // a finite wing gains less than the 2-D 1/β
    }
  }
}

TEST_CASE("At high aspect ratio the lift slope scales with 1/beta (Prandtl-Glauert rule)",
          "[aero_aircraft][compressibility]") {
  // A = 1000: the section at mid-span is 2-D, c_l(M)/c_l(0) = 1/β to the 0.2 % lifting-line
  // correction (which itself shrinks by β: 2/(βA)).
  const aircraft_configuration c = single_surface(flat_wing(1.0, 1.0, 500.0, 0.0, 2, 80, panel_spacing::half_cosine_tip));
  const aircraft_model m0(c, 0.0), m7(c, 0.7);
  const double d = 1.0 * units::degree;
  const double ratio = m7.flowfield(1.0, d).span_loading(0).front().cl / m0.flowfield(1.0, d).span_loading(0).front().cl;
  CHECK(ratio == Approx(1.0 / std::sqrt(1.0 - 0.49)).epsilon(3e-3));
}

}  // namespace STORESEP_UNITY_ID
