// The slender-body flowfield "full_potential" in case files (io/case_file/build_full_potential.hpp):
// report 000's coupled field of the aircraft (panels plus the field's nonlinear volume sources,
// aero/full_potential/field_panel_solver.hpp), directly and through the grid. A coarse WL/AD-like
// wing and pylon (slender_body_test.cpp's), few panels and a coarse box: the whole file is cheap.
//  - the case loads, builds, and says what the coupling did;
//  - hostile inputs are refused before any work, naming the key, the value and what was expected;
//  - the linear limit ("nonlinear": false, G ≡ 0) is the panel flowfield exactly (the wiring);
//  - at M 0.3 the nonlinear field differs from the panels' by O(M² q'/V) only;
//  - the grid over the field reproduces its direct evaluation within the grid's path tolerance.

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "aero_store/store_query.hpp"
#include "case_fixtures.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_full_potential.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/parse.hpp"
#include "storesep/io/case_file/write.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::Contains;

/// The coarse wing, pylon and generic store of slender_body_test.cpp, in the coupled field at M 0.6.
json fp_case() {
  const double d = 1.6667 * units::foot, r = 0.5 * d;
  json c = json::parse(R"({
    "schema": "storesep-case/1",
    "name": "fp",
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
    "aero": {"model": "slender_body", "CA": 0.3,
             "flowfield": {"model": "full_potential",
                           "panel": {"paneling": {"surface": {"chordwise": 4}}},
                           "full_potential": {"spacing": 0.5, "margin": 0.5}}},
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
  // The Release spacing under the sanitizers too: 1 m leaves fewer than 4 cells in z.
  c["aero"]["flowfield"]["full_potential"]["spacing"] = 0.5 /* the Release value: 1 m leaves fewer than 4 cells in z */;
  return c;
}

json& fp_settings(json& c) { return c["aero"]["flowfield"]["full_potential"]; }
case_spec parsed(const json& c) { return parse_case(c, ".", "test"); }
invalid_input error_of(const json& c) {
  return test::thrown_by([&] { (void)build_case(parsed(c)); });
}

/// The store's coefficients at carriage and at two poses below it (0.3 m, 0.6 m; pitched).
std::vector<aero_coefficients<double>> store_loads(const case_setup& s) {
  std::vector<aero_coefficients<double>> out;
  for (double drop : {0.0, 0.3, 0.6}) {
    rigid_body_state<double> x = s.carriage;
    x.p_WB_W.z() += drop;
    x.q_WB = x.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * drop * 0.1, Eigen::Vector3d::UnitY()));
    out.push_back(test::coefficients_at(s.aero, x, s.flight, s.store));
  }
  return out;
}

}  // namespace

TEST_CASE("A case with the coupled full-potential flowfield loads, builds and reports the coupling",
          "[case_file][case_fp]") {
  const json c = fp_case();
  const case_spec spec = parsed(c);
  const flowfield_spec& f = std::get<slender_body_spec>(spec.aero).flowfield;
  REQUIRE(f.model == flowfield_kind::full_potential);
  REQUIRE(f.full_potential);
  CHECK(f.full_potential->spacing == 0.5 /* the Release value: 1 m leaves fewer than 4 cells in z */);
  // The written spec reads back to the same spec (the keys are listed like "panel"'s).
  const json written = to_json(spec);
  CHECK(parse_case(written, ".", "again") == spec);
  CHECK(written["aero"]["flowfield"]["full_potential"]["margin"] == 0.5);

  const case_setup s = build_case(spec);
  INFO(s.aero_description);
  CHECK_THAT(s.aero_description, Contains("coupled full-potential flowfield"));
  CHECK_THAT(s.aero_description, Contains("outer iterations (converged"));
  CHECK_THAT(s.aero_description, Contains("max local Mach"));
  CHECK_THAT(s.aero_description, Contains("evaluated directly"));
  // The store's loads are finite (and not the freestream's: the wing and pylon are there).
  const auto loads = store_loads(s);
  for (const auto& l : loads) CHECK(std::isfinite(l.CN));
}

TEST_CASE("The band_newton key round-trips and switches the band field to Newton", "[case_file][case_fp]") {
  // Newton and Picard converge to one discrete field (band_field.hpp "Newton": the fields within
  // 1e-8 of each other), so the coupled loads agree to the outer loop's own tolerance: the store's
  // coefficients within 1e-3 (the load tolerance 1e-4 of the aircraft's loads, relayed through
  // the field to the store). The description names the mode.
  json c = fp_case();
  const case_spec picard = parsed(c);
  CHECK_FALSE(std::get<slender_body_spec>(picard.aero).flowfield.full_potential_settings().band_newton);
  fp_settings(c)["band_newton"] = true;
  fp_settings(c)["band_picard_steps"] = 1;
  const case_spec newton = parsed(c);
  CHECK(std::get<slender_body_spec>(newton.aero).flowfield.full_potential_settings().band_newton);
  CHECK(std::get<slender_body_spec>(newton.aero).flowfield.full_potential_settings().band_picard_steps == 1);
  CHECK(to_json(newton)["aero"]["flowfield"]["full_potential"]["band_newton"] == true);
  CHECK(to_json(newton)["aero"]["flowfield"]["full_potential"]["band_picard_steps"] == 1);
  CHECK(parse_case(to_json(newton), ".", "again") == newton);
  const case_setup a = build_case(picard), b = build_case(newton);
  CHECK_THAT(b.aero_description, Contains("band Newton after 1 Picard steps"));
  const auto la = store_loads(a), lb = store_loads(b);
  for (std::size_t i = 0; i < la.size(); ++i) {
    INFO("pose " << i << ": CN " << la[i].CN << " vs " << lb[i].CN << ", Cm " << la[i].Cm << " vs " << lb[i].Cm);
    CHECK(std::abs(la[i].CN - lb[i].CN) <= 1e-3);
    CHECK(std::abs(la[i].Cm - lb[i].Cm) <= 1e-3);
    CHECK(std::abs(la[i].CY - lb[i].CY) <= 1e-3);
  }
}

TEST_CASE("Hostile full-potential settings are refused before any work, naming the key", "[case_file][case_fp]") {
  const std::string fp = "aero.flowfield.full_potential.";
  {
    json c = fp_case();
    fp_settings(c)["band_newton"] = 1;
    const invalid_input e = error_of(c);
    CHECK(e.field() == fp + "band_newton");
    CHECK_THAT(e.what(), Contains("true or false"));
  }
  {
    json c = fp_case();
    fp_settings(c)["band_picard_steps"] = 11;
    const invalid_input e = error_of(c);
    CHECK(e.field() == fp + "band_picard_steps");
  }
  {
    json c = fp_case();
    fp_settings(c)["spacings"] = 0.5;
    const invalid_input e = error_of(c);
    CHECK(e.field() == fp + "spacings");
  }
  {
    json c = fp_case();
    fp_settings(c)["spacing"] = -0.5;
    const invalid_input e = error_of(c);
    CHECK(e.field() == fp + "spacing");
    CHECK_THAT(e.what(), Contains("a cell edge h > 0"));
  }
  {
    json c = fp_case();
    fp_settings(c)["bias"] = {{"coefficient", 5.0}};
    const invalid_input e = error_of(c);
    CHECK(e.field() == fp + "bias.coefficient");
    CHECK_THAT(e.what(), Contains("[0, 4]"));
  }
  {
    json c = fp_case();
    fp_settings(c)["bias"] = {{"switching_mach", 0.2}};
    CHECK(error_of(c).field() == fp + "bias.switching_mach");
  }
  {
    json c = fp_case();
    fp_settings(c)["relaxation"] = 0.0;
    CHECK(error_of(c).field() == fp + "relaxation");
  }
  {
    json c = fp_case();
    fp_settings(c)["max_outer_iterations"] = 2.5;
    CHECK(error_of(c).field() == fp + "max_outer_iterations");
  }
  {
    json c = fp_case();
    fp_settings(c)["unconverged"] = "ignore";
    CHECK(error_of(c).field() == fp + "unconverged");
  }
  {
    json c = fp_case();
    fp_settings(c)["box"] = {{"lower_A", {-8, -7, -1}}};
    CHECK(error_of(c).field() == fp + "box.upper_A");
    fp_settings(c)["box"]["upper_A"] = {1, 7, -2};
    const invalid_input e = error_of(c);
    CHECK(e.field() == fp + "box.upper_A");
    CHECK_THAT(e.what(), Contains("above lower_A's z"));
  }
  {
    // The cell budget: refused naming the cells the box would need, before any solve (the
    // 5 cm box of 5e7 cells would take minutes to classify and tens of GB).
    json c = fp_case();
    fp_settings(c)["spacing"] = 0.05;
    const auto t0 = std::chrono::steady_clock::now();
    const invalid_input e = error_of(c);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(e.field() == fp + "spacing");
    CHECK_THAT(e.what(), Contains("this box needs"));
    CHECK_THAT(e.what(), Contains("max_cells = 1000000"));
    CHECK(seconds < 2.0);
  }
  {
    // A duplicate key (the reader's own check).
    const std::string text = to_json(parsed(fp_case())).dump();
    const std::string key = "\"spacing\":" + json(0.5 /* the Release value: 1 m leaves fewer than 4 cells in z */).dump();
    std::string twice = text;
    const std::size_t at = twice.find("\"full_potential\":{");
    REQUIRE(at != std::string::npos);
    twice.insert(at + std::string("\"full_potential\":{").size(), key + ",");
    const invalid_input e = test::thrown_by([&] { (void)parse_case_text(twice); });
    CHECK(e.field() == fp + "spacing");
    CHECK_THAT(e.what(), Contains("a second time"));
  }
  {
    // Supersonic flight: named.
    json c = fp_case();
    c["flight"]["mach"] = 1.2;
    CHECK(error_of(c).field() == "flight.mach");
  }
}

TEST_CASE("The linear limit of the coupled flowfield is the panel flowfield (the wiring)", "[case_file][case_fp]") {
  // "nonlinear": false makes the field's operator L_PG exactly: G ≡ 0, the loop stops after one
  // panel solve (field_panel_solver.hpp), which is the panel method's own solve(onset), and the
  // volume field has no sources. So the store's loads in it must equal those in the panel
  // flowfield (the same paneling) to round-off: a wrong frame, speed or placement in the wiring
  // would show. At M 0.3 with the nonlinear field the difference is the coupling's own,
  // O(M² q'/V) of the loads.
  json c = fp_case();
  fp_settings(c)["nonlinear"] = false;
  json p = c;
  p["aero"]["flowfield"].erase("full_potential");
  p["aero"]["flowfield"]["model"] = "panel";
  const case_setup fp = build_case(parsed(c)), pn = build_case(parsed(p));
  CHECK_THAT(fp.aero_description, Contains("1 outer iterations (converged"));
  const auto a = store_loads(fp), b = store_loads(pn);
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("pose " << i << ": CN " << a[i].CN << " vs " << b[i].CN << ", Cm " << a[i].Cm << " vs " << b[i].Cm);
    CHECK(a[i].CN == Approx(b[i].CN).epsilon(1e-12).margin(1e-12));
    CHECK(a[i].CY == Approx(b[i].CY).epsilon(1e-12).margin(1e-12));
    CHECK(a[i].Cm == Approx(b[i].Cm).epsilon(1e-12).margin(1e-12));
    CHECK(a[i].Cn == Approx(b[i].Cn).epsilon(1e-12).margin(1e-12));
    CHECK(a[i].Cl == Approx(b[i].Cl).epsilon(1e-12).margin(1e-12));
  }
  // The nonlinear field at M 0.3: close to the panels' (q'/V ≈ 0.1 at the store, so the
  // nonlinear part is about M² q'/V ≈ 1 % of the perturbation; measured 0.03-0.13 % of the
  // store's interference loads), but not identical.
  json lo = fp_case(), lp = p;
  for (json* j : {&lo, &lp}) {
    (*j)["flight"]["mach"] = 0.3;
    (*j)["flight"]["airspeed"] = 100.0;
  }
  const case_setup fl = build_case(parsed(lo)), pl = build_case(parsed(lp));
  const auto x = store_loads(fl), y = store_loads(pl);
  const auto free = [&] {
    json u = lo;
    u["aero"]["flowfield"] = {{"model", "uniform"}};
    return store_loads(build_case(parsed(u)));
  }();
  bool differs = false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double interference = std::abs(y[i].CN - free[i].CN) + std::abs(y[i].Cm - free[i].Cm);
    INFO("pose " << i << ": CN fp " << x[i].CN << " panel " << y[i].CN << " free " << free[i].CN << "; Cm fp "
                 << x[i].Cm << " panel " << y[i].Cm << " free " << free[i].Cm);
    CHECK(std::abs(x[i].CN - y[i].CN) + std::abs(x[i].Cm - y[i].Cm) <= 0.02 * interference);
    differs = differs || x[i].CN != y[i].CN;
  }
  CHECK(differs);
}

TEST_CASE("The grid over the coupled flowfield reproduces its direct evaluation", "[case_file][case_fp]") {
  // The grid is refined until its error at the store's load points along the path is within
  // path_tolerance × V (0.2 % here); a velocity error δ at the load points changes the normal
  // force by about CN_α δ/V with CN_α ≈ 5 per rad (body and fins, on S_ref), so the loads at
  // poses along the path agree within 5 × 0.002 = 0.01.
  json c = fp_case();
  json g = fp_case();
  g["aero"]["flowfield"]["model"] = "grid";
  g["aero"]["flowfield"]["source"] = "full_potential";
  g["aero"]["flowfield"]["spacing"] = 0.2;
  g["aero"]["flowfield"]["drop_distance"] = 0.8;
  g["aero"]["flowfield"]["lateral_half_width"] = 0.4;
  g["aero"]["flowfield"]["path_tolerance"] = 0.002;
  // One explicit box for both (the default box would follow each one's store-path box).
  const json box = {{"lower_A", {-9.0, -7.5, -1.0}}, {"upper_A", {1.0, 7.5, 2.5}}};
  fp_settings(c)["box"] = box;
  fp_settings(g)["box"] = box;
  const case_spec gs = parsed(g);
  CHECK(to_json(gs)["aero"]["flowfield"]["source"] == "full_potential");
  CHECK(parse_case(to_json(gs), ".", "again") == gs);
  const case_setup direct = build_case(parsed(c)), grid = build_case(gs);
  INFO(grid.aero_description);
  CHECK_THAT(grid.aero_description, Contains("through a precomputed grid"));
  CHECK_THAT(grid.aero_description, Contains("coupled full-potential"));
  const auto a = store_loads(direct), b = store_loads(grid);
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("pose " << i << ": CN " << a[i].CN << " vs " << b[i].CN << ", Cm " << a[i].Cm << " vs " << b[i].Cm);
    CHECK(std::abs(a[i].CN - b[i].CN) <= 0.01);
    CHECK(std::abs(a[i].CY - b[i].CY) <= 0.01);
    CHECK(std::abs(a[i].Cm - b[i].Cm) <= 0.01);
  }
}

}  // namespace STORESEP_UNITY_ID
