// A hostile user's inputs against the two report 000 aero models of case files, "full_potential"
// (io/case_file/aero/full_potential.hpp) and "synthesis" (aero/synthesis.hpp), and the fixes they
// led to (issue 11, task H25):
//  - a given field box of aero model "full_potential" that is swapped or flat is refused naming
//    "aero.full_potential.box.upper_A" (it was read as its mirror, or refused as a fault of
//    "spacing"; the slender-body flowfield's box was checked already, pinned here);
//  - cells larger than the store (it ran on 30 km cells), and a store path or margin over 100 m
//    (refused as a cell count of "spacing", with a 300-digit GB figure) are refused by their keys;
//  - a given box that does not hold the store at carriage is refused naming "aero.full_potential.box"
//    (it ran: the panel model's loads under the full-potential name); a box holding it builds;
//  - a query whose coupled loop fails mid-run (full_potential_aero_error) ends the run as a
//    failure with its files written, marked partial (it escaped the runner as an internal error,
//    exit code 3, everything the run had written thrown away);
//  - aero model "full_potential" as a synthesis source: refused (as before), the message now says
//    how to get report 000's field into the computation (the slender body in its flowfield);
//  - the refusals that already held, pinned: a cell-count explosion refused by max_cells before any
//    allocation, iteration and cell budgets out of range, M >= 1, a huge blend radius, a
//    full-potential aero model as a synthesis source, a nested synthesis.
// Every case is refused before any solve or costs one coarse carriage solve: about 1 s in Release.

#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "case_fixtures.hpp"
#include "runner_fixtures.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/parse.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

/// case_fixtures.hpp's coarse full_potential case, named for this file.
json fp_case() {
  json c = test::coarse_fp_aero_case();
  c["name"] = "hostile_fp";
  return c;
}

case_spec parsed(const json& c) { return parse_case(c, ".", "test"); }
invalid_input build_error(const json& c) {
  return test::thrown_by([&] { (void)build_case(parsed(c)); });
}

/// Runs as the compiled classic_rk4 × fixed pair until the recorder passes t = 0.01 s, then throws
/// what a query of aero model "full_potential" throws when its coupled loop stops on its
/// iteration budget under "unconverged": "error" (full_potential_aero.hpp "Statuses").
run_result<double> run_then_unconverged_query(const case_setup& s, case_observers& obs) {
  case_observers first_part = obs;
  first_part.stop_requested = [&obs] { return obs.record->last() && obs.record->last()->t >= 0.01; };
  (void)case_registry().find("classic_rk4", "fixed")(s, first_part);
  throw aero::full_potential::full_potential_aero_error(aero::full_potential::field_panel_status::iteration_budget,
                                                        obs.record->last()->t, 3, 2.5e-2, "store CG at -5 3 1 m in A");
}

}  // namespace

TEST_CASE("Hostile full-potential and synthesis inputs are refused before any work, naming key, value and "
          "expectation (H25)",
          "[case_file][hostile][hostile_fp][coarse_under_sanitizers]") {
  struct bad {
    const char* what;
    std::function<void(json&)> edit;
    const char* key;
    const char* says;
  };
  const json store_box = {{"lower_A", {-7.0, 2.0, -0.5}}, {"upper_A", {-3.0, 4.5, 2.0}}};  // holds the store
  const std::vector<bad> cases = {
      // the fixes
      {"swapped box corners",
       [&](json& c) { c["aero"]["full_potential"]["box"] = {{"lower_A", store_box["upper_A"]}, {"upper_A", store_box["lower_A"]}}; },
       "aero.full_potential.box.upper_A", "each coordinate above lower_A's"},
      {"a flat box",
       [&](json& c) {
         c["aero"]["full_potential"]["box"] = store_box;
         c["aero"]["full_potential"]["box"]["upper_A"][2] = -0.5;
       },
       "aero.full_potential.box.upper_A", "a box of positive extent"},
      {"a box away from the store",
       [](json& c) { c["aero"]["full_potential"]["box"] = {{"lower_A", {30, 30, 30}}, {"upper_A", {34, 34, 34}}}; },
       "aero.full_potential.box", "a box holding the store at carriage"},
      {"a box holding the store's nose but not its base",
       [&](json& c) {
         c["aero"]["full_potential"]["box"] = store_box;
         c["aero"]["full_potential"]["box"]["lower_A"][0] = -5.5;  // the base is at x = -6.76 m
       },
       "aero.full_potential.box", "its nose and base at"},
      {"the slender-body flowfield's swapped box",
       [&](json& c) {
         c["aero"] = {{"model", "slender_body"},
                      {"CA", 0.3},
                      {"flowfield", {{"model", "full_potential"},
                                     {"full_potential",
                                      {{"spacing", 0.5},
                                       {"box", {{"lower_A", store_box["upper_A"]}, {"upper_A", store_box["lower_A"]}}}}}}}};
       },
       "aero.flowfield.full_potential.box.upper_A", "above lower_A's"},  // held already (the flowfield's check)
      {"cells larger than the store (h 5 m, the store 3.02 m long)",
       [](json& c) {
         c["aero"]["full_potential"]["spacing"] = 5.0;  // 10 x 12 x 8 cells: the grid's own check passes
         c["aero"]["full_potential"]["box"] = {{"lower_A", {-30, -30, -20}}, {"upper_A", {10, 30, 20}}};
       },
       "aero.full_potential.spacing",
       "at most the store's length"},
      {"a drop distance of 1e300 m", [](json& c) { c["aero"]["drop_distance"] = 1e300; }, "aero.drop_distance",
       "<= 100 m"},
      {"a lateral half-width of 1e300 m", [](json& c) { c["aero"]["lateral_half_width"] = 1e300; },
       "aero.lateral_half_width", "<= 100 m"},
      {"a margin of 1e300 m", [](json& c) { c["aero"]["full_potential"]["margin"] = 1e300; },
       "aero.full_potential.margin", "<= 100 m"},
      // the refusals that held (pinned)
      {"a cell-count explosion (spacing 1e-9)", [](json& c) { c["aero"]["full_potential"]["spacing"] = 1e-9; },
       "aero.full_potential.spacing", "this box needs"},
      {"a box of 1e6 m", [](json& c) {
         c["aero"]["full_potential"]["box"] = {{"lower_A", {-1e6, -1e6, -1e6}}, {"upper_A", {1e6, 1e6, 1e6}}};
       },
       "aero.full_potential.spacing", "this box needs"},
      {"a cell budget of 1e30", [](json& c) { c["aero"]["full_potential"]["max_cells"] = 1e30; },
       "aero.full_potential.max_cells", "64 to 2e7"},
      {"1e9 outer iterations", [](json& c) { c["aero"]["full_potential"]["max_outer_iterations"] = 1e9; },
       "aero.full_potential.max_outer_iterations", ""},
      {"M 1", [](json& c) { c["flight"]["mach"] = 1.0; }, "flight.mach", "M < 1"},
      {"an unknown key in the field block", [](json& c) { c["aero"]["full_potential"]["spacng"] = 0.5; },
       "aero.full_potential.spacng", ""},
      {"a nested synthesis",
       [](json& c) {
         const json inner = {{"model", "synthesis"}};
         c["aero"] = {{"model", "synthesis"}, {"blend_radius", 0.5}, {"tunnel", inner}};
       },
       "aero.tunnel.model", "a synthesis inside a synthesis"},
      {"aero model full_potential as the synthesis's computation",
       [](json& c) {
         const json fp = c["aero"];
         c["aero"] = {{"model", "synthesis"}, {"blend_radius", 0.5},
                      {"tunnel", {{"model", "constant"}, {"coefficients", {{"CA", 0.3}}}}},
                      {"carriage", {{"model", "constant"}, {"coefficients", {{"CA", 0.3}}}}}, {"computed", fp}};
       },
       "aero.computed.model", "is not built as a synthesis source: for report 000's field"},
      {"a blend radius of 1e300", [](json& c) {
         c["aero"] = {{"model", "synthesis"}, {"blend_radius", 1e300}};
       },
       "aero.blend_radius", "<= 100 m"},
  };
  for (const bad& b : cases) {
    json c = fp_case();
    b.edit(c);
    INFO(b.what << ": " << c["aero"].dump());
    const invalid_input e = build_error(c);
    CHECK(e.field() == b.key);
    CHECK_THAT(std::string(e.what()), Contains(b.says));
    CHECK_FALSE(e.value().empty());
    CHECK_FALSE(e.expected().empty());
  }
}

TEST_CASE("A given field box that holds the store at carriage builds (the box check is not over-strict)",
          "[case_file][hostile_fp][coarse_under_sanitizers]") {
  json c = fp_case();
  // The store (x -6.76 .. -3.74 m, y 3.302, z 0.61 m in A) and the pylon's lower part: 8 x 5 x 5 cells.
  c["aero"]["full_potential"]["box"] = {{"lower_A", {-7.5, 2.3, -0.5}}, {"upper_A", {-3.3, 4.3, 2.0}}};
  const case_setup s = build_case(parsed(c));
  CHECK_THAT(s.aero_description, Contains("coupled full potential (report 000)"));
}

TEST_CASE("A full-potential query that fails mid-run ends the run as a failure, its files written and marked "
          "partial (H25)",
          "[case_file][runner][hostile_fp]") {
  test::temp_dir tmp;
  policy_registry reg;
  reg.add({"classic_rk4", "fixed", &run_then_unconverged_query});
  // The runner's handling is the subject: the cheap constant-aero fixture stands in for the model.
  const fs::path file = tmp.write("case.json", test::valid_case().dump(2));
  const fs::path dir = tmp.path() / "out";
  const test::run_outcome r = test::run_in_process(file, dir, reg);
  INFO(r.err);
  CHECK(r.code == io::output::run_failed);  // was: uncaught, "internal error", exit code 3, nothing kept
  CHECK_THAT(r.err, Contains("the run FAILED: full-potential aero: the coupled field-panel loop iteration budget "
                             "reached at t = 0.01"));
  const json s = test::json_of(dir / "summary.json");
  CHECK(s["status"] == "failed");
  CHECK(s["partial_output"] == true);
  CHECK(s["failure"]["reason"] == "full-potential coupling not converged");
  CHECK(s["failure"]["t"].get<double>() == Approx(0.01).margin(1.5e-4));
  CHECK_THAT(s["failure"]["message"].get<std::string>(), Contains("\"unconverged\": \"warn\""));
  CHECK_THAT(test::lines_of(dir / "trajectory.csv")[0], Contains("# PARTIAL: the run FAILED"));
  const auto rows = test::csv_rows(dir / "trajectory.csv");
  REQUIRE_FALSE(rows.empty());
  CHECK(rows.back()[0] == Approx(s["t_final"].get<double>()).epsilon(1e-9));
}

}  // namespace STORESEP_UNITY_ID
