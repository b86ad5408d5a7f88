// Bad case files: one test per class of bad input, each checking that the error names the key
// path of the offending field (invalid_input::field() and the message), before anything runs.

#include <catch2/catch.hpp>

#include "case_fixtures.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/detail/json.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::Contains;

/// parse + build of a case given as JSON, CSV files in `dir`.
void load(const json& doc, const std::filesystem::path& dir = ".") {
  const case_spec spec = parse_case(doc, dir, "test");
  (void)build_case(spec);
}

invalid_input error_of(const json& doc, const std::filesystem::path& dir = ".") {
  return test::thrown_by([&] { load(doc, dir); });
}

}  // namespace

TEST_CASE("The fixture case is valid, so each mutation below tests one fault", "[case_file][bad_input]") {
  CHECK_NOTHROW(load(test::valid_case()));
}

TEST_CASE("A missing field is named by its key path", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["store"]["inertia"].erase("Iyy");
  invalid_input e = error_of(c);
  CHECK(e.field() == "store.inertia.Iyy");
  CHECK_THAT(e.what(), Contains("missing"));

  c = test::valid_case();
  c.erase("termination");
  CHECK(error_of(c).field() == "termination");

  c = test::valid_case();
  c["ejector"]["pistons"][1].erase("stroke");
  CHECK(error_of(c).field() == "ejector.pistons[1].stroke");

  c = test::valid_case();
  c["store"].erase("weight");
  e = error_of(c);
  CHECK(e.field() == "store.weight");
  CHECK_THAT(e.what(), Contains("\"mass\""));
}

TEST_CASE("A field of the wrong type is named with what was expected", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["store"]["weight"] = "heavy";
  invalid_input e = error_of(c);
  CHECK(e.field() == "store.weight");
  CHECK_THAT(e.what(), Contains("a force"));

  c = test::valid_case();
  c["ejector"]["pistons"] = json::object();
  CHECK(error_of(c).field() == "ejector.pistons");

  c = test::valid_case();
  c["output"] = {{"every_n_steps", 2.5}};
  CHECK(error_of(c).field() == "output.every_n_steps");

  c = test::valid_case();
  c["store"]["inertia"] = json::array({20, 360, 360});
  CHECK(error_of(c).field() == "store.inertia");
}

TEST_CASE("An unknown unit names the unit's key path and lists the accepted units", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["store"]["cg_from_nose"] = {{"value", 4.65}, {"unit", "furlong"}};
  invalid_input e = error_of(c);
  CHECK(e.field() == "store.cg_from_nose.unit");
  CHECK_THAT(e.what(), Contains("ft"));

  c = test::valid_case();
  c["store"]["weight"] = {{"value", 2000}, {"unit", "ft"}};  // a unit of the wrong dimension
  CHECK(error_of(c).field() == "store.weight.unit");

  c = test::valid_case();
  c["units"] = "imperial";
  CHECK(error_of(c).field() == "units");
}

TEST_CASE("An out-of-range value is named with the range expected", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["store"]["weight"] = -2000;
  invalid_input e = error_of(c);
  CHECK(e.field() == "store.weight");
  CHECK_THAT(e.what(), Contains("> 0"));

  c = test::valid_case();
  c["ejector"]["pistons"][1]["stroke"] = 0;
  CHECK(error_of(c).field() == "ejector.pistons[1].stroke");

  c = test::valid_case();
  c["termination"]["end_time"] = -1;
  CHECK(error_of(c).field() == "termination.end_time");

  c = test::valid_case();
  c["flight"]["angle_of_attack"] = 95;  // degrees
  CHECK(error_of(c).field() == "flight.angle_of_attack");

  c = test::valid_case();
  c["step_controller"]["dt"] = 0;
  CHECK(error_of(c).field() == "step_controller.dt");
}

TEST_CASE("An inertia tensor no body can have is refused at load time (report 003 eq. A-10 convention)",
          "[case_file][bad_input]") {
  json c = test::valid_case();
  c["store"]["inertia"]["Ixx"] = 800;  // 800 > 360 + 360: violates the triangle inequality
  CHECK(error_of(c).field() == "store.inertia");
  c["store"]["mathematical_body"] = true;  // a validation test body may do that
  CHECK_NOTHROW(load(c));
}

TEST_CASE("An unknown policy name is refused with the known names", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["integrator"] = "rk45";
  invalid_input e = error_of(c);
  CHECK(e.field() == "integrator");
  CHECK_THAT(e.what(), Contains("lie_dormand_prince54"));

  c = test::valid_case();
  c["step_controller"] = {{"model", "adaptive"}};
  CHECK(error_of(c).field() == "step_controller.model");

  c = test::valid_case();
  c["ejector"]["model"] = "catapult";
  CHECK(error_of(c).field() == "ejector.model");

  c = test::valid_case();
  c["aero"] = {{"model", "panel_method"}};
  e = error_of(c);
  CHECK(e.field() == "aero.model");
  CHECK_THAT(e.what(), Contains("\"slender_body\""));
}

TEST_CASE("An integrator and a controller that cannot go together are refused, naming both "
          "(simulator/policies.hpp mandates)",
          "[case_file][bad_input]") {
  json c = test::valid_case();
  c["step_controller"] = {{"model", "error_controlled"}, {"tolerance", {{"relative", 1e-8}, {"absolute", 1e-8}}}};
  invalid_input e = error_of(c);  // classic_rk4 has no error estimate
  CHECK(e.field() == "step_controller.model");
  CHECK_THAT(e.what(), Contains("classic_rk4") && Contains("error_controlled") && Contains("dormand_prince54"));

  // A self-controlled integrator (issue 9 item 6) takes no step controller: the case's fixed
  // controller would silently discard odeint's step control.
  c = test::valid_case();
  c["integrator"] = "odeint_controlled_dopri5";
  e = error_of(c);
  CHECK(e.field() == "step_controller.model");
  CHECK_THAT(e.what(), Contains("controls its own step") && Contains("remove \"step_controller\""));

  c.erase("step_controller");
  CHECK_NOTHROW(load(c));
  c["integrator"] = {{"name", "odeint_controlled_dopri5"}, {"initial_dt", 0.0}};
  CHECK(error_of(c).field() == "integrator.initial_dt");

  // A plain integrator still needs one.
  c = test::valid_case();
  c.erase("step_controller");
  CHECK(error_of(c).field() == "step_controller");

  // The pseudo-controller of earlier versions is gone, with a message that says what to write.
  c = test::valid_case();
  c["integrator"] = "odeint_dense_dopri5";
  c["step_controller"] = {{"model", "odeint_step_control"}};
  e = error_of(c);
  CHECK(e.field() == "step_controller.model");
  CHECK_THAT(e.what(), Contains("remove \"step_controller\""));
}

TEST_CASE("A misspelt key is refused rather than ignored", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["store"]["wieght"] = 2000;
  invalid_input e = error_of(c);
  CHECK(e.field() == "store.wieght");
  CHECK_THAT(e.what(), Contains("weight"));

  c = test::valid_case();
  c["aero"]["damping"] = {{"Cmq", -10}};  // no damping without an aero model
  CHECK(error_of(c).field() == "aero.damping");

  c = test::valid_case();
  c["comment"] = "free text is fine";
  c["store"]["_source"] = "report 003 Table 1";
  CHECK_NOTHROW(load(c));
}

TEST_CASE("A missing CSV file names the key that refers to it", "[case_file][bad_input]") {
  test::temp_dir dir;
  json c = test::valid_case();
  c["aero"] = {{"model", "coefficient_history"}, {"csv", "no_such_file.csv"}};
  const invalid_input e = error_of(c, dir.path());
  CHECK(e.field() == "aero.csv");
  CHECK_THAT(e.what(), Contains("no_such_file.csv"));
}

TEST_CASE("A malformed CSV row names the key, the file line and the column", "[case_file][bad_input]") {
  test::temp_dir dir;
  dir.write("loads.csv", "# measured loads\nt,CA,CY,CN,Cl,Cm,Cn\n0,0.3,0,0,0,0.1,0\n0.01,0.3,0,abc,0,0.1,0\n");
  json c = test::valid_case();
  c["aero"] = {{"model", "coefficient_history"}, {"csv", "loads.csv"}};
  invalid_input e = error_of(c, dir.path());
  CHECK(e.field() == "aero.csv");
  CHECK_THAT(e.what(), Contains("loads.csv:4") && Contains("'CN'") && Contains("abc"));

  dir.write("loads.csv", "t,CA,CY,CN,Cl,Cm,Cn\n0,0.3,0,0,0,0.1,0\n0.01,0.3,0\n");  // too few cells
  e = error_of(c, dir.path());
  CHECK(e.field() == "aero.csv");
  CHECK_THAT(e.what(), Contains("loads.csv:3"));

  dir.write("loads.csv", "t,CA,CY,CN,Cl,Cm,Cn\n0,0.3,0,0,0,0.1,0\n0,0.3,0,0,0,0.1,0\n");  // t not increasing
  e = error_of(c, dir.path());
  CHECK(e.field() == "aero.csv");
  CHECK_THAT(e.what(), Contains("loads.csv:3"));

  dir.write("loads.csv", "t [fortnight],CA,CY,CN,Cl,Cm,Cn\n0,0.3,0,0,0,0.1,0\n1,0.3,0,0,0,0.1,0\n");
  e = error_of(c, dir.path());
  CHECK(e.field() == "aero.csv");
  CHECK_THAT(e.what(), Contains("fortnight"));
}

TEST_CASE("A grid table CSV that is not a full grid is refused", "[case_file][bad_input]") {
  test::temp_dir dir;
  dir.write("grid.csv", "dz [ft],theta [deg],CA,CN,Cm\n0,0,0.3,0.1,0.2\n0,5,0.3,0.3,0.1\n1,0,0.3,0.05,0.1\n");
  json c = test::valid_case();
  c["aero"] = {{"model", "grid_table"}, {"csv", "grid.csv"}};
  const invalid_input e = error_of(c, dir.path());
  CHECK(e.field() == "aero.csv");
  CHECK_THAT(e.what(), Contains("4 rows"));
}

TEST_CASE("A case of another schema version or malformed JSON is refused", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["schema"] = "storesep-case/2";
  CHECK(error_of(c).field() == "schema");

  const invalid_input e = test::thrown_by([] { (void)parse_case_text("{\"schema\": \"storesep-case/1\",, }"); });
  CHECK(e.field() == "case text");
  CHECK_THAT(e.what(), Contains("line 1"));

  test::temp_dir dir;
  const auto file = dir.write("broken.json", "{\n  \"schema\": \"storesep-case/1\"\n  \"units\": \"SI\"\n}\n");
  const invalid_input f = test::thrown_by([&] { (void)load_case_file(file); });
  CHECK(f.field() == "case file");
  CHECK_THAT(f.what(), Contains("line 3"));
}

TEST_CASE("An incomplete flight condition names the accepted sets", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["flight"].erase("mach");
  invalid_input e = error_of(c);
  CHECK(e.field() == "flight");
  CHECK_THAT(e.what(), Contains("{altitude, mach}"));

  c = test::valid_case();
  c["flight"] = {{"altitude", 100000}, {"mach", 0.8}};  // ft: above the 1976 atmosphere's 80 km? no: 30.5 km
  CHECK_NOTHROW(load(c));
  c["flight"]["altitude"] = 300000;  // 91 km
  CHECK(error_of(c).field() == "flight.altitude");
}

TEST_CASE("Controller settings the controller rejects are reported at load time", "[case_file][bad_input]") {
  json c = test::valid_case();
  c["step_controller"] = {{"model", "fuzzy_logic"}, {"dt_min", 1e-2}, {"dt_max", 1e-3}};
  CHECK(error_of(c).field() == "step_controller.dt_max");
}

}  // namespace STORESEP_UNITY_ID
