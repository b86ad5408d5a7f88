// The Boost.Odeint adapters at fixed steps: traits, exactness on free fall (report 003 B.1),
// order of convergence, agreement of odeint's RK4 with our classic_rk4, and the FSAL
// derivative that is reused only when a step continues from where the last one ended.
#include "integrators/odeint_problems.hpp"
#include "support/validation_figure.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::integrators;

// ---------------------------------------------------------------------------------------------
// Traits and concepts (compile time).
// ---------------------------------------------------------------------------------------------
static_assert(Integrator<odeint_rk4<double>, double>);
static_assert(Integrator<odeint_cash_karp54<double>, double>);
static_assert(Integrator<odeint_dopri5<double>, double>);
static_assert(Integrator<odeint_controlled_dopri5<double>, double>);
static_assert(Integrator<odeint_controlled_cash_karp54<double>, double>);
static_assert(Integrator<odeint_dense_dopri5<double>, double>);

static_assert(odeint_rk4<double>::order == 4 && !odeint_rk4<double>::has_error_estimate &&
              !SelfControlled<odeint_rk4<double>>);
static_assert(ErrorEstimatingIntegrator<odeint_cash_karp54<double>, double> &&
              odeint_cash_karp54<double>::order == 5 && !SelfControlled<odeint_cash_karp54<double>>);
static_assert(ErrorEstimatingIntegrator<odeint_dopri5<double>, double> &&
              odeint_dopri5<double>::order == 5 && odeint_dopri5<double>::is_fsal);
// Controlled and dense-output steppers are their own category (issue 9 item 6).
static_assert(SelfControlled<odeint_controlled_dopri5<double>> &&
              !odeint_controlled_dopri5<double>::has_error_estimate &&
              odeint_controlled_dopri5<double>::order == 5);
static_assert(SelfControlled<odeint_controlled_cash_karp54<double>>);
static_assert(SelfControlled<odeint_dense_dopri5<double>> && odeint_dense_dopri5<double>::order == 5);

// The mandates of simulator/policies.hpp: a self-controlled integrator takes no controller
// (`void`), every other integrator one, and error control needs an error estimate. The
// disallowed pairs stop with the mandate's sentence (tests/compile_fail/self_controlled_*,
// void_controller_*, error_control_without_error_estimate).
namespace {
template <class I, class C>
constexpr bool pairing_allowed = SelfControlled<I> == std::is_void_v<C> &&
                                 (std::is_void_v<C> || !storesep::detail::controller_requires_error_estimate<C>() ||
                                  I::has_error_estimate);
}  // namespace
static_assert(pairing_allowed<odeint_controlled_dopri5<double>, void>);
static_assert(pairing_allowed<odeint_dense_dopri5<double>, void>);
static_assert(pairing_allowed<odeint_dopri5<double>, stepping::error_controlled<double>>);
static_assert(pairing_allowed<odeint_rk4<double>, stepping::fixed_step<double>>);
static_assert(!pairing_allowed<odeint_controlled_dopri5<double>, stepping::fixed_step<double>>);
static_assert(!pairing_allowed<odeint_dense_dopri5<double>, stepping::error_controlled<double>>);
static_assert(!pairing_allowed<odeint_rk4<double>, void>);
static_assert(!pairing_allowed<classic_rk4<double>, void>);
// ... and the allowed self-controlled pairs compose into a simulator (its mandates run when the
// class is instantiated).
static_assert(sizeof(simulator<test::odeint_test_policies<odeint_controlled_dopri5<double>, void>>) > 0);
static_assert(sizeof(simulator<test::odeint_test_policies<odeint_dense_dopri5<double>, void>>) > 0);

// ---------------------------------------------------------------------------------------------
// Free fall (report 003 B.1).
// ---------------------------------------------------------------------------------------------
namespace {
struct fall_result {
  run_result<double> run;
  Eigen::Vector3d p_exact, v_exact;
};

template <class Integrator, class Controller>
fall_result free_fall(Integrator integ, Controller ctrl) {
  using C = std::conditional_t<std::is_same_v<Controller, storesep::detail::no_step_controller>, void, Controller>;
  using P = test::odeint_test_policies<Integrator, C, loads::no_user_loads<double>>;
  simulator<P> sim({.store = test::generic_store(), .flight = test::generic_flight(),
                    .step_controller = std::move(ctrl), .integrator = std::move(integ)});
  rigid_body_state<double> x0;
  x0.v_WB_W = Eigen::Vector3d(1.0, -2.0, 3.0);
  run_options o;
  o.end_time = 0.5;
  const double T = o.end_time, g = units::standard_gravity;
  return {sim.run(x0, o), Eigen::Vector3d(1.0 * T, -2.0 * T, 3.0 * T + 0.5 * g * T * T),
          Eigen::Vector3d(1.0, -2.0, 3.0 + g * T)};
}

void check_exact(const fall_result& f) {
  const auto& r = f.run;
  CHECK(r.status == run_status::reached_end_time);
  CHECK(r.t == 0.5);
  // Every Runge–Kutta method of order >= 2 integrates p'' = g exactly (the solution is a
  // quadratic), and the dense output (order 4) interpolates it exactly: only round-off
  // remains, about 4 eps |x| per step with |x| < 10 (as in tests/integrators/free_fall_test).
  const double tol = 4.0 * (static_cast<double>(r.accepted_steps) + 1.0) * 2.2e-16 * 10.0;
  INFO("steps " << r.accepted_steps << ", position error " << (r.state.p_WB_W - f.p_exact).norm());
  CHECK_THAT(Eigen::Vector3d(r.state.p_WB_W), test::is_close_to<3>(f.p_exact, tol));
  CHECK_THAT(Eigen::Vector3d(r.state.v_WB_W), test::is_close_to<3>(f.v_exact, tol));
  CHECK_THAT(r.state.q_WB, test::equals_up_to_sign(Eigen::Quaterniond::Identity(), 1e-15));
}
}  // namespace

TEMPLATE_TEST_CASE("Free fall is exact with every fixed-step odeint adapter at any step (report 003 B.1)",
                   "[odeint][integrators]", odeint_rk4<double>, odeint_cash_karp54<double>,
                   odeint_dopri5<double>) {
  for (double dt : {1e-4, 1e-3, 0.01, 0.1}) {
    INFO("dt = " << dt);
    check_exact(free_fall(TestType{}, stepping::fixed_step<double>(dt)));
  }
}

TEST_CASE("Free fall is exact with odeint's controlled and dense-output steppers (report 003 B.1)",
          "[odeint][integrators][self_controlled]") {
  const storesep::detail::no_step_controller ctl;  // they control their own step (first 1e-4 s)
  SECTION("controlled Dormand-Prince") {
    check_exact(free_fall(odeint_controlled_dopri5<double>(1e-10, 1e-10), ctl));
  }
  SECTION("controlled Cash-Karp") {
    check_exact(free_fall(odeint_controlled_cash_karp54<double>(1e-10, 1e-10), ctl));
  }
  SECTION("dense-output Dormand-Prince") {
    const fall_result f = free_fall(odeint_dense_dopri5<double>(1e-10, 1e-10), ctl);
    check_exact(f);
    // The error estimate of a quadratic solution is round-off, so odeint grows every step (by
    // up to 4.5x): far fewer steps than 0.5 s / 1e-4 s.
    CHECK(f.run.accepted_steps < 20);
  }
}

// ---------------------------------------------------------------------------------------------
// Order of convergence on the coupled tumbling problem.
// ---------------------------------------------------------------------------------------------
namespace {
template <class Integrator>
double error_with_steps(int n, const rigid_body_state<double>& reference, double T) {
  const auto r = test::run_to<Integrator, stepping::fixed_step<double>>(
      T, Integrator{}, stepping::fixed_step<double>(T / n));
  REQUIRE(r.t == T);
  REQUIRE(r.accepted_steps == static_cast<std::size_t>(n));
  return test::distance(r.state, reference);
}
}  // namespace

TEMPLATE_TEST_CASE("Fixed-step odeint adapters converge at their design order on a coupled tumbling body",
                   "[odeint][integrators][convergence]", odeint_rk4<double>,
                   odeint_cash_karp54<double>, odeint_dopri5<double>) {
  // Torque-free asymmetric rotation at 3-4 rad/s + a body-fixed force + a restoring moment
  // −k sin(θ) n: every state component couples to the attitude. With h = T/40 and T/80 the
  // errors (rk4: 2.6e-8, 1.6e-9; 5th order: 5e-11, 1.6e-12) are in the asymptotic range and
  // far above the reference's round-off (~1e-13, see reference_at), so the observed order
  // log2(e(h)/e(h/2)) is within 0.2 of the design order (measured: 4.04, 5.00, 5.07).
  const double T = 0.5;
  const rigid_body_state<double> reference = test::reference_at(T);
  const double e1 = error_with_steps<TestType>(40, reference, T);
  const double e2 = error_with_steps<TestType>(80, reference, T);
  const double observed = std::log2(e1 / e2);
  INFO("errors " << e1 << ", " << e2 << "; observed order " << observed);
  const std::string name = std::is_same_v<TestType, odeint_rk4<double>>           ? "odeint runge_kutta4"
                           : std::is_same_v<TestType, odeint_cash_karp54<double>> ? "odeint cash_karp54"
                                                                                  : "odeint dopri5";
  const char* group = "Integrators: convergence order, Boost.Odeint adapters";
  test::validation_figure(group, name + " error at h = T/40", e1, 0.0, test::not_asserted, "", "fine reference run",
                          test::figure_series{"error vs step: " + name, "h [s]", T / 40});
  test::validation_figure(group, name + " error at h = T/80", e2, 0.0, test::not_asserted, "", "fine reference run",
                          test::figure_series{"error vs step: " + name, "h [s]", T / 80});
  test::validation_figure(group, name + " observed order", observed, TestType::order, 0.2, "", "design order");
  CHECK(std::abs(observed - TestType::order) <= 0.2);
}

TEST_CASE("odeint's runge_kutta4 and classic_rk4 agree to round-off over a trajectory (the same method)",
          "[odeint][integrators]") {
  const double T = 0.5;
  const int n = 500;
  const auto ours = test::run_to<classic_rk4<double>, stepping::fixed_step<double>>(
      T, {}, stepping::fixed_step<double>(T / n));
  const auto theirs = test::run_to<odeint_rk4<double>, stepping::fixed_step<double>>(
      T, odeint_rk4<double>{}, stepping::fixed_step<double>(T / n));
  // The same stages and weights, summed in another order: each step differs by O(eps |x|)
  // (|x| < 10), and over n steps of this stable problem at most n times that. A different
  // method (e.g. RK4's 3/8 rule) would differ by its truncation error, ~1e-9 here.
  const double tol = n * 2.2e-16 * 10.0;
  const double d = test::distance(ours.state, theirs.state);
  INFO("difference " << d << " (tolerance " << tol << ")");
  CHECK(d <= tol);
  CHECK(ours.rhs_evaluations == theirs.rhs_evaluations);  // 4 per step both
}

// ---------------------------------------------------------------------------------------------
// FSAL: the derivative at the end of a step is reused only by a step that starts there.
// ---------------------------------------------------------------------------------------------
TEST_CASE("An odeint FSAL step reuses the last derivative only when it continues from where the last step ended",
          "[odeint][integrators][fsal]") {
  using P = test::odeint_test_policies<odeint_dopri5<double>, stepping::fixed_step<double>>;
  auto sim = test::make_sim<P>(odeint_dopri5<double>{}, stepping::fixed_step<double>{});
  auto sys = sim.make_system();
  const rigid_body_state<double> x0 = test::tumbling_state();
  const double h = 0.01;

  odeint_dopri5<double> stepper;
  sys.reset_evaluations();
  const auto first = stepper.step(sys, x0, 0.0, h);
  CHECK(sys.evaluations() == 7);  // the start derivative + 6 stages

  SECTION("continuing: 6 evaluations, the same result as a fresh stepper") {
    const auto cont = stepper.step(sys, first.state, h, h);
    CHECK(sys.evaluations() == 13);
    odeint_dopri5<double> fresh;
    const auto ref = fresh.step(sys, first.state, h, h);
    // The remembered derivative is the one at the renormalised state (attitude rate divided by
    // the norm): equal to a fresh evaluation up to round-off of the renormalisation.
    CHECK(test::distance(cont.state, ref.state) <= 1e-15);
  }
  SECTION("restarting from another state (an event changed it): a fresh derivative, bit-identical to a fresh stepper") {
    rigid_body_state<double> moved = first.state;
    moved.v_WB_W.z() += 1.0;
    const auto restarted = stepper.step(sys, moved, h, h);
    CHECK(sys.evaluations() == 14);
    odeint_dopri5<double> fresh;
    const auto ref = fresh.step(sys, moved, h, h);
    CHECK(to_flat(restarted.state) == to_flat(ref.state));
  }
  SECTION("after reset(): a fresh derivative even from the same state") {
    stepper.reset();
    stepper.step(sys, first.state, h, h);
    CHECK(sys.evaluations() == 14);
  }
  SECTION("a retry from the same start (after a rejection) reuses the start derivative") {
    odeint_dopri5<double> saved = stepper;  // what the engine keeps before an attempt
    stepper.step(sys, first.state, h, h);
    stepper = saved;                         // rejected: restored
    stepper.step(sys, first.state, h, 0.5 * h);
    CHECK(sys.evaluations() == 7 + 6 + 6);
  }
}

TEST_CASE("The odeint error estimate is reported as a state_error and shrinks like h^5",
          "[odeint][integrators]") {
  using P = test::odeint_test_policies<odeint_cash_karp54<double>, stepping::fixed_step<double>>;
  auto sim = test::make_sim<P>(odeint_cash_karp54<double>{}, stepping::fixed_step<double>{});
  auto sys = sim.make_system();
  auto size = [&](double h) {
    odeint_cash_karp54<double> s;
    const state_error<double> e = s.step(sys, test::tumbling_state(), 0.0, h).error;
    return std::max({e.position.norm(), e.velocity.norm(), e.attitude.norm(),
                     e.angular_velocity.norm()});
  };
  // The embedded 4th-order solution's local error is O(h^5): halving h divides the estimate
  // by about 32 (between 2^4.5 and 2^5.5 in the asymptotic range).
  const double e1 = size(0.02), e2 = size(0.01);
  INFO("estimates " << e1 << ", " << e2);
  CHECK(e1 > 0.0);
  CHECK(std::log2(e1 / e2) == Approx(5.0).margin(0.5));
}

}  // namespace STORESEP_UNITY_ID
