// Automatic differentiation through the whole engine (issue 2, section 2; STYLE section 4):
// the simulator, its integrators and the loads run with Eigen::AutoDiffScalar, and the
// derivatives of the final state with respect to the initial body rates match central
// differences of double runs.
//
// Case: the generic store (report 003 Table 1) at the report's flight condition (M 0.95,
// q∞ = 22.8 kPa) with gravity, a linear aero model of the store's incidence (computed by
// compute_airflow: atan2 and asin of the air-relative velocity) and pitch/yaw damping
// (aero::with_rate_damping), so every load depends on the state; released with rates
// ω(0) = (0.5, 2, −0.3) rad/s, 0.3 s at a fixed step of 1 ms. Fixed steps: an adaptive step on
// dual numbers would make the step sequence depend on the derivatives (STYLE section 4).
//
// Both sides differentiate the same discrete map (same steps), so they agree to the error of
// the central difference alone, D(ε) = f' + ε² f'''/6 + O(ε⁴), plus round-off δ/ε with δ the
// round-off of one run (about 300 steps × a few eps × |f|). ε = 1e-4 rad/s balances the two
// (f varies on a scale of 1 rad/s). The truncation part is estimated from the run itself:
// D(2ε) − D(ε) = ε² f'''/2 + O(ε⁴), three times it, so |D(2ε) − D(ε)| bounds it with a
// factor of 3 to spare. The round-off of one run of 300 steps, each adding a few eps, is taken
// as δ = 100 eps max(1, |f|) (a random walk gives about 17 × a few eps; the dual and double
// runs, which sum in different orders, differ by up to 12 eps), so δ/ε ≈ 2e-10.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>  // needs Eigen/Core first

#include "support/rigid_body_cases.hpp"
#include "support/validation_figure.hpp"
#include "storesep/aero/callable_coefficients.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/core/euler_angles.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

constexpr int n_parameters = 3;  // the three initial body rates
using dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, n_parameters, 1>>;

constexpr double end_time = 0.3;                      // [s]
constexpr double dt = 1e-3;                           // [s]
const Eigen::Vector3d initial_rates(0.5, 2.0, -0.3);  // [rad/s]

/// Linear static aerodynamics of the store's incidence: normal and side force slopes and
/// statically stable pitching and yawing moments, a little roll coupling.
struct incidence_aero {
  template <class S>
  aero_coefficients<S> operator()(const load_query<S>& q) const {
    aero_coefficients<S> c;
    c.CA = S(0.3);
    c.CN = S(3.0) * q.airflow.alpha;
    c.CY = S(-3.0) * q.airflow.beta;
    c.Cm = S(-5.0) * q.airflow.alpha;
    c.Cn = S(5.0) * q.airflow.beta;
    c.Cl = S(0.1) * q.airflow.alpha * q.airflow.beta;
    return c;
  }
};

template <class S>
using store_aero = aero::with_rate_damping<S, aero::callable_coefficients<S, incidence_aero>>;

template <class S>
store_aero<S> make_aero() {
  // Report 003 Table 1 reference area 2.18166 ft² and length 1.6667 ft.
  const reference_geometry<S> ref{S(units::feet(1.0) * units::feet(2.18166)),
                                  S(units::feet(1.6667))};
  return store_aero<S>(aero::callable_coefficients<S, incidence_aero>(incidence_aero{}, ref),
                       aero::damping_derivatives<S>{S(-2.0), S(-100.0), S(-100.0)});
}

template <class S>
flight_condition<S> flight_of() {
  const flight_condition<double> f = test::generic_flight();
  flight_condition<S> g;
  g.density = S(f.density);
  g.speed_of_sound = S(f.speed_of_sound);
  g.airspeed = S(f.airspeed);
  g.gravity = S(f.gravity);
  return g;
}

/// The final quantities differentiated: pitch and yaw angle [rad], the CG's fall and the
/// final pitch rate.
template <class S>
Eigen::Matrix<S, 4, 1> outputs(const rigid_body_state<S>& x) {
  const euler_321<S> e = euler_angles(x.q_WB);
  Eigen::Matrix<S, 4, 1> y;
  y << e.theta, e.psi, x.p_WB_W.z(), x.w_WB_B.y();
  return y;
}
const char* output_names[4] = {"theta [rad]", "psi [rad]", "z [m]", "q [rad/s]"};

/// One run with scalar S from the given initial rates.
template <template <class> class Integrator, class S>
Eigen::Matrix<S, 4, 1> final_outputs(const vec3<S>& w0) {
  using policies = test::case_policies<Integrator<S>, stepping::fixed_step<S>, store_aero<S>,
                                       loads::no_user_loads<S>, constraints::free_flight<S>, S>;
  simulator<policies> sim({.store = test::generic_store().cast<S>(),
                           .flight = flight_of<S>(),
                           .aero = make_aero<S>(),
                           .step_controller = stepping::fixed_step<S>(dt)});
  rigid_body_state<S> x0;
  x0.w_WB_B = w0;
  run_options o;
  o.end_time = end_time;
  const run_result<S> r = sim.run(x0, o);
  REQUIRE(r.status == run_status::reached_end_time);
  REQUIRE(r.accepted_steps == static_cast<std::size_t>(std::llround(end_time / dt)));
  return outputs(r.state);
}

/// Central difference of the double runs with respect to initial rate j, step eps.
template <template <class> class Integrator>
Eigen::Vector4d central_difference(int j, double step) {
  Eigen::Vector3d wp = initial_rates, wm = initial_rates;
  wp(j) += step;
  wm(j) -= step;
  return (final_outputs<Integrator, double>(wp) - final_outputs<Integrator, double>(wm)) /
         (2 * step);
}

// The integrators as templates of the scalar.
template <class S>
using classic_rk4 = integrators::classic_rk4<S>;
template <class S>
using three_quarter_rk2 = integrators::three_quarter_rk2<S>;
template <class S>
using lie_rk4 = integrators::lie_rk4<S>;
template <class S>
using dormand_prince54 = integrators::dormand_prince54<S>;
template <class S>
using lie_dormand_prince54 = integrators::lie_dormand_prince54<S>;
template <class S>
using sixdof_split = integrators::sixdof_split<S>;
template <class S>
using adams_bashforth_moulton4 = integrators::adams_bashforth_moulton4<S>;

template <template <class> class Integrator>
void check_sensitivities(const char* name) {
  vec3<dual> w0;
  for (int j = 0; j < n_parameters; ++j) w0(j) = dual(initial_rates(j), n_parameters, j);
  const Eigen::Matrix<dual, 4, 1> y = final_outputs<Integrator, dual>(w0);
  const Eigen::Vector4d values = final_outputs<Integrator, double>(initial_rates);

  const double eps_fd = 1e-4;                // [rad/s], see the top
  const double round_off = 100 * test::eps;  // relative round-off of one run, see the top
  double worst = 0;                          // largest |AD − FD| / tolerance
  for (int j = 0; j < n_parameters; ++j) {
    const Eigen::Vector4d d1 = central_difference<Integrator>(j, eps_fd);
    const Eigen::Vector4d d2 = central_difference<Integrator>(j, 2 * eps_fd);
    for (int i = 0; i < 4; ++i) {
      const double ad = y(i).derivatives()(j);
      const double tol =
          std::abs(d2(i) - d1(i)) + round_off * std::max(1.0, std::abs(values(i))) / eps_fd;
      INFO(name << ": d " << output_names[i] << " / d w0(" << j << "): AD " << ad
                << ", central difference " << d1(i) << ", tolerance " << tol);
      CHECK(std::isfinite(ad));
      // The value part is the double run, up to the order of the sums (Eigen vectorises double
      // arithmetic, not dual numbers): within the round-off of one run.
      CHECK(std::abs(y(i).value() - values(i)) <= round_off * std::max(1.0, std::abs(values(i))));
      CHECK(std::abs(ad - d1(i)) <= tol);
      worst = std::max(worst, std::abs(ad - d1(i)) / tol);
    }
  }
  test::validation_figure("AutoDiff sensitivities through the simulator",
                          std::string(name) + ": largest |AD - central difference| / tolerance", worst, 0.0, 1.0, "",
                          "central differences at 1e-4 and 2e-4 rad/s (tolerance: their difference + round-off)");
  // The sensitivities are not trivially small: a pitch-rate change moves the final pitch.
  CHECK(std::abs(y(0).derivatives()(1)) > 0.05);
  WARN(name << ": d theta(T)/d q0 = " << y(0).derivatives()(1) << " s, d z(T)/d q0 = "
            << y(2).derivatives()(1) << " m s; largest |AD - FD| / tolerance " << worst);
}

}  // namespace

TEST_CASE("AutoDiff through the simulator matches central differences: classic_rk4",
          "[autodiff][classic_rk4]") {
  check_sensitivities<classic_rk4>("classic_rk4");
}
TEST_CASE("AutoDiff through the simulator matches central differences: three_quarter_rk2",
          "[autodiff][three_quarter_rk2]") {
  check_sensitivities<three_quarter_rk2>("three_quarter_rk2");
}
TEST_CASE("AutoDiff through the simulator matches central differences: lie_rk4",
          "[autodiff][lie_rk4]") {
  check_sensitivities<lie_rk4>("lie_rk4");
}
TEST_CASE("AutoDiff through the simulator matches central differences: dormand_prince54",
          "[autodiff][dormand_prince54]") {
  check_sensitivities<dormand_prince54>("dormand_prince54");
}
TEST_CASE("AutoDiff through the simulator matches central differences: lie_dormand_prince54",
          "[autodiff][lie_dormand_prince54]") {
  check_sensitivities<lie_dormand_prince54>("lie_dormand_prince54");
}
TEST_CASE("AutoDiff through the simulator matches central differences: sixdof_split",
          "[autodiff][sixdof_split]") {
  check_sensitivities<sixdof_split>("sixdof_split");
}
TEST_CASE("AutoDiff through the simulator matches central differences: adams_bashforth_moulton4",
          "[autodiff][adams_bashforth_moulton4]") {
  check_sensitivities<adams_bashforth_moulton4>("adams_bashforth_moulton4");
}

}  // namespace STORESEP_UNITY_ID
