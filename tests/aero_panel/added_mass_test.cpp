// A sphere accelerating from rest in still air: the unsteady Bernoulli pressure
// p − p∞ = −ρ ∂φ/∂t gives the force F = −m_a a with the added mass m_a = ½ ρ (4/3) π R³
// (Lamb, Hydrodynamics §92; design brief §4.1). ∂φ/∂t at fixed geometry is the solution for the
// acceleration as onset (φ is linear in the onset): panel_method::potential_rate. The sphere is
// an on_store component, so this also checks report 000 eq. 8's sign (σ = −(u∞ − V^l)·n).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "solver_meshes.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::test::full_or_coarse;

TEST_CASE("An accelerating sphere feels its added mass 1/2 rho (4/3) pi R^3 through the unsteady Bernoulli pressure",
          "[panel][solver][coarse_under_sanitizers]") {
  // Tolerance ±1 % (brief §4.1). The force is ρ ∫ ∂φ/∂t n dS over flat panels inscribed in the
  // sphere: measured −0.65 % at 800 panels, falling at second order with the paneling (the
  // surface potential converges like the sphere test's, 2.1e-4 U R at 1,568 panels).
  const double R = 0.4, rho = 1.2;
  const int rings = full_or_coarse(28, 12);
  const surface_mesh m = test::solver_meshes::spheroid(R, R, rings, 2 * rings, Eigen::Vector3d(1.0, -2.0, 0.5), true);
  const panel_method pm(m, 0.0);
  const double added_mass = 0.5 * rho * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  for (const Eigen::Vector3d& a : {Eigen::Vector3d(3.0, 0.0, 0.0), Eigen::Vector3d(0.0, -1.0, 2.0)}) {
    onset_flow rate;  // d/dt of the onset: the store's acceleration, no freestream
    rate.store_velocity_A = a;
    rate.store_cg_A = Eigen::Vector3d(1.0, -2.0, 0.5);
    const Eigen::VectorXd phi_t = pm.potential_rate(rate);
    // p − p∞ = −ρ ∂φ/∂t at the instant of rest (no ½|∇φ|² term): integrate_pressure with q = 1, Cp = p
    const Eigen::VectorXd p = -rho * phi_t;
    const pressure_loads L = integrate_pressure(m, p, 1.0, rate.store_cg_A, true);
    const Eigen::Vector3d expected = -added_mass * a;
    INFO(m.panel_count() << " panels, a = " << a.transpose() << ": F = " << L.force_A.transpose() << " N, exact "
                         << expected.transpose() << " N");
    CHECK((L.force_A - expected).norm() <= (test::coarse_under_sanitizers ? 3e-2 : 1e-2) * expected.norm());
    CHECK(L.moment_A.norm() <= 1e-6 * expected.norm() * R);  // a sphere: no moment about its centre
  }
  // moving fixed components are not moved: the same rate on a non-store sphere gives nothing
  surface_mesh fixed = m;
  fixed.components[0].on_store = false;
  onset_flow rate;
  rate.store_velocity_A = {3.0, 0.0, 0.0};
  CHECK(panel_method(fixed, 0.0).potential_rate(rate).norm() == 0.0);
}

TEST_CASE("A translating store and the equivalent freestream give the same surface velocity relative to the body (report 000 eq. 8)",
          "[panel][solver]") {
  // The store moving with V^l through still air relative to A sees the air at −V^l; with u∞ it
  // sees u∞ − V^l: the singularity strengths and relative velocities must equal those of a
  // fixed body in u∞ − V^l. A rotation Ω about the CG adds −Ω × (x − x_cg).
  const surface_mesh m = test::solver_meshes::spheroid(1.0, 0.3, 16, 12, Eigen::Vector3d(0.2, 0.0, 1.0), true);
  const panel_method pm(m, 0.0);
  onset_flow moving, equivalent;
  moving.freestream_A = {-100.0, 0.0, 5.0};
  moving.store_velocity_A = {0.0, 2.0, 7.0};
  equivalent.freestream_A = moving.freestream_A - moving.store_velocity_A;
  // the store sees u∞ − V^l; the Cp reference stays |u∞| in `moving`, |u∞ − V^l| in `equivalent`
  const panel_solution a = pm.solve(moving), b = pm.solve(equivalent);
  CHECK((a.doublet - b.doublet).norm() <= 1e-12 * b.doublet.norm());
  CHECK((a.surface_velocity - b.surface_velocity).norm() <= 1e-12 * b.surface_velocity.norm());
  // Cp = (|V_rel|² − |q|²)/V∞²: the same pressure p − p∞ up to the moving frame's reference
  const double va = moving.freestream_A.squaredNorm(), vb = equivalent.freestream_A.squaredNorm();
  const Eigen::VectorXd pa = a.pressure_coefficient * va, pb = b.pressure_coefficient * vb;
  CHECK((pa - pb).norm() <= 1e-9 * pb.norm());
  // a pitch rate: the relative velocity at each centroid is u∞ − Ω × (x − x_cg), so the solution has
  // tangency to it: (q_rel)·n = 0 at every closed panel
  onset_flow pitching = moving;
  pitching.store_rate_A = {0.0, 0.5, 0.0};
  pitching.store_cg_A = Eigen::Vector3d(0.2, 0.0, 1.0);
  const panel_solution c = pm.solve(pitching);
  double normal = 0.0;
  for (std::size_t i = 0; i < m.panel_count(); ++i)
    normal = std::max(normal, std::abs(c.surface_velocity.col(static_cast<Eigen::Index>(i)).dot(pm.physical_panels()[i].normal)));
  CHECK(normal <= 1e-9 * 100.0);
  CHECK((c.doublet - a.doublet).norm() > 1e-3 * a.doublet.norm());  // the rate changes the flow
}

}  // namespace STORESEP_UNITY_ID
