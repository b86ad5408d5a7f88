// Lifting-surface and airfoil geometry: published section ordinates, derived planform
// quantities, and the `invalid_input` errors that name each bad field.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "support/helpers.hpp"

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/geometry/airfoil_section.hpp"
#include "storesep/geometry/lifting_surface.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::geometry;
using storesep::test::field_of_error;

namespace {
lifting_surface simple_wing() {
  return lifting_surface::trapezoidal_wing("wing", Eigen::Vector3d::Zero(), 2.0, 1.0, 4.0, 0.3, 0.0,
                                           airfoil_section::naca_64a(0.1), true);
}
}  // namespace

TEST_CASE("Thickness forms reproduce the published NACA ordinates (Abbott & von Doenhoff App. I)",
          "[aero_aircraft][geometry]") {
  const thickness_distribution naca4 = thickness_distribution::naca_four_digit(false);
  // NACA 0012 at x/c = 0.30: y/c = 0.06002 (table value 6.002 %c); formula exact to 1e-5.
  CHECK(naca4.half_thickness(0.30, 0.12) == Approx(0.06002).margin(2e-5));
  // 0012 at x/c = 0.10: 4.683 %c
  CHECK(naca4.half_thickness(0.10, 0.12) == Approx(0.04683).margin(2e-5));
  // closed trailing edge variant ends at zero thickness
  CHECK(thickness_distribution::naca_four_digit(true).half_thickness(1.0, 0.12) == Approx(0.0).margin(1e-12));
  // 64A010: tabulated points are reproduced exactly; between them the monotone cubic in √x stays
  // within 0.02 %c of the PDAS recomputed table (e.g. 37.5 % lies between 4.9672 and 4.9946).
  const thickness_distribution a64 = thickness_distribution::naca_64a();
  CHECK(a64.half_thickness(0.40, 0.10) == Approx(0.049946).margin(1e-9));
  CHECK(a64.half_thickness(0.05, 0.10) == Approx(0.023307).margin(1e-9));
  const double mid = a64.half_thickness(0.375, 0.10);
  CHECK(mid > 0.049672);
  CHECK(mid < 0.04995);
  // linear scaling with thickness ratio
  CHECK(a64.half_thickness(0.2, 0.06) == Approx(0.6 * a64.half_thickness(0.2, 0.10)).epsilon(1e-12));
  // pylon section: sharp edges, constant thickness between the ogives
  const thickness_distribution ogive = thickness_distribution::ogive_flat_ogive(0.25, 0.25);
  CHECK(ogive.half_thickness(0.0, 0.1) == Approx(0.0).margin(1e-15));
  CHECK(ogive.half_thickness(0.5, 0.1) == Approx(0.05).epsilon(1e-14));
  CHECK(ogive.half_thickness(0.25, 0.1) == Approx(0.05).epsilon(1e-12));  // tangent to the flat
  CHECK(ogive.half_thickness(1.0, 0.1) == Approx(0.0).margin(1e-15));
}

TEST_CASE("NACA 4-digit mean-line slope matches the analytic derivative (Abbott & von Doenhoff §6.4)",
          "[aero_aircraft][geometry]") {
  const camber_line c = camber_line::naca_four_digit(0.02, 0.4);
  // dz/dx = 2m/p² (p − x) ahead of p, 2m/(1−p)² (p − x) behind
  CHECK(c.slope(0.1) == Approx(2 * 0.02 / 0.16 * 0.3).epsilon(1e-14));
  CHECK(c.slope(0.4) == Approx(0.0).margin(1e-15));
  CHECK(c.slope(0.9) == Approx(2 * 0.02 / 0.36 * (-0.5)).epsilon(1e-14));
  const camber_line u = camber_line::from_slope([](double x) { return 0.1 * (0.5 - x); });
  CHECK(u.slope(0.2) == Approx(0.03).epsilon(1e-14));
}

TEST_CASE("Sweep, taper and dihedral follow from the sections of a lifting surface",
          "[aero_aircraft][geometry]") {
  const lifting_surface w = lifting_surface::trapezoidal_wing(
      "w", Eigen::Vector3d(1, 0, 0), 3.0, 1.0, 5.0, 40.0 * units::degree, 5.0 * units::degree,
      airfoil_section::flat_plate(), false);
  // the leading-edge sweep is recovered exactly; strip_sweep measures it in the surface's own
  // plane, tan Λ = tan Λ_planform cos Γ; the quarter chord: tan Λ_c/4 = tan Λ_LE − (c_r − c_t)/(4s)
  const double cos_dihedral = std::cos(5.0 * units::degree);
  CHECK(std::tan(w.strip_sweep(0, 0.0)) == Approx(std::tan(40.0 * units::degree) * cos_dihedral).epsilon(1e-12));
  CHECK(std::tan(w.strip_sweep(0, 0.25)) ==
        Approx((std::tan(40.0 * units::degree) - 0.25 * 2.0 / 5.0) * cos_dihedral).epsilon(1e-12));
  CHECK(w.planform_area() == Approx(0.5 * 4.0 * 5.0 / std::cos(5.0 * units::degree)).epsilon(1e-12));
  CHECK(w.sections[1].leading_edge_A.z() == Approx(-5.0 * std::tan(5.0 * units::degree)).epsilon(1e-12));
  // incidence turns the chord nose-up (trailing edge down, +z) on a starboard wing
  lifting_surface t = w;
  t.sections[0].incidence = 0.1;
  CHECK(t.chord_vector(0).z() > 0.0);
  // section breaks are panel edges
  lifting_surface k = simple_wing();
  k.sections.insert(k.sections.begin() + 1, surface_section{k.surface_point(0.37, 0.0), 1.63, 0.0,
                                                            airfoil_section::naca_64a(0.1)});
  const std::vector<double> nodes = k.spanwise_nodes();
  const double break_eta = k.section_stations()[1];
  CHECK(std::find(nodes.begin(), nodes.end(), break_eta) != nodes.end());
}

TEST_CASE("Bad lifting-surface and body inputs throw invalid_input naming the field",
          "[aero_aircraft][geometry][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using aero::aircraft::aircraft_configuration;
  const auto check_surface = [](lifting_surface w) {
    return field_of_error([&] {
      aircraft_configuration c;
      c.surfaces.push_back(w);
      c.validate();
    });
  };
  {
    lifting_surface w = simple_wing();
    w.sections[1].chord = -1.0;
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[1].chord");
  }
  {
    lifting_surface w = simple_wing();
    w.sections[0].leading_edge_A.x() = nan;
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[0].leading_edge_A");
  }
  {
    lifting_surface w = simple_wing();  // zero-span panel: the tip at the root's span station
    w.sections[1].leading_edge_A = w.sections[0].leading_edge_A + Eigen::Vector3d(-1.0, 0.0, 0.0);
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[1].leading_edge_A");
  }
  {
    lifting_surface w = simple_wing();  // sections folding back across each other
    w.sections.push_back(w.sections[1]);
    w.sections[2].leading_edge_A.y() = 2.0;
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[2].leading_edge_A");
  }
  {
    // a self-intersecting surface curling back over itself: each strip turns by only 80° from
    // the previous one (the fold-back check passes), but the third strip runs back across the
    // first: (y, z) leading edges (0, 0), (1, 0), (1.17, −0.98), (0.23, −1.33)
    lifting_surface w = simple_wing();
    w.mirrored = false;
    const double t1 = 80.0 * units::degree, t2 = 160.0 * units::degree;
    w.sections[1].leading_edge_A = Eigen::Vector3d(0.0, 1.0, 0.0);
    w.sections.push_back(w.sections[1]);
    w.sections[2].leading_edge_A += Eigen::Vector3d(0.0, std::cos(t1), -std::sin(t1));
    w.sections.push_back(w.sections[2]);
    w.sections[3].leading_edge_A += Eigen::Vector3d(0.0, std::cos(t2), -std::sin(t2));
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[3].leading_edge_A");
    w.sections.pop_back();  // two 80° turns are not a crossing
    CHECK(check_surface(w).empty());
  }
  {
    lifting_surface w = simple_wing();
    w.sections[1].incidence = 1.0;
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[1].incidence");
  }
  {
    lifting_surface w = simple_wing();
    w.sections[0].airfoil.thickness_ratio = 0.6;
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[0].airfoil.thickness_ratio");
  }
  {
    lifting_surface w = simple_wing();
    w.sections[0].airfoil.camber = camber_line::naca_four_digit(0.02, 1.5);
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections[0].airfoil.camber.max_camber_position");
  }
  {
    lifting_surface w = simple_wing();
    w.sections[0].airfoil.camber = camber_line::from_slope([](double) { return std::nan(""); });
    CHECK(check_surface(w).rfind("aircraft.surfaces[0].sections[0].airfoil.camber.slope", 0) == 0);
  }
  {
    lifting_surface w = simple_wing();  // mirrored surface crossing the symmetry plane
    for (auto& s : w.sections) s.leading_edge_A.y() -= 1.0;
    CHECK(check_surface(w) == "aircraft.surfaces[0].mirrored");
  }
  {
    lifting_surface w = simple_wing();
    w.sections.resize(1);
    CHECK(check_surface(w) == "aircraft.surfaces[0].sections");
  }
  {
    lifting_surface w = simple_wing();
    w.chordwise_panels = 0;
    CHECK(check_surface(w) == "aircraft.surfaces[0].chordwise_panels");
  }
  {
    lifting_surface w = simple_wing();
    w.name.clear();
    CHECK(check_surface(w) == "aircraft.surfaces[0].name");
  }
  {
    aircraft_configuration c;
    placed_body b;
    b.shape.conical_nose(1.0, 0.2).cylinder(2.0);
    b.nose_direction_A = Eigen::Vector3d::Zero();
    c.bodies.push_back(b);
    CHECK(field_of_error([&] { c.validate(); }) == "aircraft.bodies[0].nose_direction_A");
    c.bodies[0] = placed_body{};  // no profile
    CHECK(field_of_error([&] { c.validate(); }) == "aircraft.bodies[0].shape");
  }
  CHECK(field_of_error([] { aircraft_configuration{}.validate(); }) == "aircraft");
  {
    // a pylon hung from the middle of a wing panel column (no wing section at its station)
    aircraft_configuration c;
    lifting_surface w = simple_wing();
    w.spanwise_panels = 4;
    c.surfaces.push_back(w);
    c.surfaces.push_back(lifting_surface::pylon("pylon", w.surface_point(0.3, 0.3), 0.5, 0.2,
                                                airfoil_section::naca_64a(0.1), true));
    CHECK(field_of_error([&] { c.validate(); }) == "aircraft.surfaces[1].sections[0].leading_edge_A");
    // with a wing section at the pylon station it is accepted
    c.surfaces[0].sections.insert(c.surfaces[0].sections.begin() + 1,
                                  surface_section{w.surface_point(0.3, 0.0), (w.surface_point(0.3, 1.0) - w.surface_point(0.3, 0.0)).norm(),
                                                  0.0, airfoil_section::naca_64a(0.1)});
    CHECK_NOTHROW(c.validate());
  }
  // the model validates before any work, and checks the Mach number and flight condition
  {
    aircraft_configuration c;
    c.surfaces.push_back(simple_wing());
    c.surfaces[0].sections[0].chord = 0.0;
    CHECK(field_of_error([&] { aero::aircraft::aircraft_model m(c, 0.5); }) ==
          "aircraft.surfaces[0].sections[0].chord");
    c.surfaces[0].sections[0].chord = 2.0;
    CHECK(field_of_error([&] { aero::aircraft::aircraft_model m(c, 1.2); }) == "mach");
    aero::aircraft::model_options o;
    o.vortex_core_fraction = 0.0;
    CHECK(field_of_error([&] { aero::aircraft::aircraft_model m(c, 0.5, o); }) ==
          "options.vortex_core_fraction");
    const aero::aircraft::aircraft_model m(c, 0.5);
    CHECK(field_of_error([&] { (void)m.flowfield(-1.0, 0.0); }) == "flight.airspeed");
    CHECK(field_of_error([&] { (void)m.flowfield(100.0, nan); }) == "flight.alpha");
  }
}

TEST_CASE("The WL/AD configuration has the open-literature planform (report 003 §3.2.1)",
          "[aero_aircraft][geometry][wlad]") {
  const aero::aircraft::aircraft_configuration c = aero::aircraft::wlad_wing_pylon();
  REQUIRE(c.surfaces.size() == 2);
  const lifting_surface& wing = c.surfaces[0];
  CHECK(wing.sections.front().chord == Approx(7.62));
  CHECK(wing.sections.back().chord / wing.sections.front().chord == Approx(0.1333).margin(5e-4));
  CHECK(wing.span_length() == Approx(6.604));
  CHECK(wing.strip_sweep(0, 0.0) == Approx(45.0 * units::degree).epsilon(1e-12));
  // clipped delta with a 45° leading edge: the trailing edge is unswept
  CHECK(std::abs(wing.strip_sweep(0, 1.0)) < 1e-12);
  CHECK(c.surfaces[1].kind == surface_kind::pylon);
  CHECK(c.surfaces[1].sections.front().leading_edge_A.y() == Approx(0.5 * wing.span_length()));
  const aero::aircraft::wlad_dimensions d;
  CHECK(d.store_nose_at_carriage_A().x() - d.store_cg_at_carriage_A().x() == Approx(1.417));
  CHECK_NOTHROW(c.validate());
}

}  // namespace STORESEP_UNITY_ID
