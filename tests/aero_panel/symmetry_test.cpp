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
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/units.hpp"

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
  const surface_mesh store = test::solver_meshes::spheroid(1.5, 0.18, 24, 16, Eigen::Vector3d(0.0, 0.0, 0.5), true);
  test::solver_meshes::append_mesh(m, store);
  return m;
}
}  // namespace

TEST_CASE("A store centred under a symmetric pylon at zero sideslip has no side force, rolling or yawing moment",
          "[panel][solver][symmetry]") {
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

}  // namespace STORESEP_UNITY_ID
