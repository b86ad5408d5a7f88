// Hostile or impossible case files (issue 8, section 2): each is refused at load time as
// invalid_input naming the key path (or the file), before anything runs; the runner answers
// exit code 2 (bad input) and writes nothing.

#include <catch2/catch.hpp>

#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "case_fixtures.hpp"
#include "runner_fixtures.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/detail/json.hpp"
#include "storesep/io/case_file/write.hpp"
#include "storesep/io/output/run_case.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
using nlohmann::json;
using Catch::Matchers::Contains;

void load(const json& doc) { (void)build_case(parse_case(doc, ".", "test")); }
invalid_input error_of(const json& doc) {
  return test::thrown_by([&] { load(doc); });
}
invalid_input text_error_of(const std::string& text) {
  return test::thrown_by([&] { (void)build_case(parse_case_text(text)); });
}

/// The fixture as text with `insert` spliced in just after the opening brace of `object` (a
/// key such as "\"store\": {"), or of the whole document when `object` is empty.
std::string fixture_text_with(const std::string& object, const std::string& insert) {
  std::string t = test::valid_case().dump(2);
  const std::size_t at = object.empty() ? 0 : t.find(object);
  REQUIRE(at != std::string::npos);
  const std::size_t brace = t.find('{', at);
  t.insert(brace + 1, insert);
  return t;
}

}  // namespace

TEST_CASE("A repeated key is refused with its key path, at any depth (issue 8 item 1)", "[case_file][hostile]") {
  // Last-one-wins would re-read every number of the ft-slug-lbf fixture as SI.
  const invalid_input top = text_error_of(fixture_text_with("", "\"units\": \"SI\","));
  CHECK(top.field() == "units");
  CHECK_THAT(top.what(), Contains("second time"));

  const invalid_input nested = text_error_of(fixture_text_with("\"inertia\": {", "\"Izz\": 1,"));
  CHECK(nested.field() == "store.inertia.Izz");

  std::string t = test::valid_case().dump(2);
  const std::size_t at = t.find("\"stroke\": 0.33");
  REQUIRE(at != std::string::npos);
  t.insert(at, "\"stroke\": 0.5, ");
  const invalid_input piston = text_error_of(t);
  CHECK(piston.field() == "ejector.pistons[0].stroke");
}

TEST_CASE("Deep nesting, huge strings and oversized files are refused without a crash (issue 8 item 4)",
          "[case_file][hostile]") {
  // 1e5 levels: the reader stops at the 65th, before the tree is built deeper.
  const std::string deep = std::string(100000, '[').append(100000, ']');
  const invalid_input e = text_error_of(fixture_text_with("", "\"_deep\": " + deep + ","));
  CHECK(e.field() == "_deep" + [] {
    std::string p;
    for (int i = 0; i < max_json_depth - 1; ++i) p += "[0]";
    return p;
  }());
  CHECK_THAT(e.what(), Contains("nested at most 64 levels"));

  const invalid_input s = text_error_of(fixture_text_with("", std::string("\"description\": \"").append(max_json_string + 1, 'x').append("\",")));
  CHECK(s.field() == "description");
  CHECK_THAT(s.what(), Contains("at most 1048576 characters"));

  const invalid_input big = test::thrown_by([] { (void)parse_case_text(std::string(max_case_file_bytes + 1, ' ')); });
  CHECK(big.field() == "case text");

  // A deep value built in memory (not by the reader) is shown bounded in a message.
  json c = test::valid_case();
  json v = json::array();
  for (int i = 0; i < 100000; ++i) v = json::array({std::move(v)});
  c["store"]["radius"] = std::move(v);
  const invalid_input m = error_of(c);
  CHECK(m.field() == "store.radius");
  CHECK(std::string(m.what()).size() < 600);
}

TEST_CASE("Out-of-range numbers and a directory as the case file name the key or the file (issue 8 item 7)",
          "[case_file][hostile]") {
  std::string t = test::valid_case().dump(2);
  const std::size_t at = t.find("\"force\": 2400");
  REQUIRE(at != std::string::npos);
  t.replace(at, 13, "\"force\": 1e400");
  const invalid_input e = text_error_of(t);
  CHECK(e.field() == "ejector.pistons[0].force");
  CHECK_THAT(e.what(), Contains("out of range"));

  const invalid_input syntax = text_error_of("{\"schema\": \"storesep-case/1\", \"store\": {\"mass\": 1,, }}");
  CHECK(syntax.field() == "case text");
  CHECK_THAT(syntax.what(), Contains("byte") && Contains("line 1") && Contains("store.mass"));

  test::temp_dir dir;
  const invalid_input d = test::thrown_by([&] { (void)load_case_file(dir.path()); });
  CHECK(d.field() == "case file");
  CHECK_THAT(d.what(), Contains("a directory"));
  const invalid_input missing = test::thrown_by([&] { (void)load_case_file(dir.path() / "none.json"); });
  CHECK(missing.field() == "case file");
  CHECK_THAT(missing.what(), Contains("no such file"));
}

TEST_CASE("Step sizes the simulator would refuse are input errors naming the keys (issue 8 items 6, 10)",
          "[case_file][hostile]") {
  json c = test::valid_case();
  c["termination"]["min_step"] = 1e-3;  // dt = 1e-4
  invalid_input e = error_of(c);
  CHECK(e.field() == "step_controller.dt");
  CHECK_THAT(e.what(), Contains("termination.min_step"));

  c = test::valid_case();
  c["termination"]["max_step"] = 1e-5;  // a fixed dt = 1e-4 would be clipped silently
  e = error_of(c);
  CHECK(e.field() == "step_controller.dt");
  CHECK_THAT(e.what(), Contains("termination.max_step"));

  c = test::valid_case();
  c["step_controller"] = {{"model", "inverse_rate_law"}, {"dt_min", 1e-6}, {"dt_max", 1e-3}};
  c["termination"]["min_step"] = 1e-5;
  CHECK(error_of(c).field() == "step_controller.dt_min");

  c = test::valid_case();
  c["termination"]["event_tolerance"] = 0.2;  // end_time 0.1 s
  CHECK(error_of(c).field() == "termination.event_tolerance");
}

TEST_CASE("The step and output budgets: defaults, ranges, the fixed-step check and the round trip",
          "[case_file][hostile][budget]") {
  json c = test::valid_case();
  case_spec s = parse_case(c, ".", "t");
  CHECK(s.termination.max_steps == 10'000'000);
  CHECK(s.output.max_bytes == std::size_t{2} << 30);
  CHECK(build_case(s).options.max_steps == 10'000'000);

  c["termination"]["max_steps"] = 999;  // 0.1 s / 1e-4 s = 1000 fixed steps
  invalid_input e = error_of(c);
  CHECK(e.field() == "termination.max_steps");
  CHECK_THAT(e.what(), Contains("1000 steps") && Contains("raise termination.max_steps"));
  c["termination"]["max_steps"] = 1000;
  s = parse_case(c, ".", "t");
  CHECK(build_case(s).options.max_steps == 1000);

  c["termination"]["max_steps"] = 0;
  CHECK(error_of(c).field() == "termination.max_steps");
  c = test::valid_case();
  c["output"] = {{"max_bytes", 1000}};
  e = error_of(c);
  CHECK(e.field() == "output.max_bytes");
  CHECK_THAT(e.what(), Contains(">= 1048576"));

  c = test::valid_case();
  c["termination"]["max_steps"] = 5000;
  c["output"] = {{"max_bytes", 5 << 20}};
  s = parse_case(c, ".", "t");
  const case_spec again = parse_case(to_json(s), ".", "unused");
  CHECK(again.termination.max_steps == 5000);
  CHECK(again.output.max_bytes == std::size_t{5} << 20);
}

TEST_CASE("Flight inputs are checked for plausibility by the case's keys (issue 8 item 10)", "[case_file][hostile]") {
  json c = test::valid_case();
  c["flight"]["mach"] = 9.5;  // a = 961.3 ft/s / 9.5 = 30.8 m/s: no air
  invalid_input e = error_of(c);
  CHECK(e.field() == "flight.mach");
  CHECK_THAT(e.what(), Contains("150-400 m/s"));

  c = test::valid_case();
  c["flight"].erase("mach");
  c["flight"]["speed_of_sound"] = 3000;  // ft/s: 914 m/s
  CHECK(error_of(c).field() == "flight.speed_of_sound");

  // report 003 D.5: a = 961.3 / 0.95 = 1011.9 ft/s = 308.4 m/s, accepted.
  CHECK_NOTHROW(load(test::valid_case()));
}

TEST_CASE("Library errors are reported by the case file's keys (issue 8 item 10)", "[case_file][hostile]") {
  // A curve with all forces zero: the piston ejector's own check (field ".curve").
  json c = test::valid_case();
  c["ejector"]["pistons"][0].erase("force");
  c["ejector"]["pistons"][0]["force_curve"] = {{"argument", "stroke"}, {"points", {{0, 0}, {0.33, 0}}}};
  CHECK(error_of(c).field() == "ejector.pistons[0].force_curve");

  // Force-curve abscissae out of order: ".points[1].argument" is points[1][0] in the file.
  c["ejector"]["pistons"][0]["force_curve"] = {{"argument", "stroke"}, {"points", {{0.2, 100}, {0.1, 100}}}};
  CHECK(error_of(c).field() == "ejector.pistons[0].force_curve.points[1][0]");

  // Prescribed table: a row's theta is the table's column 5.
  c = test::valid_case();
  c["ejector"] = {{"model", "prescribed_motion"}, {"table", {{0, 0, 0, 0, 0, 0, 0}, {0.1, 0, 0, 1, 0, 100, 0}}}};
  CHECK(error_of(c).field() == "ejector.table[1][5]");
}

TEST_CASE("A piston pulling the store into the pylon is refused (issue 8 item 10)", "[case_file][hostile]") {
  json c = test::valid_case();
  c["ejector"]["pistons"][1]["direction"] = {0, 0, -1};
  const invalid_input e = error_of(c);
  CHECK(e.field() == "ejector.pistons[1].direction");
  CHECK_THAT(e.what(), Contains("positive body-z"));
  c["ejector"]["pistons"][1]["direction"] = {0.2, 0.1, 1};  // canted, pushing down: fine
  CHECK_NOTHROW(load(c));
}

TEST_CASE("Body-fixed points off the store and a start inside the pylon are refused (issue 8 item 5)",
          "[case_file][hostile][geometry]") {
  json c = test::valid_case();
  c["store"]["length"] = 9.9167;  // ft: report 003's generic store, 2.5 + 5.0 + 2.4167 ft
  CHECK_NOTHROW(load(c));
  c["ejector"]["pistons"][1]["station"] = 40.0;
  invalid_input e = error_of(c);
  CHECK(e.field() == "ejector.pistons[1].station");
  CHECK_THAT(e.what(), Contains("store.length"));

  c = test::valid_case();
  c["store"]["length"] = 9.9167;
  c["store"]["cg_from_nose"] = 12.0;
  CHECK(error_of(c).field() == "store.cg_from_nose");
  c["store"]["cg_from_nose"] = -1.0;  // no length needed: ahead of the nose
  c["store"].erase("length");
  CHECK(error_of(c).field() == "store.cg_from_nose");

  c = test::valid_case();
  c["store"]["radius"] = 0.8333333;
  c["ejector"]["pistons"][0]["height_above_axis"] = 3.0;  // 3.6 radii above the axis
  CHECK(error_of(c).field() == "ejector.pistons[0].height_above_axis");

  c = test::valid_case();
  c["ejector"] = {{"model", "initial_separation"}, {"offset", {0, 0, -0.5}}};  // up, into the pylon
  e = error_of(c);
  CHECK(e.field() == "ejector.offset[2]");
  CHECK_THAT(e.what(), Contains("inside the pylon"));
}

TEST_CASE("The runner answers hostile files with exit code 2 and writes nothing (issue 8)", "[case_file][hostile][runner]") {
  test::temp_dir dir;
  const std::filesystem::path out = dir.path() / "out";
  std::string dup = test::valid_case().dump(2);
  dup.insert(1, "\"units\": \"SI\",");
  std::string overflow = test::valid_case().dump(2);
  overflow.replace(overflow.find("\"force\": 2400"), 13, "\"force\": 1e400");
  json small_dt = test::valid_case();
  small_dt["termination"]["min_step"] = 1e-3;
  const std::vector<std::pair<std::string, std::string>> files{
      {dup, "units"}, {overflow, "ejector.pistons[0].force"}, {small_dt.dump(), "step_controller.dt"},
      {std::string("[").append(100000, '[').append(100001, ']'), "nested at most 64"}};
  auto run = [&](const std::filesystem::path& file) {
    storesep::io::output::run_request req;
    req.case_file = file;
    req.out_dir = out;
    req.quiet = true;
    std::ostringstream o, err;
    const int code = storesep::io::output::run_case(req, storesep::test::rk4_fixed_registry(), o, err);
    return std::pair{code, err.str()};
  };
  for (const auto& [text, key] : files) {
    INFO(key);
    const auto [code, err] = run(dir.write("hostile.json", text));
    CHECK(code == storesep::io::output::bad_input);
    CHECK_THAT(err, Contains(key));
    CHECK_FALSE(std::filesystem::exists(out));
  }
  const auto [code, err] = run(dir.path());
  CHECK(code == storesep::io::output::bad_input);
  CHECK_THAT(err, Contains("case file") && Contains("a directory"));
}

TEST_CASE("A starting pose inside the aircraft is refused like a carriage pose (issue 8 item 5)",
          "[case_file][hostile][geometry]") {
  // Report 003's generic store (ft) carried at A's origin, a wing 3 ft below it (10 % thick: its
  // top 2.4 ft down, 1.6 ft under the store's bottom at carriage).
  json c = test::valid_case();
  c["store"]["geometry"] = {
      {"body", json::array({{{"shape", "tangent_ogive_nose"}, {"length", 2.5}, {"radius", 0.8333333}},
                            {{"shape", "cylinder"}, {"length", 5.0}},
                            {{"shape", "tangent_ogive_boattail"}, {"length", 2.4166667}, {"radius", 0.5}}})}};
  c["carriage"] = {{"cg_A", {0, 0, 0}}};
  const json section_root = {{"leading_edge_A", {4, 0, 3}}, {"chord", 12}, {"airfoil", {{"name", "NACA 64A010"}}}};
  const json section_tip = {{"leading_edge_A", {4, 6, 3}}, {"chord", 12}, {"airfoil", {{"name", "NACA 64A010"}}}};
  json wing = {{"name", "lower wing"}, {"kind", "wing"}, {"mirrored", true}};
  wing["sections"] = json::array({section_root, section_tip});
  c["aircraft"] = {{"surfaces", json::array({wing})}};
  c["ejector"] = {{"model", "initial_separation"}, {"offset", {0, 0, 0.5}}};
  CHECK_NOTHROW(load(c));
  c["ejector"]["offset"] = {0, 0, 3.0};  // the store's axis in the wing's chord plane
  const invalid_input e = error_of(c);
  CHECK(e.field() == "ejector.offset");
  CHECK_THAT(e.what(), Contains("lower wing"));
}

}  // namespace STORESEP_UNITY_ID
