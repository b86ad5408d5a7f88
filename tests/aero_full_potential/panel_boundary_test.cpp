// The field box's Dirichlet value from the panel method (panel_boundary.hpp, report 000 eq. 4):
// the frames and signs between A axes and the solver's S, against the sphere's exact potential
// Φ = x (1 + R³/(2 r³)) (Lamb §92, U∞ = 1 along +x_S), at incidence and sideslip.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "aero_panel/solver_meshes.hpp"
#include "field_fixtures.hpp"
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

TEST_CASE("panel_boundary as the field box's Dirichlet value: the unit sphere at M 0 as with the exact dipole far field",
          "[aero_full_potential][panel_boundary][fp3d][coarse_under_sanitizers]") {
  // The same cut-cell field (quarter box, half-width 2R, R/6) with two box values: the dipole
  // measured from the field (exact for the sphere at M 0, sphere_full_potential_test.cpp) and
  // the panel method's potential (24 rings: its error at the box faces is 2 δ (R/r)² ≈ 1e-3 R,
  // δ the facet sag). The wall speed inside feels the box value's error attenuated ((R/L)³ ≈
  // 1/8 for the dipole it carries): q_eq within 0.1 % of the dipole's; both are the field's
  // own −1.4 % from 1.5 at R/6. Measured: 1.47947 (dipole) and 1.47934 (panels), −0.009 %.
  using namespace storesep::test::fp3d;
  const int n = full_or_coarse(6, 4);
  const cut_cells cells(box_grid(quarter_box(1.0 / n, 2.0)), implicit_body::sphere(Eigen::Vector3d::Zero(), 1.0));
  field_solver with_dipole(cells, {});
  REQUIRE(with_dipole.solve().converged);
  const double dipole_q = equator_speed(with_dipole.surface());

  const aero::panel::panel_method pm(test::solver_meshes::spheroid(1.0, 1.0, 24, 48), 0.0);
  aero::panel::onset_flow on;
  on.freestream_A = aero::freestream_in_aircraft_axes(100.0, 0.0, 0.0);
  const aero::panel::panel_solution sol = pm.solve(on);
  const panel_boundary boundary(pm, sol, solver_placement::for_flight(0.0, 0.0, Eigen::Vector3d::Zero()), 100.0);
  field_solver_settings s;
  s.boundary_potentials = [&](const Eigen::Matrix3Xd& p, Eigen::VectorXd& out) { boundary.potentials(p, out); };
  field_solver with_panels(cells, s);
  REQUIRE(with_panels.solve().converged);
  const double panel_q = equator_speed(with_panels.surface());
  INFO("q_eq: dipole far field " << dipole_q << ", panel boundary " << panel_q << " (" << 100 * (panel_q / dipole_q - 1) << " %)");
  CHECK(panel_q == Approx(dipole_q).epsilon(1e-3));
  CHECK(panel_q == Approx(1.5).epsilon(full_or_coarse(0.02, 0.04)));

  // bad boundary values are refused before any work, naming the key
  field_solver_settings bad;
  bad.boundary_potentials = [](const Eigen::Matrix3Xd& p, Eigen::VectorXd& out) {
    out = p.row(0).transpose();
    out[0] = std::nan("");
  };
  CHECK_THROWS_WITH(field_solver(cells, bad), Catch::Contains("field_solver.boundary_potentials"));
  bad.boundary_potentials = [](const Eigen::Matrix3Xd&, Eigen::VectorXd& out) { out.resize(3); };
  CHECK_THROWS_WITH(field_solver(cells, bad), Catch::Contains("one potential per box face"));
}

}  // namespace STORESEP_UNITY_ID
