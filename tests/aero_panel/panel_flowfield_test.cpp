// The aircraft's panel flowfield (aero/panel/panel_flowfield.hpp): the AircraftFlowfield of the
// aircraft alone solved by panel_method.
//  - it is panel_method's perturbation field for u∞_A = −V (cα cβ, sβ, sα cβ) (bit-equal), batched
//    as single, for 1 and 2 threads alike;
//  - it is the perturbation only: linear in V at fixed α, β (the whole field is linear in the
//    onset), so twice the speed gives twice the velocity (to rounding);
//  - it vanishes far from the aircraft: the far field of a lifting wing is that of its bound and
//    trailing vorticity, O(Γ/r) lateral to the wake and O(ΓS/r²) upstream: 1 km upstream of a 7 m
//    wing at V = 200 m/s it is below 1e-3 m/s (Γ ~ ½ V c C_L ~ 20 m²/s, ΓS/(4π r²) ~ 1e-5);
//  - under the wing it agrees in sign with report 002's vortex lattice of the same wing (both
//    linear potential theory of one wing: they differ in their discretisation, not in sign), the
//    differences printed;
//  - flowfield_grid<panel_flowfield> tabulates it: the grid's own refinement error estimate bounds
//    its difference from the direct field at points between the nodes;
//  - slender_body_aero runs in it; the supercritical warning comes at M 0.95, not at M 0.3.

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <filesystem>
#include <memory>

#include "policy_fixtures.hpp"
#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_slender_body.hpp"
#include "storesep/io/case_file/parse.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::aero::panel;

std::shared_ptr<const panel_method> coarse_method(double mach, int threads = 2) {
  panel_method_options o;
  o.threads = threads;
  return aircraft_panel_method(test::coarse_wlad(), mach, test::coarse_paneling(), o);
}
}  // namespace

TEST_CASE("The panel flowfield is panel_method's perturbation field for the flight condition",
          "[aero_panel][panel_flowfield]") {
  const auto method = coarse_method(0.5);
  const double V = 170.0, alpha = 0.05, beta = 0.02;
  const panel_flowfield f(method, V, alpha, beta);
  CHECK(f.freestream_speed() == V);
  CHECK(f.alpha() == alpha);
  CHECK(f.mach() == 0.5);
  onset_flow onset;
  onset.freestream_A = aero::freestream_in_aircraft_axes(V, alpha, beta);
  const panel_solution s = method->solve(onset);
  const Eigen::Vector3d cg = test::carriage_cg_A();
  Eigen::Matrix3Xd pts(3, 4);
  pts << cg, cg + Eigen::Vector3d(1.0, 0.0, 0.3), cg + Eigen::Vector3d(-2.0, 0.5, 0.8), Eigen::Vector3d(-3.0, 1.0, -1.0);
  Eigen::Matrix3Xd batch, direct;
  f.perturbation_velocities(pts, batch);
  method->perturbation_velocities(s, pts, direct);
  CHECK(batch == direct);
  for (Eigen::Index k = 0; k < pts.cols(); ++k) CHECK(f.perturbation_velocity(pts.col(k)) == batch.col(k));
  // One thread: bit-identical.
  Eigen::Matrix3Xd serial;
  panel_flowfield(coarse_method(0.5, 1), V, alpha, beta).perturbation_velocities(pts, serial);
  CHECK(serial == batch);
  // Linear in V: the perturbation alone (the freestream is not in it).
  Eigen::Matrix3Xd twice;
  panel_flowfield(method, 2 * V, alpha, beta).perturbation_velocities(pts, twice);
  CHECK((twice - 2.0 * batch).norm() <= 1e-10 * batch.norm());
  CHECK(batch.norm() > 1e-3 * V);  // and not nothing near the pylon
}

TEST_CASE("The panel flowfield vanishes far from the aircraft and agrees in sign with the lattice under the wing",
          "[aero_panel][panel_flowfield]") {
  const double V = 200.0, alpha = 0.06;
  const panel_flowfield f(coarse_method(0.0), V, alpha);
  const Eigen::Vector3d far_upstream(1000.0, 3.0, 0.0);
  CHECK(f.perturbation_velocity(far_upstream).norm() < 1e-3);
  CHECK(f.perturbation_velocity(Eigen::Vector3d(200.0, 3.0, 0.0)).norm() >
        f.perturbation_velocity(Eigen::Vector3d(400.0, 3.0, 0.0)).norm());

  const aero::aircraft::aircraft_model lattice(test::coarse_wlad(), 0.0);
  const aero::aircraft::aircraft_flowfield l = lattice.flowfield(V, alpha);
  // Under the wing, beside the pylon (y = 4.5 m), 0.5 m below the chord plane at mid-chord.
  const aero::aircraft::wlad_dimensions d;
  const double y = 4.5;
  const Eigen::Vector3d p(d.wing_leading_edge_x(y) - 0.5 * (d.root_chord - (d.root_chord - d.tip_chord) * y / d.semispan),
                          y, 0.5);
  const Eigen::Vector3d up = f.perturbation_velocity(p), ul = l.perturbation_velocity(p);
  std::cout << "panel vs lattice flowfield at (" << p.transpose() << ") m, V " << V << " m/s, alpha " << alpha
            << " rad: panel (" << up.transpose() << "), lattice (" << ul.transpose() << ") m/s\n";
  CHECK(up.x() * ul.x() > 0.0);  // the same sign of u' and w' (lift and thickness together)
  CHECK(up.z() * ul.z() > 0.0);
}

TEST_CASE("A grid tabulates the panel flowfield within its own error estimate; slender_body_aero runs in it",
          "[aero_panel][panel_flowfield]") {
  const double V = 200.0, alpha = 0.04;
  const panel_flowfield f(coarse_method(0.6), V, alpha);
  const Eigen::Vector3d cg = test::carriage_cg_A();
  const aero::aircraft::grid_box box = aero::aircraft::store_path_box(cg, 3.02, 0.6, 0.2, 0.3, 0.1);
  using grid_t = aero::aircraft::flowfield_grid<panel_flowfield>;
  const grid_t grid(f, box, 0.1);
  // Points between the nodes, inside the box, below the store's top line.
  double worst = 0.0, largest = 0.0;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d p = cg + Eigen::Vector3d(-1.2 + 0.061 * i, 0.013 * (i % 7) - 0.04, 0.33 + 0.0123 * (i % 11));
    worst = std::max(worst, (grid.perturbation_velocity(p) - f.perturbation_velocity(p)).norm());
    largest = std::max(largest, f.perturbation_velocity(p).norm());
  }
  std::cout << "panel flowfield grid (0.1 m nodes) vs direct below the carriage: max |difference| " << worst
            << " m/s (max |u'| " << largest << " m/s, V " << V << " m/s)\n";
  // Trilinear interpolation error ~ h²/8 |u''|: at 0.1 m nodes, 0.3 m or more from the pylon's
  // panels, a few per cent of |u'| at most.
  CHECK(worst < 0.05 * largest + 1e-3 * V);

  const aero::slender_body_aero<double, panel_flowfield> sb(aero::generic_store_geometry(), 0.3,
                                                            aero::carriage_placement{cg}, f);
  const rigid_body_state<double> x;
  flight_condition<double> fc;
  fc.density = 0.5;
  fc.airspeed = V;
  fc.speed_of_sound = V / 0.6;
  fc.angle_of_attack = alpha;
  const store_airflow<double> air = compute_airflow(x, fc);
  const mass_properties<double> mp(900.0, Eigen::Matrix3d::Identity() * 100.0,
                                   Eigen::Vector3d(-aero::generic_store_cg_station, 0, 0));
  const aero_coefficients<double> c = sb.coefficients(load_query<double>{0.0, x, air, fc, mp});
  CHECK(std::isfinite(c.CN));
  CHECK(std::isfinite(c.Cm));
}

TEST_CASE("The panel flowfield warns above the critical Mach number (its smallest surface Cp below Cp*)",
          "[aero_panel][panel_flowfield]") {
  // Cp*: M 0.95 -> -0.0882, M 0.6 -> -1.294, M 0.3 -> -6.95 (isentropic, sonic local flow).
  CHECK(critical_pressure_coefficient(0.95) == Approx(-0.0882).epsilon(0.01));
  CHECK(critical_pressure_coefficient(0.6) == Approx(-1.294).epsilon(0.01));
  const panel_flowfield high(coarse_method(0.95), 300.0, 0.02);
  const std::vector<std::string> w = flowfield_validity_warnings(high, 0.95);
  REQUIRE(w.size() == 1);
  CHECK(w[0].find("critical Cp*") != std::string::npos);
  const panel_flowfield low(coarse_method(0.3), 100.0, 0.02);
  CHECK(flowfield_validity_warnings(low, 0.3).empty());
  // Through a grid, as slender_body_aero finds it.
  const aero::aircraft::flowfield_grid<panel_flowfield> g(high, aero::aircraft::store_path_box(test::carriage_cg_A(), 3.0, 0.2, 0.1, 0.1, 0.05), 0.2);
  CHECK(aero::aircraft::flowfield_validity_warnings(g, 0.95).size() == 1);
}


TEST_CASE("The case file's slender-body flowfield \"panel\", direct and through the grid, loads the store at carriage",
          "[aero_panel][panel_flowfield][case_file]") {
  using namespace storesep::io::case_file;
  case_spec c = parse_case_file(std::filesystem::path(STORESEP_TEST_DATA_DIR) / "generic_store_release_m06.json");
  const flight_condition<double> fc = build_flight(c.flight);
  slender_body_spec sb = std::get<slender_body_spec>(c.aero);
  const case_spec lattice = [&] {
    case_spec l = c;
    slender_body_spec m = sb;
    m.flowfield.model = flowfield_kind::vortex_lattice;
    l.aero = m;
    return l;
  }();
  panel_solver_spec ps;
  ps.paneling.body = {24, 12};
  ps.paneling.surface = {6, 0};
  sb.flowfield.model = flowfield_kind::panel;
  sb.flowfield.panel = ps;
  c.aero = sb;
  const aero_build direct = build_aero(c, fc);
  CHECK(direct.description.find("3-D panel flowfield, evaluated directly") != std::string::npos);
  sb.flowfield.model = flowfield_kind::grid;
  sb.flowfield.source = flowfield_source::panel;
  sb.flowfield.spacing = 0.2;
  sb.flowfield.drop_distance = 0.5;
  sb.flowfield.lateral_half_width = 0.2;
  sb.flowfield.aft_drift = 0.2;
  sb.flowfield.margin = 0.1;
  sb.flowfield.path_tolerance = 0.5;  // the uniform grid: this checks the wiring, not the refinement
  c.aero = sb;
  const aero_build gridded = build_aero(c, fc);
  CHECK(gridded.description.find("3-D panel flowfield through a precomputed grid") != std::string::npos);
  const aero_build l = build_aero(lattice, fc);

  const rigid_body_state<double> x = make_carriage_placement(c.carriage).carriage_state(fc);
  const store_airflow<double> air = compute_airflow(x, fc);
  const mass_properties<double> mp(c.store.mass, Eigen::Matrix3d(Eigen::Vector3d(c.store.Ixx, c.store.Iyy, c.store.Izz).asDiagonal()),
                                   Eigen::Vector3d(-c.store.cg_from_nose, 0, 0));
  const load_query<double> q{0.0, x, air, fc, mp};
  const aero_coefficients<double> d = direct.aero.coefficients(q), g = gridded.aero.coefficients(q), v = l.aero.coefficients(q);
  std::cout << "slender body at carriage, M 0.6: in the panel flowfield CN " << d.CN << " Cm " << d.Cm << " (grid: CN "
            << g.CN << " Cm " << g.Cm << "), in the lattice flowfield CN " << v.CN << " Cm " << v.Cm << "\n";
  // The same slender body in two linear-potential fields of the same wing and pylon: same signs.
  CHECK(d.CN * v.CN > 0.0);
  CHECK(d.Cm * v.Cm > 0.0);
  CHECK(g.CN * d.CN > 0.0);
  CHECK(d.CA == v.CA);
}

}  // namespace STORESEP_UNITY_ID
