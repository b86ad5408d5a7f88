// The Morino panel method (aero/panel/panel_method.hpp) on a sphere in uniform flow against the
// exact potential flow (Lamb, Hydrodynamics §92): Cp(θ) = 1 − (9/4) sin²θ, φ = −(U R/2) cos θ on
// the surface (u∞ = −U x̂, θ from +x: the upstream stagnation point), zero force; convergence with the paneling and
// bit-identical results for any thread count.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "solver_meshes.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::test::full_or_coarse;

namespace {
struct sphere_errors {
  std::size_t panels = 0;
  double cp = 0.0, potential = 0.0, force = 0.0;
};

/// A sphere of radius R with `rings` panel rows in θ (uniform) and 2 rings around, in
/// u∞ = −U x̂ (the stagnation point at +x, θ measured from +x).
sphere_errors sphere_case(int rings, int threads = 0) {
  const double R = 0.7, U = 30.0;
  const surface_mesh m = test::solver_meshes::spheroid(R, R, rings, 2 * rings);
  panel_method_options o;
  o.threads = threads;
  const panel_method pm(m, 0.0, o);
  onset_flow on;
  on.freestream_A = {-U, 0.0, 0.0};
  const panel_solution s = pm.solve(on);
  sphere_errors e;
  e.panels = m.panel_count();
  for (std::size_t i = 0; i < m.panel_count(); ++i) {
    const Eigen::Vector3d c = pm.physical_panels()[i].centroid;
    const double cos_t = c.x() / c.norm(), sin2 = 1.0 - cos_t * cos_t;
    e.cp = std::max(e.cp, std::abs(s.pressure_coefficient[static_cast<Eigen::Index>(i)] - (1.0 - 2.25 * sin2)));
    // φ = −U R³ cos θ / (2 r²) for u∞ = −U x̂ with θ from +x, on the surface −U R cos θ / 2
    e.potential = std::max(e.potential, std::abs(s.doublet[static_cast<Eigen::Index>(i)] + 0.5 * U * R * cos_t) / (U * R));
  }
  const double q = 0.5 * 1.225 * U * U;
  e.force = integrate_pressure(m, s.pressure_coefficient, q, Eigen::Vector3d::Zero(), false).force_A.norm() /
            (q * std::numbers::pi * R * R);
  return e;
}
}  // namespace

TEST_CASE("Sphere in uniform flow: Cp = 1 - 9/4 sin^2(theta) within 0.02 at about 1,600 panels, zero force (Lamb §92)",
          "[panel][solver][coarse_under_sanitizers]") {
  // Flat constant-strength panels and a Green–Gauss surface gradient of μ: the Cp error falls
  // at second order on this uniform-θ paneling (0.0013 measured at 1,568 panels); the brief's
  // §4.1 bound is 0.02. The force of a closed body vanishes by symmetry of the paneling and of
  // Σ n dA = 0 (round-off, 1e-16 measured); 1e-3 is the brief's bound.
  const int rings = full_or_coarse(28, 12);
  const sphere_errors e = sphere_case(rings);
  INFO(e.panels << " panels: max |dCp| " << e.cp << ", max |mu - phi| / (U R) " << e.potential << ", |F|/(q pi R^2) "
                << e.force);
  if (!test::coarse_under_sanitizers) {
    CHECK(e.panels == 1568);
    CHECK(e.cp <= 0.02);
  } else {
    CHECK(e.cp <= 0.05);
  }
  CHECK(e.potential <= 2e-3);  // φ = μ (report 000 eq. 6): 2.3e-4 measured at 1,568 panels
  CHECK(e.force <= 1e-3);
}

TEST_CASE("Sphere: the Cp error falls at an observed order >= 1 over three panelings",
          "[panel][solver][convergence][coarse_under_sanitizers]") {
  // The method is first order (piecewise-constant μ, flat panels) at worst; on a smooth
  // uniform paneling the error is measured at about second order (2.4, 2.2 between 10/14/20
  // rings). h ∝ 1/rings.
  const std::vector<int> rings = test::coarse_under_sanitizers ? std::vector<int>{6, 8, 11} : std::vector<int>{10, 14, 20};
  std::vector<double> err;
  for (int n : rings) {
    const sphere_errors e = sphere_case(n);
    err.push_back(e.cp);
    WARN("sphere, " << e.panels << " panels: max |dCp| = " << e.cp);
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double order = std::log(err[i - 1] / err[i]) / std::log(static_cast<double>(rings[i]) / rings[i - 1]);
    INFO("max |dCp| " << err[i - 1] << " -> " << err[i] << ": observed order " << order);
    CHECK(order >= 1.0);
  }
}

TEST_CASE("Panel method results are bit-identical for one and two threads", "[panel][solver]") {
  const surface_mesh m = test::solver_meshes::spheroid(1.0, 0.5, 10, 12);
  panel_method_options one, two;
  one.threads = 1;
  two.threads = 2;
  const panel_method a(m, 0.3, one), b(m, 0.3, two);
  onset_flow on;
  on.freestream_A = {-50.0, 3.0, -4.0};
  const panel_solution sa = a.solve(on), sb = b.solve(on);
  CHECK(sa.doublet == sb.doublet);
  CHECK(sa.source == sb.source);
  CHECK(sa.pressure_coefficient == sb.pressure_coefficient);
  CHECK(sa.surface_velocity == sb.surface_velocity);
  Eigen::Matrix3Xd pts(3, 40), va, vb;
  for (int k = 0; k < 40; ++k) pts.col(k) = Eigen::Vector3d(-2.0 + 0.1 * k, 0.3, 0.9);
  a.perturbation_velocities(sa, pts, va);
  b.perturbation_velocities(sb, pts, vb);
  CHECK(va == vb);
}

TEST_CASE("The field velocity of the sphere solution matches the exact dipole field", "[panel][solver][coarse_under_sanitizers]") {
  // Outside the sphere the perturbation is the dipole u = (U R³/2) ∇(cos θ / r²); at 1.5 R
  // and beyond, the panel field is within the surface error (measured 0.2 % of U at 800 panels).
  const double R = 1.0, U = 10.0;
  const int rings = full_or_coarse(20, 10);
  const surface_mesh m = test::solver_meshes::spheroid(R, R, rings, 2 * rings);
  const panel_method pm(m, 0.0);
  onset_flow on;
  on.freestream_A = {-U, 0.0, 0.0};
  const panel_solution s = pm.solve(on);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1.5, 0.0, 0.0), Eigen::Vector3d(0.0, 1.6, 0.3), Eigen::Vector3d(1.2, -1.0, 2.0)}) {
    // φ = −(U R³/2) x / r³ for u∞ = −U x̂
    const double r = p.norm();
    const Eigen::Vector3d exact = -0.5 * U * R * R * R * (Eigen::Vector3d::UnitX() / (r * r * r) - 3.0 * p.x() * p / std::pow(r, 5));
    const Eigen::Vector3d u = pm.perturbation_velocity(s, p);
    INFO("at " << p.transpose() << ": panel " << u.transpose() << ", exact " << exact.transpose());
    CHECK((u - exact).norm() <= (test::coarse_under_sanitizers ? 2e-2 : 5e-3) * U);
  }
}

TEST_CASE("Panel method input errors name the field before any work", "[panel][solver]") {
  const surface_mesh m = test::solver_meshes::spheroid(1.0, 1.0, 6, 8);
  CHECK_THROWS_AS(panel_method(m, 1.0), invalid_input);
  CHECK_THROWS_WITH(panel_method(m, -0.1), Catch::Contains("mach"));
  panel_method_options o;
  o.wake_length = -1.0;
  CHECK_THROWS_WITH(panel_method(m, 0.0, o), Catch::Contains("panel_method.wake_length"));
  surface_mesh bad = m;
  bad.panels[3][1] = 100000;
  CHECK_THROWS_WITH(panel_method(bad, 0.0), Catch::Contains("mesh.panels[3]"));
  const panel_method pm(m, 0.0);
  CHECK_THROWS_WITH(pm.solve(onset_flow{}), Catch::Contains("onset.freestream_A"));
}

}  // namespace STORESEP_UNITY_ID
