// Aero model "synthesis" in case files (io/case_file/aero/synthesis.hpp): report 000's synthesis of
// computation and test data (aero/data_synthesis.hpp) with its four sources read as aero specs.
//  - the stated anchors, against a hand composition of the four sources each built alone from its
//    own case (an independent path through the case files): with the tunnel a constant C_T, the
//    carriage a constant C_C, the computation the slender body in report 000's coupled
//    full-potential flowfield and its freestream the slender body in the uniform flowfield,
//    C = C_C exactly at carriage, C = C_T + (C_cfd(pose) − C_cfd,free(pose)) for r ≥ D, and the
//    half blend C_C + (C_synth − C_C)/2 at r = D/√2 (w = S(1/2) = 1/2 exactly, data_synthesis.hpp);
//  - a source on its own reference geometry is rescaled to the tunnel's;
//  - hostile inputs, each refused naming the key path before any work;
//  - a trajectory run from a case file (the summary names the model), and the round trip.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "aero_store/store_query.hpp"
#include "case_fixtures.hpp"
#include "runner_fixtures.hpp"
#include "storesep/core/policy_hooks.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/parse.hpp"
#include "storesep/io/case_file/write.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::Contains;

/// full_potential_case_test.cpp's coarse wing, pylon and generic store at M 0.6 (SI), its aero
/// model replaced by the test's.
json store_case() {
  const double d = 1.6667 * units::foot, r = 0.5 * d;
  json c = json::parse(R"({
    "schema": "storesep-case/1",
    "name": "synthesis",
    "units": "SI",
    "store": {
      "mass": 907.185, "cg_from_nose": 1.41732,
      "inertia": {"Ixx": 27.116, "Iyy": 488.09, "Izz": 488.09},
      "reference": {"area": {"value": 2.18166, "unit": "ft^2"}, "length": {"value": 1.6667, "unit": "ft"}}
    },
    "flight": {"density": 0.53043, "airspeed": 200.0, "mach": 0.6, "angle_of_attack": 2},
    "ejector": {"model": "pistons", "pistons": [
      {"name": "forward piston", "station": 1.2375, "height_above_axis": 0.254, "force": 10675.7, "stroke": 0.1},
      {"name": "aft piston", "station": 1.7465, "height_above_axis": 0.254, "force": 42702.9, "stroke": 0.1}]},
    "aero": {"model": "none"},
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
  c["carriage"] = {{"cg_A", {-4.1402 - 1.016, 3.302, 0.3556 + r}}};
  return c;
}

const json tunnel_values = {{"CA", 0.31}, {"CY", 0.02}, {"CN", 0.07}, {"Cl", 0.004}, {"Cm", -0.05}, {"Cn", 0.011}};
const json carriage_values = {{"CA", 0.52}, {"CY", -0.48}, {"CN", 0.61}, {"Cl", -0.02}, {"Cm", -1.45}, {"Cn", 0.58}};

/// The slender body in report 000's coupled full-potential flowfield (full_potential_case_test.cpp's
/// cheap settings: 0.5 m cells, coarse aircraft panels).
json computed_fp() {
  return {{"model", "slender_body"},
          {"CA", 0.3},
          {"flowfield", {{"model", "full_potential"},
                         {"panel", {{"paneling", {{"surface", {{"chordwise", 4}}}}}}},
                         {"full_potential", {{"spacing", 0.5}, {"margin", 0.5}}}}}};
}
json slender_uniform() { return {{"model", "slender_body"}, {"CA", 0.3}, {"flowfield", {{"model", "uniform"}}}}; }

json synthesis_aero(double blend_radius) {
  return {{"model", "synthesis"},
          {"blend_radius", blend_radius},
          {"tunnel", {{"model", "constant"}, {"coefficients", tunnel_values}}},
          {"carriage", {{"model", "constant"}, {"coefficients", carriage_values}}},
          {"computed", computed_fp()},
          {"computed_freestream", slender_uniform()}};
}

case_spec parsed(const json& c) { return parse_case(c, ".", "test"); }
invalid_input parse_error(const json& c) {
  return test::thrown_by([&] { (void)parsed(c); });
}

/// A case's aero model, built and initialised at its carriage.
struct built_model {
  case_setup s;
  explicit built_model(const json& c) : s(build_case(parsed(c))) {
    const run_context<double> ctx{s.flight, s.store, s.carriage};
    hooks::initialise(s.aero, ctx);
  }
  aero_coefficients<double> at(const rigid_body_state<double>& x) const {
    return test::coefficients_at(s.aero, x, s.flight, s.store);
  }
};

/// The carriage pose displaced by `drop` [m] down (W z) and `aft` [m], pitched by `theta` [rad].
rigid_body_state<double> pose(const case_setup& s, double drop, double aft, double theta) {
  rigid_body_state<double> x = s.carriage;
  x.p_WB_W += Eigen::Vector3d(-aft, 0.0, drop);
  x.q_WB = x.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  return x;
}

std::array<double, 6> row(const aero_coefficients<double>& c) { return {c.CA, c.CY, c.CN, c.Cl, c.Cm, c.Cn}; }

}  // namespace

TEST_CASE("The synthesis from a case file meets its stated anchors against the sources built alone",
          "[case_file][synthesis]") {
  const double D = 0.5;  // [m]
  json c = store_case();
  c["aero"] = synthesis_aero(D);
  const built_model synth(c);
  INFO(synth.s.aero_description);
  CHECK_THAT(synth.s.aero_description, Contains("data synthesis (report 000"));
  CHECK_THAT(synth.s.aero_description, Contains("coupled full-potential flowfield"));

  // The independent path: each source as the case's own aero model, built alone.
  json t = store_case(), k = store_case(), m = store_case(), f = store_case();
  t["aero"] = {{"model", "constant"}, {"coefficients", tunnel_values}};
  k["aero"] = {{"model", "constant"}, {"coefficients", carriage_values}};
  m["aero"] = computed_fp();
  f["aero"] = slender_uniform();
  const built_model tunnel(t), carriage(k), cfd(m), cfd_free(f);

  // At carriage: the tunnel's carriage data exactly (w = 0).
  const rigid_body_state<double> x0 = synth.s.carriage;
  CHECK(row(synth.at(x0)) == row(carriage.at(x0)));

  // Beyond the blend radius (r = 0.6 m and 1.0 m > D, pitched): C_T + (C_cfd − C_cfd,free).
  // The same sources evaluated in the same order: equal to round-off (1e-12 relative).
  for (const auto& [drop, aft, theta] : {std::tuple{0.6, 0.0, 0.05}, std::tuple{0.8, 0.6, -0.1}}) {
    const rigid_body_state<double> x = pose(synth.s, drop, aft, theta);
    const auto got = row(synth.at(x)), T = row(tunnel.at(x)), M = row(cfd.at(x)), F = row(cfd_free.at(x));
    for (int i = 0; i < 6; ++i) {
      INFO("coefficient " << coefficient_names[i] << " at drop " << drop << " m");
      CHECK(got[i] == Approx(T[i] + (M[i] - F[i])).epsilon(1e-12).margin(1e-12));
    }
    // The increment is the aircraft's: not zero at these poses (the check could fail).
    CHECK(std::abs(M[2] - F[2]) > 1e-3);
  }

  // At r = D/√2 the half blend: C_C + (C_synth − C_C)/2 (w = S(1/2) = 1/2).
  const rigid_body_state<double> xh = pose(synth.s, D / std::sqrt(2.0), 0.0, 0.0);
  const auto got = row(synth.at(xh)), T = row(tunnel.at(xh)), M = row(cfd.at(xh)), F = row(cfd_free.at(xh)),
             C = row(carriage.at(xh));
  for (int i = 0; i < 6; ++i) {
    INFO("coefficient " << coefficient_names[i] << " at r = D/sqrt(2)");
    CHECK(got[i] == Approx(C[i] + 0.5 * (T[i] + (M[i] - F[i]) - C[i])).epsilon(1e-12).margin(1e-12));
  }
}

TEST_CASE("A source's validity warning reaches the run through the synthesis", "[case_file][synthesis]") {
  // The slender body in the vortex-lattice flowfield at M 0.95, above the configuration's
  // estimated critical Mach: the computation warns (the run's `validity_warnings` hook), and so
  // must the synthesis around it, once.
  json c = store_case();
  c["flight"]["airspeed"] = 293.004;
  c["flight"]["mach"] = 0.95;
  json m = c;
  m["aero"] = {{"model", "slender_body"}, {"CA", 0.3}, {"flowfield", {{"model", "vortex_lattice"}}}};
  c["aero"] = synthesis_aero(0.5);
  c["aero"]["computed"] = m["aero"];
  const built_model synth(c), cfd(m);
  const run_context<double> ctx{synth.s.flight, synth.s.store, synth.s.carriage};
  const std::vector<std::string> expected = hooks::validity_warnings(cfd.s.aero, ctx);
  REQUIRE_FALSE(expected.empty());
  CHECK_THAT(expected.front(), Contains("critical Mach"));
  CHECK(hooks::validity_warnings(synth.s.aero, ctx) == expected);
  CHECK(synth.s.warnings == cfd.s.warnings);  // the build's too (stderr and the summary)
}

TEST_CASE("A synthesis source on its own reference geometry is rescaled to the tunnel's",
          "[case_file][synthesis]") {
  // computed = computed_freestream (the slender body in the uniform flowfield, derived): the
  // increment is zero, so beyond D the synthesis is the tunnel data; a carriage source given on
  // twice the store's area and length is rescaled by S_src/S = 2 (forces) and S_src L_src/(S L) = 4
  // (moments) onto the tunnel's (the store's) reference (data_synthesis.hpp).
  json c = store_case();
  c["aero"] = {{"model", "synthesis"},
               {"blend_radius", 0.3},
               {"tunnel", {{"model", "constant"}, {"coefficients", tunnel_values}}},
               {"carriage", {{"model", "constant"}, {"coefficients", carriage_values}}},
               {"computed", slender_uniform()}};
  const case_spec spec = parsed(c);
  const double S = spec.store.reference_area, L = spec.store.reference_length;
  c["aero"]["carriage"]["reference"] = {{"area", 2 * S}, {"length", 2 * L}};
  const built_model synth(c);
  CHECK_THAT(synth.s.aero_description, Contains("derived: the computed model in the uniform flowfield"));
  CHECK(synth.s.aero.reference().area == S);
  const auto far = row(synth.at(pose(synth.s, 1.0, 0.0, 0.1)));
  for (int i = 0; i < 6; ++i)
    CHECK(far[i] == Approx(tunnel_values[coefficient_names[i]].get<double>()).epsilon(1e-12).margin(1e-14));
  const auto at_carriage = row(synth.at(synth.s.carriage));
  for (int i = 0; i < 6; ++i)
    CHECK(at_carriage[i] == Approx((i < 3 ? 2.0 : 4.0) * carriage_values[coefficient_names[i]].get<double>()).epsilon(1e-14));
}

TEST_CASE("Hostile synthesis inputs are refused before any work, naming the key", "[case_file][synthesis]") {
  const json tunnel = {{"model", "constant"}, {"coefficients", tunnel_values}};
  const json carriage = {{"model", "constant"}, {"coefficients", carriage_values}};
  const json good = {{"model", "synthesis"}, {"blend_radius", 0.5}, {"tunnel", tunnel}, {"carriage", carriage},
                     {"computed", slender_uniform()}};
  struct bad {
    const char* what;
    std::function<void(json&)> edit;
    const char* key;
    const char* says;
  };
  const std::vector<bad> cases = {
      {"missing tunnel", [](json& a) { a.erase("tunnel"); }, "aero.tunnel", "nothing (missing)"},
      {"missing carriage", [](json& a) { a.erase("carriage"); }, "aero.carriage", "nothing (missing)"},
      {"missing computed", [](json& a) { a.erase("computed"); }, "aero.computed", "nothing (missing)"},
      {"missing blend radius", [](json& a) { a.erase("blend_radius"); }, "aero.blend_radius", "nothing (missing)"},
      {"zero blend radius", [](json& a) { a["blend_radius"] = 0.0; }, "aero.blend_radius", "> 0"},
      {"negative blend radius", [](json& a) { a["blend_radius"] = -0.5; }, "aero.blend_radius", "> 0"},
      {"huge blend radius", [](json& a) { a["blend_radius"] = 1e6; }, "aero.blend_radius", "<= 100 m"},
      {"NaN blend radius (as a string)", [](json& a) { a["blend_radius"] = "NaN"; }, "aero.blend_radius", "string"},
      {"source not an object", [](json& a) { a["tunnel"] = 0.3; }, "aero.tunnel", "an object"},
      {"source without a model", [](json& a) { a["tunnel"].erase("model"); }, "aero.tunnel.model", "nothing (missing)"},
      {"unknown source model", [](json& a) { a["computed"]["model"] = "cfd++"; }, "aero.computed.model", "one of"},
      {"nested synthesis", [](json& a) { a["computed"] = a; }, "aero.computed.model", "a synthesis inside a synthesis"},
      {"carriage from a computation", [](json& a) { a["carriage"] = slender_uniform(); }, "aero.carriage.model",
       "is not a source for carriage"},
      {"time history as a source", [](json& a) { a["tunnel"] = {{"model", "coefficient_history"}, {"t", {0, 1}}}; },
       "aero.tunnel.model", "is not a source for tunnel"},
      {"damping in a source", [](json& a) { a["tunnel"]["damping"] = {{"Cmq", -50}}; }, "aero.tunnel.damping",
       "once, around the synthesis"},
      {"captive grid as a source",
       [](json& a) {
         a["tunnel"] = {{"model", "grid_table"}, {"captive_trajectory", true},
                        {"axes", {{{"name", "alpha"}, {"nodes", {0, 5}}}}}, {"values", {{0.3, 0, 0, 0, 0, 0}, {0.3, 0, 0.2, 0, 0, 0}}}};
       },
       "aero.tunnel.captive_trajectory", "false in a synthesis source"},
      {"tunnel slender body in the aircraft's field",
       [](json& a) { a["tunnel"] = slender_uniform(), a["tunnel"]["flowfield"]["model"] = "vortex_lattice"; },
       "aero.tunnel.flowfield.model", "\"uniform\""},
      {"no freestream for a grid computation",
       [](json& a) {
         a["computed"] = {{"model", "grid_table"}, {"axes", {{{"name", "dz"}, {"nodes", {0, 1}}}}},
                          {"values", {{0.3, 0, 0, 0, 0, 0}, {0.3, 0, 0.2, 0, 0, 0}}}};
       },
       "aero.computed_freestream", "required with \"grid_table\""},
      {"no freestream for the panel model", [](json& a) { a["computed"] = {{"model", "panel"}, {"CA", 0.3}}; },
       "aero.computed_freestream", "required with \"panel\""},
      {"unknown key in a source", [](json& a) { a["carriage"]["coefficent"] = 1; }, "aero.carriage.coefficent", ""},
      {"bad value inside a source", [](json& a) { a["carriage"]["coefficients"]["Cm"] = "x"; },
       "aero.carriage.coefficients.Cm", ""},
      {"bad source reference", [](json& a) { a["tunnel"]["reference"] = {{"area", -1}, {"length", 1}}; },
       "aero.tunnel.reference.area", "> 0"},
      {"a source's own check, under its key (the full-potential box's lower corner)",
       [](json& a) {
         a["computed"] = computed_fp();
         a["computed"]["flowfield"]["full_potential"]["box"] = {{"upper_A", {1, 1, 1}}};
       },
       "aero.computed.flowfield.full_potential.box.lower_A", "nothing (missing)"},
  };
  for (const bad& b : cases) {
    json c = store_case();
    c["aero"] = good;
    b.edit(c["aero"]);
    INFO(b.what << ": " << c["aero"].dump());
    const invalid_input e = parse_error(c);
    CHECK(e.field() == b.key);
    CHECK_THAT(std::string(e.what()), Contains(b.says));
  }
  // The good case parses (the refusals above are the edits').
  json c = store_case();
  c["aero"] = good;
  CHECK_NOTHROW(parsed(c));

  // A duplicate key is refused by the reader (its parser callback), naming it.
  const std::string text = R"({"model": "synthesis", "blend_radius": 0.5, "blend_radius": 0.7})";
  json base = store_case();
  std::string doc = base.dump();
  const std::string marker = "\"aero\":{\"model\":\"none\"}";
  REQUIRE(doc.find(marker) != std::string::npos);
  doc.replace(doc.find(marker), marker.size(), "\"aero\":" + text);
  const invalid_input dup = test::thrown_by([&] { (void)parse_case_text(doc, ".", "dup"); });
  CHECK(dup.field() == "aero.blend_radius");
  CHECK_THAT(std::string(dup.what()), Contains("a second time"));

  // A library-level refusal at build time is named under the source's key: grid nodes that do
  // not increase are found by the table's constructor.
  c["aero"]["tunnel"] = {{"model", "grid_table"}, {"axes", {{{"name", "alpha"}, {"nodes", {5, 0}}}}},
                         {"values", {{0.3, 0, 0, 0, 0, 0}, {0.3, 0, 0.2, 0, 0, 0}}}};
  const invalid_input grid = test::thrown_by([&] { (void)build_case(parsed(c)); });
  CHECK_THAT(grid.field(), Contains("aero.tunnel."));

  // Imperial units at the boundary: the blend radius in feet.
  json u = test::valid_case();  // ft-slug-lbf
  u["aero"] = {{"model", "synthesis"}, {"blend_radius", 1.5}, {"tunnel", tunnel}, {"carriage", carriage},
               {"computed", {{"model", "grid_table"}, {"axes", {{{"name", "dz"}, {"nodes", {0, 1}}}}},
                             {"values", {{0.3, 0, 0, 0, 0, 0}, {0.3, 0, 0.2, 0, 0, 0}}}}},
               {"computed_freestream", tunnel}};
  CHECK(std::get<synthesis_spec>(parsed(u).aero).blend_radius == Approx(1.5 * 0.3048).epsilon(1e-15));
}

TEST_CASE("A trajectory runs from a synthesis case file, and the case survives the round trip",
          "[case_file][synthesis]") {
  json c = store_case();
  c["aero"] = synthesis_aero(0.3);
  c["aero"]["damping"] = {{"Cmq", -40}};
  const case_spec spec = parsed(c);
  // The round trip: parse, write, parse gives the same spec, and the writer is a fixed point.
  const json written = to_json(spec);
  CHECK(parse_case(written, ".", "again") == spec);
  CHECK(to_json(parse_case(written, ".", "again")).dump() == written.dump());
  CHECK(written["aero"].contains("computed_freestream"));  // given here, so written

  test::temp_dir dir;
  const std::filesystem::path file = dir.write("synthesis.json", c.dump(2));
  const test::run_outcome r = test::run_in_process(file, dir.path() / "out");
  INFO(r.out << r.err);
  REQUIRE(r.code == io::output::ok);
  json s;
  std::ifstream(dir.path() / "out" / "summary.json") >> s;
  CHECK(s["status"] == "reached_end_time");
  CHECK(s["aero_model"] == "synthesis");
  CHECK_THAT(s["aero_description"].get<std::string>(), Contains("data synthesis (report 000"));
  CHECK_THAT(r.out, Contains("synthesis"));
}

}  // namespace STORESEP_UNITY_ID
