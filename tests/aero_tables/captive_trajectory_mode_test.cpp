// Captive-trajectory (quasi-steady) mode, report 003 section 3.2.1: a steady grid read at the
// attitude corrected for the incidence the store's own translation induces ("corrections to the
// oncoming wind vector by additional physical movement of the store"), plus rate damping
// ("multiplying each damping coefficient by its respective angular velocity").
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <random>

#include "query_fixture.hpp"
#include "storesep/aero/captive_trajectory_mode.hpp"
#include "storesep/aero/grid_table_aero.hpp"
#include "storesep/aero/stability_derivatives.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero;

namespace {
using vec6 = Eigen::Matrix<double, 6, 1>;

/// A steady survey over (psi, theta) relative to carriage: the isolated store's linear
/// aerodynamics written in attitude, CN = CNα θ, Cm = Cmα θ, CY = CYβ (−ψ), Cn = Cnβ (−ψ) (in
/// steady flow an unrolled store at (ψ, θ) has α = θ, β = −ψ). The carriage incidence θc is
/// added, since the grid's θ is measured from carriage.
grid_table_aero<double> attitude_survey(const static_derivatives<double>& d, double theta_c = 0.0) {
  const auto table = rectilinear_table<6>::sample(
      "aero.grid", {table_axis("psi", {-0.6, 0.0, 0.6}), table_axis("theta", {-0.6, 0.0, 0.6})},
      [&](std::span<const double> p) {
        const double alpha = theta_c + p[1], beta = -p[0];
        vec6 c;
        c << 0.0, d.CY_beta * beta, d.CN_alpha * alpha, 0.0, d.Cm_alpha * alpha, d.Cn_beta * beta;
        return c;
      });
  return grid_table_aero<double>(table, test::generic_reference());
}

static_derivatives<double> store_derivatives() {
  static_derivatives<double> d;
  d.CN_alpha = 6.0;
  d.Cm_alpha = -9.0;
  d.CY_beta = -6.0;
  d.Cn_beta = 9.0;
  return d;
}

template <class Aero>
struct captive_policies : default_policies<double> {
  using aero_model = Aero;
};
template <class Aero>
run_result<double> fly(const Aero& a, const rigid_body_state<double>& x0, double gravity, double T) {
  flight_condition<double> f = test::generic_flight();
  f.gravity = gravity;
  simulator<captive_policies<Aero>> sim({.store = test::generic_store(), .flight = f, .aero = a,
                                         .step_controller = stepping::fixed_step<double>(1e-3)});
  run_options o;
  o.end_time = T;
  return sim.run(x0, o);
}
}  // namespace

TEST_CASE("Captive mode reads a store moving down at w nose-up by atan(w/V∞), and one moving right at v nose-left by asin(v/V) (report 003 section 3.2.1)",
          "[aero][captive][incidence]") {
  const static_derivatives<double> d = store_derivatives();
  const auto grid = attitude_survey(d);
  const auto captive = make_captive_trajectory_mode(grid, damping_derivatives<double>{});
  test::query_fixture<> fx;
  const double V = fx.flight.airspeed;
  SECTION("down") {
    const double w = 6.0;
    fx.state.v_WB_W = Eigen::Vector3d(0.0, 0.0, w);
    const auto q = fx.query();
    // The steady grid alone sees the carriage attitude (θ = 0): no normal force.
    CHECK(grid.coefficients(q).CN == 0.0);
    // Captive: θ' = +atan(w/V∞), so CN = CNα atan(w/V∞) and Cm = Cmα atan(w/V∞).
    const aero_coefficients<double> c = captive.coefficients(q);
    // Exact up to the roundings of four quaternion products and two atan2: 1e-14 relative.
    CHECK(c.CN == Approx(d.CN_alpha * std::atan(w / V)).epsilon(1e-13));
    CHECK(c.Cm == Approx(d.Cm_alpha * std::atan(w / V)).epsilon(1e-13));
    CHECK(c.CN > 0.0);
    const rigid_body_state<double> rig = captive_rig_state(fx.state, fx.airflow, fx.flight);
    CHECK(euler_angles(rig.q_WB).theta == Approx(std::atan(w / V)).epsilon(1e-13));
  }
  SECTION("down with an axial velocity") {
    const double u = -4.0, w = 6.0;
    fx.state.v_WB_W = Eigen::Vector3d(u, 0.0, w);
    const rigid_body_state<double> rig = captive_rig_state(fx.state, fx.query().airflow, fx.flight);
    CHECK(euler_angles(rig.q_WB).theta == Approx(std::atan(w / (V + u))).epsilon(1e-13));
  }
  SECTION("right") {
    const double v = 3.0;
    fx.state.v_WB_W = Eigen::Vector3d(0.0, v, 0.0);
    const auto q = fx.query();
    const double beta = std::asin(v / std::hypot(V, v));
    const rigid_body_state<double> rig = captive_rig_state(fx.state, fx.airflow, fx.flight);
    CHECK(euler_angles(rig.q_WB).psi == Approx(-beta).epsilon(1e-13));
    const aero_coefficients<double> c = captive.coefficients(q);
    CHECK(c.CY == Approx(d.CY_beta * beta).epsilon(1e-13));
    CHECK(c.Cn == Approx(d.Cn_beta * beta).epsilon(1e-13));
  }
}

TEST_CASE("The rig's corrected attitude gives, in the steady freestream, exactly the store's actual incidence and sideslip (report 003 section 3.2.1)",
          "[aero][captive][incidence]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), speed(-15.0, 15.0);
  test::query_fixture<> fx;
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    fx.state.p_WB_W = Eigen::Vector3d(speed(rng), speed(rng), speed(rng)) * 0.1;
    fx.state.q_WB = quaternion_from_euler(angle(rng), angle(rng), 2.0 * angle(rng));
    fx.state.v_WB_W = Eigen::Vector3d(speed(rng), speed(rng), speed(rng));
    fx.state.w_WB_B = Eigen::Vector3d(speed(rng), speed(rng), speed(rng));
    const store_airflow<double> actual = fx.query().airflow;
    const rigid_body_state<double> rig = captive_rig_state(fx.state, actual, fx.flight);
    const store_airflow<double> seen = compute_airflow(rig, fx.flight);
    worst = std::max({worst, std::abs(seen.alpha - actual.alpha), std::abs(seen.beta - actual.beta)});
    CHECK(rig.p_WB_W == fx.state.p_WB_W);
    CHECK(rig.v_WB_W.norm() == 0.0);
    CHECK(rig.w_WB_B.norm() == 0.0);
    CHECK(seen.mach == Approx(fx.flight.mach()).epsilon(1e-14));
  }
  // A dozen roundings through quaternion products, atan2 and asin of O(1) numbers.
  INFO("largest incidence difference " << worst << " rad");
  CHECK(worst <= 1e-13);
}

TEST_CASE("A captive-mode trajectory on a linear attitude survey equals the free-flight stability-derivative trajectory (report 003 section 3.2.1)",
          "[aero][captive][validation]") {
  // For an unrolled store the rig's attitude is (ψ', θ') = (−β, α) exactly, so a survey linear in
  // attitude, read in captive mode with damping, gives the loads of the stability-derivative
  // model at the store's own α, β with the same damping: the same trajectory to round-off.
  // Read without the correction, the grid misses the incidence induced by the fall.
  const static_derivatives<double> d = store_derivatives();
  const damping_derivatives<double> damping{0.0, -150.0, -150.0};
  const double T = 0.5;
  SECTION("vertical plane, falling under gravity from a carriage incidence") {
    const double theta_c = 1.0 * units::degree;
    rigid_body_state<double> x0;
    x0.q_WB = quaternion_from_euler(0.0, theta_c, 0.0);
    x0.v_WB_W = Eigen::Vector3d(0.0, 0.0, 3.0);  // an ejection velocity
    const auto grid = attitude_survey(d, theta_c);
    const auto captive = fly(make_captive_trajectory_mode(grid, damping), x0, units::standard_gravity, T);
    const auto free = fly(make_stability_derivative_model(d, damping, test::generic_reference()), x0,
                          units::standard_gravity, T);
    const auto steady = fly(with_rate_damping<double, grid_table_aero<double>>(grid, damping), x0,
                            units::standard_gravity, T);
    const double tc = euler_angles(captive.state.q_WB).theta, tf = euler_angles(free.state.q_WB).theta,
                 ts = euler_angles(steady.state.q_WB).theta;
    INFO("theta(0.5 s): captive " << tc << ", free flight " << tf << ", uncorrected grid " << ts);
    // 500 RK4 steps with loads equal to ~1e-15 relative: 1e-12 absolute on θ and z.
    CHECK(std::abs(tc - tf) <= 1e-12);
    CHECK((captive.state.p_WB_W - free.state.p_WB_W).cwiseAbs().maxCoeff() <= 1e-12);
    CHECK(std::abs(ts - tf) > 1e-3);  // the induced incidence matters
  }
  SECTION("horizontal plane, drifting sideways without gravity") {
    rigid_body_state<double> x0;
    x0.v_WB_W = Eigen::Vector3d(0.0, 4.0, 0.0);
    const auto grid = attitude_survey(d);
    const auto captive = fly(make_captive_trajectory_mode(grid, damping), x0, 0.0, T);
    const auto free = fly(make_stability_derivative_model(d, damping, test::generic_reference()), x0, 0.0, T);
    const double pc = euler_angles(captive.state.q_WB).psi, pf = euler_angles(free.state.q_WB).psi;
    INFO("psi(0.5 s): captive " << pc << ", free flight " << pf);
    CHECK(std::abs(pf) > 1e-3);
    CHECK(std::abs(pc - pf) <= 1e-12);
    CHECK((captive.state.p_WB_W - free.state.p_WB_W).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

TEST_CASE("Captive mode adds the damping coefficients times the store's rates once, and forwards the carriage pose to the grid (report 003 section 3.2.1)",
          "[aero][captive][damping]") {
  const auto grid = attitude_survey(store_derivatives());
  const damping_derivatives<double> damping{-4.0, -150.0, -120.0};
  const auto captive = make_captive_trajectory_mode(grid, damping);
  const auto undamped = make_captive_trajectory_mode(grid, damping_derivatives<double>{});
  test::query_fixture<> fx;
  fx.state.v_WB_W = Eigen::Vector3d(0.0, 1.0, 4.0);
  fx.state.w_WB_B = Eigen::Vector3d(0.5, -0.3, 0.2);
  const auto q = fx.query();
  const double k = test::generic_reference().length / (2.0 * fx.flight.airspeed);
  const aero_coefficients<double> a = captive.coefficients(q), b = undamped.coefficients(q);
  CHECK(a.Cl - b.Cl == Approx(-4.0 * 0.5 * k).epsilon(1e-12));
  CHECK(a.Cm - b.Cm == Approx(-150.0 * -0.3 * k).epsilon(1e-12));
  CHECK(a.Cn - b.Cn == Approx(-120.0 * 0.2 * k).epsilon(1e-12));
  CHECK(a.CN == b.CN);  // the rates do not move the rig (zero rates in the steady read)

  rigid_body_state<double> x0;
  x0.q_WB = quaternion_from_euler(0.0, 0.02, 0.0);
  flight_condition<double> f = test::generic_flight();
  using model_t = std::remove_cvref_t<decltype(captive)>;
  simulator<captive_policies<model_t>> sim({.store = test::generic_store(), .flight = f, .aero = captive,
                                            .step_controller = stepping::fixed_step<double>(1e-3)});
  run_options o;
  o.end_time = 0.01;
  (void)sim.run(x0, o);
  CHECK(sim.aero_model().inner().inner().carriage_attitude().angularDistance(
            Eigen::Quaterniond(x0.q_WB)) <= 1e-15);
}

TEST_CASE("Dual numbers run through captive mode: ∂CN/∂w = CNα V∞/(V∞² + w²) at carriage (STYLE section 4)",
          "[aero][captive][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const static_derivatives<double> d = store_derivatives();
  const auto table = attitude_survey(d).table();
  const auto captive = make_captive_trajectory_mode(grid_table_aero<AD>(table, test::generic_reference<AD>()),
                                                    damping_derivatives<AD>{});
  test::query_fixture<AD> fx;
  const double w = 5.0, V = value_of(fx.flight.airspeed);
  fx.state.v_WB_W = vec3<AD>(AD(0.0), AD(0.0), AD(w, 1, 0));
  const aero_coefficients<AD> c = captive.coefficients(fx.query());
  CHECK(c.CN.value() == Approx(d.CN_alpha * std::atan(w / V)).epsilon(1e-13));
  // CN = CNα θ'(w) with θ' = atan(w/V∞): the chain through atan2, quaternions, Euler angles
  // and the table's weights, to a few roundings.
  CHECK(c.CN.derivatives()(0) == Approx(d.CN_alpha * V / (V * V + w * w)).epsilon(1e-12));
}

}  // namespace STORESEP_UNITY_ID
