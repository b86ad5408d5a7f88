// Step control with odeint: storesep's error_controlled driving odeint's error steppers, and
// odeint's own controlled steppers under stepping::odeint_step_control, on a torque-free
// asymmetric body; restart files with an FSAL stepper.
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

TEMPLATE_TEST_CASE("odeint's controlled steppers under odeint_step_control meet their tolerance on a torque-free asymmetric body",
                   "[odeint][stepping][odeint_step_control]", odeint_controlled_dopri5<double>,
                   odeint_controlled_cash_karp54<double>) {
  double previous_error = 0.0;
  for (double tol : {1e-8, 1e-10}) {
    const auto r = torque_free_run(TestType(tol, tol), stepping::odeint_step_control<double>(0.1));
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

TEST_CASE("odeint_step_control accepts what odeint accepted and proposes odeint's next step",
          "[odeint][stepping][odeint_step_control]") {
  const stepping::odeint_step_control<double> ctl(2e-3);
  rigid_body_state<double> x;
  load_breakdown<double> b;
  const auto store = test::asymmetric_body();
  const flight_condition<double> flight;
  CHECK(ctl.initial_step({0.0, x, b, store, flight}) == 2e-3);

  step_attempt<double> a{0.0, 1e-3, x, x};
  a.accepted_by_integrator = false;
  a.suggested_dt = 4e-4;
  step_decision<double> d = ctl.decide(a);
  CHECK_FALSE(d.accept);
  CHECK(d.next_dt == 4e-4);

  a.accepted_by_integrator = true;
  a.suggested_dt = 3e-3;
  d = ctl.decide(a);
  CHECK(d.accept);
  CHECK(d.next_dt == 3e-3);

  a.suggested_dt = 0.0;  // an integrator that suggests nothing: keep the step
  CHECK(ctl.decide(a).next_dt == 1e-3);

  CHECK_THROWS_AS(stepping::odeint_step_control<double>(0.0), invalid_input);
  CHECK_THROWS_AS(odeint_controlled_dopri5<double>(-1.0, 1e-6), invalid_input);
  CHECK_THROWS_AS(odeint_dense_dopri5<double>(1e-6, std::nan("")), invalid_input);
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
