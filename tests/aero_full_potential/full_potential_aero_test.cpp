// The full-potential store-load model (aero/full_potential/full_potential_aero.hpp; issue 11 stage
// 4): the coupled field-panel loop of report 000 with the store's panels in an
// aircraft_store_system, warm-started from the carriage G.
//  a. linear limit (band.nonlinear = false: G_nl ≡ 0, u_vol = 0): panel_aero's coefficients at
//     carriage and at a displaced, rotated, moving pose (the same solve: bits), one outer iteration;
//  b. independent path: at carriage, the loop's store loads against field_panel_solver on a
//     panel_method of the merged mesh (one LU; store_only loads about the CG): the blocks' GMRES
//     (1e-12) against the LU, so the loads agree far inside the loop's load tolerance;
//  c. M 0.6 (subcritical): the FP carriage coefficients against panel_aero's (the nonlinear
//     correction, measured and bounded below);
//  d. warm start: a displaced pose from the carriage G against the cold start (G = 0): within the
//     load tolerance, in fewer outer iterations;
//  e. 1 and 2 threads bit-identical; bad inputs named.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[fp_aero]" -s
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>

#include "aero_full_potential/store_path_box.hpp"
#include "aero_panel/policy_fixtures.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/aero/panel/panel_aero.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::full_potential;
using storesep::test::full_or_coarse;
namespace panel = storesep::aero::panel;

namespace {
flight_condition<double> flight(double mach) {
  flight_condition<double> f;
  f.density = 0.6;
  f.speed_of_sound = 310.0;
  f.airspeed = mach * 310.0;
  return f;
}

const mass_properties<double>& store_mass() {
  static const mass_properties<double> m(907.0, Eigen::Vector3d(27.1, 488.1, 488.1).asDiagonal().toDenseMatrix(),
                                         Eigen::Vector3d(-aero::generic_store_cg_station, 0, 0));
  return m;
}

full_potential_aero_options coarse_options(int threads = 2) {
  full_potential_aero_options o;
  o.paneling = test::coarse_paneling();
  o.solver.threads = threads;
  o.field.threads = threads;
  return o;
}

/// The field box: store_path_box.hpp.
box_grid_settings field_box(double mach, double h) { return test::store_path_box(mach, h); }

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-3); }

std::array<double, 6> as_array(const aero_coefficients<double>& c) { return {c.CA, c.CY, c.CN, c.Cl, c.Cm, c.Cn}; }

/// A displaced, pitched and yawed store, dropping and rotating.
rigid_body_state<double> displaced() {
  rigid_body_state<double> x;
  x.p_WB_W = Eigen::Vector3d(-0.05, 0.01, 0.3);
  x.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(-0.08, Eigen::Vector3d::UnitY()));
  x.v_WB_W = Eigen::Vector3d(0.2, 0.0, 4.0);
  x.w_WB_B = Eigen::Vector3d(0.1, -0.5, 0.02);
  return x;
}
}  // namespace

TEST_CASE("fp_aero: the linear limit gives panel_aero's coefficients at carriage and at a moved pose",
          "[aero_full_potential][fp_aero][coarse_under_sanitizers]") {
  const double mach = 0.5, h = full_or_coarse(0.5, 0.5);
  const flight_condition<double> fc = flight(mach);
  full_potential_aero_options o = coarse_options();
  o.field.band.nonlinear = false;  // G_nl ≡ 0 (band_field.hpp): u_vol = 0, the panels alone
  const full_potential_aero fp(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                               aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), fc,
                               field_box(mach, h), o);
  panel::panel_aero_options po;
  po.paneling = o.paneling;
  po.solver = o.solver;
  const panel::panel_aero pa(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                             aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), mach, po);
  CHECK(fp.carriage_diagnostics().status == field_panel_status::converged);
  CHECK(fp.carriage_diagnostics().outer_iterations == 1);
  CHECK(fp.carriage_source().cwiseAbs().maxCoeff() == 0.0);
  full_potential_aero::workspace ws = fp.make_workspace();
  for (const rigid_body_state<double>& x : {rigid_body_state<double>{}, displaced()}) {
    const store_airflow<double> air = compute_airflow(x, fc);
    const load_query<double> q{0.0, x, air, fc, store_mass()};
    const std::array<double, 6> a = as_array(fp.coefficients(q, ws)), b = as_array(pa.coefficients(q));
    INFO("pose at " << x.p_WB_W.transpose() << ": CN " << a[2] << " against " << b[2] << ", Cm " << a[4] << " against "
                    << b[4]);
    CHECK(ws.last.outer_iterations == 1);
    CHECK(ws.last.status == field_panel_status::converged);
    for (std::size_t k = 0; k < 6; ++k) CHECK(std::abs(a[k] - b[k]) <= 1e-10 * std::max(std::abs(b[k]), 1.0));
    CHECK(std::abs(b[2]) > 1e-3);  // a real load
  }
}

TEST_CASE("fp_aero: at carriage the store loads equal field_panel_solver on the merged panel_method",
          "[aero_full_potential][fp_aero][coarse_under_sanitizers]") {
  const double mach = 0.6, h = full_or_coarse(0.5, 0.5);
  const flight_condition<double> fc = flight(mach);
  const full_potential_aero_options o = coarse_options();
  const box_grid_settings grid = field_box(mach, h);
  const full_potential_aero fp(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                               aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), fc, grid, o);
  // The independent path: the merged mesh at carriage in one panel_method (one LU), the same loop.
  panel::panel_method_options merged = o.solver;
  merged.wake_length = fp.system().wake_length();
  const panel::panel_method method(fp.system().merged_mesh(fp.carriage_pose()), mach, merged);
  field_panel_settings s = fp.field_settings();
  s.moment_reference_A = test::carriage_cg_A();
  field_panel_solver solver(method, fp.placement(), grid, s);
  const field_panel_result r = solver.solve();
  const std::array<double, 6>& a = fp.carriage_loads();
  std::cout << "fp_aero carriage M 0.6: " << fp.carriage_diagnostics().outer_iterations << " outer iterations (merged "
            << r.diagnostics.outer_iterations << "), max local Mach " << fp.carriage_diagnostics().max_local_mach
            << "; store loads (A, about the CG)";
  double worst = 0.0;
  for (std::size_t k = 0; k < 6; ++k) {
    std::cout << " " << a[k] << "/" << r.loads[k];
    worst = std::max(worst, std::abs(a[k] - r.loads[k]) / std::max(std::abs(r.loads[k]), s.load_floor));
  }
  std::cout << "; max relative difference " << worst << "\n";
  CHECK(fp.carriage_diagnostics().status == field_panel_status::converged);
  CHECK(r.diagnostics.status == field_panel_status::converged);
  CHECK(fp.carriage_diagnostics().outer_iterations == r.diagnostics.outer_iterations);
  // GMRES's 1e-12 against the LU: the same iterates to ~1e-9; far inside the 1e-4 load tolerance
  CHECK(worst < 1e-6);
  CHECK(fp.carriage_diagnostics().outer_iterations > 1);  // a nonlinear loop, not the linear limit

  // The query at carriage (warm from its own G) gives the carriage loads to the load tolerance
  full_potential_aero::workspace ws = fp.make_workspace();
  const rigid_body_state<double> x;
  const store_airflow<double> air = compute_airflow(x, fc);
  const aero_coefficients<double> c = fp.coefficients(load_query<double>{0.0, x, air, fc, store_mass()}, ws);
  const double L = aero::generic_store_geometry().reference_length;
  INFO("query at carriage: CY " << c.CY << " CN " << c.CN << " Cm " << c.Cm << ", " << ws.last.outer_iterations
                                << " outer iterations");
  CHECK(ws.last.status == field_panel_status::converged);
  const double tol = 3.0 * s.load_tolerance;  // both ends within the loop's stop of the same limit
  CHECK(relative(c.CY, a[1]) < tol);
  CHECK(relative(-c.CN, a[2]) < tol);
  CHECK(relative(c.Cm, a[4] * s.reference_length / L) < tol);
  CHECK(relative(c.Cn, a[5] * s.reference_length / L) < tol);
}

TEST_CASE("fp_aero: at M 0.6 the full-potential carriage loads are the panel method's plus a small correction",
          "[aero_full_potential][fp_aero][coarse_under_sanitizers]") {
  // Subcritical (max local Mach below 1 in the field): the nonlinear sources G_nl are of second
  // order in the perturbation (band_field.hpp: ρ̃ − κ ~ M² u'²), so the full-potential loads
  // differ from the Prandtl–Glauert panels' by a correction small against the loads themselves.
  // Measured (h 0.5 m, coarse paneling): see the printed line; asserted: the normal force and
  // the pitching moment within 10 % of panel_aero's (the nonlinear correction at carriage; the
  // FP flowfield case's slender-body loads moved by 0.3 % between panel and FP fields, the note of
  // examples/cases/generic_store_release_m06_fp.json), and not equal to them (the test can fail
  // both ways: a correction of 0 would mean the coupling did nothing).
  const double mach = 0.6, h = full_or_coarse(0.5, 0.5);
  const flight_condition<double> fc = flight(mach);
  const full_potential_aero_options o = coarse_options();
  const full_potential_aero fp(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                               aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), fc,
                               field_box(mach, h), o);
  panel::panel_aero_options po;
  po.paneling = o.paneling;
  po.solver = o.solver;
  const panel::panel_aero pa(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                             aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), mach, po);
  const rigid_body_state<double> x;
  const store_airflow<double> air = compute_airflow(x, fc);
  const load_query<double> q{0.0, x, air, fc, store_mass()};
  const std::array<double, 6> a = as_array(fp.coefficients(q)), b = as_array(pa.coefficients(q));
  std::cout << "fp_aero vs panel_aero at carriage, M 0.6 (max local Mach " << fp.carriage_diagnostics().max_local_mach
            << "): CY " << a[1] << "/" << b[1] << " CN " << a[2] << "/" << b[2] << " Cl " << a[3] << "/" << b[3] << " Cm "
            << a[4] << "/" << b[4] << " Cn " << a[5] << "/" << b[5] << "\n";
  CHECK(fp.carriage_diagnostics().max_local_mach < 1.0);
  CHECK(fp.carriage_diagnostics().supersonic_cells == 0);
  for (std::size_t k : {2u, 4u}) {
    CHECK(std::abs(a[k] - b[k]) <= 0.1 * std::abs(b[k]));
    CHECK(a[k] != b[k]);
  }
}

TEST_CASE("fp_aero: the warm start from the carriage G meets the cold start in fewer outer iterations",
          "[aero_full_potential][fp_aero][coarse_under_sanitizers]") {
  const double mach = 0.6, h = full_or_coarse(0.5, 0.5);
  const flight_condition<double> fc = flight(mach);
  const full_potential_aero_options o = coarse_options();
  const full_potential_aero fp(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                               aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), fc,
                               field_box(mach, h), o);
  const rigid_body_state<double> x = displaced();
  const store_airflow<double> air = compute_airflow(x, fc);
  const load_query<double> q{0.0, x, air, fc, store_mass()};
  const panel::detail::store_query_frame f = panel::detail::query_frame(fp.carriage(), q);
  panel::aircraft_store_system::workspace scratch;
  const field_panel_result warm = fp.solve_pose(f.pose, f.onset, &fp.carriage_source(), scratch);
  const field_panel_result cold = fp.solve_pose(f.pose, f.onset, nullptr, scratch);
  double worst = 0.0;
  for (std::size_t k = 0; k < 6; ++k)
    worst = std::max(worst, std::abs(warm.loads[k] - cold.loads[k]) /
                                std::max(std::abs(cold.loads[k]), fp.field_settings().load_floor));
  std::cout << "fp_aero warm start at a displaced pose, M 0.6: " << warm.diagnostics.outer_iterations
            << " outer iterations from the carriage G, " << cold.diagnostics.outer_iterations
            << " from G = 0; loads differ by " << worst << " relative\n";
  CHECK(warm.diagnostics.status == field_panel_status::converged);
  CHECK(cold.diagnostics.status == field_panel_status::converged);
  CHECK(warm.diagnostics.outer_iterations < cold.diagnostics.outer_iterations);
  // Each end stops when its last change is below the tolerance; the loop contracts (≈ 0.4 per
  // iteration, field_panel_solver.hpp), so each is within ~tol/(1 − 0.4) of the limit: 4 × tol.
  CHECK(worst < 4.0 * fp.field_settings().load_tolerance);
  // the query itself is the warm solve
  full_potential_aero::workspace ws = fp.make_workspace();
  const aero_coefficients<double> c = fp.coefficients(q, ws);
  CHECK(ws.last.outer_iterations == warm.diagnostics.outer_iterations);
  CHECK(std::isfinite(c.CN));
}

TEST_CASE("fp_aero: 1 and 2 threads give the same bits; bad input is refused by name",
          "[aero_full_potential][fp_aero][coarse_under_sanitizers]") {
  const double mach = 0.6, h = full_or_coarse(0.5, 0.5);
  const flight_condition<double> fc = flight(mach);
  const box_grid_settings grid = field_box(mach, h);
  const aero::carriage_placement carriage{test::carriage_cg_A()};
  const full_potential_aero one(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                test::coarse_wlad(), fc, grid, coarse_options(1));
  const full_potential_aero two(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                test::coarse_wlad(), fc, grid, coarse_options(2));
  CHECK(one.carriage_source() == two.carriage_source());
  const rigid_body_state<double> x = displaced();
  const store_airflow<double> air = compute_airflow(x, fc);
  const load_query<double> q{0.0, x, air, fc, store_mass()};
  const std::array<double, 6> a = as_array(one.coefficients(q)), b = as_array(two.coefficients(q));
  for (std::size_t k = 0; k < 6; ++k) CHECK(a[k] == b[k]);
  // a copy shares the model; a reused workspace gives the same bits as a fresh one
  const full_potential_aero copy = two;
  full_potential_aero::workspace ws = copy.make_workspace();
  (void)copy.coefficients(load_query<double>{0.0, rigid_body_state<double>{}, compute_airflow(rigid_body_state<double>{}, fc), fc, store_mass()}, ws);
  CHECK(as_array(copy.coefficients(q, ws)) == b);

  auto field_of = [](auto&& f) {
    try {
      f();
    } catch (const invalid_input& e) {
      return e.field();
    }
    return std::string("nothing thrown");
  };
  // a query at another Mach number (the field's airspeed and Mach are fixed)
  const flight_condition<double> other = flight(0.5);
  CHECK(field_of([&] {
          const store_airflow<double> air2 = compute_airflow(x, other);
          (void)two.coefficients(load_query<double>{0.0, x, air2, other, store_mass()});
        }) == "flight.airspeed");
  // a box stretched for another Mach number
  box_grid_settings wrong = grid;
  wrong.stretch_mach = 0.5;
  CHECK(field_of([&] {
          (void)full_potential_aero(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                    test::coarse_wlad(), fc, wrong, coarse_options());
        }) == "field_panel.grid.stretch_mach");
  full_potential_aero_options bad = coarse_options();
  bad.field.relaxation = 1.5;
  CHECK(field_of([&] {
          (void)full_potential_aero(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                    test::coarse_wlad(), fc, grid, bad);
        }) == "aero.full_potential.relaxation");
  CHECK(field_of([&] {
          (void)full_potential_aero(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                    test::coarse_wlad(), flight(1.2), grid, coarse_options());
        }) == "flight.mach");
  // an iteration budget too small for the carriage loop: refused under `error`, warned under `warn`
  full_potential_aero_options budget = coarse_options();
  budget.field.max_outer_iterations = 2;
  CHECK(field_of([&] {
          (void)full_potential_aero(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                    test::coarse_wlad(), fc, grid, budget);
        }) == "aero.full_potential.max_outer_iterations");
  budget.unconverged = unconverged_policy::warn;
  const full_potential_aero warned(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                   test::coarse_wlad(), fc, grid, budget);
  CHECK(warned.carriage_diagnostics().status == field_panel_status::iteration_budget);
  // a query that stops on its budget (2 outer iterations from the carriage G at a displaced
  // pose: its first load change is ~1e-2): thrown under error, counted under warn
  full_potential_aero_options query_budget = coarse_options();
  query_budget.query_max_outer_iterations = 2;
  const full_potential_aero strict(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                   test::coarse_wlad(), fc, grid, query_budget);
  CHECK(strict.carriage_diagnostics().status == field_panel_status::converged);
  bool thrown = false;
  try {
    (void)strict.coefficients(load_query<double>{0.25, x, air, fc, store_mass()});
  } catch (const full_potential_aero_error& e) {
    thrown = e.status() == field_panel_status::iteration_budget && e.outer_iterations() == 2 && e.time() == 0.25;
    INFO(e.what());
    CHECK(std::string(e.what()).find("t = 0.25 s") != std::string::npos);
  }
  CHECK(thrown);
  query_budget.unconverged = unconverged_policy::warn;
  const full_potential_aero lenient(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3, carriage,
                                    test::coarse_wlad(), fc, grid, query_budget);
  full_potential_aero::workspace wws = lenient.make_workspace();
  const aero_coefficients<double> cw = lenient.coefficients(q, wws);
  CHECK(std::isfinite(cw.CN));
  CHECK(wws.last.status == field_panel_status::iteration_budget);
  CHECK(lenient.unconverged_queries() == 1);
  CHECK(lenient.queries() == 1);
  const full_potential_aero lenient_copy = lenient;  // copies share the counters
  CHECK(lenient_copy.unconverged_queries() == 1);
}

}  // namespace STORESEP_UNITY_ID
