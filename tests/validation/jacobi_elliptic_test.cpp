// Torque-free motion of an asymmetric body with principal moments I1 < I2 < I3 along its body
// axes, against the exact solution of Euler's equations in Jacobi elliptic functions (Landau &
// Lifshitz, Mechanics, §37). With the energy E = ½ Σ I_i ω_i² and M² = |I ω|², in the case
// M² > 2 E I2 and with the time origin where ω2 = 0 (ω1, ω3 > 0):
//   ω1 = a cn(τ, k),  ω2 = b sn(τ, k),  ω3 = c dn(τ, k),
//   a² = (2EI3 − M²) / (I1 (I3 − I1)),  b² = (2EI3 − M²) / (I2 (I3 − I2)),
//   c² = (M² − 2EI1) / (I3 (I3 − I1)),
//   τ = λ t,  λ² = (I3 − I2)(M² − 2EI1) / (I1 I2 I3),
//   k² = (I2 − I1)(2EI3 − M²) / ((I3 − I2)(M² − 2EI1)).
// (The sign of ω2 follows from I2 ω̇2 = (I3 − I1) ω3 ω1 > 0 at t = 0.) The body:
// I = diag(100, 400, 480) kg m² (a real mass distribution: 100 + 400 ≥ 480), ω(0) = (9, 0, 10)
// rad/s, so k² = 0.633 and the period 4K(k)/λ is 0.912 s; the run covers three periods. The
// attitude is not in the closed form (it needs elliptic integrals of the third kind); it is checked
// through the constancy of L_W = R_WB I ω_B, which holds only if the attitude is integrated
// consistently with the rates.
//
// Tolerance (`test::torque_free_tolerance`): a method of order p with principal error constant
// C on a rotation at rate Ω makes the local error C (Ωh)^(p+1) relative; over a time T that
// accumulates to C Ω T (Ωh)^p. With Ω = max|ω| (11.2 rad/s here), the fastest rate of the
// motion, this bounds the error of the rates, of |L|, of L_W (attitude) and, doubled, of the
// energy. The run prints the measured errors; they are 6 to 15 times below it.
#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <cmath>

#include "support/rigid_body_cases.hpp"
#include "support/validation_figure.hpp"
#include "storesep/integrators/adams_bashforth_moulton.hpp"
#include "storesep/integrators/sixdof_split.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

struct elliptic_case {
  Eigen::Vector3d I{100.0, 400.0, 480.0};  // principal moments [kg m²], I1 < I2 < I3
  Eigen::Vector3d w0{9.0, 0.0, 10.0};      // [rad/s]
  double a, b, c, lambda, k;

  elliptic_case() {
    const double two_E = I.dot(w0.cwiseProduct(w0));
    const double M2 = I.cwiseProduct(w0).squaredNorm();
    const double I1 = I(0), I2 = I(1), I3 = I(2);
    REQUIRE(M2 > two_E * I2);  // the case of the formulas above
    a = std::sqrt((two_E * I3 - M2) / (I1 * (I3 - I1)));
    b = std::sqrt((two_E * I3 - M2) / (I2 * (I3 - I2)));
    c = std::sqrt((M2 - two_E * I1) / (I3 * (I3 - I1)));
    lambda = std::sqrt((I3 - I2) * (M2 - two_E * I1) / (I1 * I2 * I3));
    k = std::sqrt((I2 - I1) * (two_E * I3 - M2) / ((I3 - I2) * (M2 - two_E * I1)));
  }
  Eigen::Vector3d rates(double t) const {
    double cn = 0, dn = 0;
    const double sn = boost::math::jacobi_elliptic(k, lambda * t, &cn, &dn);
    return {a * cn, b * sn, c * dn};
  }
  double period() const { return 4.0 * boost::math::ellint_1(k) / lambda; }
  mass_properties<double> store() const {
    return mass_properties<double>(test::generic_store().mass(), Eigen::Matrix3d(I.asDiagonal()));
  }
};

/// Observer: largest error of ω_B against the exact solution, and drift of L_W.
struct elliptic_error {
  const elliptic_case* exact;
  test::invariant_drift drift;
  double rate_error = 0;  // max |ω − ω_exact| [rad/s]
  double max_rate = 0;
  void operator()(const step_sample<double>& s) {
    rate_error = std::max(rate_error, (s.state.w_WB_B - exact->rates(s.t)).norm());
    max_rate = std::max(max_rate, s.state.w_WB_B.norm());
    drift(s);
  }
};

template <class Integrator>
struct elliptic_step;  // the fixed step per integrator [s]
// clang-format off
template <> struct elliptic_step<integrators::classic_rk4<double>> { static constexpr double dt = 2e-3; };
template <> struct elliptic_step<integrators::lie_rk4<double>> { static constexpr double dt = 2e-3; };
template <> struct elliptic_step<integrators::three_quarter_rk2<double>> { static constexpr double dt = 2e-4; };
template <> struct elliptic_step<integrators::dormand_prince54<double>> { static constexpr double dt = 5e-3; };
template <> struct elliptic_step<integrators::lie_dormand_prince54<double>> { static constexpr double dt = 5e-3; };
template <> struct elliptic_step<integrators::adams_bashforth_moulton4<double>> { static constexpr double dt = 1e-3; };
template <> struct elliptic_step<integrators::sixdof_split<double>> { static constexpr double dt = 2e-3; };
// clang-format on

}  // namespace

TEMPLATE_TEST_CASE(
    "Torque-free principal-axis asymmetric body follows the exact Jacobi-elliptic solution "
    "(Landau & Lifshitz 37)",
    "[validation][jacobi_elliptic][integrators]", integrators::classic_rk4<double>,
    integrators::lie_rk4<double>, integrators::three_quarter_rk2<double>,
    integrators::dormand_prince54<double>, integrators::lie_dormand_prince54<double>,
    integrators::adams_bashforth_moulton4<double>, integrators::sixdof_split<double>) {
  using step = elliptic_step<TestType>;
  const elliptic_case exact;
  const mass_properties<double> store = exact.store();
  simulator<test::case_policies<TestType>> sim(
      {.store = store,
       .flight = test::weightless_flight(),
       .step_controller = stepping::fixed_step<double>(step::dt)});
  rigid_body_state<double> x0;
  x0.w_WB_B = exact.w0;
  run_options o;
  o.end_time = 3.0 * exact.period();
  elliptic_error err{&exact, test::invariant_drift(store)};
  const run_result<double> r = sim.run(x0, o, err);
  REQUIRE(r.status == run_status::reached_end_time);

  const double Omega = err.max_rate, h = step::dt;
  const double tolerance = test::torque_free_tolerance<TestType>(Omega, h, r.accepted_steps);
  WARN(test::integrator_name<TestType>()
       << ": k^2 = " << exact.k * exact.k << ", period " << exact.period() << " s, dt = " << h
       << " s (" << r.accepted_steps
       << " steps): max |w - w_exact| / max|w| = " << err.rate_error / Omega << ", drift of L_W "
       << err.drift.L_W << ", of |L| " << err.drift.L_magnitude << ", energy " << err.drift.energy
       << " (tolerance " << tolerance << ")");
  {
    const std::string name = std::string(test::integrator_name<TestType>()) + " at dt = " + test::number_text(h) + " s";
    test::validation_figure("Torque-free principal-axis body, Jacobi-elliptic solution (Landau & Lifshitz 37)", name + ": max |w - w_exact| / max |w|", err.rate_error / Omega, 0.0, tolerance,
                            "", "exact Jacobi-elliptic rates (Boost.Math)");
    test::validation_figure("Torque-free principal-axis body, Jacobi-elliptic solution (Landau & Lifshitz 37)", name + ": relative drift of L_W", err.drift.L_W, 0.0, tolerance, "",
                            "conserved (exact)");
    test::validation_figure("Torque-free principal-axis body, Jacobi-elliptic solution (Landau & Lifshitz 37)", name + ": relative drift of the energy", err.drift.energy, 0.0, 2.0 * tolerance,
                            "", "conserved (exact)");
  }
  CHECK(err.rate_error / Omega <= tolerance);
  CHECK(err.drift.L_W <= tolerance);
  CHECK(err.drift.L_magnitude <= tolerance);
  CHECK(err.drift.energy <= 2.0 * tolerance);
}

}  // namespace STORESEP_UNITY_ID
