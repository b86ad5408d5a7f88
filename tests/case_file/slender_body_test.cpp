// Report 002's engineering aero model in case files: aero model "slender_body" with the store's
// geometry (store.geometry), the aircraft (aircraft) and the flowfield choice (aero.flowfield).
// Round trip; one test per class of bad input, each naming its key path before anything runs;
// the runner's critical-Mach warning (stderr, summary.json); and a freestream case giving the
// same coefficients as `slender_body_aero` built directly in C++.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "aero_store/store_query.hpp"
#include "case_fixtures.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/case_file/write.hpp"
#include "storesep/io/output/run_case.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::Contains;

/// The generic store (aero/store/generic_store.hpp) in SI, released from a coarse WL/AD-like wing
/// and pylon (aero/aircraft/wlad_configuration.hpp's dimensions, few panels: a fast test).
json slender_case() {
  const double d = 1.6667 * units::foot, r = 0.5 * d;
  json c = json::parse(R"({
    "schema": "storesep-case/1",
    "name": "slender",
    "units": "SI",
    "store": {
      "mass": 907.185, "cg_from_nose": 1.41732,
      "inertia": {"Ixx": 27.116, "Iyy": 488.09, "Izz": 488.09},
      "reference": {"area": {"value": 2.18166, "unit": "ft^2"}, "length": {"value": 1.6667, "unit": "ft"}}
    },
    "flight": {"density": 0.53043, "airspeed": 293.004, "mach": 0.95},
    "ejector": {"model": "pistons", "pistons": [
      {"name": "forward piston", "station": 1.2375, "height_above_axis": 0.254, "force": 10675.7, "stroke": 0.1},
      {"name": "aft piston", "station": 1.7465, "height_above_axis": 0.254, "force": 42702.9, "stroke": 0.1}]},
    "aero": {"model": "slender_body", "CA": 0.3,
             "flowfield": {"model": "grid", "spacing": 0.2, "drop_distance": 0.5, "lateral_half_width": 0.4}},
    "aircraft": {
      "surfaces": [
        {"name": "wing", "kind": "wing", "mirrored": true, "chordwise_panels": 4, "spanwise_panels": 8,
         "spanwise_spacing": "half_cosine_tip",
         "sections": [
           {"leading_edge_A": [0, 0, 0], "chord": 7.62, "airfoil": {"name": "NACA 64A010"}},
           {"leading_edge_A": [-3.302, 3.302, 0], "chord": 4.318, "airfoil": {"name": "NACA 64A010"}},
           {"leading_edge_A": [-6.604, 6.604, 0], "chord": 1.016, "airfoil": {"name": "NACA 64A010"}}]},
        {"name": "pylon", "kind": "pylon", "mirrored": true, "chordwise_panels": 3, "spanwise_panels": 2,
         "sections": [
           {"leading_edge_A": [-4.1402, 3.302, 0], "chord": 2.032,
            "airfoil": {"thickness": "ogive_flat_ogive", "thickness_ratio": 0.1}},
           {"leading_edge_A": [-4.1402, 3.302, 0.3556], "chord": 2.032,
            "airfoil": {"thickness": "ogive_flat_ogive", "thickness_ratio": 0.1}}]}]
    },
    "integrator": "classic_rk4",
    "step_controller": {"model": "fixed", "dt": 5e-4},
    "termination": {"end_time": 0.02}
  })");
  c["store"]["geometry"] = {
      {"body", json::array({{{"shape", "tangent_ogive_nose"}, {"length", 0.762}, {"radius", r}},
                            {{"shape", "cylinder"}, {"length", 1.524}},
                            {{"shape", "tangent_ogive_boattail"}, {"length", 0.7366}, {"radius", 0.1524}}})},
      {"fins", json::array({{{"count", 4},
                             {"orientation", "x"},
                             {"root_chord", 0.38},
                             {"tip_chord", 0.10},
                             {"semispan", 0.28},
                             {"leading_edge_sweep", 45},
                             {"root_leading_edge_station", 0.762 + 1.524 + 0.7366 - 0.38}}})}};
  // Store top on the pylon's lower edge, CG under the pylon's mid-chord (wlad_configuration.hpp).
  c["carriage"] = {{"cg_A", {-4.1402 - 1.016, 3.302, 0.3556 + r}}};
  return c;
}

case_spec parsed(const json& c) { return parse_case(c, ".", "test"); }
void load(const json& c) { (void)build_case(parsed(c)); }
invalid_input error_of(const json& c) { return test::thrown_by([&] { load(c); }); }

}  // namespace

TEST_CASE("A slender-body case is valid and builds report 002's model on the grid", "[case_file][slender_body]") {
  const case_spec spec = parsed(slender_case());
  REQUIRE(std::holds_alternative<slender_body_spec>(spec.aero));
  CHECK(std::get<slender_body_spec>(spec.aero).flowfield.model == flowfield_kind::grid);
  REQUIRE(spec.aircraft);
  CHECK(spec.aircraft->surfaces.size() == 2);
  // "NACA 64A010" is the uncambered 64A section, 10 % thick.
  CHECK(spec.aircraft->surfaces[0].sections[0].airfoil.thickness == thickness_form::naca_64a);
  CHECK(spec.aircraft->surfaces[0].sections[0].airfoil.thickness_ratio == Approx(0.10));
  CHECK(spec.store.geometry->fins[0].leading_edge_sweep == Approx(std::numbers::pi / 4));
  const case_setup s = build_case(spec);
  CHECK_THAT(s.aero_description, Contains("precomputed grid"));
  REQUIRE(s.critical_mach);
  CHECK(*s.critical_mach > 0.5);
  CHECK(*s.critical_mach < 0.95);
}

TEST_CASE("Slender-body cases survive parse, write, parse unchanged (every flowfield, bodies, airfoil forms)",
          "[case_file][slender_body][round_trip]") {
  json c = slender_case();
  // Everything optional given: options, a cambered and an explicit section, a dummy store body,
  // model options, a "+" fin set.
  c["aero"]["options"] = {{"viscous_crossflow", false}, {"crossflow_eta", 0.7}, {"buoyancy", false},
                          {"rotation_terms", true}, {"fin_body_interference", false},
                          {"gauss_points_per_segment", 4}, {"afterbody", "slender_body_to_base"},
                          {"jorgensen_cos_half_alpha", false}};
  c["aircraft"]["surfaces"][0]["sections"][2]["airfoil"] = {
      {"thickness", "naca_four_digit"}, {"thickness_ratio", 0.12}, {"closed_trailing_edge", false},
      {"camber", "naca_four_digit"}, {"max_camber", 0.02}, {"max_camber_position", 0.4}};
  c["aircraft"]["surfaces"][0]["sections"][1]["incidence"] = 1.5;
  c["aircraft"]["bodies"] = json::array({{{"name", "dummy_store"}, {"kind", "store"},
                                          {"profile", json::array({{{"shape", "conical_nose"}, {"length", 0.5}, {"radius", 0.25}},
                                                                   {{"shape", "cylinder"}, {"length", 1.5}},
                                                                   {{"shape", "frustum"}, {"length", 0.5}, {"radius", 0.1}}})},
                                          {"nose_A", {-3.7, -3.302, 0.61}}}});
  c["aircraft"]["options"] = {{"vortex_core_fraction", 0.05}, {"body_segments", 20}, {"fuselage_images", false}};
  c["store"]["geometry"]["fins"][0]["orientation"] = "+";
  for (const char* model : {"grid", "vortex_lattice", "uniform"}) {
    INFO(model);
    json v = c;
    v["aero"]["flowfield"] = {{"model", model}};
    const case_spec original = parsed(v);
    const json written = to_json(original);
    const case_spec again = parse_case(written, ".", "unused");
    CHECK(again == original);
    CHECK(to_json(again).dump() == written.dump());
  }
  // The written case builds the same model: equal coefficients at an incidence.
  const case_spec original = parsed(c);
  const case_spec again = parse_case(to_json(original), ".", "unused");
  const case_setup a = build_case(original), b = build_case(again);
  const auto x = test::store_at(0.1, 0.05, Eigen::Vector3d(0.1, 0.2, -0.1));
  const auto ca = test::coefficients_at(a.aero, x, a.flight, a.store);
  const auto cb = test::coefficients_at(b.aero, x, b.flight, b.store);
  CHECK(ca.CN == cb.CN);
  CHECK(ca.Cm == cb.Cm);
  CHECK(ca.Cn == cb.Cn);
}

TEST_CASE("A negative or zero chord is refused with its key path", "[case_file][slender_body][bad_input]") {
  json c = slender_case();
  c["aircraft"]["surfaces"][0]["sections"][1]["chord"] = -1.0;
  invalid_input e = error_of(c);
  CHECK(e.field() == "aircraft.surfaces[0].sections[1].chord");
  CHECK_THAT(e.what(), Contains("a chord > 0"));

  c = slender_case();
  c["store"]["geometry"]["fins"][0]["root_chord"] = 0.0;
  CHECK(error_of(c).field() == "store.geometry.fins[0].root_chord");

  c = slender_case();
  c["store"]["geometry"]["fins"][0]["tip_chord"] = 0.5;  // longer than the root
  CHECK(error_of(c).field() == "store.geometry.fins[0].tip_chord");
}

TEST_CASE("Zero fins, or a fin set off the body, are refused", "[case_file][slender_body][bad_input]") {
  json c = slender_case();
  c["store"]["geometry"]["fins"][0]["count"] = 0;
  invalid_input e = error_of(c);
  CHECK(e.field() == "store.geometry.fins[0].count");
  CHECK_THAT(e.what(), Contains("1 to 8"));

  c = slender_case();
  c["store"]["geometry"]["fins"][0]["orientation"] = "y";
  CHECK(error_of(c).field() == "store.geometry.fins[0].orientation");

  c = slender_case();
  c["store"]["geometry"]["fins"][0]["root_leading_edge_station"] = 2.9;  // overhangs the base
  CHECK(error_of(c).field() == "store.geometry.fins[0].root_chord");
}

TEST_CASE("A bad body profile is refused at the segment's key path", "[case_file][slender_body][bad_input]") {
  json c = slender_case();
  c["store"]["geometry"]["body"][0]["shape"] = "cylinder";
  CHECK(error_of(c).field() == "store.geometry.body[0].shape");

  c = slender_case();
  c["store"]["geometry"]["body"][2]["radius"] = 0.4;  // a "boattail" that grows
  invalid_input e = error_of(c);
  CHECK(e.field() == "store.geometry.body[2].radius");
  CHECK_THAT(e.what(), Contains("below the current radius"));

  c = slender_case();
  c["store"]["geometry"]["body"][1]["length"] = -1.524;
  CHECK(error_of(c).field() == "store.geometry.body[1].length");

  c = slender_case();
  c["store"]["geometry"]["body"][1]["radius"] = 0.3;  // a cylinder keeps the current radius
  CHECK(error_of(c).field() == "store.geometry.body[1].radius");
}

TEST_CASE("A store inside the pylon at carriage is refused before anything runs (carriage clearance)",
          "[case_file][slender_body][bad_input]") {
  json c = slender_case();
  c["carriage"]["cg_A"][2] = c["carriage"]["cg_A"][2].get<double>() - 0.05;  // 5 cm up into the pylon
  invalid_input e = error_of(c);
  CHECK(e.field() == "carriage.cg_A");
  CHECK_THAT(e.what(), Contains("surface 'pylon'"));
  CHECK_THAT(e.what(), Contains("0.05"));

  // Up into the wing (and through the pylon): the worst surface is named.
  c = slender_case();
  c["carriage"]["cg_A"][2] = 0.1;
  CHECK(error_of(c).field() == "carriage.cg_A");

  // Touching is clearance; a store moved 1 cm down is clear too.
  c = slender_case();
  CHECK_NOTHROW(load(c));
  c["carriage"]["cg_A"][2] = c["carriage"]["cg_A"][2].get<double>() + 0.01;
  CHECK_NOTHROW(load(c));
}

TEST_CASE("An unknown flowfield or airfoil name, a bad grid and misplaced keys are refused",
          "[case_file][slender_body][bad_input]") {
  json c = slender_case();
  c["aero"]["flowfield"]["model"] = "panel_method";
  invalid_input e = error_of(c);
  CHECK(e.field() == "aero.flowfield.model");
  CHECK_THAT(e.what(), Contains("\"vortex_lattice\""));

  c = slender_case();
  c["aero"]["flowfield"]["spacing"] = -0.1;
  CHECK(error_of(c).field() == "aero.flowfield.spacing");

  c = slender_case();
  c["aero"]["flowfield"] = {{"model", "uniform"}, {"spacing", 0.1}};  // a grid key without a grid
  CHECK(error_of(c).field() == "aero.flowfield.spacing");

  c = slender_case();
  c["aircraft"]["surfaces"][0]["sections"][0]["airfoil"] = {{"name", "Clark Y"}};
  CHECK(error_of(c).field() == "aircraft.surfaces[0].sections[0].airfoil.name");

  c = slender_case();
  c["store"]["geometry"]["fins"][0]["sweep"] = 45;  // misspelt leading_edge_sweep
  CHECK(error_of(c).field() == "store.geometry.fins[0].sweep");

  c = slender_case();
  c["aero"].erase("CA");
  CHECK(error_of(c).field() == "aero.CA");
}

TEST_CASE("What the slender-body model needs is required, and its damping is not counted twice",
          "[case_file][slender_body][bad_input]") {
  json c = slender_case();
  c.erase("aircraft");
  invalid_input e = error_of(c);
  CHECK(e.field() == "aircraft");
  CHECK_THAT(e.what(), Contains("\"grid\" needs it"));
  c["aero"]["flowfield"] = {{"model", "uniform"}};  // the freestream needs no aircraft
  CHECK_NOTHROW(load(c));

  c = slender_case();
  c["carriage"].erase("cg_A");
  CHECK(error_of(c).field() == "carriage.cg_A");

  c = slender_case();
  c["store"].erase("geometry");
  CHECK(error_of(c).field() == "store.geometry");

  c = slender_case();
  c["aero"]["damping"] = {{"Cmq", -100}};
  CHECK(error_of(c).field() == "aero.damping");
  c["aero"]["options"] = {{"rotation_terms", false}};  // handbook damping instead of the model's
  CHECK_NOTHROW(parsed(c));
}

TEST_CASE("An aircraft the lattice cannot take is refused with the library's key path",
          "[case_file][slender_body][bad_input]") {
  // Without the wing section at the pylon station the pylon's root falls inside a wing panel.
  json c = slender_case();
  c["aircraft"]["surfaces"][0]["sections"].erase(1);
  invalid_input e = error_of(c);
  CHECK(e.field() == "aircraft.surfaces[1].sections[0].leading_edge_A");
  CHECK_THAT(e.what(), Contains("panel edge"));

  c = slender_case();
  c["aircraft"]["surfaces"][0]["sections"][1]["leading_edge_A"] = {-3.302, -1.0, 0};  // folds back
  CHECK(error_of(c).field().rfind("aircraft.surfaces[0]", 0) == 0);
}

TEST_CASE("A freestream slender-body case gives the coefficients of slender_body_aero built directly "
          "(aero/store/generic_store.hpp)",
          "[case_file][slender_body]") {
  json c = slender_case();
  c["aero"]["flowfield"] = {{"model", "uniform"}};
  c.erase("aircraft");
  const case_setup s = build_case(parsed(c));

  aero::carriage_placement carriage;
  carriage.cg_A = Eigen::Vector3d(c["carriage"]["cg_A"][0], c["carriage"]["cg_A"][1], c["carriage"]["cg_A"][2]);
  const aero::slender_body_aero<double, aero::uniform_flowfield> direct(
      aero::generic_store_geometry(), 0.3, carriage, aero::uniform_flowfield(s.flight.airspeed));
  CHECK(s.store.cg_from_reference_B().x() == Approx(-1.41732));
  for (const auto& x : {test::store_at(0.0), test::store_at(0.12), test::store_at(-0.05, 0.08),
                        test::store_at(0.3, -0.1, Eigen::Vector3d(0.5, -1.0, 0.7))}) {
    const auto a = test::coefficients_at(s.aero, x, s.flight, s.store);
    const auto b = test::coefficients_at(direct, x, s.flight, s.store);
    INFO("CN " << a.CN << " / " << b.CN << ", Cm " << a.Cm << " / " << b.Cm);
    CHECK(a.CA == Approx(b.CA).epsilon(1e-12));
    CHECK(a.CN == Approx(b.CN).epsilon(1e-12).margin(1e-14));
    CHECK(a.CY == Approx(b.CY).epsilon(1e-12).margin(1e-14));
    CHECK(a.Cl == Approx(b.Cl).epsilon(1e-12).margin(1e-14));
    CHECK(a.Cm == Approx(b.Cm).epsilon(1e-12).margin(1e-14));
    CHECK(a.Cn == Approx(b.Cn).epsilon(1e-12).margin(1e-14));
  }
  // Not trivially zero: the store at 0.12 rad has a normal force and the axial force is CA.
  const auto c12 = test::coefficients_at(s.aero, test::store_at(0.12), s.flight, s.store);
  CHECK(c12.CN > 0.1);
  CHECK(c12.CA == Approx(0.3));
}

namespace {
const policy_registry& rk4_fixed_registry() { return case_registry(); }  // holds classic_rk4 x fixed
struct run_outcome {
  int code;
  std::string out, err;
  json summary;
};
run_outcome run(const json& c, const test::temp_dir& dir, const std::string& name) {
  io::output::run_request req;
  req.case_file = dir.write(name + ".json", c.dump(2));
  req.out_dir = dir.path() / name;
  req.quiet = true;
  std::ostringstream out, err;
  run_outcome r{io::output::run_case(req, rk4_fixed_registry(), out, err), out.str(), err.str(), {}};
  std::ifstream(dir.path() / name / "summary.json") >> r.summary;
  return r;
}
}  // namespace

TEST_CASE("The runner warns when the flight Mach number exceeds the configuration's critical Mach "
          "(stderr and summary.json), and not below it",
          "[case_file][slender_body][runner]") {
  test::temp_dir dir;
  const run_outcome hi = run(slender_case(), dir, "m095");
  INFO(hi.out << hi.err);
  REQUIRE(hi.code == io::output::ok);
  CHECK_THAT(hi.err, Contains("WARNING: M 0.95 exceeds the configuration's estimated critical Mach"));
  CHECK_THAT(hi.err, Contains("results are outside its validity"));
  REQUIRE(hi.summary["warnings"].size() == 1);
  CHECK_THAT(hi.summary["warnings"][0].get<std::string>(), Contains("valid only below it"));
  CHECK(hi.summary["aero_model"] == "slender_body");
  const double Mcrit = hi.summary["critical_mach_estimate"];
  CHECK(Mcrit < 0.95);

  // Below the estimate: same case at M 0.5 (same density and speed of sound), no warning.
  json c = slender_case();
  c["flight"]["airspeed"] = 293.004 * 0.5 / 0.95;
  c["flight"]["mach"] = 0.5;
  const run_outcome lo = run(c, dir, "m05");
  INFO(lo.out << lo.err);
  REQUIRE(lo.code == io::output::ok);
  CHECK(0.5 < lo.summary["critical_mach_estimate"].get<double>());
  CHECK_THAT(lo.err, !Contains("WARNING"));
  CHECK(lo.summary["warnings"].empty());
}

}  // namespace STORESEP_UNITY_ID
