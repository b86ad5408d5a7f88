// Step control with odeint: storesep's error_controlled driving odeint's error steppers, and
// odeint's controlled steppers as self-controlled integrators (no step controller, issue 9
// item 6), on a torque-free asymmetric body; restart files with an FSAL stepper.
#include "integrators/odeint_problems.hpp"
#include "support/validation_figure.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::integrators;

namespace {
constexpr double end_time = 0.5;

/// The torque-free asymmetric body tumbling at 3-4 rad/s (gravity on the translation only).
const rigid_body_state<double>& torque_free_reference() {
  static const rigid_body_state<double> ref =
      test::reference_at<test::torque_free_loads>(end_time);
  return ref;
}

template <class Integrator, class Controller>
run_result<double> torque_free_run(Integrator integ, Controller ctrl) {
  return test::run_to<Integrator, Controller, test::torque_free_loads>(end_time, std::move(integ),
                                                                      std::move(ctrl));
}

template <class Integrator>
run_result<double> torque_free_run(Integrator integ) {
  return test::run_self_controlled<Integrator, test::torque_free_loads>(end_time, std::move(integ));
}

// Why "error below 10 tol (1 + max|x|)": each accepted step has a scaled local error ≤ 1,
// i.e. a local error ≤ tol (1 + |x|) per component (atol = rtol = tol; |x| ≤ 8 here: the
// velocity under gravity, and |q| = 1). Over the 10-40 steps these runs take, the global error
// of this non-expanding problem is at most the sum of the local errors; the 5th-order solution
// is propagated while the 4th-order one is controlled, so the actual error is well below that
// sum (measured: 0.2-1.8 tol). A controller that failed to control (one fixed large step)
// would miss the bound by orders of magnitude.
double error_bound(double tol) { return 10.0 * tol * (1.0 + 8.0); }
}  // namespace

TEMPLATE_TEST_CASE("error_controlled driving an odeint error stepper meets its tolerance on a torque-free asymmetric body",
                   "[odeint][stepping][error_controlled]", odeint_dopri5<double>,
                   odeint_cash_karp54<double>) {
  double previous_error = 0.0;
  for (double tol : {1e-8, 1e-10}) {
    // A first step of 0.1 s is far too large: the first attempts are rejected, so the retry
    // path (engine restores the integrator, FSAL memory included) is exercised.
    const stepping::error_controlled<double> ctl(stepping::error_tolerances::uniform(tol, tol), 0.1);
    const auto r = torque_free_run(TestType{}, ctl);
    const double e = test::distance(r.state, torque_free_reference());
    INFO("tol " << tol << ": error " << e << ", " << r.accepted_steps << " accepted, "
                << r.rejected_steps << " rejected");
    test::validation_figure("Error control (Boost.Odeint steppers)",
                            std::string(std::is_same_v<TestType, odeint_dopri5<double>> ? "dopri5" : "cash_karp54") +
                                " under error_controlled, tol " + test::number_text(tol) + ": final error",
                            e, 0.0, error_bound(tol), "", "torque-free reference; bound 10 tol (1 + 8)");
    CHECK(r.t == end_time);
    CHECK(r.rejected_steps > 0);
    CHECK(e <= error_bound(tol));
    // Tolerance proportionality: 100x tighter gives a clearly smaller error (measured ~100x).
    if (previous_error > 0.0) CHECK(e < previous_error / 10.0);
    previous_error = e;
  }
}

TEMPLATE_TEST_CASE("odeint's controlled steppers, controlling their own step, meet their tolerance on a torque-free asymmetric body",
                   "[odeint][stepping][self_controlled]", odeint_controlled_dopri5<double>,
                   odeint_controlled_cash_karp54<double>) {
  static_assert(SelfControlled<TestType>);
  double previous_error = 0.0;
  for (double tol : {1e-8, 1e-10}) {
    const auto r = torque_free_run(TestType(tol, tol, 0.1));  // first step 0.1 s
    const double e = test::distance(r.state, torque_free_reference());
    INFO("tol " << tol << ": error " << e << ", " << r.accepted_steps << " accepted, "
                << r.rejected_steps << " rejected");
    CHECK(r.t == end_time);
    // odeint rejected the 0.1 s first try (its own error check) and the engine retried with
    // odeint's smaller step; a run that ignored odeint's verdict would take 5 steps of 0.1 s.
    CHECK(r.rejected_steps > 0);
    CHECK(r.accepted_steps > 5);
    CHECK(e <= error_bound(tol));
    if (previous_error > 0.0) CHECK(e < previous_error / 10.0);
    previous_error = e;
  }
}

TEST_CASE("A self-controlled integrator's try_step: odeint's verdict and next step, the start state kept on rejection",
          "[odeint][stepping][self_controlled]") {
  using P = test::odeint_test_policies<odeint_controlled_dopri5<double>, void>;
  auto sim = test::make_sim<P>(odeint_controlled_dopri5<double>(1e-10, 1e-10));
  auto sys = sim.make_system();  // gravity and the coupled loads
  const rigid_body_state<double> x = test::tumbling_state();
  odeint_controlled_dopri5<double> c(1e-10, 1e-10, 2e-3);
  CHECK(c.initial_step() == 2e-3);

  // 0.1 s at 1e-10: far outside the tolerance, so odeint rejects and proposes less.
  const controlled_step_outcome<double> big = c.try_step(sys, x, 0.0, 0.1);
  CHECK_FALSE(big.accepted);
  CHECK(big.next_dt > 0.0);
  CHECK(big.next_dt < 0.1);
  CHECK(to_flat(big.state) == to_flat(x));

  // odeint's own proposal, retried until it passes (what the engine does), is then accepted.
  controlled_step_outcome<double> o = big;
  int tries = 0;
  while (!o.accepted && ++tries < 50) o = c.try_step(sys, x, 0.0, o.next_dt);
  REQUIRE(o.accepted);
  CHECK(o.dt_taken > 0.0);
  CHECK(o.dt_taken < 0.1);
  CHECK(o.next_dt > 0.0);

  CHECK_THROWS_AS(odeint_controlled_dopri5<double>(-1.0, 1e-6), invalid_input);
  CHECK_THROWS_AS(odeint_dense_dopri5<double>(1e-6, std::nan("")), invalid_input);
  CHECK_THROWS_AS(odeint_dense_dopri5<double>(1e-6, 1e-6, 0.0), invalid_input);
  CHECK(odeint_dense_dopri5<double>(self_control_settings{{1e-7, 1e-8}, 5e-4}).initial_step() == 5e-4);
}

TEMPLATE_TEST_CASE("A run with an odeint stepper continued from a restart text is bit-identical to one that never stopped",
                   "[odeint][restart]", odeint_dopri5<double>, odeint_cash_karp54<double>) {
  // error_controlled + an FSAL stepper: the remembered derivative is part of the restart text.
  using C = stepping::error_controlled<double>;
  using P = test::odeint_test_policies<TestType, C>;
  const C ctl(stepping::error_tolerances::uniform(1e-9, 1e-9), 0.1);
  run_options o;
  o.end_time = end_time;

  auto whole = test::make_sim<P>(TestType{}, ctl);
  const auto uninterrupted = whole.run(test::tumbling_state(), o);

  auto first = test::make_sim<P>(TestType{}, ctl);
  run_options part = o;
  part.max_steps = 7;
  REQUIRE(first.run(test::tumbling_state(), part).status == run_status::reached_step_limit);
  const std::string text = first.checkpoint();

  auto second = test::make_sim<P>(TestType{}, ctl);
  const auto continued = second.resume(text, o);
  CHECK(continued.t == uninterrupted.t);
  CHECK(to_flat(continued.state) == to_flat(uninterrupted.state));
  CHECK(continued.accepted_steps == uninterrupted.accepted_steps);
  CHECK(continued.rhs_evaluations == uninterrupted.rhs_evaluations);
}

}  // namespace STORESEP_UNITY_ID
