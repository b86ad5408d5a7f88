// The bad-input table of issue 8: one row per way a case file or a run used to go wrong quietly,
// each run through the whole runner pipeline (io/output/run_case.hpp) and checked for the exit
// code, the key path (or file) in the message, and what is on disk afterwards: nothing for an
// input error, a complete set of files marked partial (summary status and `partial_output: true`) for
// a run stopped by a budget. The deeper tests of each item are named in the row's comment.

#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <vector>

#include "case_fixtures.hpp"
#include "runner_fixtures.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using nlohmann::json;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;
namespace out = storesep::io::output;

enum class on_disk { nothing, partial };

struct row {
  const char* item;                             ///< issue 8, section 2 item
  std::function<std::string()> text;            ///< the case file's text
  int code;                                     ///< expected exit code
  std::vector<std::string> message;             ///< substrings of stderr (the key path first)
  on_disk written;
  const char* status = "";                      ///< summary status when partial
};

std::string with(const std::function<void(json&)>& edit) {
  json c = storesep::test::valid_case();
  edit(c);
  return c.dump(2);
}

std::string replaced(std::string text, const std::string& what, const std::string& by) {
  const std::size_t at = text.find(what);
  REQUIRE(at != std::string::npos);
  return text.replace(at, what.size(), by);
}

}  // namespace

TEST_CASE("Bad-input table: every category of issue 8 gives its exit code, names its key and writes nothing "
          "(or files marked partial)",
          "[case_file][bad_input][table]") {
  const std::string fixture = storesep::test::valid_case().dump(2);
  const std::vector<row> rows{
      // 1: a repeated key (hostile_input_test "A repeated key ...")
      {"1 duplicate key", [&] { return replaced(fixture, "{", "{\"units\": \"SI\","); }, out::bad_input,
       {"units", "repeated"}, on_disk::nothing},
      {"1 duplicate nested key", [&] { return replaced(fixture, "\"Izz\": 360", "\"Izz\": 360, \"Izz\": 36"); },
       out::bad_input, {"store.inertia.Izz"}, on_disk::nothing},
      // 3: a run that needs more steps than the budget is refused before it starts ...
      {"3 step budget at load",
       [] { return with([](json& c) { c["termination"]["end_time"] = 1e9; }); }, out::bad_input,
       {"termination.max_steps"}, on_disk::nothing},
      // ... and a run that reaches a budget stops with its files marked (run_output_test)
      {"3 output budget at run time",
       [] {
         return with([](json& c) {
           c["termination"]["end_time"] = 20.0;
           c["termination"]["max_steps"] = 1000000;
           c["output"] = {{"max_bytes", 1048576}};
         });
       },
       out::run_failed, {"output"}, on_disk::partial, "output_budget_exhausted"},
      // 4: deep nesting (hostile_input_test "Deep nesting ...")
      {"4 deep nesting", [] { return std::string("{\"name\": ").append(100000, '[').append(100000, ']').append("}"); },
       out::bad_input, {"nested at most 64"}, on_disk::nothing},
      // 5: impossible geometry (hostile_input_test "Body-fixed points ...")
      {"5 piston off the store",
       [] { return with([](json& c) { c["store"]["length"] = 9.9; c["ejector"]["pistons"][1]["station"] = 40.0; }); },
       out::bad_input, {"ejector.pistons[1].station"}, on_disk::nothing},
      {"5 CG outside the body",
       [] { return with([](json& c) { c["store"]["length"] = 9.9; c["store"]["cg_from_nose"] = 12.0; }); },
       out::bad_input, {"store.cg_from_nose"}, on_disk::nothing},
      {"5 start inside the pylon",
       [] {
         return with([](json& c) { c["ejector"] = {{"model", "initial_separation"}, {"offset", {0, 0, -0.5}}}; });
       },
       out::bad_input, {"ejector.offset[2]"}, on_disk::nothing},
      // 6: dt below min_step (hostile_input_test "Step sizes ...")
      {"6 dt below min_step", [] { return with([](json& c) { c["termination"]["min_step"] = 1e-3; }); },
       out::bad_input, {"step_controller.dt", "termination.min_step"}, on_disk::nothing},
      // 7: numbers out of range (hostile_input_test "Out-of-range numbers ...")
      {"7 number out of range", [&] { return replaced(fixture, "\"force\": 2400", "\"force\": 1e400"); },
       out::bad_input, {"ejector.pistons[0].force"}, on_disk::nothing},
      {"7 syntax error", [&] { return fixture.substr(0, fixture.size() / 2); }, out::bad_input, {"line"},
       on_disk::nothing},
      // 10: library names, plausibility, piston direction, tolerances, max_step
      {"10 implausible speed of sound", [] { return with([](json& c) { c["flight"]["mach"] = 9.5; }); },
       out::bad_input, {"flight.mach", "150-400 m/s"}, on_disk::nothing},
      {"10 piston pulling into the pylon",
       [] { return with([](json& c) { c["ejector"]["pistons"][1]["direction"] = {0, 0, -1}; }); }, out::bad_input,
       {"ejector.pistons[1].direction"}, on_disk::nothing},
      {"10 event tolerance longer than the run",
       [] { return with([](json& c) { c["termination"]["event_tolerance"] = 1.0; }); }, out::bad_input,
       {"termination.event_tolerance"}, on_disk::nothing},
      {"10 max_step below a fixed dt", [] { return with([](json& c) { c["termination"]["max_step"] = 1e-5; }); },
       out::bad_input, {"step_controller.dt", "max_step"}, on_disk::nothing},
      {"10 name escaping the output directory",
       [] { return with([](json& c) { c["name"] = "../escape"; }); }, out::bad_input, {"name"}, on_disk::nothing},
  };

  for (const row& r : rows) {
    INFO("issue 8 item " << r.item);
    storesep::test::temp_dir dir;
    const fs::path file = dir.write("case.json", r.text());
    // "10 name ..." needs the case's own output directory (no --out); the others write to dir/out.
    const bool own_directory = std::string(r.item).find("name escaping") != std::string::npos;
    const fs::path target = dir.path() / "out";
    const storesep::test::run_outcome o =
        storesep::test::run_in_process(file, own_directory ? std::optional<fs::path>{} : std::optional<fs::path>{target});
    CHECK(o.code == r.code);
    for (const std::string& s : r.message) CHECK_THAT(o.err + o.out, Contains(s));
    if (r.written == on_disk::nothing) {
      CHECK_FALSE(fs::exists(target));
      if (own_directory) CHECK_FALSE(fs::exists(dir.path().parent_path() / "escape"));
    } else {
      REQUIRE(fs::exists(target / "summary.json"));
      const json summary = storesep::test::json_of(target / "summary.json");
      CHECK(summary.at("status") == r.status);
      CHECK(summary.at("partial_output") == true);
      CHECK(fs::exists(target / "trajectory.csv"));
    }
  }
}

TEST_CASE("Bad-input table: a directory or a missing file as the case file is an input error naming the file",
          "[case_file][bad_input][table]") {
  storesep::test::temp_dir dir;
  const fs::path target = dir.path() / "out";
  storesep::test::run_outcome o = storesep::test::run_in_process(dir.path(), target);
  CHECK(o.code == out::bad_input);
  CHECK_THAT(o.err, Contains("a directory"));
  o = storesep::test::run_in_process(dir.path() / "missing.json", target);
  CHECK(o.code == out::bad_input);
  CHECK_THAT(o.err, Contains("missing.json"));
  CHECK_FALSE(fs::exists(target));
}

TEST_CASE("Bad-input table: a distance limit already exceeded at t = 0 stops the run at once (issue 8 item 8)",
          "[case_file][bad_input][table]") {
  storesep::test::temp_dir dir;
  const fs::path file = dir.write("case.json", with([](json& c) {
                                    c["ejector"] = {{"model", "initial_separation"}, {"offset", {0, 0, 1.0}}};
                                    c["termination"]["max_distance_from_carriage"] = 0.5;
                                  }));
  const fs::path target = dir.path() / "out";
  const storesep::test::run_outcome o = storesep::test::run_in_process(file, target);
  CHECK(o.code == out::ok);
  const json summary = storesep::test::json_of(target / "summary.json");
  CHECK(summary.at("status") == "reached_distance");
  CHECK(summary.at("t_final").get<double>() == 0.0);
}

}  // namespace STORESEP_UNITY_ID
