// Issue 11 stage 3, validation: the Galilean test of the time-accurate full-potential mode
// (full_potential_aero.hpp "Time-accurate mode"; report 000 eqs. 2, 8, 13). A body moving through
// still air gives the fixed body's loads: the reference is the same model in the store's own frame.
//  F (fixed): the isolated store (no aircraft: an empty aircraft_configuration), pitched 5°, at rest
//    in a freestream V∞ (M 0.5), the quasi-steady model (steady: its Δt → ∞ limit);
//  G (Galilean): the frame A with the air at V_A = (1 − w) V∞ (M_A = (1 − w) M, the panels' and the
//    box's PG stretch at M_A) and the store translating at w V∞ into the air (relative speed V∞),
//    w = 0.2, the time-accurate mode from the carriage field (the store at rest) over N aero steps.
// The loads in N (the wrench: the coefficients refer to the frame's q, the Cp to V_A²; the wrench's
// forces are p − p∞ integrated, frame-free). The quasi-steady model in G (PG at the wrong Mach,
// no ∂/∂t) is the check that the unsteady terms do the work.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[fp_galilean]" -s
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <vector>

#include "aero_panel/policy_fixtures.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::full_potential;
using storesep::test::full_or_coarse;
namespace panel = storesep::aero::panel;

namespace {
constexpr double mach_inf = 0.5, sound = 310.0, speed_inf = mach_inf * sound, w_frame = 0.2;
const double pitch = 5.0 * std::acos(-1.0) / 180.0;

flight_condition<double> air_at(double airspeed) {
  flight_condition<double> f;
  f.density = 0.6;
  f.speed_of_sound = sound;
  f.airspeed = airspeed;
  return f;
}
const mass_properties<double>& store_mass() {
  static const mass_properties<double> m(907.0, Eigen::Vector3d(27.1, 488.1, 488.1).asDiagonal().toDenseMatrix(),
                                         Eigen::Vector3d(-aero::generic_store_cg_station, 0, 0));
  return m;
}
Eigen::Quaterniond attitude() { return Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY())); }

/// The box (S, stretched at `mach`) around the store pitched at carriage (CG at A's origin) and its
/// path `travel` m forward (+x_A), padded by 1 m, cells h.
box_grid_settings store_box(const Eigen::Vector3d& cg_A, double mach, double h, double travel, double pad) {
  const solver_placement p = solver_placement::for_flight(0.0, 0.0, cg_A);
  const panel::surface_mesh s =
      panel::mesh_store(aero::generic_store_geometry(), aero::generic_store_cg_station, test::coarse_paneling());
  const Eigen::Matrix3d R = attitude().toRotationMatrix();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  auto add = [&](const Eigen::Vector3d& x_A) {
    const Eigen::Vector3d x_S = p.axes_A.transpose() * (x_A - p.origin_A);
    lo = lo.cwiseMin(x_S);
    hi = hi.cwiseMax(x_S);
  };
  for (const Eigen::Vector3d& v : s.vertices) {
    add(cg_A + R * v);
    add(cg_A + R * v + Eigen::Vector3d(travel, 0, 0));
  }
  const double beta = std::sqrt(1.0 - mach * mach);
  box_grid_settings g;
  g.spacing = h;
  g.stretch_mach = mach;
  g.lower = Eigen::Vector3d((lo.x() - pad) / beta, lo.y() - pad, lo.z() - pad);
  g.upper = Eigen::Vector3d((hi.x() + pad) / beta, hi.y() + pad, hi.z() + pad);
  return g;
}
/// The store's carriage `depth` m below the coarse WL/AD wing's (the model needs an aircraft: the
/// smallest, far away; its effect measured below by doubling the depth).
Eigen::Vector3d carriage_at(double depth) { return test::carriage_cg_A() + Eigen::Vector3d(0, 0, depth); }
full_potential_aero isolated_store(double airspeed, double h, double travel, bool time_accurate, double aero_step,
                                   double depth = 30.0, double pad = 1.0,
                                   panel::pressure_rule cp = panel::pressure_rule::isentropic) {
  full_potential_aero_options o;
  o.paneling = test::coarse_paneling();
  o.solver.threads = 2;
  o.field.threads = 2;
  o.time_accurate = time_accurate;
  o.time_step = aero_step;
  o.cp = cp;
  return full_potential_aero(aero::generic_store_geometry(), aero::generic_store_cg_station, 0.3,
                             aero::carriage_placement{carriage_at(depth), attitude()}, test::coarse_wlad(),
                             air_at(airspeed), store_box(carriage_at(depth), airspeed / sound, h, travel, pad), o);
}
struct galilean_loads {
  double normal = 0.0, pitching = 0.0;  ///< −F_z [N], M_y [N m] in B
};
galilean_loads loads_of(const body_wrench<double>& b) { return {-b.force_B.z(), b.moment_B.y()}; }
/// The coupled loop's load tolerance (the model's default field settings).
double fixed_load_tolerance() { return field_panel_settings{}.load_tolerance; }
double miss(const galilean_loads& a, const galilean_loads& ref) {
  return std::max(std::abs(a.normal - ref.normal) / std::abs(ref.normal),
                  std::abs(a.pitching - ref.pitching) / std::abs(ref.pitching));
}
}  // namespace

namespace {
/// G: the store at w V∞ forward (+x_W = +x_A at α = 0: into the air, compute_airflow's v + V_A).
rigid_body_state<double> galilean_state(double t) {
  rigid_body_state<double> x;
  x.q_WB = attitude();
  x.v_WB_W = Eigen::Vector3d(w_frame * speed_inf, 0, 0);
  x.p_WB_W = x.v_WB_W * t;
  return x;
}
struct galilean_run {
  galilean_loads fixed, time_accurate, previous_step, quasi_steady;
};
/// F, G time-accurate over `duration` at aero step dt (the loads after the last step, and after
/// the one before), G quasi-steady at the path's end; cells h, the aircraft `depth` m below.
galilean_run run_cases(double h, double dt, double duration, double depth = 30.0) {
  const double travel = w_frame * speed_inf * duration, speed_A = (1.0 - w_frame) * speed_inf;
  const flight_condition<double> fc_inf = air_at(speed_inf), fc_A = air_at(speed_A);
  rigid_body_state<double> rest;
  rest.q_WB = attitude();
  galilean_run r;
  const full_potential_aero fixed = isolated_store(speed_inf, h, travel, false, 0.0, depth);
  r.fixed = loads_of(fixed.wrench({0.0, rest, compute_airflow(rest, fc_inf), fc_inf, store_mass()}));
  full_potential_aero g = isolated_store(speed_A, h, travel, true, dt, depth);
  g.initialise(run_context<double>{fc_A, store_mass(), galilean_state(0.0)});
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt;
    const rigid_body_state<double> x = galilean_state(t);
    g.on_step_accepted(t, x);
    r.previous_step = r.time_accurate;
    r.time_accurate = loads_of(g.wrench({t, x, compute_airflow(x, fc_A), fc_A, store_mass()}));
  }
  const full_potential_aero qs = isolated_store(speed_A, h, travel, false, 0.0, depth);
  const rigid_body_state<double> xe = galilean_state(duration);
  r.quasi_steady = loads_of(qs.wrench({duration, xe, compute_airflow(xe, fc_A), fc_A, store_mass()}));
  return r;
}
}  // namespace

// Measured (Release, h 0.5 m, pad 1 m, 648 cells, M 0.5, w 0.2, 80 ms: the store moves 2.48 m):
//  F: normal force 675.57 N, pitching moment −363.21 N m (aircraft 30 m / 60 m below: 3.5e-4 apart);
//  G time-accurate: steady after 2 aero steps (the last two within 4.1e-4), normal 668.9 N, miss
//    1.00 % (Δt 20 ms, Δτ = V_A Δt 2.48 m) and 0.99 % (Δt 10 ms, 1.24 m): the miss does NOT fall
//    with Δt — it is not BDF1's error; a pad of 2 m or 3 m: 0.97 %, 0.98 % (not the box's size);
//    h 0.35 / 0.25: 1.18 %, 1.18 % ("[fp_galilean_slow]"; not the grid's error);
//  G quasi-steady (PG at M_A = 0.4): miss 1.23 % (h 0.25: 1.25 %).
// So the time-accurate mode FAILS the Galilean test: it recovers 19 % (h 0.5) to 5 % (h 0.25) of
// the quasi-steady mode's Mach error, and the rest is independent of Δt, h and the box. Asserted:
// what holds (the quasi-steady miss measurable, the time-accurate miss smaller and stationary),
// and the measured failure's size (so a change to it shows).
TEST_CASE("fp_galilean: a store translating through still air against the fixed store's loads (time-accurate mode)",
          "[aero_full_potential][fp_galilean][coarse_under_sanitizers]") {
  const double h = full_or_coarse(0.5, 0.5), duration = 0.08;
  const galilean_run coarse_step = run_cases(h, 0.02, duration), fine_step = run_cases(h, 0.01, duration);
  const galilean_run deeper = run_cases(h, 0.02, 0.02, 60.0);
  const galilean_loads& f = fine_step.fixed;
  const double aircraft_effect = miss(f, deeper.fixed);
  const double e20 = miss(coarse_step.time_accurate, f), e10 = miss(fine_step.time_accurate, f);
  const double quasi = miss(fine_step.quasi_steady, f);
  const double stationary = miss(fine_step.time_accurate, fine_step.previous_step);
  std::cout << "fp_galilean (M 0.5, w " << w_frame << ", h " << h << "): fixed normal " << f.normal << " N, moment "
            << f.pitching << " N m (aircraft 30 m / 60 m below: " << aircraft_effect << " apart); time-accurate normal "
            << fine_step.time_accurate.normal << " N, moment " << fine_step.time_accurate.pitching << " N m, miss " << e20
            << " (Δt 20 ms), " << e10 << " (Δt 10 ms), last two steps " << stationary << " apart; quasi-steady normal "
            << fine_step.quasi_steady.normal << " N, moment " << fine_step.quasi_steady.pitching << " N m, miss " << quasi
            << "\n";
  // The far aircraft (the model needs one) is not in the comparison: 3.5e-4 measured, 10× below the misses.
  CHECK(aircraft_effect < 1e-3);
  // The quasi-steady mode misses by a measurable amount (PG at M_A): 1.23 %, 100× the load tolerance.
  CHECK(quasi > 100.0 * fixed_load_tolerance());
  // The time-accurate loads are stationary after the start-up (the miss is the mode's steady state).
  CHECK(stationary < 10.0 * fixed_load_tolerance());
  // What holds: the unsteady terms move the loads towards F (0.99 % against 1.23 %).
  CHECK(e10 < 0.9 * quasi);
  // What fails (measured, see above): the miss does not fall with Δt (within 5 % of each other,
  // BDF1's first order would halve it), and it stays near 1 % (asserted below 1.5 %: a change shows).
  CHECK(std::abs(e20 - e10) < 0.05 * e10);
  CHECK(e10 < 0.015);
}

TEST_CASE("fp_galilean_slow: the Galilean miss against the cell size", "[.][fp_galilean_slow]") {
  for (double h : {0.5, 0.35, 0.25}) {
    const galilean_run r = run_cases(h, 0.02, 0.08);
    const double e = miss(r.time_accurate, r.fixed), q = miss(r.quasi_steady, r.fixed);
    std::cout << "fp_galilean_slow h " << h << ": fixed normal " << r.fixed.normal << " N; time-accurate miss " << e
              << ", quasi-steady miss " << q << "\n";
    CHECK(e < q);
  }
}

}  // namespace STORESEP_UNITY_ID
