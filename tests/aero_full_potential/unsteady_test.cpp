// Issue 11 stage 3: the unsteady terms of the full potential (report 000 eqs. 2 and 13) in the
// band field and the coupled loop (band_field.hpp "Unsteady", field_panel_solver.hpp,
// full_potential_aero::solve_pose's `unsteady`). Each check against an independent reference:
//  a. G of a Gaussian bump translating at speed s through the box (Φ = x + φ(x − s τ e_x),
//     M 0.5) against the closed form written out below (the relative velocity ∇Φ − s e_x appears:
//     the continuous equation's Galilean invariance), first order in Δτ (BDF1), second in h;
//     the steady formula misses it by far more (the check can fail);
//  b. the steady limit in the band: Φ^{n−1} = Φ and ρ^{n−1} = ρ give the steady G bit for bit,
//     and the unsteady Picard solve from the steady field's previous state returns that field;
//  c. the steady limit in the coupled store model: at carriage, no motion, the previous field the
//     carriage field: the carriage loads within the load tolerance; a store dropping at 10 m/s
//     from the same previous field changes the loads measurably (the unsteady term acts);
//  d. the time-accurate mode (time_accurate: true): held at carriage it keeps the quasi-steady
//     carriage loads; trial-stage queries leave the committed state unchanged; a simulator run
//     continued from its checkpoint is bit-identical to the whole run, and 1 and 2 threads give
//     the same bits.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[fp_unsteady]" -s
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include "aero_full_potential/store_path_box.hpp"
#include "aero_panel/policy_fixtures.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/full_potential/band_field.hpp"
#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/core/error.hpp"
#include "storesep/simulator.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::full_potential;
using storesep::test::coarse_under_sanitizers;
using storesep::test::full_or_coarse;
namespace panel = storesep::aero::panel;

namespace {
constexpr double amplitude = 0.05, width = 0.3;

struct bump_value {
  double phi;
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
};
/// φ = A exp(−|p|²/(2 w²)) with its gradient and Hessian.
bump_value bump(const Eigen::Vector3d& p) {
  const double w2 = width * width;
  const double phi = amplitude * std::exp(-p.squaredNorm() / (2.0 * w2));
  return {phi, -phi * p / w2, phi * (p * p.transpose() / (w2 * w2) - Eigen::Matrix3d::Identity() / w2)};
}
/// Φ(p, τ) = x + φ(p − s τ e_x): the bump translating at s (freestream units).
double total(const Eigen::Vector3d& p, double s, double tau) {
  return p.x() + bump(p - s * tau * Eigen::Vector3d::UnitX()).phi;
}

box_grid cube(double half_width, double spacing, double stretch_mach) {
  box_grid_settings gs;
  gs.spacing = spacing;
  gs.stretch_mach = stretch_mach;
  gs.lower = Eigen::Vector3d::Constant(-half_width);
  gs.upper = Eigen::Vector3d::Constant(half_width);
  return box_grid(gs);
}
Eigen::Vector3d centre_of(const box_grid& g, int cell) {
  const auto [i, j, k] = g.ijk(cell);
  return g.centre(i, j, k);
}
Eigen::VectorXd cells_at(const box_grid& g, double s, double tau) {
  Eigen::VectorXd v(g.cell_count());
  for (int c = 0; c < g.cell_count(); ++c) v[c] = total(centre_of(g, c), s, tau);
  return v;
}
Eigen::VectorXd faces_at(const band_field& f, double s, double tau) {
  Eigen::VectorXd v(f.dirichlet_points().cols());
  for (Eigen::Index q = 0; q < v.size(); ++q) v[q] = total(f.dirichlet_points().col(q), s, tau);
  return v;
}
/// Loads the bump at τ into a band (no surfaces: every cell unknown).
void load(band_field& f, double s, double tau) {
  f.set_dirichlet_potentials(faces_at(f, s, tau));
  f.set_unknown_potentials(cells_at(f.grid(), s, tau));
}
/// Φ = x per cell (the freestream).
Eigen::VectorXd freestream(const box_grid& g) {
  Eigen::VectorXd v(g.cell_count());
  for (int c = 0; c < g.cell_count(); ++c) v[c] = centre_of(g, c).x();
  return v;
}
}  // namespace

TEST_CASE("fp_unsteady: G of a translating bump against the closed form of the unsteady remainder",
          "[aero_full_potential][fp_unsteady][coarse_under_sanitizers]") {
  // Independent reference, written out from the exact field Φ = x + φ(x − sτ e_x) at τ = 0:
  // ρ = (a²)^{1/(γ−1)}, a² = 1 + (γ−1)/2 M² (1 − q² − 2Φ_t) with Φ_t = −s φ_x (eq. 2), so
  // dρ = −(M²ρ/(2a²)) d(q² + 2Φ_t), ∇(q² + 2Φ_t) = 2H w and ∂_τ(q² + 2Φ_t) = −2s e_x·H w with
  // w = ∇Φ − s e_x, H the Hessian of φ; hence ∂ρ/∂τ + ∇·(ρ∇Φ) = ρ[∇²φ − (M²/a²) w·H w] (the
  // relative velocity w: Galilean invariance), and G = β²φ_xx + φ_yy + φ_zz − that.
  // The discrete G: the previous state's density from a band at τ = −Δτ (its own Φ_t from
  // τ = −2Δτ, as a time step hands it on), BDF1 in Φ_t and ∂ρ/∂τ: O(Δτ) + O(h²); Δτ = h, so the
  // error relative to max|G| falls at first order: measured (printed), asserted below 2 h/w and
  // a ratio above 1.5 (first order: 2). The steady formula (s = 0 in the reference, a², w) is
  // further away than the discrete G by a factor (asserted > 3 at the finer h).
  const double mach = 0.5, gamma = 1.4, beta2 = 1.0 - mach * mach, s = -0.5;
  const std::vector<double> spacings = full_or_coarse(std::vector<double>{0.125, 0.0625}, std::vector<double>{0.25, 0.125});
  std::vector<double> errors;
  double steady_miss = 0.0;
  for (double h : spacings) {
    band_field_settings bs;
    bs.mach = mach;
    const box_grid grid = cube(1.25, h, mach);
    const double dt = h;
    // τ = −Δτ: the previous accepted state (its Φ_t from τ = −2Δτ, no ρ before it)
    band_field previous(grid, {}, bs);
    load(previous, s, -dt);
    band_unsteady_input before;
    before.time_step = dt;
    before.previous_potential = cells_at(grid, s, -2.0 * dt);
    before.previous_density = Eigen::VectorXd::Constant(grid.cell_count(), std::numeric_limits<double>::quiet_NaN());
    previous.set_unsteady(before);
    band_unsteady_input in;
    in.time_step = dt;
    in.previous_potential = previous.cell_potential();
    in.previous_density = previous.cell_density();
    band_field f(grid, {}, bs), steady(grid, {}, bs);
    load(f, s, 0.0);
    load(steady, s, 0.0);
    f.set_unsteady(in);
    Eigen::VectorXd g, g_steady;
    f.nonlinear_sources(g);
    steady.nonlinear_sources(g_steady);
    double error = 0.0, scale = 0.0, error_steady = 0.0, quasi = 0.0;
    for (int c = 0; c < grid.cell_count(); ++c) {
      const Eigen::Vector3d p = centre_of(grid, c);
      const bump_value e = bump(p);
      const Eigen::Vector3d v = Eigen::Vector3d::UnitX() + e.gradient;
      const double lpg = beta2 * e.hessian(0, 0) + e.hessian(1, 1) + e.hessian(2, 2);
      auto lfp = [&](double speed) {
        const Eigen::Vector3d w = v - speed * Eigen::Vector3d::UnitX();
        const double a2 = 1.0 + 0.5 * (gamma - 1.0) * mach * mach * (1.0 - v.squaredNorm() + 2.0 * speed * e.gradient.x());
        const double rho = std::pow(a2, 1.0 / (gamma - 1.0));
        return rho * (e.hessian.trace() - mach * mach / a2 * w.dot(e.hessian * w));
      };
      const double exact = lpg - lfp(s), steady = lpg - lfp(0.0);
      error = std::max(error, std::abs(g[c] - exact));
      error_steady = std::max(error_steady, std::abs(steady - exact));
      quasi = std::max(quasi, std::abs(g_steady[c] - exact));
      scale = std::max(scale, std::abs(exact));
    }
    std::cout << "fp_unsteady translating bump (M 0.5, s " << s << "), h = Δτ = " << h
              << ": max |G − G_exact| / max |G_exact| = " << error / scale << "; the steady formula's "
              << error_steady / scale << ", the steady band's " << quasi / scale << "\n";
    CHECK(error / scale < 2.0 * h / width);
    errors.push_back(error / scale);
    steady_miss = quasi / scale;
  }
  CHECK(errors[0] / errors[1] > 1.5);
  CHECK(steady_miss > 3.0 * errors.back());
}

TEST_CASE("fp_unsteady: the steady limit in the band gives the steady G and the steady field",
          "[aero_full_potential][fp_unsteady][coarse_under_sanitizers]") {
  const double mach = 0.5, h = full_or_coarse(0.125, 0.25);
  band_field_settings bs;
  bs.mach = mach;
  const box_grid grid = cube(1.25, h, mach);
  // G: Φ^{n−1} = Φ and ρ^{n−1} = the steady ρ: Φ_t = 0 and ∂ρ/∂τ = 0 exactly, the same bits.
  band_field steady(grid, {}, bs), f(grid, {}, bs);
  load(steady, 0.0, 0.0);
  load(f, 0.0, 0.0);
  band_unsteady_input in;
  in.time_step = 0.1;
  in.previous_potential = steady.cell_potential();
  in.previous_density = steady.cell_density();
  f.set_unsteady(in);
  Eigen::VectorXd g, g_steady;
  f.nonlinear_sources(g);
  steady.nonlinear_sources(g_steady);
  CHECK(g == g_steady);
  // The solve: the box faces hold Φ = x + 0.05 (y² − z²) (a smooth disturbance of the box's
  // size), the unknowns start at the freestream. The steady solve's field as the previous state
  // is a fixed point of the unsteady equations: the unsteady solve returns it (within the solves'
  // residual drop, 1e-8: asserted 1e-5 of the perturbation).
  auto faces = [](const band_field& fld) {
    Eigen::VectorXd v(fld.dirichlet_points().cols());
    for (Eigen::Index q = 0; q < v.size(); ++q) {
      const Eigen::Vector3d p = fld.dirichlet_points().col(q);
      v[q] = p.x() + 0.05 * (p.y() * p.y() - p.z() * p.z());
    }
    return v;
  };
  band_field a(grid, {}, bs);
  a.set_dirichlet_potentials(faces(a));
  const band_field_diagnostics da = a.solve();
  REQUIRE(da.converged);
  const double perturbation = (a.cell_potential() - freestream(grid)).lpNorm<Eigen::Infinity>();
  band_unsteady_input fixed;
  fixed.time_step = 0.1;
  fixed.previous_potential = a.cell_potential();
  fixed.previous_density = a.cell_density();
  band_field b(grid, {}, bs);
  b.set_unsteady(fixed);
  b.set_dirichlet_potentials(faces(b));
  const band_field_diagnostics db = b.solve();
  REQUIRE(db.converged);
  const double diff = (a.cell_potential() - b.cell_potential()).lpNorm<Eigen::Infinity>();
  // The other way: a previous state with the disturbance 10 % larger gives a different field.
  band_unsteady_input moved = fixed;
  moved.previous_potential = a.cell_potential() + 0.1 * (a.cell_potential() - freestream(grid));
  band_field c(grid, {}, bs);
  c.set_unsteady(moved);
  c.set_dirichlet_potentials(faces(c));
  const band_field_diagnostics dc = c.solve();
  REQUIRE(dc.converged);
  const double changed = (a.cell_potential() - c.cell_potential()).lpNorm<Eigen::Infinity>();
  std::cout << "fp_unsteady steady limit in the band (h " << h << "): " << da.iterations << " / " << db.iterations
            << " Picard iterations steady / unsteady, max |ΔΦ| " << diff << "; with a previous disturbance 10 % larger "
            << changed << " (max |Φ − x| " << perturbation << ")\n";
  CHECK(diff < 1e-5 * perturbation);
  CHECK(changed > 1e-3 * perturbation);
  // Bad input is named.
  band_unsteady_input bad = fixed;
  bad.time_step = 0.0;
  CHECK_THROWS_WITH(b.set_unsteady(bad), Catch::Contains("band_field.unsteady.time_step"));
  bad = fixed;
  bad.previous_density.resize(3);
  CHECK_THROWS_WITH(b.set_unsteady(bad), Catch::Contains("band_field.unsteady.previous_density"));
}

namespace {
flight_condition<double> flight(double mach) {
  flight_condition<double> f;
  f.density = 0.6;
  f.speed_of_sound = 310.0;
  f.airspeed = mach * 310.0;
  return f;
}
/// The field box: store_path_box.hpp.
box_grid_settings field_box(double mach, double h) { return test::store_path_box(mach, h); }
}  // namespace

TEST_CASE("fp_unsteady: the coupled store model's steady limit at carriage, and a dropping store",
          "[aero_full_potential][fp_unsteady][coarse_under_sanitizers]") {
  const double mach = 0.6, h = full_or_coarse(0.5, 0.5);
  const flight_condition<double> fc = flight(mach);
  full_potential_aero_options o;
  o.paneling = test::coarse_paneling();
  o.solver.threads = 2;
  o.field.threads = 2;
  const full_potential_aero fp(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                               aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), fc,
                               field_box(mach, h), o);
  panel::onset_flow onset;
  onset.freestream_A = aero::freestream_in_aircraft_axes(fp.airspeed(), 0.0, 0.0);
  onset.store_cg_A = test::carriage_cg_A();
  panel::aircraft_store_system::workspace scratch;
  // The carriage field (steady), then one 10 ms step held at carriage from it.
  const field_panel_result carriage = fp.solve_pose(fp.carriage_pose(), onset, &fp.carriage_source(), scratch);
  REQUIRE(carriage.field_potential.size() == fp.box().grid().cell_count());
  band_unsteady_input in;
  in.time_step = fp.airspeed() * 0.01;
  in.previous_potential = carriage.field_potential;
  in.previous_density = carriage.field_density;
  const field_panel_result held =
      fp.solve_pose(fp.carriage_pose(), onset, &carriage.source, scratch, 0, &in);
  double worst = 0.0;
  for (std::size_t k = 0; k < 6; ++k)
    worst = std::max(worst, std::abs(held.loads[k] - fp.carriage_loads()[k]) /
                                std::max(std::abs(fp.carriage_loads()[k]), fp.field_settings().load_floor));
  // The store dropping at 10 m/s (eq. 8), quasi-steady and with the unsteady terms from the carriage field.
  panel::onset_flow dropping = onset;
  dropping.store_velocity_A = Eigen::Vector3d(0.0, 0.0, 10.0);
  const field_panel_result qs = fp.solve_pose(fp.carriage_pose(), dropping, &fp.carriage_source(), scratch);
  const field_panel_result un = fp.solve_pose(fp.carriage_pose(), dropping, &fp.carriage_source(), scratch, 0, &in);
  double moved = 0.0;
  for (std::size_t k = 0; k < 6; ++k)
    moved = std::max(moved, std::abs(un.loads[k] - qs.loads[k]) / std::max(std::abs(qs.loads[k]), fp.field_settings().load_floor));
  std::cout << "fp_unsteady coupled steady limit at carriage (M 0.6, h " << h << ", Δt 10 ms): loads within " << worst
            << " relative of the carriage loads, " << held.diagnostics.outer_iterations
            << " outer iterations; dropping at 10 m/s: C_Fz " << un.loads[2] << " unsteady / " << qs.loads[2]
            << " quasi-steady (max relative load difference " << moved << ", " << un.diagnostics.outer_iterations
            << " / " << qs.diagnostics.outer_iterations << " outer iterations)\n";
  CHECK(held.diagnostics.status == field_panel_status::converged);
  CHECK(un.diagnostics.status == field_panel_status::converged);
  // The carriage field is a fixed point (Φ_t = 0, ∂ρ/∂t = 0 up to the loop's own tolerance): each end
  // stops within ~tol/(1 − 0.4) of the limit, so 4 × tol (full_potential_aero_test's bound).
  CHECK(worst < 4.0 * fp.field_settings().load_tolerance);
  CHECK(moved > 4.0 * fp.field_settings().load_tolerance);
}

namespace {
const mass_properties<double>& store_mass() {
  static const mass_properties<double> m(907.0, Eigen::Vector3d(27.1, 488.1, 488.1).asDiagonal().toDenseMatrix(),
                                         Eigen::Vector3d(-aero::generic_store_cg_station, 0, 0));
  return m;
}
full_potential_aero time_accurate_model(double mach, int threads, double aero_step) {
  full_potential_aero_options o;
  o.paneling = test::coarse_paneling();
  o.solver.threads = threads;
  o.field.threads = threads;
  o.time_accurate = true;
  o.time_step = aero_step;
  return full_potential_aero(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                             aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), flight(mach),
                             field_box(mach, full_or_coarse(0.5, 0.5)), o);
}
struct fp_policies : default_policies<double> {
  using aero_model = full_potential_aero;
};
}  // namespace

TEST_CASE("fp_unsteady: the time-accurate model held at carriage keeps the carriage loads; trial stages change nothing",
          "[aero_full_potential][fp_unsteady][coarse_under_sanitizers]") {
  const double mach = 0.6;
  const flight_condition<double> fc = flight(mach);
  full_potential_aero fp = time_accurate_model(mach, 2, 0.0);
  const rigid_body_state<double> carriage;
  fp.initialise(run_context<double>{fc, store_mass(), carriage});
  const store_airflow<double> air = compute_airflow(carriage, fc);
  const load_query<double> q0{0.0, carriage, air, fc, store_mass()};
  const std::array<double, 6> c0 = fp.carriage_loads();
  // Held at carriage: three 10 ms steps; Φ_t and ∂ρ/∂t stay at the loop's round-off, dμ/dt too.
  for (double t : {0.01, 0.02, 0.03}) fp.on_step_accepted(t, carriage);
  CHECK(fp.committed().steps == 3);
  full_potential_aero::workspace ws = fp.make_workspace();
  const aero_coefficients<double> c = fp.coefficients(load_query<double>{0.03, carriage, air, fc, store_mass()}, ws);
  const aero_coefficients<double> ref = [&] {
    full_potential_aero_options o;
    o.paneling = test::coarse_paneling();
    o.solver.threads = 2;
    o.field.threads = 2;
    const full_potential_aero qs(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                                 aero::carriage_placement{test::carriage_cg_A()}, test::coarse_wlad(), fc,
                                 field_box(mach, full_or_coarse(0.5, 0.5)), o);
    return qs.coefficients(q0);
  }();
  const std::array<double, 6> a{c.CA, c.CY, c.CN, c.Cl, c.Cm, c.Cn}, b{ref.CA, ref.CY, ref.CN, ref.Cl, ref.Cm, ref.Cn};
  double worst = 0.0;
  for (std::size_t k = 0; k < 6; ++k) worst = std::max(worst, std::abs(a[k] - b[k]) / std::max(std::abs(b[k]), 1e-3));
  std::cout << "fp_unsteady time-accurate model held at carriage 30 ms: CN " << c.CN << " / " << ref.CN
            << " quasi-steady, Cm " << c.Cm << " / " << ref.Cm << ", max relative difference " << worst
            << "; max |dμ/dt| " << fp.committed().mu_rate.lpNorm<Eigen::Infinity>() << " m²/s²\n";
  (void)c0;
  // Each loop stops within ~tol/(1 − 0.4) of its limit (full_potential_aero_test's bound): 4 × tol.
  CHECK(worst < 4.0 * fp.field_settings().load_tolerance);
  // A trial-stage query at a displaced, moving state reads the committed state and changes none of it.
  const full_potential_aero::time_accurate_state before = fp.committed();
  rigid_body_state<double> x;
  x.p_WB_W = Eigen::Vector3d(0.0, 0.0, 0.05);
  x.v_WB_W = Eigen::Vector3d(0.0, 0.0, 5.0);
  x.w_WB_B = Eigen::Vector3d(0.0, -0.5, 0.0);
  const load_query<double> q{0.035, x, compute_airflow(x, fc), fc, store_mass()};
  const aero_coefficients<double> first = fp.coefficients(q, ws), second = fp.coefficients(q);
  CHECK(first.CN == second.CN);
  CHECK(first.Cm == second.Cm);
  CHECK(first.CN != c.CN);
  const full_potential_aero::time_accurate_state& after = fp.committed();
  CHECK(after.t == before.t);
  CHECK(after.steps == before.steps);
  CHECK(after.source == before.source);
  CHECK(after.mu == before.mu);
  CHECK(after.mu_rate == before.mu_rate);
  CHECK(after.volume_potential == before.volume_potential);
  // a NaN never equals itself: compare the field vectors' bits through their finite cells and NaN pattern
  bool same_field = after.field_potential.size() == before.field_potential.size();
  for (Eigen::Index k = 0; same_field && k < after.field_potential.size(); ++k)
    same_field = (std::isnan(after.field_potential[k]) && std::isnan(before.field_potential[k])) ||
                 after.field_potential[k] == before.field_potential[k];
  CHECK(same_field);
}

TEST_CASE("fp_unsteady: a time-accurate run continued from its checkpoint is bit-identical; 1 and 2 threads agree",
          "[aero_full_potential][fp_unsteady][restart]") {
  const double mach = 0.6;
  const full_potential_aero two = time_accurate_model(mach, 2, 1e-2), one = time_accurate_model(mach, 1, 1e-2);
  auto make_sim = [&](const full_potential_aero& m) {
    return simulator<fp_policies>({.store = store_mass(),
                                   .flight = flight(mach),
                                   .aero = m,
                                   .step_controller = stepping::fixed_step<double>(5e-3)});
  };
  rigid_body_state<double> x0;
  x0.v_WB_W = Eigen::Vector3d(0.0, 0.0, 3.0);  // ejected downwards
  x0.w_WB_B = Eigen::Vector3d(0.0, -0.5, 0.0);
  // The aero step 10 ms (V∞ Δt = 1.86 m, 3.7 cells): at 4 ms (0.74 m) the coupled loop diverges
  // (measured: 11 outer iterations; the stiff ∂ρ/∂t in G, full_potential_aero.hpp "Time-accurate").
  run_options o;
  o.end_time = 2e-2;
  auto whole = make_sim(two);
  const auto r_whole = whole.run(x0, o);
  REQUIRE(r_whole.status == run_status::reached_end_time);
  auto first = make_sim(one);
  run_options part = o;
  part.max_steps = 3;  // 15 ms: after the commit at 10 ms, before the one at 20 ms
  REQUIRE(first.run(x0, part).status == run_status::reached_step_limit);
  const std::string text = first.checkpoint();
  CHECK(text.find("fp_aero.field_density") != std::string::npos);
  auto second = make_sim(one);
  const auto r_resumed = second.resume(text, o);
  REQUIRE(r_resumed.status == run_status::reached_end_time);
  CHECK(r_resumed.t == r_whole.t);
  CHECK(r_resumed.state.p_WB_W == r_whole.state.p_WB_W);
  CHECK(r_resumed.state.v_WB_W == r_whole.state.v_WB_W);
  CHECK(r_resumed.state.q_WB.coeffs() == r_whole.state.q_WB.coeffs());
  CHECK(r_resumed.state.w_WB_B == r_whole.state.w_WB_B);
  std::cout << "fp_unsteady time-accurate run to 20 ms (5 ms steps, 10 ms aero steps): z " << r_whole.state.p_WB_W.z()
            << " m, q " << r_whole.state.w_WB_B.y() << " rad/s\n";
}

}  // namespace STORESEP_UNITY_ID
