// Report 003 appendix B.3: a completely asymmetric body (inertia tensor in CFD Body axes
// [[20, −36, −2], [−36, 360, −36], [−2, −36, 360]] slug ft²) spinning freely with initial rates
// (20, 30, 40) rad/s in CFD Body axes, for 0.4 s. With no torque the inertial angular momentum
// L_W = R_WB I ω_B is constant, and so are |L| = |I ω_B| (report 003 eq. B-1 and the dot product
// that follows it) and the rotational energy ½ ωᵀ I ω. The report held them with Δt = 0.001 s
// (|ω|Δt ≈ 0.05) and lost about 8 % of |L| with Δt = 0.01 s, whence its rule |ω|Δt ≤ 0.05.
//
// Bound at large steps: one RK4 step of a motion whose fastest frequency is λ makes a relative
// error of about (λΔt)⁵/120 (the remainder of exp(λΔt) after its fourth-order Taylor polynomial).
// Torque-free, nothing moves faster than |ω|: the attitude turns at |ω|, and the body-axis rates
// ω_B(t) turn at the body-frame precession rate, about (Izz − Ixx)/Iyy |ω_x| ≈ 0.9 |ω_x| ≤ |ω|
// for this inertia (Iyy ≈ Izz ≫ Ixx).
// So N steps with |ω|Δt ≤ r drift |L| and L_W by at most about N r⁵/120, and the energy, a
// quadratic invariant, by twice that.
#include "support/rigid_body_cases.hpp"
#include "support/validation_figure.hpp"
#include "storesep/integrators/sixdof_split.hpp"
#include "storesep/stepping/angular_rate_limit.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

constexpr double end_time = 0.4;  // [s], report 003 Fig. B-1

struct drift_run {
  test::invariant_drift drift;
  std::size_t steps = 0;
  rigid_body_state<double> final_state{};
};

template <class Integrator, class Controller>
drift_run run_asymmetric_body(const Controller& controller) {
  const mass_properties<double> store = test::report003_asymmetric_body();
  simulator<test::case_policies<Integrator, Controller>> sim(
      {.store = store, .flight = test::weightless_flight(), .step_controller = controller});
  rigid_body_state<double> x0;
  x0.w_WB_B = test::report003_asymmetric_rates_B();
  run_options o;
  o.end_time = end_time;
  drift_run r{test::invariant_drift(store)};
  const run_result<double> res = sim.run(x0, o, r.drift);
  REQUIRE(res.status == run_status::reached_end_time);
  r.steps = res.accepted_steps;
  r.final_state = res.state;
  return r;
}

/// B.3 with |ω|Δt ≤ `ratio` (report 003's rule with ratio 0.05). dt_max is far above
/// ratio/|ω| so that the rule alone sets the step.
template <class Integrator>
drift_run run_rate_limited(double ratio) {
  return run_asymmetric_body<Integrator>(stepping::angular_rate_limit<double>(ratio, 1.0));
}

/// The bound on the relative drift of |L| and L_W derived at the top.
double rk4_drift_bound(std::size_t steps, double rotation_per_step) {
  return static_cast<double>(steps) * std::pow(rotation_per_step, 5) / 120.0;
}

}  // namespace

TEST_CASE(
    "Torque-free asymmetric body with RK4 at |w| dt <= 0.05 keeps |L| and L_W to 1e-6 over 0.4 s "
    "(report 003 B.3)",
    "[validation][torque_free][classic_rk4]") {
  const drift_run r = run_rate_limited<integrators::classic_rk4<double>>(0.05);
  WARN("classic_rk4, |w| dt <= 0.05 (" << r.steps << " steps, max |w| " << r.drift.max_rate
                                       << " rad/s): relative drift of |L| " << r.drift.L_magnitude
                                       << ", of L_W " << r.drift.L_W << ", of the energy "
                                       << r.drift.energy);
  CHECK(r.drift.samples == r.steps + 1);
  test::validation_figure("Torque-free asymmetric body (report 003 B.3)", "classic_rk4, |w| dt <= 0.05: relative drift of |L| over 0.4 s",
                          r.drift.L_magnitude, 0.0, 1e-6, "", "conserved (exact); issue 2's goal 1e-6");
  test::validation_figure("Torque-free asymmetric body (report 003 B.3)", "classic_rk4, |w| dt <= 0.05: relative drift of L_W over 0.4 s", r.drift.L_W,
                          0.0, 1e-6, "", "conserved (exact); issue 2's goal 1e-6");
  test::validation_figure("Torque-free asymmetric body (report 003 B.3)", "classic_rk4, |w| dt <= 0.05: relative drift of the energy over 0.4 s",
                          r.drift.energy, 0.0, 1e-6, "", "conserved (exact); issue 2's goal 1e-6");
  // The requirement.
  CHECK(r.drift.L_magnitude < 1e-6);
  CHECK(r.drift.L_W < 1e-6);
  CHECK(r.drift.energy < 1e-6);
}

TEMPLATE_TEST_CASE(
    "Torque-free asymmetric body at a ten times larger step loses |L| and L_W measurably but "
    "within the RK4 truncation bound (report 003 B.3)",
    "[validation][torque_free][integrators]", integrators::classic_rk4<double>,
    integrators::lie_rk4<double>, integrators::sixdof_split<double>) {
  const drift_run small = run_rate_limited<TestType>(0.05);
  const drift_run large = run_rate_limited<TestType>(0.5);
  const double bound = rk4_drift_bound(large.steps, 0.5);
  WARN(test::integrator_name<TestType>()
       << ", |w| dt <= 0.05 (" << small.steps << " steps): drift of |L| " << small.drift.L_magnitude
       << ", L_W " << small.drift.L_W << ", energy " << small.drift.energy << "; |w| dt <= 0.5 ("
       << large.steps << " steps): |L| " << large.drift.L_magnitude << ", L_W " << large.drift.L_W
       << ", energy " << large.drift.energy << " (derived bound " << bound << ")");
  // Global error of a fourth-order method: ten times the step, 10⁴ times the drift in the
  // asymptotic range; |ω|dt = 0.5 is at its edge, so ask for 10³.
  {
    const std::string name = test::integrator_name<TestType>();
    test::validation_figure("Torque-free asymmetric body (report 003 B.3)", name + ", |w| dt <= 0.5: relative drift of |L|", large.drift.L_magnitude, 0.0,
                            bound, "", "conserved; derived RK4 truncation bound N (|w| dt)^5 / 120");
    test::validation_figure("Torque-free asymmetric body (report 003 B.3)", name + ", |w| dt <= 0.5: relative drift of L_W", large.drift.L_W, 0.0, bound,
                            "", "conserved; derived RK4 truncation bound N (|w| dt)^5 / 120");
  }
  CHECK(large.drift.L_magnitude > 1e3 * small.drift.L_magnitude);
  CHECK(large.drift.L_W > 1e3 * small.drift.L_W);
  CHECK(large.drift.energy > 1e3 * small.drift.energy);
  CHECK(large.drift.L_magnitude < bound);
  CHECK(large.drift.L_W < bound);
  CHECK(large.drift.energy < 2.0 * bound);
  // All three are RK4 in the rotation (the split freezes a zero moment), so at the rate-limited
  // step they also meet the requirement of the small step.
  CHECK(small.drift.L_magnitude < 1e-6);
  CHECK(small.drift.L_W < 1e-6);
}

TEST_CASE("Torque-free asymmetric body with RK4 at the report's fixed dt = 0.01 s (report 003 B.3)",
          "[validation][torque_free][classic_rk4]") {
  const drift_run r =
      run_asymmetric_body<integrators::classic_rk4<double>>(stepping::fixed_step<double>(0.01));
  const double r_max = r.drift.max_rate * 0.01;
  const double bound = rk4_drift_bound(r.steps, r_max);
  WARN("classic_rk4, dt = 0.01 s ("
       << r.steps << " steps, max |w| dt = " << r_max << "): drift of |L| " << r.drift.L_magnitude
       << ", L_W " << r.drift.L_W << ", energy " << r.drift.energy << " (derived bound " << bound
       << "; report 003's Euler-angle RK4: about 0.08)");
  test::validation_figure("Torque-free asymmetric body (report 003 B.3)", "classic_rk4, fixed dt = 0.01 s: relative drift of |L|", r.drift.L_magnitude,
                          0.0, bound, "", "conserved; derived RK4 bound (report 003 saw about 0.08)");
  CHECK(r.drift.L_magnitude > 1e-4);  // measurable, as the report found
  CHECK(r.drift.L_magnitude < bound);
  CHECK(r.drift.L_W < bound);
  CHECK(r.drift.energy < 2.0 * bound);
}

TEST_CASE(
    "The Lie-group RK4 keeps |q| = 1 to round-off without renormalising (report 003 B.3 case)",
    "[validation][torque_free][lie_rk4]") {
  const drift_run r = run_rate_limited<integrators::lie_rk4<double>>(0.05);
  const double q_norm_error = std::abs(r.final_state.q_WB.norm() - 1.0);
  WARN("lie_rk4 after " << r.steps << " steps: | |q| - 1 | = " << q_norm_error
                        << " at the end, at most " << r.drift.quaternion_norm << " during the run");
  // Each step multiplies by exp(Θ), a unit quaternion to a few eps; the product's norm error
  // grows at most linearly: below 2 N eps after N steps (about 2.5e-13 here).
  test::validation_figure("Torque-free asymmetric body (report 003 B.3)", "lie_rk4: largest | |q| - 1 | without renormalising", r.drift.quaternion_norm,
                          0.0, 2.0 * static_cast<double>(r.steps) * test::eps, "", "unit quaternion; 2 N eps");
  CHECK(r.drift.quaternion_norm <= 2.0 * static_cast<double>(r.steps) * test::eps);
  CHECK(r.drift.L_magnitude < 1e-6);
  CHECK(r.drift.L_W < 1e-6);
}

}  // namespace STORESEP_UNITY_ID
