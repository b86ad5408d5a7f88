// Store geometry (bodies of revolution, fins, store_geometry) and the slender-body policy's
// input checks: bad input is an invalid_input naming the field before any work starts.
#include <cmath>
#include <limits>
#include <numbers>

#include "store_query.hpp"
#include "storesep/aero/concepts.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/loads/run_context.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using aero::slender_body_aero;
using aero::uniform_flowfield;
using model_t = slender_body_aero<double, uniform_flowfield>;

static_assert(AeroModel<model_t, double>, "the slender-body policy is an AeroModel");
static_assert(model_t::includes_rate_damping);

namespace {
constexpr double pi = std::numbers::pi;
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

template <class F>
std::string field_of(F&& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e.field();
  }
  return "(no exception)";
}

model_t make(const geometry::store_geometry& g, double CA = 0.3,
             aero::carriage_placement c = {}, aero::slender_body_options o = {}) {
  return model_t(g, CA, c, uniform_flowfield(100.0), o);
}
}  // namespace

TEST_CASE("A tangent-ogive boattail is tangent to the body at its start, ends at its radius and has the closed-form volume (report 003 3.2.1 store shape)",
          "[aero_store][geometry]") {
  const double R0 = 0.25, R1 = 0.15, l = 0.7;
  geometry::body_of_revolution b;
  b.tangent_ogive_nose(0.75, R0).cylinder(1.5).tangent_ogive_boattail(l, R1);
  const double x0 = 2.25;
  CHECK(b.radius(x0 + 1e-12) == Approx(R0).epsilon(1e-12));
  CHECK(std::abs(b.slope(x0 + 1e-12)) < 1e-11);            // tangent at the joint
  CHECK(b.radius(x0 + l) == Approx(R1).epsilon(1e-12));    // truncated base
  CHECK(b.base_radius() == R1);
  CHECK(b.slope(x0 + 0.5 * l) < 0.0);
  // The boattail is the mirror image of a tangent-ogive "nose" frustum: r(u) = R0 − (ρ − sqrt(ρ² − u²)),
  // ρ = (l² + Δ²)/(2Δ); its volume π∫(R0 − ρ + sqrt(ρ² − u²))² du in closed form:
  const double d = R0 - R1, rho = (l * l + d * d) / (2 * d), k = R0 - rho;
  const double I1 = 0.5 * (l * std::sqrt(rho * rho - l * l) + rho * rho * std::asin(l / rho));
  const double V_boattail = pi * (k * k * l + 2 * k * I1 + rho * rho * l - l * l * l / 3);
  const double V_expected = test::tangent_ogive_volume(0.75, R0) + pi * R0 * R0 * 1.5 + V_boattail;
  // 5-point Gauss per segment on the ogives' square roots sqrt(ρ² − t²): the error goes as
  // (l/ρ)^10 ≈ 0.6^10 for this nose, measured 6e-8 relative.
  CHECK(b.volume() == Approx(V_expected).epsilon(3e-7));
  CHECK(b.max_area_station() == Approx(2.25).epsilon(1e-15));
  CHECK(b.fineness_ratio() == Approx((2.25 + l) / (2 * R0)).epsilon(1e-15));
  CHECK(b.planform_area() ==
        Approx(test::tangent_ogive_planform(0.75, R0) + 2 * R0 * 1.5 +
               2 * (k * l + I1)).epsilon(3e-7));
}

TEST_CASE("Store geometry defaults its reference to pi d^2/4 and d (report 002) and the generic store matches report 003 Table 1",
          "[aero_store][geometry]") {
  geometry::store_geometry g;
  g.body.conical_nose(0.5, 0.1).cylinder(1.0);
  CHECK(g.reference_area_or_default() == Approx(pi * 0.01).epsilon(1e-15));
  CHECK(g.reference_length_or_default() == Approx(0.2).epsilon(1e-15));
  const auto gs = aero::generic_store_geometry();
  REQUIRE_NOTHROW(gs.validate());
  CHECK(gs.reference_area == Approx(2.18166 * 0.3048 * 0.3048).epsilon(1e-12));  // 0.2027 m²
  CHECK(gs.reference_length == Approx(1.6667 * 0.3048).epsilon(1e-12));
  CHECK(gs.body.length() == Approx(3.0226).epsilon(1e-12));
  CHECK(2 * gs.body.max_radius() == Approx(0.508).epsilon(1e-3));
  CHECK(aero::generic_store_cg_station == Approx(1.41732).epsilon(1e-6));
  // π d²/4 with d = 1.6667 ft is the tabulated area to 4e-5.
  CHECK(pi / 4 * gs.reference_length * gs.reference_length == Approx(gs.reference_area).epsilon(1e-4));
}

TEST_CASE("Bad store geometry, CA, carriage and options raise invalid_input naming the field (storesep error conventions)",
          "[aero_store][inputs]") {
  const auto good = aero::generic_store_geometry();
  REQUIRE_NOTHROW(make(good));

  CHECK(field_of([] { geometry::body_of_revolution().tangent_ogive_nose(-1.0, 0.1); }) ==
        "body.segments[0] (tangent_ogive_nose).length");
  CHECK(field_of([] { geometry::body_of_revolution().tangent_ogive_nose(1.0, not_a_number); }) ==
        "body.segments[0] (tangent_ogive_nose).radius");
  CHECK(field_of([] { geometry::body_of_revolution().tangent_ogive_nose(1.0, 0.1).tangent_ogive_boattail(0.5, 0.2); }) ==
        "body.segments[1] (tangent_ogive_boattail).radius_end");

  CHECK(field_of([&] { make(good, not_a_number); }) == "aero.axial_force_coefficient");
  CHECK(field_of([&] { make(geometry::store_geometry{}); }) == "aero.geometry.body");

  auto g = good;
  g.fins[0].root_leading_edge_station = good.body.length() + 0.1;  // fins aft of the body end
  CHECK(field_of([&] { make(g); }) == "aero.geometry.fins[0].root_leading_edge_station");
  g = good;
  g.fins[0].root_leading_edge_station = good.body.length() - 0.2;  // root chord 0.38 overhangs
  CHECK(field_of([&] { make(g); }) == "aero.geometry.fins[0].root_chord");
  g = good;
  g.fins[0].root_leading_edge_station = 0.0;  // root on the nose tip, where r = 0
  CHECK(field_of([&] { make(g); }) == "aero.geometry.fins[0].root_leading_edge_station");
  g = good;
  g.fins[0].planform.semispan = 0.0;
  CHECK(field_of([&] { make(g); }) == "aero.geometry.fins[0].semispan");
  g = good;
  g.fins[0].count = 0;
  CHECK(field_of([&] { make(g); }) == "aero.geometry.fins[0].count");
  g = good;
  g.reference_area = -1.0;
  CHECK(field_of([&] { make(g); }) == "aero.geometry.reference_area");

  aero::carriage_placement c;
  c.cg_A = Eigen::Vector3d(not_a_number, 0, 0);
  CHECK(field_of([&] { make(good, 0.3, c); }) == "aero.carriage.cg_A");
  c = {};
  c.attitude_AB = Eigen::Quaterniond(2, 0, 0, 0);
  CHECK(field_of([&] { make(good, 0.3, c); }) == "aero.carriage.attitude_AB");

  aero::slender_body_options o;
  o.gauss_points_per_segment = 0;
  CHECK(field_of([&] { make(good, 0.3, {}, o); }) == "aero.options.gauss_points_per_segment");
  o = {};
  o.viscous.eta = 1.5;
  CHECK(field_of([&] { make(good, 0.3, {}, o); }) == "aero.options.viscous.eta");

  CHECK(field_of([&] { model_t(good, 0.3, {}, std::shared_ptr<const uniform_flowfield>{}); }) ==
        "aero.flowfield");
}

TEST_CASE("The slender-body policy refuses a supersonic freestream and a flowfield computed for another airspeed when a run starts (report 002: subsonic method)",
          "[aero_store][inputs]") {
  auto m = make(aero::generic_store_geometry());  // flowfield for V = 100 m/s
  const auto mp = test::generic_store();
  const rigid_body_state<double> x0;
  auto f = test::flight_at_mach(1.2);
  CHECK(field_of([&] { m.initialise(run_context<double>{f, mp, x0, 0.0}); }) == "flight.mach");
  f = test::flight_at_mach(0.5);
  CHECK(field_of([&] { m.initialise(run_context<double>{f, mp, x0, 0.0}); }) ==
        "aero.flowfield.freestream_speed");
  f.airspeed = 100.0;
  CHECK_NOTHROW(m.initialise(run_context<double>{f, mp, x0, 0.0}));
  // A perturbation-free field (V = 0) fits any flight.
  model_t free(aero::generic_store_geometry(), 0.3, {}, uniform_flowfield(0.0));
  CHECK_NOTHROW(free.initialise(run_context<double>{test::generic_flight(), mp, x0, 0.0}));
}

TEST_CASE("The axial force is q_bar S_ref CA along -x_B and the carriage attitude maps to W through the aircraft incidence (report 002; aircraft_axes.hpp)",
          "[aero_store][policy]") {
  const auto f = test::generic_flight();
  const auto m = make(aero::generic_store_geometry(), 0.31);
  const auto c = test::coefficients_at(m, test::store_at(0.0), f, test::generic_store());
  CHECK(c.CA == Approx(0.31).epsilon(1e-14));  // at rest in W the store flies at V∞: q_bar = q∞
  CHECK(std::abs(c.CN) < 1e-14);
  CHECK(std::abs(c.Cm) < 1e-14);
  // Store aligned with the aircraft; aircraft at 4° incidence: the store is pitched 4° up in W.
  aero::carriage_placement cp;
  const auto q = cp.attitude_WB(4 * pi / 180, 0.0);
  const Eigen::Vector3d nose_W = q * Eigen::Vector3d::UnitX();
  CHECK(nose_W.z() == Approx(-std::sin(4 * pi / 180)).epsilon(1e-14));
  auto fa = f;
  fa.angle_of_attack = 4 * pi / 180;
  const auto x0 = cp.carriage_state(fa);
  CHECK(compute_airflow(x0, fa).alpha == Approx(4 * pi / 180).epsilon(1e-12));
}

}  // namespace STORESEP_UNITY_ID
