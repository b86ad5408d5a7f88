// The Newton mode of the 3-D field solver (field_solver.hpp "Newton", core/newton_krylov.hpp)
// on the sphere: the same discrete equations as Picard, so the same converged field, in fewer
// outer iterations; and past the critical Mach, where Picard slows down or stalls. The lifting
// cases (AR 5, ONERA M6) are in lifting_wing_test.cpp. Reproduce:
// build/tests/storesep_aero_full_potential_tests "[fpnewton]" -s (the heavy ones: "[fpnewton_slow]").
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "field_fixtures.hpp"
#include "storesep/aero/full_potential/shock_diagnostics.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep::test::fp3d;
using storesep::test::coarse_under_sanitizers;
using storesep::test::full_or_coarse;

const implicit_body newton_sphere = implicit_body::sphere(Eigen::Vector3d::Zero(), 1.0);

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

field_solver_settings sphere_settings(double mach, bool newton) {
  field_solver_settings s;
  s.mach = mach;
  s.newton.enabled = newton;
  return s;
}

TEST_CASE("fpnewton: sphere at M 0.5: Newton and Picard converge to the same field, Newton in fewer outer iterations",
          "[aero_full_potential][fpnewton][coarse_under_sanitizers]") {
  // R/8 (R/4 under the sanitizers), box half-width 2R, from the freestream. Both stop at the
  // same 1e-8 drop of the same residual (the dipole measured from Φ inside Newton's R, Picard's
  // fixed point), so the fields differ by the two stopping residuals: |ΔΦ| ≲ |J⁻¹| 1e-8 |R₀|.
  // Measured (Release, R/8): Picard 21 iterations, 458 CG, 0.08 s, drop 7.5e-9; Newton 4 steps,
  // 24 FGMRES, 29 R evaluations, 370 CG, 0.08 s, drop 1e-13; moment 0.671059 both, q_eq 1.60261
  // both, max |ΔΦ| 1.9e-9. Asserted: both converged; the dipole moment and the equator speed
  // within 1e-6 relative, max |ΔΦ| ≤ 1e-6; Newton fewer outer iterations.
  const int n = full_or_coarse(8, 4);
  const cut_cells cells(box_grid(quarter_box(1.0 / n, 2.0)), newton_sphere);
  field_solver picard(cells, sphere_settings(0.5, false)), newton(cells, sphere_settings(0.5, true));
  auto t0 = std::chrono::steady_clock::now();
  const auto dp = picard.solve();
  const double tp = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const auto dn = newton.solve();
  const double tn = seconds_since(t0);
  const double qp = equator_speed(picard.surface()), qn = equator_speed(newton.surface());
  const double dphi = (picard.potential() - newton.potential()).lpNorm<Eigen::Infinity>();
  WARN("sphere R/" << n << " M 0.5: Picard " << dp.iterations << " iterations, " << dp.linear_iterations << " CG, " << tp
                   << " s; Newton " << dn.iterations << " steps (" << dn.newton_status << "), " << dn.krylov_iterations
                   << " FGMRES, " << dn.residual_evaluations << " R evaluations, " << dn.linear_iterations << " CG, " << tn
                   << " s; drops " << dp.residual_drop << " / " << dn.residual_drop << "; moment " << dp.dipole.x() << " / "
                   << dn.dipole.x() << ", q_eq " << qp << " / " << qn << ", max |dPhi| " << dphi);
  REQUIRE(dp.converged);
  REQUIRE(dn.converged);
  CHECK(dn.dipole.x() == Approx(dp.dipole.x()).epsilon(1e-6));
  CHECK(qn == Approx(qp).epsilon(1e-6));
  CHECK(dphi <= 1e-6);
  CHECK(dn.iterations < dp.iterations);
}

TEST_CASE("fpnewton: sphere past its critical Mach (0.6-0.7): Newton converges where Picard slows down",
          "[aero_full_potential][fpnewton][coarse_under_sanitizers]") {
  // R/8 (R/4 under the sanitizers), box 2R, the critical Mach ≈ 0.57. Both methods start from
  // the same Picard-converged M 0.5 field and step 0.6 → 0.65 → 0.7 (each from the last, the
  // default bias (1, 0.95)); Picard gets 100 iterations a step. Reported: iterations, the
  // supersonic pocket (shock_diagnostics.hpp: cells, max local Mach, shock Mach). Measured
  // (Release, R/8; Newton steps / FGMRES / R evaluations):
  //   M      Picard                      Newton          time (P / N)   supersonic  max M  shock M
  //   0.60   45, converged               3 / 23 / 27     0.17 / 0.08 s     72       1.11   1.11
  //   0.65   63, converged               4 / 45 / 50     0.24 / 0.14 s    199       1.30   1.30
  //   0.70   100, not (a 2.4e-6 drop)    5 / 82 / 89     0.39 / 0.24 s    434       1.56   1.56
  // (the max Mach the wall fit's, shock_diagnostics.hpp; R/4: Newton 3, 3, 4 steps). Asserted:
  // Newton converged at every step, in at most 15 Newton steps.
  const int n = full_or_coarse(8, 4);
  const cut_cells cells(box_grid(quarter_box(1.0 / n, 2.0)), newton_sphere);
  field_solver_settings ps = sphere_settings(0.5, false);
  ps.max_iterations = 100;
  field_solver picard(cells, ps), newton(cells, sphere_settings(0.5, false));
  REQUIRE(picard.solve().converged);
  REQUIRE(newton.solve().converged);
  field_newton_settings on;
  on.enabled = true;
  newton.set_newton(on);
  bool picard_ok = true;
  for (double mach : {0.6, 0.65, 0.7}) {
    picard.set_conditions(mach, picard.settings().bias);
    newton.set_conditions(mach, newton.settings().bias);
    auto t0 = std::chrono::steady_clock::now();
    const auto dp = picard_ok ? picard.solve() : field_diagnostics{};
    const double tp = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const auto dn = newton.solve();
    const double tn = seconds_since(t0);
    const auto shock = shock_diagnostics(newton);
    WARN("sphere R/" << n << " M " << mach << ": Picard " << dp.iterations << " iterations (drop " << dp.residual_drop
                     << (dp.converged ? ", converged" : ", not converged") << ", " << tp << " s); Newton " << dn.iterations
                     << " steps (" << dn.newton_status << ", drop " << dn.residual_drop << "), " << dn.krylov_iterations
                     << " FGMRES, " << dn.residual_evaluations << " R, " << tn << " s; supersonic cells "
                     << shock.supersonic_cells << ", max local Mach " << shock.max_local_mach << ", shock Mach "
                     << shock.shock_mach << " (downstream " << shock.downstream_mach << ")");
    if (picard_ok && !dp.converged) picard_ok = false;  // Picard's later steps would start from a stalled field
    CHECK(dn.converged);
    CHECK(dn.iterations <= 15);
  }
}

TEST_CASE("fpnewton: fixed box values far from the start: Newton alone stalls and says so; Picard steps first converge",
          "[aero_full_potential][fpnewton][coarse_under_sanitizers]") {
  // The box faces' Dirichlet values fixed (`boundary_potentials`, as panel_boundary.hpp gives
  // them) at the sphere's M 0.5 dipole, moment 0.671 (the dipole far field's converged one),
  // and the freestream start, which jumps against them at the box's half cells. Measured (R/8):
  // Picard 18 iterations; Newton alone spends its 30-step budget at a 2.4e-2 drop (the line
  // search takes small steps throughout: the start is outside Newton's basin, not understood in
  // more detail); `picard_iterations` 3 first: converged, 3 + 3 steps. Asserted: Newton alone
  // not converged, its status the budget, never a silent result; with the Picard steps
  // converged to Picard's field (max |ΔΦ| ≤ 1e-6).
  const int n = full_or_coarse(8, 4);
  const cut_cells cells(box_grid(quarter_box(1.0 / n, 2.0)), newton_sphere);
  dipole_far_field far;
  far.beta = std::sqrt(1.0 - 0.5 * 0.5);
  far.moment = Eigen::Vector3d(0.671, 0.0, 0.0);
  auto fixed = [&](bool newton, int picard_first) {
    field_solver_settings s = sphere_settings(0.5, newton);
    s.newton.picard_iterations = picard_first;
    s.boundary_potentials = [far](const Eigen::Matrix3Xd& p, Eigen::VectorXd& v) {
      v.resize(p.cols());
      for (Eigen::Index k = 0; k < p.cols(); ++k) v[k] = far.potential(p.col(k));
    };
    return s;
  };
  field_solver picard(cells, fixed(false, 0)), alone(cells, fixed(true, 0)), started(cells, fixed(true, 3));
  const auto dp = picard.solve(), da = alone.solve(), ds = started.solve();
  const double dphi = (picard.potential() - started.potential()).lpNorm<Eigen::Infinity>();
  WARN("fixed box values, R/" << n << " M 0.5: Picard " << dp.iterations << " iterations; Newton alone " << da.iterations
                              << " steps (" << da.newton_status << ", drop " << da.residual_drop << "); 3 Picard + Newton: "
                              << ds.iterations << " iterations (" << ds.newton_status << ", drop " << ds.residual_drop
                              << "), max |dPhi| to Picard " << dphi);
  REQUIRE(dp.converged);
  if (!coarse_under_sanitizers) {
    CHECK_FALSE(da.converged);
    CHECK(da.newton_status == storesep::to_string(storesep::newton_krylov_status::iteration_budget));
  }
  CHECK_FALSE(da.newton_status.empty());
  CHECK(ds.converged);
  CHECK(dphi <= 1e-6);
}

TEST_CASE("fpnewton: bad Newton settings are refused before any work, naming the key", "[aero_full_potential][fpnewton]") {
  const cut_cells cells(box_grid(quarter_box(0.25, 2.0)), newton_sphere);
  field_solver_settings s = sphere_settings(0.5, true);
  s.newton.preconditioner_tolerance = 1.0;
  CHECK_THROWS_WITH(field_solver(cells, s), Catch::Contains("field_solver.newton.preconditioner_tolerance"));
  s.newton.preconditioner_tolerance = 1e-2;
  s.newton.krylov.restart = 0;
  CHECK_THROWS_WITH(field_solver(cells, s), Catch::Contains("field_solver.newton.krylov.restart"));
  field_solver ok(cells, sphere_settings(0.5, false));
  field_newton_settings bad;
  bad.krylov.max_iterations = 0;
  CHECK_THROWS_WITH(ok.set_newton(bad), Catch::Contains("field_solver.newton.krylov.max_iterations"));
  bad.krylov.max_iterations = 30;
  bad.picard_iterations = -1;
  CHECK_THROWS_WITH(ok.set_newton(bad), Catch::Contains("field_solver.newton.picard_iterations"));
}

}  // namespace STORESEP_UNITY_ID
