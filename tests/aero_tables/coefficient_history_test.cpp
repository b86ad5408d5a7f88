// Replay of tabulated coefficient histories: report 003 appendix B.4 (CTS measured coefficients
// listed every 0.01 s, linearly interpolated at each 0.0001 s SIXDOF step) and report 001
// section 3.2 (decoupled analysis driven by wind-tunnel coefficients).
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <numbers>

#include "query_fixture.hpp"
#include "support/validation_figure.hpp"
#include "storesep/aero/callable_coefficients.hpp"
#include "storesep/aero/coefficient_history.hpp"
#include "storesep/aero/constant_coefficients.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero;

namespace {
template <class Aero>
struct replay_policies : default_policies<double> {
  using aero_model = Aero;
};

/// Runs the generic store from carriage for `T` seconds at dt = 1e-4 s (report 003 B.4's SIXDOF
/// step) with the given aero model, and returns the final state.
template <class Aero>
rigid_body_state<double> replay(const Aero& aero, double T, double dt = 1e-4) {
  simulator<replay_policies<Aero>> sim({.store = test::generic_store(),
                                        .flight = test::generic_flight(),
                                        .aero = aero,
                                        .step_controller = stepping::fixed_step<double>(dt)});
  run_options o;
  o.end_time = T;
  return sim.run(rigid_body_state<double>{}, o).state;
}

double pitch_of(const rigid_body_state<double>& x) { return euler_angles(x.q_WB).theta; }
}  // namespace

TEST_CASE("A trajectory driven by a tabulated constant Cm equals the one driven by constant coefficients (report 003 B.4)",
          "[aero][history][validation]") {
  const aero_coefficients<double> c{0.25, -0.01, 0.4, 0.002, 0.05, -0.008};
  const double T = 0.3;
  const auto history = coefficient_history<double>::sampled(
      [&](double) { return c; }, 0.0, 0.01, 31, test::generic_reference());
  const constant_coefficients<double> constant(c, test::generic_reference());
  const rigid_body_state<double> a = replay(history, T), b = replay(constant, T);
  // Interpolation is lo + w (hi - lo): for equal rows it returns the row bit for bit, so the two
  // runs perform identical arithmetic. Any difference means the replay altered the data.
  CHECK((a.p_WB_W - b.p_WB_W).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.v_WB_W - b.v_WB_W).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.q_WB.coeffs() - b.q_WB.coeffs()).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.w_WB_B - b.w_WB_B).cwiseAbs().maxCoeff() == 0.0);
  CHECK(std::abs(pitch_of(a)) > 1e-3);  // the moment did act
}

TEST_CASE("A history sampled every 0.01 s from a smooth Cm(t) replays the function's trajectory within the interpolation error (report 003 B.4)",
          "[aero][history][validation]") {
  // Pure pitch: Cm(t) = A sin(ωt), no forces but gravity, so θ̈ = q∞ S L Cm(t)/Iyy exactly (no
  // product of inertia, p = r = 0) and the attitude is linear in Cm.
  const double A = 0.05, omega = 20.0, T = 0.5;
  const auto cm = [=](double t) {
    aero_coefficients<double> c;
    c.Cm = A * std::sin(omega * t);
    return c;
  };
  const auto ref = test::generic_reference();
  const auto exact = make_callable_coefficients<double>(
      [=](const load_query<double>& q) { return cm(q.t); }, ref);
  const double theta_exact = pitch_of(replay(exact, T));
  auto replay_error = [&](double h) {
    const auto history = coefficient_history<double>::sampled(
        cm, 0.0, h, static_cast<std::size_t>(std::lround(T / h)) + 1, ref);
    return std::abs(pitch_of(replay(history, T)) - theta_exact);
  };
  const double e10 = replay_error(0.01), e5 = replay_error(0.005);
  // Bound: |ΔCm| <= h²/8 max|Cm''| = h²/8 A ω² (linear interpolation), and
  // Δθ(T) = ∫(T − s) ΔM(s)/Iyy ds, so |Δθ| <= q∞ S L/Iyy · h²/8 A ω² · T²/2.
  const auto f = test::generic_flight();
  const double Iyy = test::generic_store().inertia_B()(1, 1);
  const double k = f.dynamic_pressure() * ref.area * ref.length / Iyy;
  const double bound = k * 0.01 * 0.01 / 8.0 * A * omega * omega * T * T / 2.0;
  INFO("theta " << theta_exact << " rad; replay errors " << e10 << " (h = 0.01 s), " << e5
                << " (h = 0.005 s); bound " << bound);
  CHECK(std::abs(theta_exact) > 20.0 * bound);  // the data matter: the test can see an error
  CHECK(e10 <= bound);
  // Leading-order estimate: on each interval the interpolant exceeds f by f''/2 (s − a)(b − s)
  // in magnitude, whose mean is h²/12 f''; integrating (T − s) f''(s) by parts gives
  // |Δθ| ≈ k h²/12 |f(T) − f(0) − T f'(0)| = k h²/12 A |sin ωT − ωT|, with a relative
  // correction O((ωh)²) = 4 %: allow 5 %.
  const double estimate = k * 0.01 * 0.01 / 12.0 * A * std::abs(std::sin(omega * T) - omega * T);
  INFO("leading-order estimate " << estimate);
  test::validation_figure("Coefficient histories (report 003 B.4)",
                          "replayed Cm(t) sampled every 0.01 s: pitch error at 0.5 s", e10, estimate, 0.05 * estimate,
                          "rad", "derived leading-order interpolation error k h^2/12 A |sin wT - wT| (5 %)");
  test::validation_figure("Coefficient histories (report 003 B.4)", "pitch error ratio on halving the interval",
                          e10 / e5, 4.0, 0.6, "", "second order (linear interpolation)");
  CHECK(e10 == Approx(estimate).epsilon(0.05));
  // The error of the trapezoid-like integral of a piecewise-linear interpolant is O(h²):
  // halving the tabulation interval divides it by about 4 (the RK4 error at dt = 1e-4,
  // ~ (ω dt)^4, is far below either).
  CHECK(e10 / e5 == Approx(4.0).margin(0.6));
}

TEST_CASE("A history asked for a time beyond its table throws or holds as chosen, naming the table, the variable and the time (report 003 B.4)",
          "[aero][history][out_of_range]") {
  const auto ref = test::generic_reference();
  const std::vector<double> times{0.0, 0.05, 0.1};
  std::vector<aero_coefficients<double>> rows(3);
  rows[0].Cm = 0.01;
  rows[1].Cm = 0.02;
  rows[2].Cm = 0.03;
  SECTION("error: the exception leaves simulator::run with the time") {
    const coefficient_history<double> h(times, rows, ref, out_of_range::error);
    try {
      (void)replay(h, 0.2, 1e-3);
      FAIL("no table_range_error");
    } catch (const table_range_error& e) {
      INFO(e.what());
      CHECK(e.table() == "aero.history");
      CHECK(e.variable() == "t");
      REQUIRE(e.time().has_value());
      CHECK(*e.time() > 0.1);
      CHECK(*e.time() < 0.1 + 1e-3 + 1e-12);  // the first stage point past the table
      CHECK(e.value() == *e.time());
      CHECK(std::string(e.what()).find("at t = ") != std::string::npos);
    }
  }
  SECTION("clamp: the last row is held") {
    const coefficient_history<double> h(times, rows, ref, out_of_range::clamp);
    test::query_fixture<> fx;
    fx.t = 0.7;
    CHECK(h.coefficients(fx.query()).Cm == 0.03);
    fx.t = -0.1;
    CHECK(h.coefficients(fx.query()).Cm == 0.01);
    fx.t = 0.075;
    CHECK(h.coefficients(fx.query()).Cm == Approx(0.025).margin(1e-17));
  }
}

TEST_CASE("Rate damping on a replayed history is added once, as the CTS-loads check case used it (report 003 B.4)",
          "[aero][history][damping]") {
  const auto ref = test::generic_reference();
  const auto h = coefficient_history<double>::sampled(
      [](double t) { aero_coefficients<double> c; c.Cm = 0.01 + t; return c; }, 0.0, 0.01, 11, ref);
  const with_rate_damping<double, coefficient_history<double>> damped(h, {-5.0, -120.0, -110.0});
  test::query_fixture<> fx;
  fx.t = 0.034;
  fx.state.w_WB_B = Eigen::Vector3d(0.3, -0.2, 0.1);
  const auto q = fx.query();
  const double k = ref.length / (2.0 * fx.flight.airspeed);
  CHECK(damped.coefficients(q).Cm == Approx(h.coefficients(q).Cm - 120.0 * (-0.2) * k).epsilon(1e-14));
  CHECK(damped.coefficients(q).Cl == Approx(-5.0 * 0.3 * k).epsilon(1e-14));
  CHECK(damped.coefficients(q).Cn == Approx(-110.0 * 0.1 * k).epsilon(1e-14));
}

TEST_CASE("Bad coefficient histories are refused with invalid_input naming the field",
          "[aero][history][input]") {
  using test::invalid_input_from;
  const auto ref = test::generic_reference();
  {
    const invalid_input e = invalid_input_from(
        [&] { coefficient_history<double>({0.0, 0.01, 0.02}, std::vector<double>(17), ref); });
    CHECK(e.field() == "aero.history.coefficients.size");
    CHECK(e.value() == "17");
    CHECK(std::string(e.what()).find("18 = 6 per time x 3 times") != std::string::npos);
  }
  CHECK(invalid_input_from([&] {
          coefficient_history<double>({0.0, 0.02, 0.01}, std::vector<double>(18), ref);
        }).field() == "aero.history.times[2]");
  {
    std::vector<double> v(18, 0.0);
    v[10] = std::nan("");
    const invalid_input e =
        invalid_input_from([&] { coefficient_history<double>({0.0, 0.01, 0.02}, v, ref); });
    CHECK(e.field() == "aero.history.values[10]");
    CHECK(std::string(e.what()).find("t = 0.01, component 4") != std::string::npos);
  }
  CHECK(invalid_input_from([&] {
          coefficient_history<double>({0.0, 0.01}, std::vector<double>(12), {0.0, 1.0});
        }).field() == "aero.history.reference.area");
  CHECK(invalid_input_from([&] {
          coefficient_history<double>::sampled([](double) { return aero_coefficients<double>{}; },
                                               0.0, 0.0, 10, ref);
        }).field() == "aero.history.interval");
}

TEST_CASE("Dual numbers run through a history lookup: ∂C/∂t is the slope of the tabulated segment (STYLE section 4)",
          "[aero][history][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  std::vector<aero_coefficients<double>> rows(3);
  rows[1].CN = 0.2;
  rows[2].CN = 0.1;
  const coefficient_history<AD> h({0.0, 0.01, 0.03}, rows, test::generic_reference<AD>());
  test::query_fixture<AD> fx;
  fx.t = AD(0.02, 1, 0);
  const aero_coefficients<AD> c = h.coefficients(fx.query());
  CHECK(c.CN.value() == Approx(0.15).epsilon(1e-15));
  CHECK(c.CN.derivatives()(0) == Approx(-0.1 / 0.02).epsilon(1e-13));
}

}  // namespace STORESEP_UNITY_ID
