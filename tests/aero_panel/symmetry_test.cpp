// Mirror symmetry (design brief P13): a store body centred under a symmetric pylon at zero
// sideslip has no side force, rolling or yawing moment; with sideslip, the side force changes
// sign with β. A thick pylon (closed, Dirichlet rows, Morino wake) and a thin one (a doublet
// sheet, Neumann rows) each under an on_store body.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "solver_meshes.hpp"
#include "storesep/aero/aircraft/aircraft_configuration.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/units.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;

namespace {
/// A vertical pylon (the wing mesher's planform turned so its span runs along z) above a
/// spheroidal store whose axis is at z = 0.5, both symmetric about y = 0.
surface_mesh store_under_pylon(double thickness) {
  // x → x, y → −z, z → y: the span (y) becomes z (down), the thickness (z) becomes y
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  surface_mesh m = test::solver_meshes::transformed(test::solver_meshes::wing(1.2, 1.2, 0.15, 0.0, thickness, 8, 4), R,
                                                    Eigen::Vector3d(0.3, 0.0, 0.1));
  m.components[0].name = "pylon";
  m.components[0].role = component_role::pylon;
  const surface_mesh store = test::solver_meshes::spheroid(1.5, 0.18, test::full_or_coarse(24, 12), test::full_or_coarse(16, 8),
                                                           Eigen::Vector3d(0.0, 0.0, 0.5), true);
  test::solver_meshes::append_mesh(m, store);
  return m;
}
}  // namespace

TEST_CASE("A store centred under a symmetric pylon at zero sideslip has no side force, rolling or yawing moment",
          "[panel][solver][symmetry][coarse_under_sanitizers]") {
  // The mesh is mirror-symmetric in y = 0 to round-off of cos/sin (the store's angles 2πk/n with
  // n even), so the solution is too: 1e-6 relative (brief P13) is far above the LU's round-off.
  const double V = 150.0, q = 0.5 * 1.0 * V * V;
  for (double thickness : {0.10, 0.0}) {
    const surface_mesh m = store_under_pylon(thickness);
    const panel_method pm(m, 0.5);
    const Eigen::Vector3d cg(0.0, 0.0, 0.5);
    auto loads = [&](double alpha, double beta) {
      onset_flow on;
      on.freestream_A = -V * Eigen::Vector3d(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
      const panel_solution s = pm.solve(on);
      return integrate_pressure(m, s.pressure_coefficient, q, cg, true);
    };
    const double alpha = 3.0 * units::degree;
    const pressure_loads L = loads(alpha, 0.0);
    // scales: q × the store's frontal area, and that times its length
    const double force_scale = q * std::numbers::pi * 0.18 * 0.18, moment_scale = force_scale * 3.0;
    INFO("pylon t/c " << thickness << ": store force " << L.force_A.transpose() << " N, moment " << L.moment_A.transpose()
                      << " N m");
    REQUIRE(std::abs(L.moment_A.y()) > 1e-2 * moment_scale);  // the Munk moment at least
    CHECK(std::abs(L.force_A.y()) <= 1e-6 * force_scale);
    CHECK(std::abs(L.moment_A.x()) <= 1e-6 * moment_scale);
    CHECK(std::abs(L.moment_A.z()) <= 1e-6 * moment_scale);
    // with sideslip the side force appears and flips with β
    const pressure_loads P = loads(alpha, 2.0 * units::degree), N = loads(alpha, -2.0 * units::degree);
    INFO("side force at beta +2 / -2 deg: " << P.force_A.y() << " / " << N.force_A.y() << " N");
    CHECK(std::abs(P.force_A.y()) > 1e-3 * force_scale);
    CHECK(P.force_A.y() == Approx(-N.force_A.y()).epsilon(1e-6));
    CHECK(P.force_A.z() == Approx(N.force_A.z()).epsilon(1e-6));
  }
}

TEST_CASE("The generic store under a centre pylon (paneling.hpp meshes) has no side force, roll or yaw at zero sideslip",
          "[panel][solver][symmetry]") {
  // A mirrored NACA 0010 wing, a NACA 0010 pylon at y = 0 hosted by it (its root open on the
  // wing's lower surface), the generic store (thin cruciform fins) 0.05 m below the pylon, on
  // panel-mesh's paneling; Mach 0.6, α 2°. Zero side force, roll and yaw to 1e-6 of q S L.
  aero::aircraft::aircraft_configuration cfg;
  const auto naca0010 = geometry::airfoil_section{geometry::camber_line::none(), geometry::thickness_distribution::naca_four_digit(), 0.10};
  cfg.surfaces.push_back(geometry::lifting_surface::trapezoidal_wing("wing", Eigen::Vector3d::Zero(), 3.0, 1.5, 4.0,
                                                                     30.0 * units::degree, 0.0, naca0010, true));
  cfg.surfaces.back().spanwise_panels = 6;
  cfg.surfaces.push_back(geometry::lifting_surface::pylon("pylon", Eigen::Vector3d(-0.8, 0.0, 0.0), 1.4, 0.3, naca0010, false));
  cfg.surfaces.back().spanwise_panels = 2;
  paneling_options o;
  o.surface.chordwise = 6;
  o.body.axial = 16;
  o.body.circumferential = 12;
  o.fins.chordwise = 3;
  o.fins.spanwise = 2;
  surface_mesh m = mesh_aircraft(cfg, o);
  const geometry::store_geometry store = aero::generic_store_geometry();
  const double radius = 0.5 * units::feet(1.6667);
  const Eigen::Vector3d cg_A(-1.5 + 0.0, 0.0, 0.3 + 0.05 + radius);
  append(m, placed(mesh_store(store, aero::generic_store_cg_station, o), Eigen::Matrix3d::Identity(), cg_A));
  const panel_method pm(m, 0.6);
  const double V = 200.0, q = 0.5 * 0.7 * V * V, alpha = 2.0 * units::degree;
  onset_flow on;
  on.freestream_A = -V * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
  const panel_solution s = pm.solve(on);
  const pressure_loads L = integrate_pressure(m, s.pressure_coefficient, q, cg_A, true);
  const double force_scale = q * std::numbers::pi * radius * radius, moment_scale = force_scale * store.body.length();
  INFO(m.panel_count() << " panels; store force " << L.force_A.transpose() << " N, moment " << L.moment_A.transpose() << " N m");
  REQUIRE(L.force_A.norm() > 1e-3 * force_scale);  // the wing and pylon load the store
  CHECK(std::abs(L.force_A.y()) <= 1e-6 * force_scale);
  CHECK(std::abs(L.moment_A.x()) <= 1e-6 * moment_scale);
  CHECK(std::abs(L.moment_A.z()) <= 1e-6 * moment_scale);
}

}  // namespace STORESEP_UNITY_ID
