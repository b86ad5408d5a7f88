// The dense-output adapter: interpolation order, the step as an upper bound, landing on the
// end time.
#include "integrators/odeint_problems.hpp"
#include "support/validation_figure.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::integrators;

namespace {
using dense = odeint_dense_dopri5<double>;
using dense_policies = test::odeint_test_policies<dense, void>;  // self-controlled: no controller

/// One internal step of exactly h from the tumbling state (tolerances so loose that odeint
/// accepts the first try), and the largest interpolation error at θ = 1/4, 1/2, 3/4.
double interpolation_error(double h) {
  auto sim = test::make_sim<dense_policies>(dense(1e3, 1e3));
  auto sys = sim.make_system();
  dense d(1e3, 1e3);
  const auto out = d.try_step(sys, test::tumbling_state(), 0.0, h);
  REQUIRE(out.dt_taken == h);
  double e = 0.0;
  for (double theta : {0.25, 0.5, 0.75})
    e = std::max(e, test::distance(d.interpolate(theta * h), test::reference_at(theta * h)));
  return e;
}
}  // namespace

TEST_CASE("Dense-output states match a fine reference to the interpolant's order",
          "[odeint][dense_output]") {
  // Dormand–Prince's continuous extension is of order 4: inside a step its error is O(h^5).
  // At h = 0.025 and 0.0125 s (|ω| h ≤ 0.1) the errors (4.8e-9, 1.6e-10) are asymptotic and
  // far above the reference's ~1e-14, so log2 of their ratio is within 0.2 of 5 (measured 4.93).
  const double e1 = interpolation_error(0.025), e2 = interpolation_error(0.0125);
  INFO("interpolation errors " << e1 << ", " << e2);
  test::validation_figure("Integrators: convergence order, Boost.Odeint adapters",
                          "dopri5 dense-output interpolation: observed order of the in-step error", std::log2(e1 / e2),
                          5.0, 0.2, "", "continuous extension of order 4: in-step error O(h^5)");
  CHECK(std::log2(e1 / e2) == Approx(5.0).margin(0.2));
}

TEST_CASE("A dense-output step treats dt as an upper bound and continues by interpolation",
          "[odeint][dense_output]") {
  auto sim = test::make_sim<dense_policies>(dense(1e3, 1e3));
  auto sys = sim.make_system();
  const rigid_body_state<double> x0 = test::tumbling_state();

  // The engine offers 0.01 s; the internal step (started with 0.01 s) is accepted and odeint
  // proposes a larger one. The next offer, 0.004 s, needs a new internal step, which goes
  // further: the state at 0.014 s is interpolated back, never more than offered.
  dense d(1e3, 1e3);
  sys.reset_evaluations();
  const auto a = d.try_step(sys, x0, 0.0, 0.01);
  CHECK(a.dt_taken == 0.01);
  CHECK(a.next_dt > 0.01);
  const std::size_t n_a = sys.evaluations();
  const auto b = d.try_step(sys, a.state, 0.01, 0.004);
  CHECK(b.dt_taken == Approx(0.004).epsilon(1e-14));
  CHECK(sys.evaluations() > n_a);  // a new internal step was needed
  // The rest of that internal step is offered next, and served without any evaluation.
  const std::size_t n_b = sys.evaluations();
  const auto c = d.try_step(sys, b.state, 0.014, b.next_dt);
  CHECK(sys.evaluations() == n_b);
  CHECK(c.dt_taken == Approx(b.next_dt).epsilon(1e-12));
  // Every state handed out has a unit quaternion, and agrees with the reference to the
  // error of these loose steps (5th-order local error at |ω| h ≤ 0.2: 1e-8 measured).
  for (const auto* o : {&a, &b, &c}) CHECK(std::abs(o->state.q_WB.norm() - 1.0) <= 1e-15);
  CHECK(test::distance(c.state, test::reference_at(0.014 + c.dt_taken)) <= 1e-6);

  // From a state it did not hand out (an event changed it), it restarts there.
  rigid_body_state<double> moved = c.state;
  moved.v_WB_W.x() += 1.0;
  dense fresh(1e3, 1e3);
  const double t_c = 0.014 + c.dt_taken;
  const auto restarted = d.try_step(sys, moved, t_c, 0.01);
  const auto reference = fresh.try_step(sys, moved, t_c, 0.01);
  CHECK(to_flat(restarted.state) == to_flat(reference.state));
}

TEST_CASE("The dense-output adapter lands on the end time even when its first internal step is rejected",
          "[odeint][dense_output][simulator]") {
  // The integrator's first step is the whole run (0.5 s); odeint rejects it and
  // steps shorter, so the engine must not take the step for one that reached the end.
  const double T = 0.5, tol = 1e-9;
  auto sim = test::make_sim<dense_policies>(dense(tol, tol, T));
  run_options o;
  o.end_time = T;
  const auto r = sim.run(test::tumbling_state(), o);
  CHECK(r.status == run_status::reached_end_time);
  CHECK(r.t == T);
  CHECK(r.accepted_steps > 1);
  // The final state is the dense output at T (interpolated when the last internal step went
  // past it): within 10 tol (1 + max|x|) of the reference, as for the controlled steppers.
  const double e = test::distance(r.state, test::reference_at(T));
  INFO("error " << e << " after " << r.accepted_steps << " steps");
  CHECK(e <= 10.0 * tol * (1.0 + 9.0));
}

TEST_CASE("The dense-output adapter respects run_options::max_step by interpolating",
          "[odeint][dense_output][simulator]") {
  const double T = 0.5, tol = 1e-9;
  auto sim = test::make_sim<dense_policies>(dense(tol, tol, 1e-3));
  run_options o;
  o.end_time = T;
  o.max_step = 0.01;
  std::size_t too_long = 0;
  const auto r = sim.run(test::tumbling_state(), o, [&](const step_sample<double>& s) {
    if (s.dt > o.max_step * (1.0 + 1e-12)) ++too_long;
  });
  CHECK(too_long == 0);
  CHECK(r.accepted_steps >= 50);
  CHECK(test::distance(r.state, test::reference_at(T)) <= 10.0 * tol * (1.0 + 9.0));
}

}  // namespace STORESEP_UNITY_ID
