// Held degrees of freedom (constraints/dof_hold.hpp) in a run: report 000's rotation-only release
// (no translation, rotation free) and report 001's stroke phase (only vertical translation until
// the stroke length, located as an event, then free), and the constraint's bad inputs.
#include <cmath>
#include <limits>
#include <vector>

#include "simulator/loop_support.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {
using hold = constraints::dof_hold<double>;
using lie = integrators::lie_rk4<double>;
using wrench_loads = counting_loads;  // a constant wrench (the count is not used here)

template <class Constraint, class Integrator = lie>
using held_sim = simulator<loop_policies<Integrator, stepping::fixed_step<double>, wrench_loads, Constraint>>;

/// A push down (z_B), a push to starboard (y_B) and moments about all three body axes.
body_wrench<double> pushes_and_moments() {
  return {Eigen::Vector3d(0.0, 300.0, 8000.0), Eigen::Vector3d(40.0, 900.0, -60.0)};
}

template <class Constraint, class Integrator = lie>
held_sim<Constraint, Integrator> make_sim(const Constraint& c, const body_wrench<double>& w, double dt) {
  return held_sim<Constraint, Integrator>({.store = generic_store(), .flight = still_air(),
                                           .step_controller = stepping::fixed_step<double>(dt),
                                           .constraint = c, .user_loads = wrench_loads{nullptr, w}});
}
}  // namespace

TEST_CASE("Rotation about the CG only: X, Y and Z stay constant, the rotation is that of the free "
          "body (report 000, rotation-only release)",
          "[simulator][constraints]") {
  run_options o;
  o.end_time = 0.2;
  auto held = make_sim(hold::rotation_about_cg_only(), pushes_and_moments(), 0.002);
  auto free = make_sim(constraints::free_flight<double>{}, pushes_and_moments(), 0.002);
  rigid_body_state<double> x0;
  x0.w_WB_B = Eigen::Vector3d(0.5, -0.2, 0.1);
  const run_result<double> r_held = held.run(x0, o);
  const run_result<double> r_free = free.run(x0, o);
  // Gravity and an 8 kN push act, yet the CG does not move.
  CHECK(r_held.state.p_WB_W.isZero(0.0));
  CHECK(r_held.state.v_WB_W.isZero(0.0));
  CHECK(r_free.state.p_WB_W.norm() > 0.1);
  // The rotation is untouched by the hold (no load here depends on the translation): the same
  // numbers as in free flight.
  CHECK(r_held.state.w_WB_B == r_free.state.w_WB_B);
  CHECK(r_held.state.q_WB.coeffs() == r_free.state.q_WB.coeffs());
  CHECK(r_held.events.empty());
  CHECK(held.constraint().active());

  SECTION("pitch under a constant pitching moment is ½ (M/Iyy) t² (exact for Lie RK4 about a "
          "fixed axis)") {
    const double M = 900.0;
    auto sim = make_sim(hold::rotation_about_cg_only(),
                        body_wrench<double>{Eigen::Vector3d(0, 0, 8000.0), Eigen::Vector3d(0, M, 0)},
                        0.002);
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
    const double Iyy = generic_store().inertia_B()(1, 1), T = 0.2;
    const double theta = 0.5 * M / Iyy * T * T;
    CHECK(r.state.p_WB_W.isZero(0.0));
    CHECK(r.state.w_WB_B.y() == Approx(M / Iyy * T).epsilon(1e-13));
    // The Lie-group stages are exact for a rate along a fixed axis; round-off over 100 steps.
    CHECK(so3::log(r.state.q_WB).y() == Approx(theta).epsilon(1e-12));
    CHECK(std::abs(so3::log(r.state.q_WB).x()) <= 1e-15);
  }
}

TEST_CASE("Vertical translation only until the stroke, located as an event, then free "
          "(report 001 stroke phase)",
          "[simulator][constraints][events]") {
  const double stroke = 0.1;  // report 001 Table 1 [m]
  const body_wrench<double> w = pushes_and_moments();
  const double m = generic_store().mass();
  // During the hold only z moves, under gravity and the push: z = ½ a t², released at
  // t_r = sqrt(2 stroke / a).
  const double a = g0 + w.force_B.z() / m;
  const double t_release = std::sqrt(2.0 * stroke / a);
  run_options o;
  o.end_time = 0.15;
  std::vector<seen_sample> seen;
  auto sim = make_sim(hold::vertical_translation_only(stroke), w, 0.004);
  rigid_body_state<double> x0;
  x0.w_WB_B = Eigen::Vector3d(1.0, 2.0, 3.0);  // held rates are zeroed at the start of the hold
  const run_result<double> r = sim.run(x0, o, sample_log<>{&seen});

  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "constraint released (displacement)");
  CHECK(std::abs(r.events[0].t - t_release) <= o.event_tolerance + 1e-15);
  CHECK_FALSE(sim.constraint().active());
  for (const seen_sample& s : seen) {
    if (s.t > r.events[0].t) break;
    INFO("t = " << s.t);
    CHECK(s.state.p_WB_W.x() == 0.0);
    CHECK(s.state.p_WB_W.y() == 0.0);
    CHECK(s.state.w_WB_B.isZero(0.0));
    CHECK(s.state.q_WB.coeffs() == Eigen::Quaterniond::Identity().coeffs());
    CHECK(s.state.p_WB_W.z() == Approx(0.5 * a * s.t * s.t).epsilon(1e-12));
  }
  // After the release the store starts from rest in rotation, so ω ≈ I⁻¹ M (t − t_r) and the
  // starboard push gives y ≈ ½ (F_y/m) (t − t_r)². Over the 46 ms after the release |ω| stays
  // below 0.1 rad/s: the gyroscopic term |ω|² I/|M| < 0.5 % and the attitude change (< 0.3°)
  // perturb both by well under 1 %.
  const double T = o.end_time - r.events[0].t;
  const Eigen::Vector3d w_expected = generic_store().inertia_inverse_B() * w.moment_B * T;
  CHECK((r.state.w_WB_B - w_expected).norm() <= 0.01 * w_expected.norm());
  CHECK(r.state.w_WB_B.y() > 0.0);  // the +y moment pitches the nose up
  CHECK(r.state.p_WB_W.y() == Approx(0.5 * w.force_B.y() / m * T * T).epsilon(0.01));
}

TEST_CASE("An imposed stroke velocity of 5 m/s ends at the stroke length (report 001: 0.257 m)",
          "[simulator][constraints][events]") {
  // Report 001: "a vertical velocity of 5 m/s was imposed on the store, with other degrees of
  // freedom set to zero. This phase ended when the stroke length was reached."
  const double stroke = 0.257, w_z = 5.0;
  auto sim = make_sim(hold::vertical_translation_only(stroke, true), pushes_and_moments(), 0.004);
  rigid_body_state<double> x0;
  x0.v_WB_W.z() = w_z;
  run_options o;
  o.end_time = 0.1;
  const run_result<double> r = sim.run(x0, o);
  REQUIRE(r.events.size() == 1);
  CHECK(std::abs(r.events[0].t - stroke / w_z) <= o.event_tolerance + 1e-15);
  // The vertical velocity is 5 m/s at the release, then gravity and the pushes act: at most
  // g + |F|/m (the store rolls a little, so part of the side push points down).
  const double a_max = g0 + pushes_and_moments().force_B.norm() / generic_store().mass();
  CHECK(r.state.v_WB_W.z() > w_z);
  CHECK(r.state.v_WB_W.z() < w_z + a_max * (0.1 - r.events[0].t));
  SECTION("during the stroke the vertical velocity is held at 5 m/s") {
    std::vector<seen_sample> seen;
    auto sim2 = make_sim(hold::vertical_translation_only(stroke, true), pushes_and_moments(), 0.004);
    (void)sim2.run(x0, o, sample_log<>{&seen});
    for (const seen_sample& s : seen) {
      if (s.t > stroke / w_z) break;
      CHECK(s.state.v_WB_W.z() == w_z);
      CHECK(s.state.p_WB_W.z() == Approx(w_z * s.t).epsilon(1e-13));
    }
  }
}

TEST_CASE("A simulator run twice with a hold gives the same result twice", "[simulator][constraints]") {
  auto sim = make_sim(hold::vertical_translation_only(0.1), pushes_and_moments(), 0.004);
  run_options o;
  o.end_time = 0.15;
  const run_result<double> first = sim.run(rigid_body_state<double>{}, o);
  const run_result<double> second = sim.run(rigid_body_state<double>{}, o);
  REQUIRE(first.events.size() == 1);
  REQUIRE(second.events.size() == 1);
  CHECK(second.events[0].t == first.events[0].t);
  CHECK(second.state.p_WB_W == first.state.p_WB_W);
  CHECK(second.state.w_WB_B == first.state.w_WB_B);
}

TEST_CASE("A hold released at t = 0 does not hold", "[simulator][constraints]") {
  auto sim = make_sim(hold::rotation_about_cg_only(0.0), body_wrench<double>{}, 0.01);
  run_options o;
  o.end_time = 0.1;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
  CHECK(r.state.p_WB_W.z() == Approx(0.5 * g0 * 0.01).epsilon(1e-12));
  CHECK_FALSE(sim.constraint().active());
}

TEST_CASE("A hold with a negative or NaN release time or a non-positive release displacement is "
          "rejected naming the field",
          "[simulator][constraints][invalid_input]") {
  const double not_a_number = std::numeric_limits<double>::quiet_NaN();
  for (double t : {-1e-3, not_a_number}) {
    try {
      (void)hold::rotation_about_cg_only(t);
      FAIL("expected invalid_input");
    } catch (const invalid_input& e) {
      CHECK(e.field() == "constraint.release_time");
      CHECK(e.value() == detail::to_text(t));
    }
  }
  for (double d : {0.0, -0.1, not_a_number}) {
    try {
      (void)hold::vertical_translation_only(d);
      FAIL("expected invalid_input");
    } catch (const invalid_input& e) {
      CHECK(e.field() == "constraint.release_displacement");
      CHECK(e.value() == detail::to_text(d));
    }
  }
}

}  // namespace STORESEP_UNITY_ID
