// Events with every odeint adapter kind: the end of a held stroke (report 001: only vertical
// translation until the CG has moved the stroke length) is located to the engine's tolerance,
// and the motion after the release is right, which it is only if the adapter restarts
// correctly from the event (FSAL memory, dense-output state).
#include "integrators/odeint_problems.hpp"
#include "storesep/constraints/dof_hold.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::integrators;

namespace {
constexpr double stroke = 0.1;        // [m] (report 003 Table 1: 0.33 ft)
constexpr double v0 = 1.0;            // initial vertical velocity [m/s]
constexpr double push = 500.0;        // body-axis force along x_B [N]: held until release
constexpr double end_time = 0.3;      // [s]

struct forward_push {
  using policy_kind = load_source_tag;
  body_wrench<double> wrench(const load_query<double>&) const {
    return {Eigen::Vector3d(push, 0.0, 0.0), Eigen::Vector3d::Zero()};
  }
};

template <class Integrator, class Controller = storesep::detail::no_step_controller>
void check_stroke_event(Integrator integ, Controller ctrl = {}) {
  using hold = constraints::dof_hold<double>;
  using C = std::conditional_t<std::is_same_v<Controller, storesep::detail::no_step_controller>, void, Controller>;
  using P = test::odeint_test_policies<Integrator, C, forward_push, hold>;
  simulator<P> sim({.store = test::generic_store(), .flight = test::generic_flight(),
                    .step_controller = std::move(ctrl), .integrator = std::move(integ),
                    .constraint = hold::vertical_translation_only(stroke)});
  rigid_body_state<double> x0;
  x0.v_WB_W = Eigen::Vector3d(0.0, 0.0, v0);
  run_options o;
  o.end_time = end_time;
  const auto r = sim.run(x0, o);

  // Exact motion: z = v0 t + g t²/2 throughout, so the stroke ends at t* with z(t*) = stroke;
  // x is held until t* and then accelerates at a = F/m: x(T) = a (T − t*)²/2.
  const double g = units::standard_gravity, m = test::generic_store().mass(), a = push / m;
  const double t_star = (-v0 + std::sqrt(v0 * v0 + 2.0 * g * stroke)) / g;
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "constraint released (displacement)");
  INFO("event at " << r.events[0].t << " s, exact " << t_star << " s");
  // Located to run_options::event_tolerance (the solution is a quadratic, integrated and
  // interpolated exactly; the root's round-off is ~1e-17 s).
  CHECK(std::abs(r.events[0].t - t_star) <= o.event_tolerance + 1e-15);

  // After the release: an event time off by δ ≤ event_tolerance moves x by a (T − t*) δ and v_x
  // by a δ; round-off adds ~1e-14. A stale start derivative after the event (FSAL memory from
  // the held phase) would miss v_x by ~b1 a h ≈ 5e-4 m/s.
  const double tol = a * end_time * o.event_tolerance + 1e-13;
  CHECK(r.t == end_time);
  CHECK(r.state.p_WB_W.x() == Approx(0.5 * a * (end_time - t_star) * (end_time - t_star)).margin(tol));
  CHECK(r.state.v_WB_W.x() == Approx(a * (end_time - t_star)).margin(tol));
  CHECK(r.state.p_WB_W.z() == Approx(v0 * end_time + 0.5 * g * end_time * end_time).margin(1e-13));
  CHECK(r.state.p_WB_W.y() == 0.0);
}
}  // namespace

TEST_CASE("An end-of-stroke event is located within run_options::event_tolerance with every odeint adapter kind (report 001 stroke hold)",
          "[odeint][events]") {
  using stepping::error_controlled;
  using stepping::error_tolerances;
  using stepping::fixed_step;
  SECTION("plain stepper: runge_kutta4, fixed step") {
    check_stroke_event(odeint_rk4<double>{}, fixed_step<double>(0.01));
  }
  SECTION("error stepper: Cash-Karp 5(4) under error_controlled") {
    check_stroke_event(odeint_cash_karp54<double>{},
                       error_controlled<double>(error_tolerances::uniform(1e-9, 1e-9), 1e-3));
  }
  SECTION("FSAL error stepper: Dormand-Prince 5(4) under error_controlled") {
    check_stroke_event(odeint_dopri5<double>{},
                       error_controlled<double>(error_tolerances::uniform(1e-9, 1e-9), 1e-3));
  }
  SECTION("FSAL error stepper: Dormand-Prince 5(4), fixed step") {
    check_stroke_event(odeint_dopri5<double>{}, fixed_step<double>(0.01));
  }
  SECTION("controlled stepper: Dormand-Prince 5(4), self-controlled") {
    check_stroke_event(odeint_controlled_dopri5<double>(1e-9, 1e-9, 1e-3));
  }
  SECTION("controlled stepper: Cash-Karp 5(4), self-controlled") {
    check_stroke_event(odeint_controlled_cash_karp54<double>(1e-9, 1e-9, 1e-3));
  }
  SECTION("dense-output stepper: Dormand-Prince 5(4), self-controlled") {
    check_stroke_event(odeint_dense_dopri5<double>(1e-9, 1e-9, 1e-3));
  }
}

}  // namespace STORESEP_UNITY_ID
