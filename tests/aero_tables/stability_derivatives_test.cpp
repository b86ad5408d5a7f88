// Freestream stability-derivative model: the polynomial in the store's own α and β, the sign of
// the incidence its own translation induces, static stability as a pitch oscillation at
// ω_n = sqrt(−Cmα q∞ S L / Iyy), and rate damping added once (report 003 section 3.2.1 and
// Table 1's damping coefficients; aero/rate_damping.hpp).
#include <cmath>
#include <numbers>
#include <vector>

#include "query_fixture.hpp"
#include "support/validation_figure.hpp"
#include "storesep/aero/stability_derivatives.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero;

namespace {
static_derivatives<double> sample_derivatives() {
  static_derivatives<double> d;
  d.CA0 = 0.3;
  d.CA_alpha2 = 1.5;
  d.CN0 = 0.02;
  d.CN_alpha = 8.0;
  d.Cm0 = -0.01;
  d.Cm_alpha = -12.0;
  d.CY_beta = -8.0;
  d.Cn_beta = 12.0;
  d.Cl0 = 0.001;
  d.Cl_beta = -0.2;
  return d;
}

template <class Aero>
struct pitch_policies : default_policies<double> {
  using aero_model = Aero;
};

/// θ(t) of a pure-pitch run from θ0 at rest, no gravity, recorded at every step.
template <class Aero>
std::vector<std::pair<double, double>> pitch_history(const Aero& aero, double theta0, double T,
                                                     double dt) {
  flight_condition<double> f = test::generic_flight();
  f.gravity = 0.0;
  simulator<pitch_policies<Aero>> sim({.store = test::generic_store(), .flight = f, .aero = aero,
                                       .step_controller = stepping::fixed_step<double>(dt)});
  rigid_body_state<double> x0;
  x0.q_WB = quaternion_from_euler(0.0, theta0, 0.0);
  run_options o;
  o.end_time = T;
  std::vector<std::pair<double, double>> h;
  sim.run(x0, o, [&](const step_sample<double>& s) {
    h.emplace_back(s.t, euler_angles(s.state.q_WB).theta);
  });
  return h;
}
}  // namespace

TEST_CASE("The stability-derivative model reproduces CN0 + CNα α and the other polynomials at the store's incidence (report 003 conventions)",
          "[aero][stability]") {
  const static_stability_model<double> m(sample_derivatives(), test::generic_reference());
  test::query_fixture<> fx;
  const double theta = 3.0 * units::degree, psi = -2.0 * units::degree;
  // Nose-up pitch θ in still air: v_air_B = V∞ (cos θ, 0, sin θ), so α = θ.
  fx.state.q_WB = quaternion_from_euler(0.0, theta, 0.0);
  aero_coefficients<double> c = m.coefficients(fx.query());
  CHECK(fx.airflow.alpha == Approx(theta).epsilon(1e-15));
  // α = atan2 of the rotated freestream: exact to a couple of roundings of θ.
  CHECK(c.CN == Approx(0.02 + 8.0 * theta).epsilon(1e-14));
  CHECK(c.Cm == Approx(-0.01 - 12.0 * theta).epsilon(1e-14));
  CHECK(c.CA == Approx(0.3 + 1.5 * theta * theta).epsilon(1e-14));
  CHECK(c.CY == Approx(0.0).margin(1e-15));
  // Nose-right yaw ψ: the wind comes from the left, β = −ψ; Cnβ > 0 turns the nose back (Cn < 0).
  fx.state.q_WB = quaternion_from_euler(psi, 0.0, 0.0);
  c = m.coefficients(fx.query());
  CHECK(fx.airflow.beta == Approx(-psi).epsilon(1e-14));
  CHECK(c.CY == Approx(-8.0 * -psi).epsilon(1e-14));
  CHECK(c.Cn == Approx(12.0 * -psi).epsilon(1e-14));
  CHECK(c.Cn * psi < 0.0);
  CHECK(c.Cl == Approx(0.001 - 0.2 * -psi).epsilon(1e-14));
}

TEST_CASE("A store moving down relative to the air sees a positive incidence increment atan(w/V∞) (compute_airflow, report 003 section 3.2.1)",
          "[aero][stability][incidence]") {
  const static_stability_model<double> m(sample_derivatives(), test::generic_reference());
  test::query_fixture<> fx;
  const double V = fx.flight.airspeed;
  for (double w : {5.0, -3.0}) {
    fx.state.v_WB_W = Eigen::Vector3d(0.0, 0.0, w);  // z down: w > 0 is moving down
    const aero_coefficients<double> c = m.coefficients(fx.query());
    CHECK(fx.airflow.alpha == Approx(std::atan(w / V)).epsilon(1e-14));
    CHECK(fx.airflow.alpha * w > 0.0);  // down gives +α, up gives −α
    CHECK(c.CN == Approx(0.02 + 8.0 * std::atan(w / V)).epsilon(1e-14));
  }
  // Sideways: moving right at v gives β = asin(v/V) > 0 with V = sqrt(V∞² + v²).
  fx.state.v_WB_W = Eigen::Vector3d(0.0, 4.0, 0.0);
  (void)m.coefficients(fx.query());
  CHECK(fx.airflow.beta == Approx(std::asin(4.0 / std::hypot(V, 4.0))).epsilon(1e-14));
}

TEST_CASE("A statically stable store oscillates in pitch at ω_n = sqrt(−Cmα q∞ S L / Iyy) (report 003 conventions)",
          "[aero][stability][validation]") {
  // Only Cm = Cmα α and no gravity: no force acts, the CG stays at rest in W, α = θ exactly, and
  // Iyy θ̈ = q∞ S L Cmα θ: θ(t) = θ0 cos(ω_n t).
  static_derivatives<double> d;
  d.Cm_alpha = -5.0;
  const auto ref = test::generic_reference();
  const static_stability_model<double> m(d, ref);
  const auto f = test::generic_flight();
  const double Iyy = test::generic_store().inertia_B()(1, 1);
  const double wn = std::sqrt(-d.Cm_alpha * f.dynamic_pressure() * ref.area * ref.length / Iyy);
  const double theta0 = 2.0 * units::degree, dt = 1e-3;
  const double T = 2.0 * std::numbers::pi / wn;
  const auto h = pitch_history(m, theta0, T, dt);
  double worst = 0.0;
  for (const auto& [t, theta] : h) worst = std::max(worst, std::abs(theta - theta0 * std::cos(wn * t)));
  // RK4 phase error ~ N (ω dt)^5 / 120 per unit amplitude: 1300 (0.005)^5/120 ~ 3e-11; allow
  // 1e-9 θ0. A wrong frequency (e.g. a factor 2 in q∞ S L) would give errors ~ θ0.
  INFO("omega_n " << wn << " rad/s, period " << T << " s, largest deviation " << worst << " rad");
  test::validation_figure("Stability derivatives (report 003 conventions)",
                          "pitch oscillation, Cm_alpha -5: largest deviation from theta0 cos(w_n t)", worst, 0.0,
                          1e-9 * theta0, "rad", "exact solution; RK4 phase-error budget 1e-9 theta0");
  CHECK(h.size() > 1000);
  CHECK(worst <= 1e-9 * theta0);
  CHECK(std::abs(h.back().second - theta0) <= 1e-9 * theta0);  // back after one period
}

TEST_CASE("Pitch damping Cmq is applied once: the oscillation decays at σ = −Cmq q∞ S L² / (4 V∞ Iyy) (report 003 Table 1 damping)",
          "[aero][stability][damping][validation]") {
  static_derivatives<double> d;
  d.Cm_alpha = -5.0;
  const double Cmq = -150.0;
  const auto ref = test::generic_reference();
  const auto model = make_stability_derivative_model<double>(d, {0.0, Cmq, 0.0}, ref);
  const auto f = test::generic_flight();
  const double Iyy = test::generic_store().inertia_B()(1, 1);
  const double k = f.dynamic_pressure() * ref.area * ref.length / Iyy;
  // Iyy θ̈ = q∞ S L (Cmα θ + Cmq θ̇ L/(2V∞)): θ̈ + 2σ θ̇ + ω_n² θ = 0.
  const double wn2 = -d.Cm_alpha * k, sigma = -Cmq * k * ref.length / (4.0 * f.airspeed);
  const double wd = std::sqrt(wn2 - sigma * sigma);
  const double theta0 = 2.0 * units::degree, T = 1.5;
  const auto h = pitch_history(model, theta0, T, 1e-3);
  double worst = 0.0;
  for (const auto& [t, theta] : h) {
    const double exact = theta0 * std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(theta - exact));
  }
  // Same RK4 error budget as the undamped case. Counting the damping twice would double σ
  // (here σ T = 0.15): an error of order 0.1 θ0.
  INFO("sigma " << sigma << " 1/s, largest deviation " << worst << " rad");
  test::validation_figure("Stability derivatives (report 003 conventions)",
                          "damped pitch oscillation, Cmq -150: largest deviation from the exact decay", worst, 0.0,
                          1e-9 * theta0, "rad", "exact damped solution; RK4 budget 1e-9 theta0");
  CHECK(sigma * T > 0.1);
  CHECK(worst <= 1e-9 * theta0);
}

TEST_CASE("Non-finite stability or damping derivatives are refused with invalid_input naming the field",
          "[aero][stability][input]") {
  using test::invalid_input_from;
  const auto ref = test::generic_reference();
  static_derivatives<double> d = sample_derivatives();
  d.Cm_alpha = std::nan("");
  CHECK(invalid_input_from([&] { static_stability_model<double>(d, ref); }).field() ==
        "aero.stability.Cm_alpha");
  d = sample_derivatives();
  d.CA_alpha2 = INFINITY;
  CHECK(invalid_input_from([&] { static_stability_model<double>(d, ref); }).field() ==
        "aero.stability.CA_alpha2");
  CHECK(invalid_input_from([&] {
          make_stability_derivative_model<double>(sample_derivatives(), {0.0, std::nan(""), 0.0}, ref);
        }).field() == "aero.damping.Cmq");
  CHECK(invalid_input_from([&] {
          static_stability_model<double>(sample_derivatives(), {1.0, -1.0});
        }).field() == "aero.stability.reference.length");
}

}  // namespace STORESEP_UNITY_ID
