// Grid-method aerodynamics: coefficients tabulated over the store's displacement and attitude
// relative to carriage and Mach, as captive-trajectory grid surveys give them (report 000 NAL
// CTS "grid and trajectory tests"; report 003 section 3.2.1), read by multilinear interpolation.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>

#include "query_fixture.hpp"
#include "storesep/aero/grid_table_aero.hpp"
#include "storesep/aero/stability_derivatives.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero;

namespace {
/// Six multilinear functions of (dz, theta, mach), one per coefficient.
Eigen::Matrix<double, 6, 1> survey(double dz, double theta, double mach) {
  Eigen::Matrix<double, 6, 1> c;
  c << 0.3 + 0.1 * mach, 0.01 * dz, 0.2 - 0.4 * dz + 7.0 * theta + 0.5 * dz * theta,
      0.001 * dz * mach, -0.05 + 0.2 * dz - 11.0 * theta * mach, -0.003 * theta;
  return c;
}

rectilinear_table<6> survey_table(out_of_range dz_policy = out_of_range::error) {
  return rectilinear_table<6>::sample(
      "aero.grid",
      {table_axis("dz", {0.0, 0.1, 0.25, 0.5}, dz_policy),
       table_axis("theta", {-0.3, -0.1, 0.0, 0.1, 0.3}), table_axis("mach", {0.8, 0.9, 1.0})},
      [](std::span<const double> p) { return survey(p[0], p[1], p[2]); });
}

template <class Aero>
struct grid_policies : default_policies<double> {
  using aero_model = Aero;
};
template <class Aero>
simulator<grid_policies<Aero>> make_sim(const Aero& a, double dt, double gravity) {
  flight_condition<double> f = test::generic_flight();
  f.gravity = gravity;
  return simulator<grid_policies<Aero>>({.store = test::generic_store(), .flight = f, .aero = a,
                                         .step_controller = stepping::fixed_step<double>(dt)});
}
}  // namespace

TEST_CASE("A grid table is read at the store's displacement from carriage in W, its attitude relative to carriage and the freestream Mach",
          "[aero][grid]") {
  grid_table_aero<double> grid(survey_table(), test::generic_reference());
  test::query_fixture<> fx;  // Mach 0.95
  const double theta_c = 2.0 * units::degree, dtheta = 0.07;
  rigid_body_state<double> carriage;
  carriage.q_WB = quaternion_from_euler(0.0, theta_c, 0.0);
  grid.set_carriage(carriage);
  fx.state.p_WB_W = Eigen::Vector3d(0.4, -0.2, 0.37);
  fx.state.q_WB = quaternion_from_euler(0.0, theta_c + dtheta, 0.0);
  const Eigen::Matrix<double, 6, 1> c = grid.coefficients(fx.query()).as_vector();
  // Multilinear data are reproduced exactly inside the grid; θ relative to carriage comes out of
  // a quaternion product and an atan2 (a few roundings of 0.07).
  using vec6 = Eigen::Matrix<double, 6, 1>;
  CHECK_THAT(vec6(c), test::is_close_to<6>(survey(0.37, dtheta, 0.95), 1e-13));
  CHECK(grid.variables() == std::vector<grid_variable>{grid_variable::dz, grid_variable::theta,
                                                       grid_variable::mach});
}

TEST_CASE("A grid table in alpha and beta reads the store's airflow, its own motion included",
          "[aero][grid][incidence]") {
  const auto table = rectilinear_table<6>::sample(
      "aero.grid", {table_axis("alpha", {-0.2, 0.2}), table_axis("beta", {-0.2, 0.2})},
      [](std::span<const double> p) {
        Eigen::Matrix<double, 6, 1> c;
        c << 0, -8.0 * p[1], 8.0 * p[0], 0, -12.0 * p[0], 12.0 * p[1];
        return c;
      });
  const grid_table_aero<double> grid(table, test::generic_reference());
  test::query_fixture<> fx;
  fx.state.v_WB_W = Eigen::Vector3d(0.0, 2.0, 6.0);
  const aero_coefficients<double> c = grid.coefficients(fx.query());
  CHECK(fx.airflow.alpha > 0.0);
  CHECK(c.CN == Approx(8.0 * fx.airflow.alpha).epsilon(1e-13));
  CHECK(c.Cn == Approx(12.0 * fx.airflow.beta).epsilon(1e-13));
}

TEST_CASE("A pitch-only grid reproduces the stability-derivative model's oscillation when the store does not translate",
          "[aero][grid][validation]") {
  // The store is carried at θc = 0.03 rad; the grid holds Cm = Cmα (θc + θ) over θ relative to
  // carriage, on three nodes: linear, hence exact. With no force and no gravity the store stays
  // at rest in W, where θc + θ equals α: the two models give the same loads and trajectory up to
  // round-off.
  const double Cm_alpha = -5.0, theta_c = 0.03;
  const auto table = rectilinear_table<6>::sample(
      "aero.grid", {table_axis("theta", {-0.5, 0.0, 0.5})}, [&](std::span<const double> p) {
        Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
        c(4) = Cm_alpha * (theta_c + p[0]);
        return c;
      });
  const grid_table_aero<double> grid(table, test::generic_reference());
  static_derivatives<double> d;
  d.Cm_alpha = Cm_alpha;
  const static_stability_model<double> stab(d, test::generic_reference());
  rigid_body_state<double> x0;
  x0.q_WB = quaternion_from_euler(0.0, theta_c, 0.0);
  x0.w_WB_B = Eigen::Vector3d(0.0, 0.2, 0.0);
  run_options o;
  o.end_time = 1.0;
  auto s1 = make_sim(grid, 1e-3, 0.0);
  auto s2 = make_sim(stab, 1e-3, 0.0);
  const auto a = s1.run(x0, o);
  const auto b = s2.run(x0, o);
  const double ta = euler_angles(a.state.q_WB).theta, tb = euler_angles(b.state.q_WB).theta;
  INFO("theta(1 s): grid " << ta << ", derivatives " << tb);
  CHECK(std::abs(ta - theta_c) > 1e-2);  // it did move
  CHECK(a.state.p_WB_W.norm() == 0.0);   // and did not translate
  // 1000 RK4 steps; the two loads differ by a few roundings of θ: 1e-12 rad is ~1e4 eps θ.
  CHECK(std::abs(ta - tb) <= 1e-12);
}

TEST_CASE("The grid's carriage pose is the run's initial state and survives a restart (report 003 SXDFRST)",
          "[aero][grid][restart]") {
  const grid_table_aero<double> grid(survey_table(out_of_range::clamp), test::generic_reference());
  rigid_body_state<double> x0;
  x0.q_WB = quaternion_from_euler(0.01, 0.04, -0.02);
  run_options o;
  o.end_time = 0.2;
  auto full = make_sim(grid, 1e-3, units::standard_gravity);
  const auto r_full = full.run(x0, o);
  CHECK(full.aero_model().carriage_attitude().angularDistance(
            Eigen::Quaterniond(x0.q_WB)) <= 1e-15);
  auto first = make_sim(grid, 1e-3, units::standard_gravity);
  run_options part = o;
  part.max_steps = 80;
  (void)first.run(x0, part);
  const std::string restart = first.checkpoint();
  auto second = make_sim(grid, 1e-3, units::standard_gravity);  // fresh: carriage not yet known
  const auto r_resumed = second.resume(restart, o);
  CHECK(second.aero_model().carriage_attitude().angularDistance(Eigen::Quaterniond(x0.q_WB)) == 0.0);
  // Bit-identical continuation (restart_archive writes hexadecimal doubles).
  CHECK((r_full.state.p_WB_W - r_resumed.state.p_WB_W).cwiseAbs().maxCoeff() == 0.0);
  CHECK((r_full.state.q_WB.coeffs() - r_resumed.state.q_WB.coeffs()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("A store leaving the grid raises table_range_error from the run naming the variable and the time, or is held at the edge",
          "[aero][grid][out_of_range]") {
  // Falling from rest, the CG reaches dz = 0.5 m (the last node) at t = sqrt(2·0.5/g) = 0.319 s;
  // the aero forces are small against the weight (CN·q∞S ~ 2 kN vs 8.9 kN) but not nil, so the
  // crossing is bracketed loosely.
  SECTION("error") {
    auto sim = make_sim(grid_table_aero<double>(survey_table(out_of_range::error),
                                                test::generic_reference()),
                        1e-3, units::standard_gravity);
    run_options o;
    o.end_time = 0.6;
    try {
      (void)sim.run(rigid_body_state<double>{}, o);
      FAIL("no table_range_error");
    } catch (const table_range_error& e) {
      INFO(e.what());
      CHECK(e.table() == "aero.grid");
      CHECK(e.variable() == "dz");
      CHECK(e.value() > 0.5);
      CHECK(e.value() < 0.51);
      REQUIRE(e.time().has_value());
      CHECK(*e.time() > 0.25);
      CHECK(*e.time() < 0.40);
      CHECK(std::string(e.what()).find("variable 'dz'") != std::string::npos);
    }
  }
  SECTION("clamp") {
    const grid_table_aero<double> grid(survey_table(out_of_range::clamp), test::generic_reference());
    auto sim = make_sim(grid, 1e-3, units::standard_gravity);
    run_options o;
    o.end_time = 0.6;
    const auto r = sim.run(rigid_body_state<double>{}, o);
    REQUIRE(r.status == run_status::reached_end_time);
    CHECK(r.state.p_WB_W.z() > 0.6);
    test::query_fixture<> fx;
    fx.state = r.state;
    const double theta = euler_angles(r.state.q_WB).theta;
    using vec6 = Eigen::Matrix<double, 6, 1>;
    CHECK_THAT(vec6(sim.aero_model().coefficients(fx.query()).as_vector()),
               test::is_close_to<6>(survey(0.5, theta, 0.95), 1e-12));
  }
}

TEST_CASE("Dual numbers run through a grid lookup: ∂C/∂z equals the table's slope (STYLE section 4)",
          "[aero][grid][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const grid_table_aero<AD> grid(survey_table(), test::generic_reference<AD>());
  test::query_fixture<AD> fx;
  const double z = 0.17, theta = 0.05;
  fx.state.p_WB_W = vec3<AD>(AD(0.0), AD(0.0), AD(z, 1, 0));
  fx.state.q_WB = quaternion<AD>(Eigen::AngleAxis<AD>(AD(theta), vec3<AD>::UnitY()));
  const aero_coefficients<AD> c = grid.coefficients(fx.query());
  // CN = 0.2 − 0.4 dz + 7 θ + 0.5 dz θ and Cm = −0.05 + 0.2 dz − 11 θ M: slopes −0.4 + 0.5 θ, 0.2.
  CHECK(c.CN.derivatives()(0) == Approx(-0.4 + 0.5 * theta).epsilon(1e-12));
  CHECK(c.Cm.derivatives()(0) == Approx(0.2).epsilon(1e-12));
  CHECK(c.CN.value() == Approx(survey(z, theta, 0.95)(2)).epsilon(1e-13));
}

TEST_CASE("A grid axis that is not a grid variable is refused with invalid_input naming the axis",
          "[aero][grid][input]") {
  const auto table = rectilinear_table<6>(
      "aero.grid", {table_axis("dz", {0.0, 1.0}), table_axis("pitch", {0.0, 1.0})},
      std::vector<double>(24, 0.0));
  const invalid_input e =
      test::invalid_input_from([&] { grid_table_aero<double>(table, test::generic_reference()); });
  CHECK(e.field() == "aero.grid.axes[1].name");
  CHECK(e.value() == "pitch");
  CHECK(std::string(e.what()).find("dx, dy, dz, psi, theta, phi, alpha, beta, mach") != std::string::npos);
}

}  // namespace STORESEP_UNITY_ID
