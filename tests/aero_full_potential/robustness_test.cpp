// The 3-D full potential's robustness and the store body (issue 11 stage 2): Mach continuation
// (continuation.hpp), the shock-Mach diagnostic and the validity warning (shock_diagnostics.hpp),
// the body of revolution (implicit_body.hpp) against the sphere's distance, Lamb's spheroid and
// the panel method on the generic store, box-size independence (brief P6), grid convergence at
// three levels and mass conservation around the spheroid.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[fprobust]" -s
// (the finer grids and the timing: "[fprobust_slow]").
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

#include "field_fixtures.hpp"
#include "storesep/aero/full_potential/continuation.hpp"
#include "storesep/aero/full_potential/shock_diagnostics.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep::test::fp3d;
using storesep::test::coarse_under_sanitizers;
using storesep::test::full_or_coarse;

const implicit_body sphere = implicit_body::sphere(Eigen::Vector3d::Zero(), 1.0);
const density_bias final_bias{1.0, 0.95};

/// Settings with the divergence guard on (continuation.hpp's advice).
field_solver_settings guarded(double mach = 0.0) {
  field_solver_settings s;
  s.mach = mach;
  s.divergence_factor = 10.0;
  return s;
}

/// The largest difference of two fields' potentials, and of their surface speeds.
struct field_difference {
  double potential = 0.0, speed = 0.0, dipole = 0.0;
};
field_difference difference(const field_solver& a, const field_solver& b) {
  field_difference out;
  out.potential = (a.potential() - b.potential()).cwiseAbs().maxCoeff();
  const auto sa = a.surface(), sb = b.surface();
  for (std::size_t k = 0; k < sa.size(); ++k) out.speed = std::max(out.speed, std::abs(sa[k].speed - sb[k].speed));
  out.dipole = std::abs(a.far_field().moment.x() - b.far_field().moment.x());
  return out;
}

TEST_CASE("fprobust: the continuation's end state does not depend on the path",
          "[aero_full_potential][fprobust][coarse_under_sanitizers]") {
  // The end state is the discrete problem's at the target conditions: the adaptive path and
  // the fixed 0.1 steps (growth 1) must agree to the residual tolerance. With |R|₂ ≤ 1e-8 of
  // the blocked flux, the potential's error is about cond(L) × 1e-8 × |R(freestream)|; measured
  // at R/6, M 0.6 (a small supersonic pocket): max |ΔΦ| 3.4e-10, surface speeds 2.0e-9.
  // Tolerances 1e-6 on Φ and on the speeds (the field's scale is 1): a different branch or an
  // unconverged field differs by 1e-3 or more (one Picard iteration short: 1e-4, measured).
  const int n = full_or_coarse(6, 4);
  const cut_cells cells(box_grid(quarter_box(1.0 / n, 2.0)), sphere);
  field_solver adaptive(cells, guarded()), fixed(cells, guarded());
  const auto ra = continue_to(adaptive, 0.6, final_bias);
  continuation_settings steady;
  steady.growth = 1.0;
  const auto rf = continue_to(fixed, 0.6, final_bias, steady);
  const auto diff = difference(adaptive, fixed);
  INFO("adaptive: " << ra.describe() << "; fixed 0.1 steps: " << rf.describe() << "; max |dPhi| " << diff.potential
                    << ", max |dq| " << diff.speed << ", |d dipole| " << diff.dipole);
  REQUIRE(ra.converged());
  REQUIRE(rf.converged());
  CHECK(rf.steps.size() == 7);  // 0, 0.1, …, 0.6
  CHECK(ra.steps.size() < rf.steps.size());
  CHECK(diff.potential < 1e-6);
  CHECK(diff.speed < 1e-6);
  // Kratos-style bias continuation (C 3, M_c 0.85 first): the same end state.
  field_solver biased(cells, guarded());
  continuation_settings kratos;
  kratos.start_bias = density_bias{3.0, 0.85};
  const auto rb = continue_to(biased, 0.6, final_bias, kratos);
  const auto diff_bias = difference(adaptive, biased);
  INFO("bias continuation: " << rb.describe() << ", max |dPhi| " << diff_bias.potential);
  REQUIRE(rb.converged());
  CHECK(biased.settings().bias.coefficient == 1.0);
  CHECK(biased.settings().bias.switching_mach == 0.95);
  CHECK(diff_bias.potential < 1e-6);
}

TEST_CASE("fprobust: a continuation that cannot go on says so and keeps the last converged field",
          "[aero_full_potential][fprobust][coarse_under_sanitizers]") {
  const cut_cells cells(box_grid(quarter_box(0.25, 2.0)), sphere);
  // Step underflow: the sphere at R/4 straight to M 0.85 (min_step = the step: no halving left).
  // The first solve (M 0) converges; the step to 0.85 fails; the solver is back at M 0 with
  // that field (the potential equal to the M 0 solution's, bit for bit).
  field_solver reference(cells, guarded());
  reference.solve();
  field_solver solver(cells, guarded());
  continuation_settings one_step;
  one_step.initial_step = one_step.min_step = one_step.max_step = 0.85;
  const auto r = continue_to(solver, 0.85, final_bias, one_step);
  INFO(r.describe());
  CHECK(r.status == continuation_status::step_underflow);
  CHECK(r.mach_reached == 0.0);
  CHECK(r.rejected_steps == 1);
  CHECK(solver.settings().mach == 0.0);
  CHECK((solver.potential().array() == reference.potential().array()).all());
  CHECK(r.describe().find("min_step") != std::string::npos);
  // The iteration budget: 5 Picard iterations cannot reach M 0.5.
  field_solver budget(cells, guarded());
  continuation_settings short_budget;
  short_budget.max_iterations = 5;
  const auto rb = continue_to(budget, 0.5, final_bias, short_budget);
  INFO(rb.describe());
  CHECK(rb.status == continuation_status::iteration_budget);
  CHECK(rb.mach_reached < 0.5);
  CHECK(budget.settings().mach == rb.mach_reached);
  // Bad settings are refused before any work, naming the key.
  continuation_settings bad;
  bad.min_step = 0.5;
  CHECK_THROWS_WITH(continue_to(budget, 0.5, final_bias, bad), Catch::Contains("continuation.min_step"));
  bad = {};
  bad.growth = 0.5;
  CHECK_THROWS_WITH(continue_to(budget, 0.5, final_bias, bad), Catch::Contains("continuation.growth"));
  CHECK_THROWS_WITH(continue_to(budget, 1.2, final_bias), Catch::Contains("continuation.mach"));
  field_solver_settings s;
  s.divergence_factor = 0.5;
  CHECK_THROWS_WITH(field_solver(cells, s), Catch::Contains("field_solver.divergence_factor"));
  CHECK_THROWS_WITH(budget.restore({Eigen::VectorXd::Zero(3), Eigen::Vector3d::Zero(), {}}), Catch::Contains("field_solver.state"));
}

TEST_CASE("fprobust: the potential shock relation behind the diagnostic's downstream Mach", "[aero_full_potential][fprobust]") {
  // The isentropic jump keeps ρq: checked with the solver's own density law (isentropic_gas,
  // freestream units, any M∞: the local Mach M gives q² = M² (1/M∞² + (γ−1)/2) / (1 + (γ−1)/2 M²)),
  // to 1e-9 (the bisection's 1e-12 in M). Against Rankine–Hugoniot, M₂² = (1 + 0.2 M₁²) /
  // (1.4 M₁² − 0.2) (0.84217 at M₁ 1.2, 0.78596 at 1.3), the isentropic jump is stronger (brief
  // P4: M₂ lower), by a gap that grows with M₁ (measured −2.6 %, −5.4 %); M₁ 1 gives 1.
  CHECK(potential_shock_downstream_mach(1.0) == Approx(1.0).margin(1e-6));
  const isentropic_gas gas{0.6, 1.4};
  auto speed2 = [&](double m) { return m * m * (1.0 / (0.36) + 0.2) / (1.0 + 0.2 * m * m); };
  double previous_gap = 0.0;
  for (double m1 : {1.2, 1.3}) {
    const double rh = std::sqrt((1.0 + 0.2 * m1 * m1) / (1.4 * m1 * m1 - 0.2));
    const double m2 = potential_shock_downstream_mach(m1);
    const double q1 = speed2(m1), q2 = speed2(m2);
    const double flux1 = gas.density(q1) * std::sqrt(q1), flux2 = gas.density(q2) * std::sqrt(q2);
    INFO("M1 " << m1 << ": isentropic M2 " << m2 << ", Rankine-Hugoniot " << rh << "; rho q " << flux1 << " / " << flux2);
    CHECK(gas.local_mach_squared(q1) == Approx(m1 * m1).epsilon(1e-12));
    CHECK(flux2 == Approx(flux1).epsilon(1e-9));
    CHECK(m2 < rh);
    CHECK(rh - m2 > previous_gap);
    previous_gap = rh - m2;
  }
  CHECK(previous_gap / std::sqrt((1.0 + 0.2 * 1.69) / (1.4 * 1.69 - 0.2)) == Approx(0.054).margin(0.002));
  CHECK_THROWS_WITH(potential_shock_downstream_mach(0.9), Catch::Contains("shock.upstream_mach"));
}

TEST_CASE("fprobust: a cold start that diverges is reached by continuation; shock Mach and the validity warning",
          "[aero_full_potential][fprobust][coarse_under_sanitizers]") {
  // The sphere, quarter box 2R, R/8. At M 0.7 (a supersonic pocket ending in a shock) Picard
  // from the freestream at once diverges (measured: the residual up 10× from its smallest after
  // 9 iterations, where the guard stops it; without the guard it runs its 200 iterations). The
  // continuation reaches it, here in three legs for the diagnostics on the way (0 → 0.15 → 0.35
  // → 0.5; 0.6; 0.7: 157 Picard iterations at 0.7). The check can fail both ways: the cold start
  // must diverge and be caught early, the continuation must reach M 0.7 with the 1e-8 drop.
  // The diagnostics: M 0.5 is subcritical (critical Mach ≈ 0.57, sphere_full_potential_test.cpp):
  // no supersonic cell, no transition, M_s 0, no warning. M 0.6: a pocket ending in a weak
  // shock (measured M_s 1.106 near the equator; no warning at 1.3, the warning forced with the
  // threshold 1.05). M 0.7: a strong one (measured M_s 1.559 > 1.3: the warning, naming the
  // shock Mach and the threshold). The jump at M 0.7 against the equal-ρq (isentropic) shock
  // from its M_s: measured downstream Mach 0.611 against 0.576; tolerance 0.05 (the jump is
  // smeared over 2–3 cells and re-expands around the sphere: about the change of M over one
  // cell behind it). Weaker than asked: at R/8, M 0.65 the gap is 0.057 (M_s 1.296), and at
  // M 0.6 (a weak jump, M_s 1.1) the smallest Mach behind it is 0.18 below the jump's (the wall
  // fit's scatter): not checked; R/10 and R/12 at M 0.65 in [fprobust_slow].
  const int n = full_or_coarse(8, 6);
  const cut_cells cells(box_grid(quarter_box(1.0 / n, 2.0)), sphere);
  field_solver cold(cells, guarded(0.7));
  const auto d = cold.solve();
  INFO("cold start at M 0.7, R/" << n << ": " << d.iterations << " iterations, residual drop " << d.residual_drop);
  if (!coarse_under_sanitizers) {  // R/6 converges cold (70 iterations): the continuation is still run
    CHECK_FALSE(d.converged);
    CHECK(d.diverged);
    CHECK(d.iterations < 50);
  }

  field_solver solver(cells, guarded());
  continuation_settings sweep;
  const auto r5 = continue_to(solver, 0.5, final_bias, sweep);
  REQUIRE(r5.converged());
  CHECK(r5.steps.size() >= 3);
  const auto sub = shock_diagnostics(solver);
  INFO("M 0.5: " << r5.describe() << "; max Mach " << sub.max_local_mach << ", supersonic " << sub.supersonic_cells);
  CHECK(sub.supersonic_cells == 0);
  CHECK(sub.transitions == 0);
  CHECK(sub.shock_mach == 0.0);
  CHECK(sub.max_local_mach < 1.0);
  CHECK_FALSE(sub.warning);

  sweep.start_mach = 0.5;
  REQUIRE(continue_to(solver, 0.6, final_bias, sweep).converged());
  const auto weak = shock_diagnostics(solver);
  INFO("M 0.6: M_s " << weak.shock_mach << " at " << weak.shock_point.transpose() << ", downstream " << weak.downstream_mach
                     << ", transitions " << weak.transitions << ", supersonic " << weak.supersonic_cells);
  CHECK(weak.transitions > 0);
  CHECK(weak.shock_mach > 1.0);
  CHECK(weak.shock_mach < 1.3);
  CHECK(weak.shock_mach <= weak.max_local_mach);
  CHECK(weak.downstream_mach < 1.0);
  CHECK_FALSE(weak.warning);
  CHECK(std::abs(weak.shock_point.x()) < 0.6);  // near the equator, where the speed peaks
  shock_diagnostic_settings strict;
  strict.validity_shock_mach = 1.05;
  const auto forced = shock_diagnostics(solver, strict);
  REQUIRE(forced.warning);
  INFO(*forced.warning);
  CHECK(forced.warning->find("exceeds 1.05") != std::string::npos);
  std::ostringstream named;  // the text names the shock Mach (two decimals)
  named << std::fixed << std::setprecision(2) << "shock Mach " << weak.shock_mach << " ";
  CHECK(forced.warning->find(named.str()) != std::string::npos);

  sweep.start_mach = 0.6;
  const auto r7 = continue_to(solver, 0.7, final_bias, sweep);
  INFO("M 0.7: " << r7.describe());
  REQUIRE(r7.converged());
  CHECK(r7.mach_reached == 0.7);
  CHECK(solver.settings().mach == 0.7);
  CHECK(r7.diagnostics.residual_drop <= 1e-8);
  const auto strong = shock_diagnostics(solver);
  const double jump = potential_shock_downstream_mach(strong.shock_mach);
  INFO("M 0.7: M_s " << strong.shock_mach << ", downstream " << strong.downstream_mach << ", equal-rho-q jump " << jump);
  CHECK(strong.shock_mach > 1.3);
  CHECK(strong.shock_mach > weak.shock_mach);
  if (!coarse_under_sanitizers) CHECK(std::abs(strong.downstream_mach - jump) < 0.05);
  REQUIRE(strong.warning);
  CHECK(strong.warning->find("exceeds 1.30") != std::string::npos);
  strict.upstream_cells = 0;
  CHECK_THROWS_WITH(shock_diagnostics(solver, strict), Catch::Contains("shock_diagnostics.upstream_cells"));
}

TEST_CASE("fprobust: the captured shock's jump against the isentropic shock relation on finer grids",
          "[.slow][fprobust_slow]") {
  // The sphere at M 0.65, R/10 and R/12: the strongest transition's downstream Mach (the
  // smallest within 3 cells behind it) against the equal-ρq jump from its M_s. Measured:
  // R/10: M_s 1.326, downstream 0.712 against 0.725; R/12: 1.337, 0.729 against 0.716.
  // Tolerance 0.05 in Mach (the default set's, at R/8 and M 0.7).
  for (int n : {10, 12}) {
    const cut_cells cells(box_grid(quarter_box(1.0 / n, 2.0)), sphere);
    field_solver solver(cells, guarded());
    const auto r = continue_to(solver, 0.65, final_bias);
    REQUIRE(r.converged());
    const auto s = shock_diagnostics(solver);
    const double expected = potential_shock_downstream_mach(s.shock_mach);
    INFO("R/" << n << ", M 0.65: M_s " << s.shock_mach << ", downstream " << s.downstream_mach << ", equal-rho-q jump "
              << expected << "; " << r.describe());
    CHECK(s.shock_mach > 1.2);
    CHECK(std::abs(s.downstream_mach - expected) < 0.05);
  }
}

TEST_CASE("fprobust: the body of revolution's level is the signed distance (a sphere, the spheroid's poles)",
          "[aero_full_potential][fprobust]") {
  // R(s) = √(s (2 − s)), nose at −1: the unit sphere, whose signed distance is |p| − 1. The
  // cosine-spaced polyline of 2048 stations is within its sagitta, (Δs)²/8 ≤ (π/2048)²/8 ≈ 3e-7,
  // of the circle; tolerance 1e-6 within R_max of the body, and far out the box bound may only
  // be lower (|level| ≤ distance, what cut_cells relies on).
  const implicit_body revolved = implicit_body::body_of_revolution(
      Eigen::Vector3d(-1.0, 0.0, 0.0), 2.0, [](double s) { return std::sqrt(std::max(0.0, s * (2.0 - s))); });
  double near = 0.0;
  int sign_errors = 0, above_distance = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d p = 3.0 * Eigen::Vector3d::Random();
    const double exact = p.norm() - 1.0, level = revolved.level(p);
    if ((level > 0.0) != (exact > 0.0)) ++sign_errors;
    if (std::abs(level) > std::abs(exact) + 1e-6) ++above_distance;
    if (std::abs(exact) < 1.0) near = std::max(near, std::abs(level - exact));
  }
  INFO("max |level - (|p| - 1)| within 1 of the sphere " << near);
  CHECK(sign_errors == 0);
  CHECK(above_distance == 0);
  CHECK(near < 1e-6);
  CHECK(revolved.lower().isApprox(Eigen::Vector3d(-1.0, -1.0, -1.0), 1e-12));
  // A flat base (R(L) > 0) is closed: inside just before it, outside just after.
  const implicit_body cylinder = implicit_body::body_of_revolution(Eigen::Vector3d::Zero(), 1.0, [](double) { return 0.5; });
  CHECK(cylinder.level(Eigen::Vector3d(0.99, 0.2, 0.0)) == Approx(-0.01).margin(1e-12));
  CHECK(cylinder.level(Eigen::Vector3d(1.01, 0.2, 0.0)) == Approx(0.01).margin(1e-12));
  CHECK(cylinder.level(Eigen::Vector3d(-0.01, 0.0, 0.3)) == Approx(0.01).margin(1e-12));
  CHECK(cylinder.level(Eigen::Vector3d(0.5, 0.0, 0.6)) == Approx(0.1).margin(1e-12));
  CHECK_THROWS_WITH(implicit_body::body_of_revolution(Eigen::Vector3d::Zero(), -1.0, [](double) { return 0.5; }),
                    Catch::Contains("body.length"));
  CHECK_THROWS_WITH(implicit_body::body_of_revolution(Eigen::Vector3d::Zero(), 1.0, [](double) { return -0.5; }),
                    Catch::Contains("body.radius"));
}

TEST_CASE("fprobust: the spheroid as a body of revolution: q_max against Lamb, as the analytic level",
          "[aero_full_potential][fprobust][coarse_under_sanitizers]") {
  // Lamb §373, a/b = 4: q_max/U = 2/(2 − α₀) = 1.08156 (sphere_full_potential_test.cpp's case,
  // its box |x| ≤ 1.6a, y, z ≤ 1.2a; b/3 here). The profile R(s) = b √(1 − (s/a − 1)²) through
  // body_of_revolution must give the analytic level's figure (measured at b/4: q_max 1.08128
  // against 1.08127, −0.026 % from Lamb; b/3: 1.08046 for both, −0.10 %) — the polyline's sagitta at the
  // poles, 1e-4 b, is far below the cell. Tolerances: Lamb ±1 % (the existing test's; ±3 % at
  // b/2 under the sanitizers), the analytic body's ±1e-4.
  const double a = 1.0, b = 0.25;
  box_grid_settings g = quarter_box(b / full_or_coarse(3.0, 2.0), 1.6);
  g.upper = Eigen::Vector3d(1.6, 1.2, 1.2);
  const cut_cells revolved(box_grid(g), implicit_body::body_of_revolution(Eigen::Vector3d(-a, 0.0, 0.0), 2.0 * a, [=](double s) {
                             const double u = s / a - 1.0;
                             return b * std::sqrt(std::max(0.0, 1.0 - u * u));
                           }));
  const cut_cells analytic(box_grid(g), implicit_body::prolate_spheroid(Eigen::Vector3d::Zero(), a, b));
  field_solver sr(revolved, {}), sa(analytic, {});
  REQUIRE(sr.solve().converged);
  REQUIRE(sa.solve().converged);
  auto q_max = [](const field_solver& s) {
    return fitted_intercept(s.surface(), [](const Eigen::Vector3d& p) { return p.x() * p.x(); }, 0.25);
  };
  const double e = std::sqrt(1.0 - b * b / (a * a));
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (0.5 * std::log((1.0 + e) / (1.0 - e)) - e);
  const double qr = q_max(sr), qa = q_max(sa);
  INFO("q_max: body of revolution " << qr << ", analytic level " << qa << ", Lamb " << 2.0 / (2.0 - alpha0));
  CHECK(qr == Approx(2.0 / (2.0 - alpha0)).epsilon(full_or_coarse(0.01, 0.03)));
  CHECK(qr == Approx(qa).epsilon(1e-4));
}

TEST_CASE("fprobust: the generic store body at M 0: surface Cp along the cylinder against the panel method",
          "[aero_full_potential][fprobust][coarse_under_sanitizers]") {
  // The generic store's body (aero/store/generic_store.hpp: tangent ogive 0.762 m, cylinder
  // 1.524 m, ogive boattail to the 0.1524 m flat base; L 3.023 m, R 0.254 m), in axial flow at
  // M 0, against the panel method (aero/panel/: constant source–doublet panels, Morino) on the
  // same profile. Along the cylinder (the middle 80 %) both resolve the smooth Cp ≈ −0.03…−0.06
  // well; measured (FP quarter box |x| ≤ 0.8L, y, z ≤ 0.6L):
  //   FP R/3, panels 60 × 24: rms 0.0009, max 0.0019;  R/4, 80 × 32: 0.0008, 0.0014;
  //   R/6, 80 × 32: 0.0006, 0.0010;  R/4, 120 × 48: 0.0007, 0.0014.
  // The difference falls with the FP cell and not with the panels: it is the field's wall
  // discretisation (first order) plus a bias of −0.0006 (the dipole far field of a body this
  // long in a 0.6L box). Tolerance at R/3: rms ≤ 0.003, max ≤ 0.005 (a Cp shift of 0.01 — the
  // nose or boattail resolved wrongly — fails it).
  const auto shape = storesep::aero::generic_store_geometry().body;
  const double L = shape.length(), R = shape.max_radius();
  box_grid_settings g = quarter_box(R / full_or_coarse(3, 2), 0.8 * L);
  g.upper = Eigen::Vector3d(0.8 * L, 0.6 * L, 0.6 * L);
  const cut_cells cells(box_grid(g), implicit_body::body_of_revolution(Eigen::Vector3d(-0.5 * L, 0.0, 0.0), shape));
  field_solver solver(cells, {});
  REQUIRE(solver.solve().converged);

  using namespace storesep::aero::panel;
  const std::vector<double> stations = body_stations(shape, full_or_coarse(60, 30));
  std::vector<double> radii;
  for (double s : stations) radii.push_back(shape.radius(s));
  const int around = full_or_coarse(24, 12);
  const surface_mesh mesh = mesh_revolution("store", component_role::other, stations, radii, around,
                                            Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX());
  const panel_method panels(mesh, 0.0);
  onset_flow axial;
  axial.freestream_A = -Eigen::Vector3d::UnitX();  // nose at 0, stations along −x_A
  const panel_solution p = panels.solve(axial);
  std::map<double, std::pair<double, int>> rings;  // station → (ΣCp, count) of the side rings
  const auto geometry = panel_geometries(mesh);
  for (std::size_t i = 0; i < geometry.size(); ++i) {
    auto& ring = rings[std::round(-geometry[i].centroid.x() * 1e6) / 1e6];
    ring.first += p.pressure_coefficient[static_cast<Eigen::Index>(i)];
    ++ring.second;
  }
  std::vector<double> xs, cps;
  for (const auto& [x, ring] : rings)
    if (ring.second == around) {
      xs.push_back(x);
      cps.push_back(ring.first / around);
    }
  auto panel_cp = [&](double x) {
    const auto it = std::lower_bound(xs.begin(), xs.end(), x);
    const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - xs.begin()), 1, xs.size() - 1);
    const double w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
    return cps[k - 1] + w * (cps[k] - cps[k - 1]);
  };
  const double lo = 0.762 + 0.1 * 1.524, hi = 0.762 + 0.9 * 1.524;
  double sum = 0.0, worst = 0.0;
  int count = 0;
  for (const auto& s : solver.surface()) {
    const double x = s.point.x() + 0.5 * L;
    if (x < lo || x > hi) continue;
    const double d = s.pressure_coefficient - panel_cp(x);
    sum += d * d;
    worst = std::max(worst, std::abs(d));
    ++count;
  }
  const double rms = std::sqrt(sum / count);
  INFO("FP " << solver.unknowns() << " cells, " << mesh.panel_count() << " panels; cylinder: " << count
             << " wall samples, Cp difference rms " << rms << ", max " << worst);
  CHECK(count > 20);
  CHECK(rms <= full_or_coarse(0.003, 0.01));
  CHECK(worst <= full_or_coarse(0.005, 0.02));
}

/// The spheroid a/b = 4 (b 0.25) at M∞ by continuation in a quarter box |x| ≤ 1.6, y, z ≤ lateral.
struct spheroid_figures {
  double q_max = 0.0, dipole = 0.0, max_mach = 0.0;
  double mass_net = 0.0, mass_inflow = 0.0;
  int cells = 0;
  bool converged = false;
};
spheroid_figures spheroid_at(double cells_per_b, double lateral, double mach) {
  const double b = 0.25;
  box_grid_settings g = quarter_box(b / cells_per_b, 1.6);
  g.upper = Eigen::Vector3d(1.6, lateral, lateral);
  const cut_cells cells(box_grid(g), implicit_body::prolate_spheroid(Eigen::Vector3d::Zero(), 1.0, b));
  field_solver solver(cells, guarded());
  continuation_settings from_03;  // M 0.3 converges cold on these grids: two solves, not four
  from_03.start_mach = 0.3;
  from_03.initial_step = 0.2;
  const auto r = continue_to(solver, mach, final_bias, from_03);
  spheroid_figures f;
  f.converged = r.converged();
  f.q_max = fitted_intercept(solver.surface(), [](const Eigen::Vector3d& p) { return p.x() * p.x(); }, 0.25);
  f.dipole = r.diagnostics.dipole.x();
  f.max_mach = r.diagnostics.max_surface_mach;
  f.cells = solver.unknowns();
  // Mass around the body: the cells of |x| ≤ 1.25, y, z ≤ 0.5 (and the symmetry planes).
  const box_grid& grid = cells.grid();
  auto index_of = [&](int d, double x) { return static_cast<int>(std::lround((x - grid.lower()[d]) / grid.spacing()[d])); };
  const auto balance = solver.mass_flux({index_of(0, -1.25), 0, 0}, {index_of(0, 1.25), index_of(1, 0.5), index_of(2, 0.5)});
  f.mass_net = balance.net;
  f.mass_inflow = balance.inflow;
  return f;
}

TEST_CASE("fprobust: box-size independence on the spheroid at M 0.5 (brief P6)",
          "[aero_full_potential][fprobust][coarse_under_sanitizers]") {
  // The brief P6 / the list: the loads change < 1 % when the box grows 1.5× in y and
  // z. The spheroid a/b 4 at M 0.5, b/3: lateral half-width 1.2a → 1.8a (the dipole far field
  // needs it beyond a, sphere_full_potential_test.cpp). Figures: q_max (the fit), the dipole
  // moment (the body's far field: its volume × (1 + k₁) at M 0), the surface's maximum Mach.
  // Measured: q_max −0.115 %, moment −0.017 %, max Mach +0.12 % (b/3, M 0.5); b/4 at M 0.55:
  // q_max −0.14 %, moment −0.02 %. Tolerance 1 % (the brief's). Mass conservation (brief P5)
  // around the body: net/inflow ≤ 1e-8 (the residual drop; measured 6e-12).
  const double n = full_or_coarse(3.0, 2.0);
  const auto small = spheroid_at(n, 1.2, 0.5), large = spheroid_at(n, 1.8, 0.5);
  INFO("b/" << n << ", lateral 1.2 -> 1.8: cells " << small.cells << " -> " << large.cells << ", q_max " << small.q_max
            << " -> " << large.q_max << " (" << 100 * (large.q_max / small.q_max - 1) << " %), dipole " << small.dipole
            << " -> " << large.dipole << " (" << 100 * (large.dipole / small.dipole - 1) << " %), max Mach "
            << small.max_mach << " -> " << large.max_mach << "; mass net/inflow " << small.mass_net / small.mass_inflow);
  REQUIRE(small.converged);
  REQUIRE(large.converged);
  CHECK(large.q_max == Approx(small.q_max).epsilon(0.01));
  CHECK(large.dipole == Approx(small.dipole).epsilon(0.01));
  CHECK(large.max_mach == Approx(small.max_mach).epsilon(0.01));
  CHECK(small.mass_inflow > 0.1);
  CHECK(std::abs(small.mass_net) <= 1e-8 * small.mass_inflow);
}

TEST_CASE("fprobust: grid convergence at three levels on the spheroid at M 0.5",
          "[aero_full_potential][fprobust][coarse_under_sanitizers]") {
  // Three levels h = b/2, b/3, b/4.5 (ratio 1.5), box 1.6 × 1.2 × 1.2 (a = 1): the dipole
  // moment and q_max converge monotonically; observed order p = ln(|f₁ − f₂| / |f₂ − f₃|) / ln 1.5.
  // Measured: dipole 0.0298962, 0.0299782, 0.0300030 (p 2.94); q_max 1.087531, 1.088774,
  // 1.089205 (p 2.62). The wall is first order, the interior second: p between 1 and 3 was
  // expected; checked: monotone and p > 0.8 for the moment (q_max's fit is noisier: monotone).
  std::vector<double> levels = {2.0, 3.0, 4.5};
  if (coarse_under_sanitizers) levels = {2.0, 3.0};
  std::vector<spheroid_figures> f;
  for (double n : levels) f.push_back(spheroid_at(n, 1.2, 0.5));
  for (std::size_t k = 0; k < f.size(); ++k) {
    INFO("b/" << levels[k] << ": " << f[k].cells << " cells, q_max " << f[k].q_max << ", dipole " << f[k].dipole);
    CHECK(f[k].converged);
  }
  if (coarse_under_sanitizers) return;
  const double d1 = f[1].dipole - f[0].dipole, d2 = f[2].dipole - f[1].dipole;
  const double q1 = f[1].q_max - f[0].q_max, q2 = f[2].q_max - f[1].q_max;
  const double p_dipole = std::log(std::abs(d1 / d2)) / std::log(1.5), p_q = std::log(std::abs(q1 / q2)) / std::log(1.5);
  INFO("observed order: dipole " << p_dipole << " (differences " << d1 << ", " << d2 << "), q_max " << p_q << " (" << q1
                                 << ", " << q2 << ")");
  CHECK(d1 * d2 > 0.0);
  CHECK(std::abs(d2) < std::abs(d1));
  CHECK(p_dipole > 0.8);
  CHECK(q1 * q2 > 0.0);
  CHECK(std::abs(q2) < std::abs(q1));
}

TEST_CASE("fprobust: the sphere's cold start at R/16, M 0.5 (the field solver's open point) and its time",
          "[.slow][fprobust_slow]") {
  // field_solver.hpp's open point: from the freestream at once, R/16 (quarter box 2R, 61804
  // cells) diverges at M 0.5; the continuation converges (measured: 0 → 0.15 → 0.35 → 0.5,
  // 51 Picard iterations, 3.4 s on one core in Release; the fixed 0.1 steps 72 iterations,
  // 5.2 s), to the same field within the residual tolerance (1e-6).
  const cut_cells cells(box_grid(quarter_box(1.0 / 16.0, 2.0)), sphere);
  field_solver cold(cells, guarded(0.5));
  const auto d = cold.solve();
  CHECK_FALSE(d.converged);
  CHECK(d.diverged);
  field_solver adaptive(cells, guarded()), fixed(cells, guarded());
  const auto t0 = std::chrono::steady_clock::now();
  const auto ra = continue_to(adaptive, 0.5, final_bias);
  const auto t1 = std::chrono::steady_clock::now();
  continuation_settings steady;
  steady.growth = 1.0;
  const auto rf = continue_to(fixed, 0.5, final_bias, steady);
  const auto t2 = std::chrono::steady_clock::now();
  const auto diff = difference(adaptive, fixed);
  WARN("R/16, M 0.5: cold start " << d.iterations << " iterations, residual drop " << d.residual_drop << "; adaptive "
                                  << ra.describe() << " in " << std::chrono::duration<double>(t1 - t0).count()
                                  << " s; fixed 0.1 steps " << rf.describe() << " in "
                                  << std::chrono::duration<double>(t2 - t1).count() << " s; max |dPhi| " << diff.potential
                                  << ", max |dq| " << diff.speed);
  CHECK(ra.converged());
  CHECK(rf.converged());
  CHECK(diff.potential < 1e-6);
  CHECK(diff.speed < 1e-6);
}

TEST_CASE("fprobust: the divergence guard lets a Picard transient through (spheroid b/6, M 0.55)",
          "[.slow][fprobust_slow]") {
  // The spheroid a/b 4 at b/6 (64079 cells), 0.35 → 0.55: the residual rises about 10× from
  // its smallest after 8 iterations and then converges (21 iterations; the flow is subsonic,
  // surface Mach ≤ 0.61). A guard on the rise alone rejected that step five times and stopped
  // at M 0.5375 (step underflow); with the rise required to pass the solve's starting residual
  // too (field_solver_settings::divergence_factor) the default continuation converges: measured
  // 0 → 0.15 → 0.35 → 0.55, 48 Picard iterations, no step rejected.
  const auto f = spheroid_at(6.0, 1.2, 0.55);
  box_grid_settings g = quarter_box(0.25 / 6.0, 1.6);
  g.upper = Eigen::Vector3d(1.6, 1.2, 1.2);
  const cut_cells cells(box_grid(g), implicit_body::prolate_spheroid(Eigen::Vector3d::Zero(), 1.0, 0.25));
  field_solver solver(cells, guarded());
  const auto r = continue_to(solver, 0.55, final_bias);
  INFO(r.describe() << "; from M 0.3: converged " << f.converged << ", q_max " << f.q_max);
  CHECK(f.converged);
  CHECK(r.converged());
  CHECK(r.rejected_steps == 0);
}

}  // namespace STORESEP_UNITY_ID
