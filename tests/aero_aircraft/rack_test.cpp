// Ejector racks (TER, MER) as bodies of revolution with their carriage stations (report 002:
// "The TER rack ... has been approximated by a body of revolution"; report 003 §3.3: shoulder
// stores at 45°), the errors for stores that would overlap, and the rack with its shoulder
// stores in the aircraft flowfield as axial source distributions (report 002 Fig. 6's case:
// the flow below a TER with the bottom store missing).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "support/helpers.hpp"

#include "lattice_cases.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/geometry/ejector_rack.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::geometry;
using storesep::test::field_of_error;

namespace {
/// A store like the generic store (3.02 m, radius 0.254 m) and a TER beam (radius 0.1 m,
/// 4 m long) on a starboard pylon.
body_of_revolution store_shape() {
  body_of_revolution s;
  s.tangent_ogive_nose(0.762, 0.254).cylinder(1.75).frustum(0.508, 0.127);
  return s;
}
ejector_rack ter() {
  ejector_rack r;
  r.name = "TER";
  r.beam.tangent_ogive_nose(0.6, 0.1).cylinder(2.8).frustum(0.6, 0.05);
  r.nose_A = Eigen::Vector3d(-1.0, 3.3, 0.5);
  r.store_radius = 0.254;
  r.store_length = store_shape().length();
  r.store_nose_station = 0.3;
  r.clearance = 0.02;
  return r;
}
}  // namespace

TEST_CASE("A TER holds a bottom store below its beam and two shoulder stores beside it ejected at 45 deg, a MER two triplets in tandem (report 003 3.3)",
          "[aero_aircraft][geometry][rack]") {
  const ejector_rack r = ter();
  const double R = 0.254, c = 0.02, d = 0.1 + c + R, s45 = std::sqrt(0.5);
  REQUIRE(r.store_axis_distance() == Approx(d).epsilon(1e-15));
  const auto s = r.stations();
  REQUIRE(s.size() == 3);
  CHECK(s[0].name == "bottom");
  CHECK(s[1].name == "outboard shoulder");
  CHECK(s[2].name == "inboard shoulder");
  const Eigen::Vector3d axis = r.nose_A - Eigen::Vector3d(0.3, 0.0, 0.0);
  // bottom straight below the beam, touching it with the clearance; the shoulders (2R + c) from
  // the bottom store, up and to the side, the outboard one at +y (starboard rack)
  const double sep = 2 * R + c;
  CHECK((s[0].store_nose_A - (axis + Eigen::Vector3d(0, 0, d))).norm() < 1e-14);
  CHECK((s[1].store_nose_A - (axis + Eigen::Vector3d(0, sep * s45, d - sep * s45))).norm() < 1e-14);
  CHECK((s[2].store_nose_A - (axis + Eigen::Vector3d(0, -sep * s45, d - sep * s45))).norm() < 1e-14);
  CHECK(s[0].ejection_direction_A.isApprox(Eigen::Vector3d::UnitZ()));
  CHECK(s[1].roll_angle == Approx(0.25 * std::numbers::pi));
  CHECK(s[1].ejection_direction_A.isApprox(Eigen::Vector3d(0, s45, s45)));
  CHECK(s[2].ejection_direction_A.isApprox(Eigen::Vector3d(0, -s45, s45)));
  for (int i : {1, 2}) {
    const Eigen::Vector3d off = s[static_cast<std::size_t>(i)].store_nose_A - s[0].store_nose_A;
    CHECK(off.norm() == Approx(sep));                                                    // touching + clearance
    CHECK(std::abs(off.dot(s[static_cast<std::size_t>(i)].ejection_direction_A)) < 1e-14);  // slides past
    CHECK((s[static_cast<std::size_t>(i)].store_nose_A - axis).norm() >= 0.1 + R);          // outside the beam
  }

  ejector_rack port = ter();  // on the port side the outboard shoulder is at −y
  port.nose_A.y() = -3.3;
  CHECK(port.stations()[1].store_nose_A.y() < -3.3);

  ejector_rack mer = ter();
  mer.kind = rack_kind::mer;
  mer.beam = body_of_revolution{};
  mer.beam.tangent_ogive_nose(0.6, 0.1).cylinder(6.0).frustum(0.6, 0.05);
  mer.tandem_spacing = 3.2;
  const auto m = mer.stations();
  REQUIRE(m.size() == 6);
  CHECK(m[0].name == "forward bottom");
  CHECK(m[5].name == "aft inboard shoulder");
  for (int i = 0; i < 3; ++i)
    CHECK((m[static_cast<std::size_t>(i)].store_nose_A - m[static_cast<std::size_t>(i + 3)].store_nose_A -
           Eigen::Vector3d(3.2, 0, 0)).norm() < 1e-14);

  const placed_body beam = r.beam_body();
  CHECK(beam.kind == body_kind::rack);
  CHECK(beam.axis_point(1.0).isApprox(r.nose_A - Eigen::Vector3d(1.0, 0, 0)));
  const auto stores = r.stores(store_shape(), {1, 2});
  REQUIRE(stores.size() == 2);
  CHECK(stores[0].kind == body_kind::store);
  CHECK(stores[0].nose_A == s[1].store_nose_A);
  CHECK(stores[1].name == "TER inboard shoulder store");
}

TEST_CASE("Bad rack inputs throw invalid_input naming the field: stores inside the beam, negative clearance, short tandem spacing",
          "[aero_aircraft][geometry][rack][errors]") {
  {
    ejector_rack r = ter();  // a fat beam: the shoulder stores would be inside it
    r.beam = body_of_revolution{};
    r.beam.tangent_ogive_nose(0.6, 0.4).cylinder(2.8);
    CHECK(field_of_error([&] { (void)r.stations(); }) == "rack.store_radius");
  }
  {
    ejector_rack r = ter();
    r.clearance = -0.01;
    CHECK(field_of_error([&] { (void)r.stations(); }) == "rack.clearance");
  }
  {
    ejector_rack r = ter();
    r.shoulder_angle = 0.5 * std::numbers::pi;
    CHECK(field_of_error([&] { r.validate("aircraft.racks[0]"); }) == "aircraft.racks[0].shoulder_angle");
  }
  {
    ejector_rack r = ter();
    r.kind = rack_kind::mer;
    r.tandem_spacing = 2.0;  // shorter than the 3.02 m store
    CHECK(field_of_error([&] { (void)r.stations(); }) == "rack.tandem_spacing");
  }
  {
    ejector_rack r = ter();
    r.beam = body_of_revolution{};
    CHECK(field_of_error([&] { (void)r.stations(); }) == "rack.beam");
  }
  {
    const ejector_rack r = ter();
    body_of_revolution longer = store_shape();
    longer.cylinder(0.5);
    CHECK(field_of_error([&] { (void)r.stores(longer, {0}); }) == "rack.store_shape");
    CHECK(field_of_error([&] { (void)r.stores(store_shape(), {3}); }) == "rack.stations");
  }
}

TEST_CASE("A TER with its shoulder stores, bottom store missing, displaces the flow away from the rack without sidewash on the bottom station (report 002 TER flowfield, symmetry)",
          "[aero_aircraft][flowfield][rack]") {
  // Rack alone in axial flow (no wing: the configuration is symmetric about the rack's vertical
  // plane): on the empty bottom station's axis the sidewash vanishes by symmetry (to the
  // round-off of the tangency solve), and near the noses of the beam and the shoulder stores the
  // sources push the flow down and away from the rack (w > 0, z down), while the lattice of a
  // wing + pylon added above still meets flow tangency at its control points.
  ejector_rack r = ter();
  r.nose_A.y() = 0.0;  // on the centre line of this rack-only configuration
  aero::aircraft::aircraft_configuration c;
  c.bodies.push_back(r.beam_body());
  for (const placed_body& b : r.stores(store_shape(), {1, 2})) c.bodies.push_back(b);
  const aero::aircraft::aircraft_model m(c, 0.5);
  const double V = 170.0;
  const auto f = m.flowfield(V, 0.0);
  const rack_station bottom = r.stations()[0];
  double w_nose = 0.0, max_sidewash = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const Eigen::Vector3d p = bottom.store_nose_A - Eigen::Vector3d(3.0 * i / 20.0, 0, 0);
    const Eigen::Vector3d q = f.perturbation_velocity(p) / V;
    max_sidewash = std::max(max_sidewash, std::abs(q.y()));
    if (i <= 2) w_nose = std::max(w_nose, q.z());
  }
  INFO("max |v|/V on the bottom station " << max_sidewash << ", w/V near the nose " << w_nose);
  // the tangency solve is symmetric up to round-off in the assembled least squares
  CHECK(max_sidewash < 1e-9);
  CHECK(w_nose > 1e-3);

  // the same rack under the WL/AD pylon: the lattice still meets tangency to round-off
  const aero::aircraft::wlad_dimensions d;
  ejector_rack under = ter();
  under.nose_A = Eigen::Vector3d(d.pylon_leading_edge_x() + 0.5, d.pylon_station, d.pylon_depth + 0.1);
  aero::aircraft::wlad_options coarse;  // tangency to round-off holds for any panelling
  coarse.wing_chordwise_panels = 4;
  coarse.wing_spanwise_panels = 8;
  coarse.pylon_chordwise_panels = 4;
  coarse.pylon_spanwise_panels = 2;
  aero::aircraft::aircraft_configuration wp = aero::aircraft::wlad_wing_pylon(coarse);
  wp.bodies.push_back(under.beam_body());
  for (const placed_body& b : under.stores(store_shape(), {1, 2})) wp.bodies.push_back(b);
  const aero::aircraft::aircraft_model mw(wp, 0.5);
  CHECK(mw.flowfield(V, 2.0 * units::degree).tangency_residual() < 1e-10);
}

}  // namespace STORESEP_UNITY_ID
