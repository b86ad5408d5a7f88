// The field box's Dirichlet value from the panel method (panel_boundary.hpp, report 000 eq. 4):
// the frames and signs between A axes and the solver's S, against the sphere's exact potential
// Φ = x (1 + R³/(2 r³)) (Lamb §92, U∞ = 1 along +x_S), at incidence and sideslip.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "aero_panel/solver_meshes.hpp"
#include "storesep/aero/full_potential/panel_boundary.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::full_potential;
using storesep::test::full_or_coarse;

TEST_CASE("panel_boundary: the sphere's exact potential in the solver's frame at incidence and sideslip",
          "[aero_full_potential][panel_boundary][coarse_under_sanitizers]") {
  // The flat panels lie inside the sphere by the facet sag δ = R (Δθ)²/8: the paneled body's
  // dipole differs by O(δ/R), decaying as (R/r)² (aero_panel/perturbation_potential_test.cpp):
  // tolerance 2 δ (R/r)² [m], floored at 2e-4 R. A sign or frame error (x_S against u∞, the
  // rotation's transpose) would leave an O(R) error at these points.
  const double R = 0.5, V = 120.0;
  const Eigen::Vector3d centre_A(-1.0, 2.0, 0.3);
  const int rings = full_or_coarse(24, 12);
  const aero::panel::panel_method pm(test::solver_meshes::spheroid(R, R, rings, 2 * rings, centre_A), 0.0);
  const double sag = R * std::pow(std::numbers::pi / rings, 2) / 8.0;
  for (const auto& [alpha, sideslip] : {std::pair{0.0, 0.0}, std::pair{6.0 * units::degree, 3.0 * units::degree}}) {
    aero::panel::onset_flow on;
    on.freestream_A = aero::freestream_in_aircraft_axes(V, alpha, sideslip);
    const aero::panel::panel_solution s = pm.solve(on);
    const panel_boundary b(pm, s, solver_placement::for_flight(alpha, sideslip, centre_A), V);
    Eigen::Matrix3Xd p(3, 0);
    for (double r : {1.5 * R, 2.5 * R, 4.0 * R})
      for (double t : {0.2, 1.0, 1.7, 2.6})
        for (double f : {0.3, 2.0, 4.1}) {
          p.conservativeResize(3, p.cols() + 1);
          p.col(p.cols() - 1) = r * Eigen::Vector3d(std::cos(t), std::sin(t) * std::cos(f), std::sin(t) * std::sin(f));
        }
    Eigen::VectorXd phi;
    b.potentials(p, phi);
    double worst = 0.0;
    for (Eigen::Index k = 0; k < p.cols(); ++k) {
      const double r = p.col(k).norm();
      const double exact = p(0, k) * (1.0 + R * R * R / (2.0 * r * r * r));
      worst = std::max(worst, std::abs(phi[k] - exact) / std::max(2e-4 * R, 2.0 * sag * R * R / (r * r)));
    }
    INFO("alpha " << alpha << ", sideslip " << sideslip << ": max error / tolerance " << worst);
    CHECK(worst <= 1.0);
    CHECK(b.potential(p.col(0)) == phi[0]);
  }
  aero::panel::onset_flow on;
  on.freestream_A = aero::freestream_in_aircraft_axes(V, 0.0, 0.0);
  const aero::panel::panel_solution s = pm.solve(on);
  CHECK_THROWS_AS(panel_boundary(pm, s, solver_placement{}, 0.0), invalid_input);
}

}  // namespace STORESEP_UNITY_ID
