// Prescribed motion from a table of x, y, z, psi, theta, phi against time, then free flight
// (report 003 appendix E.2).
#include <cmath>
#include <vector>

#include "support/helpers.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/core/so3.hpp"
#include "storesep/ejectors/prescribed_motion.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

struct prescribed_policies : default_policies<double> {
  using ejector = ejectors::prescribed_motion<double>;
};
using prescribed_simulator = simulator<prescribed_policies>;

const double g = units::standard_gravity;
// A motion quadratic in time: a free fall (the CG's exact path under gravity alone), a
// constant pitch acceleration and a constant yaw rate, sampled on unequal times.
const double pitch_acc = 2.0, yaw_rate = 0.3, drift = 0.4;  // rad/s², rad/s, m/s
ejectors::prescribed_pose exact_pose(double t) {
  ejectors::prescribed_pose r;
  r.t = t;
  r.position_F = Eigen::Vector3d(drift * t, 0.0, 0.5 * g * t * t);
  r.psi = yaw_rate * t;
  r.theta = 0.5 * pitch_acc * t * t;
  r.phi = 0.0;
  return r;
}
std::vector<ejectors::prescribed_pose> quadratic_table() {
  std::vector<ejectors::prescribed_pose> rows;
  for (double t : {0.0, 0.01, 0.025, 0.03, 0.045, 0.06, 0.07, 0.08, 0.095, 0.1}) rows.push_back(exact_pose(t));
  return rows;
}

/// The table's pose, interpolated linearly between rows, computed here independently.
ejectors::prescribed_pose lerp(const std::vector<ejectors::prescribed_pose>& rows, double t) {
  std::size_t k = 0;
  while (k + 2 < rows.size() && t > rows[k + 1].t) ++k;
  const double w = (t - rows[k].t) / (rows[k + 1].t - rows[k].t);
  ejectors::prescribed_pose p;
  p.t = t;
  p.position_F = rows[k].position_F + w * (rows[k + 1].position_F - rows[k].position_F);
  p.psi = rows[k].psi + w * (rows[k + 1].psi - rows[k].psi);
  p.theta = rows[k].theta + w * (rows[k + 1].theta - rows[k].theta);
  p.phi = rows[k].phi + w * (rows[k + 1].phi - rows[k].phi);
  return p;
}

}  // namespace

TEST_CASE("Prescribed motion reproduces its table at the table times and interpolates linearly between them (report 003 E.2)",
          "[ejectors][prescribed]") {
  const auto rows = quadratic_table();
  // A step that is not the table's (report E.2 required them equal; relaxed here): 0.0035 s.
  prescribed_simulator sim({.store = test::generic_store(), .flight = test::generic_flight(),
                            .ejector = ejectors::prescribed_motion<double>(rows),
                            .step_controller = stepping::fixed_step<double>(0.0035)});
  std::size_t checked = 0;
  auto compare = [&](const step_sample<double>& s) {
    if (s.t > rows.back().t) return;
    ++checked;
    const ejectors::prescribed_pose p = lerp(rows, s.t);
    // Interpolation of the same numbers: round-off only (1e-15 m, 1e-15 rad).
    INFO("t = " << s.t);
    CHECK_THAT(Eigen::Vector3d(s.state.p_WB_W), test::is_close_to<3>(p.position_F, 1e-15));
    CHECK_THAT(s.state.q_WB, test::equals_up_to_sign(quaternion_from_euler(p.psi, p.theta, p.phi), 1e-15));
  };
  run_options o;
  o.end_time = 0.2;
  const auto r = sim.run(rigid_body_state<double>{}, o, compare);
  CHECK(checked >= 29);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "prescribed motion ends");
  CHECK(std::abs(r.events[0].t - 0.1) <= 2e-10);  // located to the event tolerance, 1e-10 s
  CHECK_FALSE(sim.ejector().active());

  // At every table time the state is the row itself (interpolation weight 0 or 1).
  const ejectors::prescribed_motion<double>& e = sim.ejector();
  for (const auto& row : rows) {
    const rigid_body_state<double> s = e.state_at(row.t);
    CHECK_THAT(Eigen::Vector3d(s.p_WB_W), test::is_close_to<3>(row.position_F, 1e-16));
    const euler_321<double> a = euler_angles(s.q_WB);
    CHECK(std::abs(a.psi - row.psi) <= 1e-15);
    CHECK(std::abs(a.theta - row.theta) <= 1e-15);
    CHECK(std::abs(a.phi - row.phi) <= 1e-15);
  }
}

TEST_CASE("Second-order velocities are exact for a quadratic motion, and free flight continues the free fall (report 003 E.2)",
          "[ejectors][prescribed][validation]") {
  const auto rows = quadratic_table();
  ejectors::prescribed_motion<double> e(rows);
  const mass_properties<double> mp = test::generic_store();
  const flight_condition<double> fc = test::generic_flight();
  const rigid_body_state<double> carriage;
  e.initialise(run_context<double>{fc, mp, carriage, 0.0});
  // Three-point differences are exact for quadratics: at the rows the velocity and the Euler
  // rates are the exact ones (round-off of the differences, ~1e-13 for rows 5 ms apart).
  for (const auto& row : rows) {
    const rigid_body_state<double> s = e.state_at(row.t);
    const Eigen::Vector3d v_exact(drift, 0.0, g * row.t);
    CHECK_THAT(Eigen::Vector3d(s.v_WB_W), test::is_close_to<3>(v_exact, 1e-12));
    // Body rates from the Euler rates (psi' = 0.3, theta' = 2 t, phi' = 0; phi = 0):
    // p = -psi' sin(theta), q = theta', r = psi' cos(theta).
    const double th = row.theta, thd = pitch_acc * row.t;
    CHECK_THAT(Eigen::Vector3d(s.w_WB_B),
               test::is_close_to<3>(Eigen::Vector3d(-yaw_rate * std::sin(th), thd, yaw_rate * std::cos(th)), 1e-12));
  }

  // The run: prescribed to 0.1 s, then gravity alone (no aero). The last row's velocity is the
  // free fall's, so the CG continues on the same parabola, which RK4 integrates exactly:
  // z(t) = g t²/2, x = 0.4 t at any later time (round-off and the located end's 1e-10 s times
  // the 1 m/s velocity: 1e-9 m).
  prescribed_simulator sim({.store = mp, .flight = fc, .ejector = ejectors::prescribed_motion<double>(rows),
                            .step_controller = stepping::fixed_step<double>(1e-3)});
  rigid_body_state<double> at_end;
  auto keep = [&](const step_sample<double>& s) {
    if (s.at_event) at_end = s.state;
  };
  run_options o;
  o.end_time = 0.3;
  const auto r = sim.run(carriage, o, keep);
  const double T = r.t;
  CHECK_THAT(Eigen::Vector3d(r.state.p_WB_W), test::is_close_to<3>(Eigen::Vector3d(drift * T, 0, 0.5 * g * T * T), 1e-9));
  CHECK_THAT(Eigen::Vector3d(r.state.v_WB_W), test::is_close_to<3>(Eigen::Vector3d(drift, 0, g * T), 1e-9));
  // Smoothly: at the hand-over the state is the last row with its (exact) rates.
  const rigid_body_state<double> last = e.state_at(0.1);
  CHECK_THAT(Eigen::Vector3d(at_end.p_WB_W), test::is_close_to<3>(Eigen::Vector3d(last.p_WB_W), 1e-9));
  CHECK_THAT(Eigen::Vector3d(at_end.v_WB_W), test::is_close_to<3>(Eigen::Vector3d(last.v_WB_W), 1e-12));
  CHECK_THAT(Eigen::Vector3d(at_end.w_WB_B), test::is_close_to<3>(Eigen::Vector3d(last.w_WB_B), 1e-12));
  CHECK_THAT(at_end.q_WB, test::equals_up_to_sign(last.q_WB, 1e-9));
}

TEST_CASE("Report 003's one-sided differences give the segment slopes, first-order at the hand-over (report 003 E.2)",
          "[ejectors][prescribed]") {
  const auto rows = quadratic_table();
  ejectors::prescribed_motion<double> e(rows, ejectors::velocity_estimate::report_003_one_sided);
  e.initialise(run_context<double>{test::generic_flight(), test::generic_store(), rigid_body_state<double>{}, 0.0});
  // At row k >= 1 the velocity is (f_k - f_{k-1}) / (t_k - t_{k-1}): for z = g t²/2 that is
  // g (t_k + t_{k-1}) / 2, the exact velocity at the midpoint, short of g t_k by g h / 2.
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const rigid_body_state<double> s = e.state_at(rows[k].t);
    CHECK(std::abs(s.v_WB_W.z() - 0.5 * g * (rows[k].t + rows[k - 1].t)) <= 1e-12);
  }
  // At t = 0 there is no previous row: the first segment's slope.
  CHECK(std::abs(e.state_at(0.0).v_WB_W.z() - 0.5 * g * rows[1].t) <= 1e-12);
}

TEST_CASE("Body rates from the Euler-angle rates agree with the quaternion's rate of change (report 003 eq. A-13)",
          "[ejectors][prescribed]") {
  // A general tumbling motion: all three angles linear in time, theta not zero.
  std::vector<ejectors::prescribed_pose> rows;
  for (int k = 0; k <= 4; ++k) {
    ejectors::prescribed_pose r;
    r.t = 0.05 * k;
    r.psi = 0.2 + 0.8 * r.t;
    r.theta = 0.3 - 0.5 * r.t;
    r.phi = -0.1 + 1.5 * r.t;
    rows.push_back(r);
  }
  ejectors::prescribed_motion<double> e(rows);
  e.initialise(run_context<double>{test::generic_flight(), test::generic_store(), rigid_body_state<double>{}, 0.0});
  const double t = 0.087, d = 1e-6;
  const rigid_body_state<double> s = e.state_at(t);
  // omega_B = 2 log(q(t - d)^-1 q(t + d)) / (2 d) + O(d²): central difference, error ~1e-12.
  const Eigen::Vector3d w_num = so3::rminus(e.state_at(t + d).q_WB, e.state_at(t - d).q_WB) / (2 * d);
  CHECK_THAT(Eigen::Vector3d(s.w_WB_B), test::is_close_to<3>(w_num, 1e-8));
}

TEST_CASE("A run checkpointed during the prescribed motion resumes bit-identically, table phase included (report 003 E.2, D.1 SXDFRST)",
          "[ejectors][prescribed][restart]") {
  auto make = [] {
    return prescribed_simulator({.store = test::generic_store(), .flight = test::generic_flight(),
                                 .ejector = ejectors::prescribed_motion<double>(quadratic_table()),
                                 .step_controller = stepping::fixed_step<double>(2e-3)});
  };
  run_options o;
  o.end_time = 0.2;
  prescribed_simulator whole = make();
  const auto r0 = whole.run(rigid_body_state<double>{}, o);
  for (std::size_t stop_after : {20u, 70u}) {  // t = 0.04 s (table running), 0.138 s (free flight)
    prescribed_simulator first = make();
    run_options stop = o;
    stop.max_steps = stop_after;
    first.run(rigid_body_state<double>{}, stop);
    CHECK(first.ejector().active() == (stop_after == 20u));
    prescribed_simulator second = make();
    const auto r1 = second.resume(first.checkpoint(), o);
    CHECK(to_flat(r1.state) == to_flat(r0.state));
    REQUIRE(r1.events.size() == 1);
    CHECK(r1.events[0].t == r0.events[0].t);
  }
}

}  // namespace STORESEP_UNITY_ID
