// Flight-condition factories: standard-day freestream from altitude and Mach or true airspeed,
// report 003's measured freestream, aircraft incidence; the pylon frame of steady flight.
#include <cmath>

#include "support/helpers.hpp"
#include "support/validation_figure.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/core/so3.hpp"
#include "storesep/environment/aircraft_motion.hpp"
#include "storesep/environment/flight_condition.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

TEST_CASE("A flight condition from altitude and Mach takes the 1976 standard atmosphere (report 004: M 0.7 at 3 km)",
          "[environment][flight_condition]") {
  const auto f = flight_condition<double>::from_altitude_and_mach(3000.0, 0.7);
  const auto air = atmosphere::us_standard_1976(3000.0);
  // Same formulas, same inputs: equal to round-off.
  CHECK(f.density == Approx(air.density).epsilon(1e-15));
  CHECK(f.speed_of_sound == Approx(air.speed_of_sound).epsilon(1e-15));
  CHECK(f.airspeed == Approx(0.7 * air.speed_of_sound).epsilon(1e-15));
  CHECK(f.mach() == Approx(0.7).epsilon(1e-15));
  CHECK(f.dynamic_pressure() == Approx(0.5 * air.density * f.airspeed * f.airspeed).epsilon(1e-15));
  // Table I at 3000 m prints rho = 0.90925 kg/m^3 (one unit of the last digit: 1e-5).
  test::validation_figure("Flight condition (report 003 D.5, report 004)", "density at 3 km", f.density, 0.90925, 1e-5, "kg/m^3",
                          "1976 standard Table I (last printed digit)");
  CHECK(std::abs(f.density - 0.90925) <= 1e-5);
  CHECK(f.angle_of_attack == 0.0);
  CHECK(f.gravity == units::standard_gravity);
}

TEST_CASE("A flight condition from altitude and true airspeed gives the Mach number V/a (1976 standard)",
          "[environment][flight_condition]") {
  const flight_attitude<double> att{units::degrees(4.0), units::degrees(-1.0), units::degrees(2.0)};
  const auto f = flight_condition<double>::from_altitude_and_airspeed(11000.0, 250.0, att);
  CHECK(f.airspeed == 250.0);
  CHECK(f.mach() == Approx(250.0 / atmosphere::us_standard_1976(11000.0).speed_of_sound).epsilon(1e-15));
  CHECK(f.angle_of_attack == att.angle_of_attack);
  CHECK(f.sideslip == att.sideslip);
  CHECK(f.flight_path_angle == att.flight_path_angle);
}

TEST_CASE("Report 003's freestream (rho 0.0010292 slug/ft^3, V 961.3 ft/s, M 0.95) gives its q and a, and is the standard day at 26,000 ft (report 003 D.5)",
          "[environment][flight_condition]") {
  using namespace units;
  const double rho = 0.0010292 * slug_per_foot3, V = feet(961.3);
  const auto f = flight_condition<double>::from_density_airspeed_and_mach(rho, V, 0.95);
  CHECK(f.mach() == Approx(0.95).epsilon(1e-15));
  CHECK(f.speed_of_sound == Approx(V / 0.95).epsilon(1e-15));
  // q = ½ ρ V² = ½ · 0.0010292 · 961.3² = ½ · 0.0010292 · 924097.69 = 475.541 lbf/ft² (by hand).
  CHECK(f.dynamic_pressure() / (pound_force / (foot * foot)) == Approx(475.541).epsilon(0).margin(0.0005));
  // The same freestream from density, speed of sound and airspeed directly.
  const auto g = flight_condition<double>::from_freestream(rho, V / 0.95, V);
  CHECK(g.dynamic_pressure() == Approx(f.dynamic_pressure()).epsilon(1e-15));
  // Report 003's freestream is the standard atmosphere at 26,000 ft: the standard's density and
  // speed of sound there match rho and V/M to the reports' printed digits (0.0010292: 5e-5
  // relative; 961.3: 5e-5 relative).
  const auto f26 = flight_condition<double>::from_altitude_and_mach(feet(26000.0), 0.95);
  test::validation_figure("Flight condition (report 003 D.5, report 004)", "standard density at 26,000 ft, relative to report 003's rho", f26.density / rho - 1.0,
                          0.0, 5e-5, "", "report 003 D.5: 0.0010292 slug/ft^3 (printed digits)");
  test::validation_figure("Flight condition (report 003 D.5, report 004)", "standard a at 26,000 ft times M 0.95, relative to report 003's V", f26.airspeed / V - 1.0,
                          0.0, 5e-5, "", "report 003 D.5: 961.3 ft/s (printed digits)");
  test::validation_figure("Flight condition (report 003 D.5, report 004)", "dynamic pressure of report 003's freestream",
                          f.dynamic_pressure() / (pound_force / (foot * foot)), 475.541, 0.0005, "lbf/ft^2",
                          "by hand from report 003 D.5");
  CHECK(f26.density == Approx(rho).epsilon(5e-5));
  CHECK(f26.airspeed == Approx(V).epsilon(5e-5));
}

TEST_CASE("Flight-condition factories reject bad inputs before any work, naming the field (storesep error rules)",
          "[environment][flight_condition][errors]") {
  auto field_of = [](auto&& make) {
    try {
      make();
    } catch (const invalid_input& e) {
      return e.field();
    }
    return std::string("no exception");
  };
  using fc = flight_condition<double>;
  CHECK(field_of([] { fc::from_altitude_and_mach(3000.0, -0.1); }) == "flight.mach");
  CHECK(field_of([] { fc::from_altitude_and_mach(3000.0, std::nan("")); }) == "flight.mach");
  CHECK(field_of([] { fc::from_altitude_and_mach(1e6, 0.8); }) == "flight.altitude");
  CHECK(field_of([] { fc::from_altitude_and_airspeed(1000.0, -5.0); }) == "flight.airspeed");
  CHECK(field_of([] { fc::from_density_airspeed_and_mach(1.0, 300.0, 0.0); }) == "flight.mach");
  CHECK(field_of([] { fc::from_freestream(-1.0, 340.0, 300.0); }) == "flight.density");
  CHECK(field_of([] { fc::from_freestream(1.0, 0.0, 300.0); }) == "flight.speed_of_sound");
  CHECK(field_of([] { fc::from_freestream(1.0, 340.0, 300.0, {2.0, 0.0, 0.0}, "case.flight"); }) ==
        "case.flight.angle_of_attack");
  CHECK(field_of([] { fc::from_altitude_and_mach(0.0, 0.5, {0.0, 1.6, 0.0}); }) == "flight.sideslip");
}

TEST_CASE("In steady flight the pylon frame is the carriage body frame, fixed in W (report 003 appendix G and D.5 G2P)",
          "[environment][aircraft_motion]") {
  // Report 003 D.5: G2P = diag(-1, 1, -1) takes Global Grid to Pylon axes for the store at zero
  // carriage angles. Global Grid axes are the Inertial axes turned 180 deg about y, so
  // R_pylon,W = G2P R_grid,W must be R_WB(carriage)^T = I.
  Eigen::Matrix3d G2P;
  G2P << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  const Eigen::Matrix3d R_P_W = G2P * frames::global_grid_from_inertial<double>().matrix();
  rigid_body_state<double> carriage;  // zero carriage angles, CG at the W origin
  const frame_pose<double> pylon = pylon_at_carriage(carriage);
  CHECK((R_P_W - pylon.R_WF().transpose()).cwiseAbs().maxCoeff() == 0.0);

  // A store carried at 3 deg nose down and 2 deg yaw: the pylon axes follow it, and steady flight
  // keeps them fixed, at rest, at any time.
  carriage.q_WB = so3::axis_rotation(2, units::degrees(2.0)) * so3::axis_rotation(1, units::degrees(-3.0));
  carriage.p_WB_W = Eigen::Vector3d(0.1, -0.2, 0.3);
  const frame_pose<double> p0 = pylon_at_carriage(carriage);
  const environment::steady_flight<double> steady;
  static_assert(AircraftMotion<environment::steady_flight<double>, double>);
  const frame_pose<double> p1 = steady.frame_at(0.75, p0);
  CHECK_THAT(p1.q_WF, test::equals_up_to_sign(carriage.q_WB, 0.0));
  CHECK(p1.p_WF_W == carriage.p_WB_W);
  CHECK(p1.v_WF_W.norm() == 0.0);
  CHECK(p1.w_WF_W.norm() == 0.0);
  // Pylon coordinates of the carriage CG are zero; a point 1 m down the store's z axis is at
  // pylon (0, 0, 1) to round-off (one rotation: a few eps).
  CHECK(p1.coordinates_in_F(carriage.p_WB_W).norm() == 0.0);
  const Eigen::Vector3d below = carriage.p_WB_W + carriage.q_WB * Eigen::Vector3d(0, 0, 1);
  CHECK_THAT(Eigen::Vector3d(p1.coordinates_in_F(below)), test::is_close_to<3>(Eigen::Vector3d(0, 0, 1), 1e-15));
}

}  // namespace STORESEP_UNITY_ID
