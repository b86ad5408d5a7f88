// Report 003 appendix B.2: the store dropped from rest in a uniform gravitational field with a
// constant torque about one body axis (all force coefficients zero). Exact solution, with
// α = I⁻¹M along the axis e:
//   ω(t) = α t e,   attitude q(t) = exp(½ α t² e),   p(t) = ½ g t² ẑ_W,   v(t) = g t ẑ_W.
//
// Why SIXDOF's Euler-angle RK4 was exact (the report: "exact solution ... independent of the
// time step") and a flat quaternion is not: from rest about one body axis, eq. A-16 reduces to
// (ψ̇, θ̇, φ̇) = (r, q, p), so the integrated Euler angle is the polynomial ½ α t² and RK4
// integrates polynomials of degree ≤ 4 exactly. A quaternion treated as four plain numbers obeys
// q̇ = ½ q ⊗ ω with the trigonometric solution (cos ½θ, sin ½θ e): RK4 (or any polynomial
// method) makes a truncation error in the half angle φ = ½θ = ¼ α t². An exponential chart
// (q = q_n ⊗ exp(Θ), Θ̇ = dexp⁻¹_Θ(ω) = ω for Θ ∥ ω) integrates the angle itself, a polynomial
// again, so lie_rk4, lie_dormand_prince54 and sixdof_split (exponential chart) are exact.
//
// The flat-quaternion attitude error, derived: in the plane of (1, e) the quaternion is
// z = cos φ + e sin φ with z' = e β t z, β = α/2; expanding one step of each tableau in h
// (done symbolically) gives the local error of the phase, at leading order,
//   classic RK4        h⁵ (βt)⁵ / 120
//   three-quarter RK2  h³ (βt)³ / 6
//   Dormand–Prince 5   h⁷ β⁵ t³ (2β²t⁴ + 7) / 4200   (the h⁶ term is radial: removed by |q| = 1)
//   ABM4 (PECE)        (19/720) h⁵ Im(z⁽⁵⁾/z) = (19/720) h⁵ (β⁵t⁵ − 15β³t)   (AM4 error constant)
// and the radial part of every local error is removed by the renormalisation. The phase of a
// rotation about a fixed axis is neutrally stable (a phase error neither grows nor decays), so
// the global phase error is the sum of the local ones, h⁻¹∫₀ᵀ(...) dt at leading order, and the
// attitude angle error is twice the half-angle error:
//   classic RK4        Δθ = θ_T (ω_T h)⁴ / 5760                  (θ_T = ½αT², ω_T = αT)
//   three-quarter RK2  Δθ = θ_T (ω_T h)² / 48
//   Dormand–Prince 5   Δθ = h⁶ β⁵ T⁴ (β²T⁴ + 7) / 8400
//   ABM4               Δθ = (19/360) h⁴ |β⁵T⁶/6 − 15β³T²/2|
// The next terms are smaller by O(h/T) ≤ 5 % and O((ω_T h)²) ≤ 4 % at the steps used; the
// bound asserted is the leading term times 1.1, and the measured error must also be at least
// 0.9 times it, so that the derivation itself, not just a loose bound, is checked. Halving the
// step must divide the error by 2^p with p the method's order for this problem (6 for
// Dormand–Prince, see above).
#include "support/rigid_body_cases.hpp"
#include "support/validation_figure.hpp"
#include "storesep/aero/constant_coefficients.hpp"
#include "storesep/integrators/adams_bashforth_moulton.hpp"
#include "storesep/integrators/sixdof_split.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

constexpr double end_time = 0.5;  // [s]
constexpr double alpha = 16.0;    // angular acceleration [rad/s²]: θ(T) = 2 rad, ω(T) = 8 rad/s

struct torque_run {
  test::state_difference error;
  std::size_t steps = 0;
};

/// Runs the B.2 case about body axis `axis` with the fixed step `dt`, returns the errors at T.
template <class Integrator>
torque_run run_constant_torque(int axis, double dt) {
  using policies = test::case_policies<Integrator, stepping::fixed_step<double>,
                                       aero::constant_coefficients<double>>;
  const mass_properties<double> store = test::generic_store();
  const flight_condition<double> flight = test::generic_flight();
  // Report 003 Table 1: reference area 2.18166 ft², length 1.6667 ft.
  const reference_geometry<double> ref{units::feet(1.0) * units::feet(2.18166),
                                       units::feet(1.6667)};
  const double qSL = flight.dynamic_pressure() * ref.area * ref.length;
  aero_coefficients<double> c;
  const double moment = store.inertia_B()(axis, axis) * alpha;  // the inertia is diagonal
  (axis == 0 ? c.Cl : axis == 1 ? c.Cm : c.Cn) = moment / qSL;

  simulator<policies> sim({.store = store,
                           .flight = flight,
                           .aero = aero::constant_coefficients<double>(c, ref),
                           .step_controller = stepping::fixed_step<double>(dt)});
  run_options o;
  o.end_time = end_time;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
  REQUIRE(r.status == run_status::reached_end_time);
  // T/dt fixed steps land on T (no sliver step for the round-off accumulated in t).
  CHECK(r.accepted_steps == static_cast<std::size_t>(std::llround(end_time / dt)));

  // The exact solution for the moment as the engine applies it (q∞ S L C, then I⁻¹).
  const vec3<double> a = store.inertia_inverse_B() *
                         wrench_from_coefficients(c, ref, flight.dynamic_pressure()).moment_B;
  const double T = end_time, g = flight.gravity;
  rigid_body_state<double> exact;
  exact.p_WB_W = vec3<double>(0, 0, 0.5 * g * T * T);
  exact.v_WB_W = vec3<double>(0, 0, g * T);
  exact.q_WB = so3::exp(vec3<double>(0.5 * T * T * a));
  exact.w_WB_B = T * a;
  return {test::difference(r.state, exact), r.accepted_steps};
}

/// Round-off tolerances for the parts every integrator gets exact. Each step adds O(eps |x|);
/// after N steps the error is below a few N eps max|x| (|p|, |v| < 10, ω_T = 8 rad/s, θ_T = 2 rad).
struct round_off {
  double translation, angular_velocity, attitude;
  explicit round_off(std::size_t steps) {
    const double n = static_cast<double>(steps) + 1.0;
    translation = 4.0 * n * test::eps * 10.0;
    angular_velocity = 4.0 * n * test::eps * alpha * end_time;
    attitude = 2.0 * n * test::eps * 0.5 * alpha * end_time * end_time;
  }
};

const char* axis_name(int axis) {
  return axis == 0 ? "x (roll)" : axis == 1 ? "y (pitch)" : "z (yaw)";
}

/// Leading-order attitude error of the flat-quaternion integrators (derivation at the top).
template <class Integrator>
struct flat_chart_case;

template <>
struct flat_chart_case<integrators::classic_rk4<double>> {
  static constexpr int order = 4;
  static constexpr double dt = 0.01;
  static double predicted(double h) {
    const double wT = alpha * end_time, thT = 0.5 * alpha * end_time * end_time;
    return thT * std::pow(wT * h, 4) / 5760.0;
  }
};
template <>
struct flat_chart_case<integrators::three_quarter_rk2<double>> {
  static constexpr int order = 2;
  static constexpr double dt = 0.005;
  static double predicted(double h) {
    const double wT = alpha * end_time, thT = 0.5 * alpha * end_time * end_time;
    return thT * std::pow(wT * h, 2) / 48.0;
  }
};
template <>
struct flat_chart_case<integrators::dormand_prince54<double>> {
  static constexpr int order = 6;  // for the phase of this problem (design order 5)
  static constexpr double dt = 0.025;
  static double predicted(double h) {
    const double b = 0.5 * alpha, T = end_time;
    return std::pow(h, 6) * std::pow(b, 5) * std::pow(T, 4) * (b * b * std::pow(T, 4) + 7.0) /
           8400.0;
  }
};
template <>
struct flat_chart_case<integrators::adams_bashforth_moulton4<double>> {
  static constexpr int order = 4;
  static constexpr double dt = 0.005;
  static double predicted(double h) {
    const double b = 0.5 * alpha, T = end_time;
    return 19.0 / 360.0 * std::pow(h, 4) *
           std::abs(std::pow(b, 5) * std::pow(T, 6) / 6.0 - 7.5 * std::pow(b, 3) * T * T);
  }
};

}  // namespace

TEMPLATE_TEST_CASE(
    "Constant torque about each body axis from rest is exact to round-off with an exponential "
    "attitude chart (report 003 B.2)",
    "[validation][constant_torque][integrators]", integrators::lie_rk4<double>,
    integrators::lie_dormand_prince54<double>, integrators::sixdof_split<double>) {
  double worst_attitude_in_eps = 0;  // largest attitude error in units of N eps
  for (int axis = 0; axis < 3; ++axis) {
    for (double dt : {1e-4, 1e-3, 0.01, 0.05}) {
      const torque_run r = run_constant_torque<TestType>(axis, dt);
      const round_off tol(r.steps);
      worst_attitude_in_eps = std::max(
          worst_attitude_in_eps, r.error.attitude / (static_cast<double>(r.steps) * test::eps));
      INFO("axis " << axis_name(axis) << ", dt = " << dt << " s, " << r.steps << " steps: errors p "
                   << r.error.position << " m, v " << r.error.velocity << " m/s, attitude "
                   << r.error.attitude << " rad, w " << r.error.angular_velocity << " rad/s");
      CHECK(r.error.position <= tol.translation);
      CHECK(r.error.velocity <= tol.translation);
      CHECK(r.error.angular_velocity <= tol.angular_velocity);
      CHECK(r.error.attitude <= tol.attitude);
    }
  }
  // Bound: 2 N eps θ_T (round_off above), i.e. θ_T = 2 rad times 2 eps per step.
  test::validation_figure("Constant torque from rest (report 003 B.2)",
                          std::string(test::integrator_name<TestType>()) + ": largest attitude error / (N eps) over axes and dt",
                          worst_attitude_in_eps, 0.0, 2.0 * 0.5 * alpha * end_time * end_time, "",
                          "exact solution, report 003 B.2");
  WARN(test::integrator_name<TestType>() << ": largest attitude error over the axes and steps "
                                         << worst_attitude_in_eps << " N eps (N steps)");
}

TEMPLATE_TEST_CASE(
    "Constant torque with a flat quaternion: translation and rates exact, attitude error at its "
    "derived truncation bound and design order (report 003 B.2)",
    "[validation][constant_torque][integrators]", integrators::classic_rk4<double>,
    integrators::three_quarter_rk2<double>, integrators::dormand_prince54<double>,
    integrators::adams_bashforth_moulton4<double>) {
  using traits = flat_chart_case<TestType>;
  for (int axis = 0; axis < 3; ++axis) {
    const double h = traits::dt;
    const torque_run coarse = run_constant_torque<TestType>(axis, h);
    const torque_run fine = run_constant_torque<TestType>(axis, h / 2);
    for (const torque_run* r : {&coarse, &fine}) {
      const round_off tol(r->steps);
      CHECK(r->error.position <= tol.translation);
      CHECK(r->error.velocity <= tol.translation);
      CHECK(r->error.angular_velocity <= tol.angular_velocity);
    }
    const double bound_coarse = traits::predicted(h), bound_fine = traits::predicted(h / 2);
    const double observed_order = std::log2(coarse.error.attitude / fine.error.attitude);
    WARN(test::integrator_name<TestType>()
         << ", torque about " << axis_name(axis) << ": attitude error " << coarse.error.attitude
         << " rad at dt = " << h << " s (derived " << bound_coarse << "), " << fine.error.attitude
         << " rad at dt = " << h / 2 << " s (derived " << bound_fine << "); observed order "
         << observed_order);
    {
      const std::string name = std::string(test::integrator_name<TestType>()) + ", torque about " + axis_name(axis);
      const char* group = "Constant torque from rest, flat quaternion (report 003 B.2)";
      const char* src = "derived leading-order truncation error (test header)";
      test::validation_figure(group, name + ": attitude error at dt = " + test::number_text(h) + " s",
                              coarse.error.attitude, bound_coarse, 0.1 * bound_coarse, "rad", src,
                              test::figure_series{"attitude error vs dt: " + std::string(test::integrator_name<TestType>()),
                                                  "dt [s]", h});
      test::validation_figure(group, name + ": attitude error at dt = " + test::number_text(h / 2) + " s",
                              fine.error.attitude, bound_fine, 0.1 * bound_fine, "rad", src,
                              test::figure_series{"attitude error vs dt: " + std::string(test::integrator_name<TestType>()),
                                                  "dt [s]", h / 2});
      test::validation_figure(group, name + ": observed order", observed_order, traits::order, 0.2, "",
                              "order of the derived error");
    }
    CHECK(coarse.error.attitude <= 1.1 * bound_coarse);
    CHECK(fine.error.attitude <= 1.1 * bound_fine);
    CHECK(coarse.error.attitude >= 0.9 * bound_coarse);
    CHECK(fine.error.attitude >= 0.9 * bound_fine);
    CHECK(std::abs(observed_order - traits::order) <= 0.2);
  }
}

}  // namespace STORESEP_UNITY_ID
