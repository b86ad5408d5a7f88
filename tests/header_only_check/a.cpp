// The header-only form (core/config.hpp, no STORESEP_SEPARATE_COMPILATION): two translation
// units (a.cpp, b.cpp) include every header with an implementation file (headers.hpp) and link
// into one program, which fails to link if a definition is not `inline`. The program then
// evaluates a small vortex lattice in both units and checks:
//  - flow tangency at every control point by direct evaluation of the field (the solved
//    system's residual; 1e-11, as tests/aero_aircraft/vortex_lattice_test.cpp: rounding in the LU solve of 96 unknowns);
//  - the same lift coefficient and field from both units, bit for bit (one definition);
//  - C_L within 10 % of the Helmbold lift slope 2πA/(2 + √(A² β² + 4)) × α (DATCOM §4.1.3.2)
//    for A = 6, β = √(1 − 0.3²): a coarse 4 × 12 lattice is within a few per cent of it.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "check_case.hpp"

int main() {
  using namespace storesep::header_only_check;
  const storesep::aero::aircraft::aircraft_flowfield f = rectangular_wing_model().flowfield(airspeed, alpha);
  const double cl = f.lift_coefficient(), residual = f.tangency_residual();
  const Eigen::Vector3d q = f.perturbation_velocity(Eigen::Vector3d(-0.5, 0.0, 1.0));
  const double A = 6.0, beta = std::sqrt(1.0 - 0.3 * 0.3);
  const double helmbold = 2.0 * std::numbers::pi * A / (2.0 + std::sqrt(A * A * beta * beta + 4.0)) * alpha;
  std::printf("C_L = %.17g (b.cpp: %.17g), Helmbold %.6g, tangency residual %.3g\n", cl, lift_coefficient_in_b(),
              helmbold, residual);
  int failures = 0;
  if (!(residual < 1e-11)) ++failures, std::puts("FAIL: tangency residual");
  if (cl != lift_coefficient_in_b() || q != velocity_below_wing_in_b()) ++failures, std::puts("FAIL: a.cpp != b.cpp");
  if (!(std::abs(cl - helmbold) < 0.1 * helmbold)) ++failures, std::puts("FAIL: C_L against Helmbold");
  return failures == 0 ? 0 : 1;
}
