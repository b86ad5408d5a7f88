// Round trip: parse -> write -> parse gives the same setup, bit for bit (the writer uses SI with
// explicit radians and round-trip precision), for every example case and for a case that uses
// every section and option of the format.

#include <catch2/catch.hpp>

#include "case_fixtures.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/write.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;

void check_round_trip(const case_spec& original) {
  const json written = to_json(original);
  const case_spec again = parse_case(written, ".", "unused");
  CHECK(again == original);
  // Writing the re-read spec gives the same text: a fixed point.
  CHECK(to_json(again).dump() == written.dump());
  CHECK_NOTHROW(build_case(test::coarse_for_sanitizers(test::cheap_full_potential(again))));  // a grid: the direct lattice under ASan
}
}  // namespace

TEST_CASE("Every example case survives parse, write, parse unchanged", "[case_file][round_trip][coarse_under_sanitizers]") {
  for (const auto& entry : std::filesystem::directory_iterator(STORESEP_TEST_DATA_DIR)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    check_round_trip(parse_case_file(entry.path()));
  }
}

TEST_CASE("A case using every section and option survives parse, write, parse unchanged",
          "[case_file][round_trip]") {
  test::temp_dir dir;
  dir.write("grid.csv",
            "dz [ft],theta,mach,CA,CY,CN,Cl,Cm,Cn\n"
            "0,0,0.9,0.3,0,0.1,0,0.2,0\n0,0,1.0,0.31,0,0.1,0,0.2,0\n0,5,0.9,0.3,0,0.3,0,0.1,0\n"
            "0,5,1.0,0.3,0,0.3,0,0.1,0\n1,0,0.9,0.3,0,0.05,0,0.1,0\n1,0,1.0,0.3,0,0.05,0,0.1,0\n"
            "1,5,0.9,0.3,0,0.25,0,0.05,0\n1,5,1.0,0.3,0,0.25,0,0.05,0.01\n");
  json c = test::valid_case();
  c["description"] = "all options";
  c["store"]["inertia"]["Ixz"] = -1.5;
  c["store"]["radius"] = 0.8333;
  c["carriage"] = {{"attitude", {{"psi", 1}, {"theta", -2}, {"phi", 3}}}};
  c["flight"]["angle_of_attack"] = 2;
  c["flight"]["flight_path_angle"] = -10;
  c["flight"]["gravity"] = 32.2;
  c["ejector"]["pistons"][0]["cant_angle"] = 45;
  c["ejector"]["pistons"][0]["lateral"] = -0.5;
  c["ejector"]["pistons"][1].erase("force");
  c["ejector"]["pistons"][1]["force_curve"] = {{"argument", "time"}, {"points", {{0, 9600}, {0.05, 8000}, {0.06, 0}}}};
  c["ejector"]["pistons"][1]["stroke_measure"] = "piston_axis";
  c["aero"] = {{"model", "grid_table"}, {"csv", "grid.csv"}, {"out_of_range", "clamp"},
               {"captive_trajectory", true}, {"damping", {{"Clp", -5}, {"Cmq", -60}, {"Cnr", -60}}}};
  c["integrator"] = "lie_dormand_prince54";
  c["step_controller"] = {{"model", "error_controlled"},
                          {"tolerance", {{"relative", 1e-9}, {"position", 1e-7}, {"velocity", 1e-7},
                                         {"attitude", 1e-6}, {"angular_velocity", 1e-5}}},
                          {"initial_dt", 1e-5}};
  c["constraint"] = {{"hold_translation", {"x", "y"}}, {"hold_rotation", {"z"}}, {"release_time", 0.02}};
  c["termination"] = {{"end_time", 0.3}, {"max_distance_from_carriage", 10}, {"max_step", 0.01}};
  c["output"] = {{"directory", "out/x"}, {"every_n_steps", 5}, {"min_interval", 0.001}, {"units", "SI"},
                 {"plots", true}};
  check_round_trip(parse_case(c, dir.path(), "all"));

  // The other models and sections, in a second case.
  json d = test::valid_case();
  d["units"] = "SI";
  d["flight"]["airspeed"] = 293.0;  // m/s now: a = V/M = 308 m/s (961.3 m/s would imply 1012 m/s, no air)
  d["ejector"] = {{"model", "prescribed_motion"},
                  {"table", {{0, 0, 0, 0, 0, 0, 0}, {0.05, 0, 0, 0.1, 0.5, 2, -1}, {0.1, 0, 0.01, 0.3, 1, 3, -2}}},
                  {"velocity_estimate", "report_003_one_sided"}};
  d["aero"] = {{"model", "coefficient_history"},
               {"t", {0, 0.05, 0.1}},
               {"CN", {0.1, 0.2, 0.3}},
               {"Cm", {{{"value", 0.2}, {"unit", "1"}}, 0.1, 0}}};
  d["integrator"] = {{"name", "odeint_dense_dopri5"},
                     {"tolerance", {{"absolute", 1e-9}, {"relative", 1e-8}}},
                     {"initial_dt", 1e-5}};
  d.erase("step_controller");  // self-controlled: no step controller
  check_round_trip(parse_case(d, dir.path(), "other"));

  for (const json& controller :
       {json{{"model", "angular_rate_limit"}, {"ratio", {{"value", 0.05}, {"unit", "rad"}}}, {"dt_max", 1e-3}},
        json{{"model", "fuzzy_logic"}, {"dt_min", 1e-4}, {"dt_max", 1e-2}, {"cm_alpha", -2},
             {"weights", {{"Cm", 3}}}},
        json{{"model", "inverse_rate_law"}, {"gain", 0.02}, {"dt_min", 1e-4}, {"dt_max", 5e-3}}}) {
    json e = test::valid_case();
    e["ejector"] = {{"model", "initial_separation"}, {"offset", {0, 0, 0.8333}}, {"velocity", {0, 0, 10}},
                    {"angular_velocity", {0, 5, 0}}};
    e["aero"] = {{"model", "stability_derivatives"},
                 {"derivatives", {{"CA0", 0.3}, {"CN_alpha", 3}, {"Cm_alpha", {{"value", -0.1}, {"unit", "1/deg"}}}}},
                 {"damping", {{"Cmq", -80}}}};
    e["step_controller"] = controller;
    INFO(controller.dump());
    check_round_trip(parse_case(e, dir.path(), "controllers"));
  }

  json f = test::valid_case();
  f["ejector"] = {{"model", "imposed_stroke"}, {"stroke", 0.843}, {"velocity", 16.4}};
  f["aero"] = {{"model", "constant"}, {"coefficients", {{"Cm", 0.05}}}};
  check_round_trip(parse_case(f, dir.path(), "imposed"));
}

TEST_CASE("A case written to a file reads back as the same setup", "[case_file][round_trip]") {
  test::temp_dir dir;
  const case_spec original = parse_case_file(std::filesystem::path(STORESEP_TEST_DATA_DIR) / "generic_store_release.json");
  write_case_file(original, dir.path() / "resolved.json");
  case_spec again = parse_case_file(dir.path() / "resolved.json");
  CHECK(again == original);
}

}  // namespace STORESEP_UNITY_ID
