// Loads: aerodynamic coefficients to a body wrench with report 003's conventions (Nomenclature
// and appendix G), rate damping (report 003 sec. 3.2.1), the coefficient and user-load policies,
// gravity in body axes, and the evaluation order and breakdown of one derivative call
// (simulator/system.hpp).
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "support/helpers.hpp"
#include "storesep/aero/callable_coefficients.hpp"
#include "storesep/aero/constant_coefficients.hpp"
#include "storesep/aero/no_aero.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/constraints/free_flight.hpp"
#include "storesep/ejectors/no_ejector.hpp"
#include "storesep/loads/user_loads.hpp"
#include "storesep/simulator/system.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
constexpr double eps = 2.220446049250313e-16;
using vec6 = Eigen::Matrix<double, 6, 1>;

const reference_geometry<double> ref{0.2027, 0.508};  // report 003: 2.18166 ft², 1.6667 ft in m

aero_coefficients<double> some_coefficients() {
  aero_coefficients<double> c;
  c.CA = 0.3;
  c.CY = -0.05;
  c.CN = 1.2;
  c.Cl = 0.01;
  c.Cm = -0.4;
  c.Cn = 0.07;
  return c;
}

/// A state with rates, velocity and an attitude (so that every term of the query is non-trivial).
rigid_body_state<double> moving_state() {
  rigid_body_state<double> x;
  x.p_WB_W = Eigen::Vector3d(0.1, -0.05, 0.8);
  x.v_WB_W = Eigen::Vector3d(-1.0, 0.3, 4.0);
  x.q_WB = quaternion_from_euler(0.05, 0.12, -0.03);
  x.w_WB_B = Eigen::Vector3d(0.4, 1.5, -0.2);
  return x;
}

template <class Aero, class Ejector = ejectors::no_ejector<double>,
          class User = loads::no_user_loads<double>, class Constraint = constraints::free_flight<double>>
using system_of = composed_system<double, Aero, Ejector, User, Constraint>;

/// Builds the query a load source receives, as the composed system does.
struct query_fixture {
  rigid_body_state<double> x = moving_state();
  flight_condition<double> flight = test::generic_flight();
  mass_properties<double> store = test::generic_store();
  store_airflow<double> air = compute_airflow(x, flight);
  load_query<double> query() const {
    return load_query<double>{0.25, x, air, flight, store, 0,
                              std::span<const rigid_body_state<double>>(&x, 1)};
  }
};
}  // namespace

TEST_CASE("Coefficients give F_B = q S (−CA, CY, −CN) and M_B = q S L (Cl, Cm, Cn) "
          "(report 003 Nomenclature and G)",
          "[dynamics][loads][coefficients]") {
  const double q = 12345.0;
  const double qS = q * ref.area, qSL = qS * ref.length;
  auto one = [](double aero_coefficients<double>::*field) {
    aero_coefficients<double> c;
    c.*field = 1.0;
    return c;
  };
  using C = aero_coefficients<double>;
  const std::pair<double C::*, body_wrench<double>> cases[] = {
      // CA positive: force along −x_B (drag on a store flying forward).
      {&C::CA, {Eigen::Vector3d(-qS, 0, 0), Eigen::Vector3d::Zero()}},
      // CY positive: along +y_B (right).
      {&C::CY, {Eigen::Vector3d(0, qS, 0), Eigen::Vector3d::Zero()}},
      // CN positive: along −z_B (up, lift).
      {&C::CN, {Eigen::Vector3d(0, 0, -qS), Eigen::Vector3d::Zero()}},
      // Cl, Cm, Cn positive about +x_B (right wing down), +y_B (nose up), +z_B (nose right).
      {&C::Cl, {Eigen::Vector3d::Zero(), Eigen::Vector3d(qSL, 0, 0)}},
      {&C::Cm, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, qSL, 0)}},
      {&C::Cn, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, qSL)}},
  };
  for (const auto& [field, expected] : cases) {
    const body_wrench<double> w = wrench_from_coefficients(one(field), ref, q);
    CHECK_THAT(w.force_B, test::is_close_to<3>(expected.force_B, 4 * eps * qS));
    CHECK_THAT(w.moment_B, test::is_close_to<3>(expected.moment_B, 4 * eps * qSL));
  }
  SECTION("coefficients_from_wrench is the inverse") {
    const aero_coefficients<double> c = some_coefficients();
    const aero_coefficients<double> back =
        coefficients_from_wrench(wrench_from_coefficients(c, ref, q), ref, q);
    CHECK_THAT(vec6(back.as_vector()),
               test::is_close_to<6>(c.as_vector(), 8 * eps));
  }
  SECTION("coefficient arithmetic is component-wise") {
    const aero_coefficients<double> c = some_coefficients();
    const aero_coefficients<double> sum = c + 2.0 * c - c;
    CHECK_THAT(vec6(sum.as_vector()),
               test::is_close_to<6>(vec6(2.0 * c.as_vector()), 8 * eps));
  }
}

TEST_CASE("Rate damping adds Clp pL/2V, Cmq qL/2V and Cnr rL/2V (report 003 sec. 3.2.1, B.4)",
          "[dynamics][loads][rate_damping]") {
  query_fixture f;
  const aero_coefficients<double> base = some_coefficients();
  const aero::damping_derivatives<double> d{-2.0, -150.0, -140.0};
  const aero::with_rate_damping<double, aero::constant_coefficients<double>> damped(
      aero::constant_coefficients<double>(base, ref), d);
  const aero_coefficients<double> c = damped.coefficients(f.query());
  const double k = ref.length / (2.0 * f.flight.airspeed);
  const Eigen::Vector3d w = f.x.w_WB_B;
  CHECK(c.Cl == Approx(base.Cl + d.Clp * w.x() * k).epsilon(1e-14));
  CHECK(c.Cm == Approx(base.Cm + d.Cmq * w.y() * k).epsilon(1e-14));
  CHECK(c.Cn == Approx(base.Cn + d.Cnr * w.z() * k).epsilon(1e-14));
  // Forces untouched; the moment opposes the rate for negative derivatives.
  CHECK(c.CA == base.CA);
  CHECK(c.CY == base.CY);
  CHECK(c.CN == base.CN);
  CHECK(c.Cm - base.Cm < 0.0);  // q > 0, Cmq < 0: nose-down damping
  CHECK(damped.reference().length == ref.length);

  SECTION("no damping without airspeed (V∞ = 0)") {
    f.flight.airspeed = 0.0;
    const aero_coefficients<double> c0 = damped.coefficients(f.query());
    CHECK(c0.Cm == base.Cm);
  }
  SECTION("a NaN derivative is rejected naming it") {
    try {
      aero::with_rate_damping<double, aero::no_aero<double>> bad(
          aero::no_aero<double>{}, {0.0, std::numeric_limits<double>::quiet_NaN(), 0.0});
      FAIL("expected invalid_input");
    } catch (const invalid_input& e) {
      CHECK(e.field() == "aero.damping.Cmq");
      CHECK(e.value() == "nan");
    }
  }
}

TEST_CASE("Coefficient models reject a bad reference geometry", "[dynamics][loads][invalid_input]") {
  try {
    aero::constant_coefficients<double> bad(some_coefficients(), {0.0, 1.0});
    FAIL("expected invalid_input");
  } catch (const invalid_input& e) {
    CHECK(e.field() == "aero.reference.area");
    CHECK(e.value() == "0");
  }
  try {
    (void)aero::make_callable_coefficients<double>(
        [](const load_query<double>&) { return aero_coefficients<double>{}; },
        reference_geometry<double>{1.0, -2.0});
    FAIL("expected invalid_input");
  } catch (const invalid_input& e) {
    CHECK(e.field() == "aero.reference.length");
    CHECK(e.value() == "-2");
  }
}

TEST_CASE("Constant and callable coefficients and both shapes of user loads reach the total wrench",
          "[dynamics][loads][user_loads]") {
  const rigid_body_state<double> x = moving_state();
  const flight_condition<double> flight = test::generic_flight();
  const mass_properties<double> store = test::generic_store();
  const double q_inf = flight.dynamic_pressure();
  const ejectors::no_ejector<double> no_ejector;
  const constraints::free_flight<double> free;
  const loads::no_user_loads<double> no_user;

  SECTION("constant coefficients") {
    const aero::constant_coefficients<double> aero(some_coefficients(), ref);
    const system_of<decltype(aero)> sys(store, flight, aero, no_ejector, no_user, free);
    const load_breakdown<double> b = sys.breakdown(0.1, x);
    const body_wrench<double> expected = wrench_from_coefficients(some_coefficients(), ref, q_inf);
    CHECK_THAT(b.aero.force_B, test::is_close_to<3>(expected.force_B, 1e-9));
    CHECK_THAT(b.aero.moment_B, test::is_close_to<3>(expected.moment_B, 1e-9));
    CHECK_THAT(b.total.force_B, test::is_close_to<3>(Eigen::Vector3d(expected.force_B + b.gravity.force_B), 1e-9));
    CHECK_THAT(b.total.moment_B, test::is_close_to<3>(expected.moment_B, 1e-9));
    CHECK(b.coefficients.Cm == some_coefficients().Cm);
  }
  SECTION("callable coefficients see the query: time, state and airflow") {
    // Cm = −0.5 α + 0.1 t, CN = 2 α (a linear model in the store's own incidence).
    const auto aero = aero::make_callable_coefficients<double>(
        [](const load_query<double>& q) {
          aero_coefficients<double> c;
          c.CN = 2.0 * q.airflow.alpha;
          c.Cm = -0.5 * q.airflow.alpha + 0.1 * q.t;
          return c;
        },
        ref);
    const system_of<decltype(aero)> sys(store, flight, aero, no_ejector, no_user, free);
    const load_breakdown<double> b = sys.breakdown(0.3, x);
    const double alpha = compute_airflow(x, flight).alpha;
    CHECK(b.airflow.alpha == alpha);
    CHECK(b.coefficients.CN == Approx(2.0 * alpha));
    CHECK(b.coefficients.Cm == Approx(-0.5 * alpha + 0.03));
    CHECK(b.aero.force_B.z() == Approx(-q_inf * ref.area * 2.0 * alpha));
    CHECK(b.total.moment_B.y() ==
          Approx(q_inf * ref.area * ref.length * (-0.5 * alpha + 0.03)).epsilon(1e-12));
  }
  SECTION("user loads from f(query) and from f(t, x)") {
    const auto by_query = loads::make_user_loads<double>([](const load_query<double>& q) {
      return body_wrench<double>{Eigen::Vector3d(q.t, 0, 0), Eigen::Vector3d(0, 0, q.store.mass())};
    });
    const auto by_time_state =
        loads::make_user_loads<double>([](double t, const rigid_body_state<double>& s) {
          return body_wrench<double>{Eigen::Vector3d(0, 10 * t, 0), s.w_WB_B};
        });
    const aero::no_aero<double> none;
    const system_of<aero::no_aero<double>, ejectors::no_ejector<double>, decltype(by_query)> s1(
        store, flight, none, no_ejector, by_query, free);
    const system_of<aero::no_aero<double>, ejectors::no_ejector<double>, decltype(by_time_state)> s2(
        store, flight, none, no_ejector, by_time_state, free);
    const load_breakdown<double> b1 = s1.breakdown(0.5, x);
    const load_breakdown<double> b2 = s2.breakdown(0.5, x);
    CHECK_THAT(b1.user.force_B, test::is_close_to<3>(Eigen::Vector3d(0.5, 0, 0), 0.0));
    CHECK_THAT(b1.user.moment_B, test::is_close_to<3>(Eigen::Vector3d(0, 0, store.mass()), 0.0));
    CHECK_THAT(b2.user.force_B, test::is_close_to<3>(Eigen::Vector3d(0, 5, 0), 0.0));
    CHECK_THAT(b2.user.moment_B, test::is_close_to<3>(x.w_WB_B, 0.0));
    CHECK_THAT(b1.total.force_B,
               test::is_close_to<3>(Eigen::Vector3d(b1.gravity.force_B + Eigen::Vector3d(0.5, 0, 0)), 1e-12));
    CHECK_THAT(b2.total.moment_B, test::is_close_to<3>(x.w_WB_B, 0.0));
    // The loads reach the equations of motion.
    CHECK_THAT(b2.rate.w_dot_B,
               test::is_close_to<3>(angular_acceleration(x.w_WB_B, store, x.w_WB_B), 1e-14));
  }
}

TEST_CASE("Gravity in body axes: a nose-up store feels it towards its tail, a rolled one towards "
          "its lowered wing",
          "[dynamics][loads][gravity]") {
  const mass_properties<double> store = test::generic_store();
  const double mg = store.mass() * units::standard_gravity;
  const aero::no_aero<double> none;
  const ejectors::no_ejector<double> no_ejector;
  const loads::no_user_loads<double> no_user;
  const constraints::free_flight<double> free;
  const double deg = units::degree;
  for (double theta : {-60.0, -10.0, 0.0, 15.0, 45.0, 89.0})
    for (double phi : {-30.0, 0.0, 20.0, 170.0}) {
      flight_condition<double> flight = test::generic_flight();
      const system_of<aero::no_aero<double>> sys(store, flight, none, no_ejector, no_user, free);
      rigid_body_state<double> x;
      x.q_WB = quaternion_from_euler(0.3, theta * deg, phi * deg);  // yaw does not matter
      const Eigen::Vector3d g_B = sys.breakdown(0.0, x).gravity.force_B;
      INFO("theta " << theta << " deg, phi " << phi << " deg");
      // Rᵀ (0, 0, mg) for R = Rz(ψ) Ry(θ) Rx(φ): mg (−sin θ, cos θ sin φ, cos θ cos φ).
      const Eigen::Vector3d expected(-std::sin(theta * deg), std::cos(theta * deg) * std::sin(phi * deg),
                                     std::cos(theta * deg) * std::cos(phi * deg));
      CHECK_THAT(g_B, test::is_close_to<3>(Eigen::Vector3d(mg * expected), 1e-12 * mg));
    }
  SECTION("climbing: gravity has a rearward component −sin γ along the flight path") {
    flight_condition<double> flight = test::generic_flight();
    flight.flight_path_angle = 10.0 * deg;
    const system_of<aero::no_aero<double>> sys(store, flight, none, no_ejector, no_user, free);
    const Eigen::Vector3d g_B = sys.breakdown(0.0, rigid_body_state<double>{}).gravity.force_B;
    CHECK_THAT(g_B, test::is_close_to<3>(Eigen::Vector3d(-mg * std::sin(10 * deg), 0,
                                                         mg * std::cos(10 * deg)),
                                         1e-12 * mg));
  }
}

namespace {
// Policies that log each call, to check the evaluation order of simulator/system.hpp.
struct call_log {
  std::vector<std::string> calls;
};
struct logging_ejector {
  using policy_kind = ejector_tag;
  call_log* log;
  body_wrench<double> wrench(const load_query<double>& q) const {
    log->calls.push_back("ejector");
    return body_wrench<double>::force_at(Eigen::Vector3d(0, 0, 1000.0 + q.t),
                                         Eigen::Vector3d(-0.3, 0, -0.25));
  }
  void constrain_rate(double, const rigid_body_state<double>&, state_rate<double>& r) const {
    log->calls.push_back("ejector.constrain_rate");
    r.v_dot_W.y() = 0.0;
  }
};
struct logging_aero {
  using policy_kind = aero_model_tag;
  call_log* log;
  aero_coefficients<double> coefficients(const load_query<double>&) const {
    log->calls.push_back("aero");
    return some_coefficients();
  }
  reference_geometry<double> reference() const { return ref; }
};
struct logging_user {
  using policy_kind = load_source_tag;
  call_log* log;
  body_wrench<double> wrench(const load_query<double>&) const {
    log->calls.push_back("user");
    return {Eigen::Vector3d(5, 6, 7), Eigen::Vector3d(-1, 2, 0.5)};
  }
};
struct logging_constraint {
  using policy_kind = constraint_tag;
  call_log* log;
  void apply(double, const rigid_body_state<double>&, state_rate<double>& r) const {
    log->calls.push_back("constraint");
    r.w_dot_B.x() = 0.0;  // hold roll
  }
};
}  // namespace

TEST_CASE("One derivative call evaluates ejector, aero, gravity, user loads, EOM, constraint, "
          "then the ejector's rate mask, and the breakdown adds up (simulator/system.hpp)",
          "[dynamics][loads][system]") {
  call_log log;
  const logging_ejector ejector{&log};
  const logging_aero aero{&log};
  const logging_user user{&log};
  const logging_constraint constraint{&log};
  const mass_properties<double> store = test::generic_store();
  const flight_condition<double> flight = test::generic_flight();
  composed_system<double, logging_aero, logging_ejector, logging_user, logging_constraint> sys(
      store, flight, aero, ejector, user, constraint);
  const rigid_body_state<double> x = moving_state();

  const state_rate<double> r = sys.rate(0.2, x);
  const std::vector<std::string> order{"ejector", "aero", "user", "constraint", "ejector.constrain_rate"};
  CHECK(log.calls == order);
  CHECK(sys.evaluations() == 1);

  log.calls.clear();
  const load_breakdown<double> b = sys.breakdown(0.2, x);
  CHECK(log.calls == order);
  CHECK(sys.evaluations() == 1);  // breakdowns (observers, controllers) are not counted

  // total = ejector + aero + gravity + user, each as its source returned it.
  const body_wrench<double> sum = b.ejector + b.aero + b.gravity + b.user;
  CHECK_THAT(b.total.force_B, test::is_close_to<3>(sum.force_B, 0.0));
  CHECK_THAT(b.total.moment_B, test::is_close_to<3>(sum.moment_B, 0.0));
  CHECK_THAT(b.aero.force_B,
             test::is_close_to<3>(wrench_from_coefficients(some_coefficients(), ref,
                                                           flight.dynamic_pressure())
                                      .force_B,
                                  1e-9));
  CHECK(b.ejector.force_B.z() == Approx(1000.2).epsilon(1e-15));
  CHECK(b.airflow.q_inf == flight.dynamic_pressure());

  // The breakdown's rate is the one integrators use, with the masks applied in order.
  CHECK(b.rate.v_dot_W == r.v_dot_W);
  CHECK(b.rate.w_dot_B == r.w_dot_B);
  CHECK(b.rate.p_dot_W == x.v_WB_W);
  CHECK(r.w_dot_B.x() == 0.0);  // the constraint held roll
  CHECK(r.v_dot_W.y() == 0.0);  // the ejector's mask
  // Unmasked components are the rigid-body equations of the total wrench.
  const state_rate<double> free_rate = rigid_body_rate(x, store, b.total);
  CHECK(r.w_dot_B.y() == free_rate.w_dot_B.y());
  CHECK(r.v_dot_W.z() == free_rate.v_dot_W.z());

  // loads() is steps 1–6 only, counted; rate_with_loads() is 7–8, not counted.
  log.calls.clear();
  const body_wrench<double> w = sys.loads(0.2, x);
  CHECK(log.calls == std::vector<std::string>{"ejector", "aero", "user"});
  CHECK(sys.evaluations() == 2);
  CHECK(w.force_B == b.total.force_B);
  log.calls.clear();
  const state_rate<double> r2 = sys.rate_with_loads(0.2, x, w);
  CHECK(log.calls == std::vector<std::string>{"constraint", "ejector.constrain_rate"});
  CHECK(sys.evaluations() == 2);
  CHECK(r2.w_dot_B == r.w_dot_B);
  sys.reset_evaluations();
  CHECK(sys.evaluations() == 0);
}

}  // namespace STORESEP_UNITY_ID
