// The runner pipeline (io/output/run_case.hpp) with one compiled pair (classic_rk4 x fixed):
// nothing is written for a bad case; a good one writes the trajectory, loads, summary and
// resolved case with machine-readable headers; a failing run writes files marked partial.

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

#include "runner_fixtures.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io;
using nlohmann::json;
using Catch::Matchers::Contains;

using test::lines_of;

test::run_outcome run(const std::filesystem::path& file, const std::filesystem::path& out_dir) {
  return test::run_in_process(file, out_dir);
}

/// The flagship case file; under the sanitizers (tests/support/coarse_settings.hpp) a copy in
/// `dir` whose grid starts at 0.2 m instead of 0.1 m and is refined to 4 % of V instead of 1 %:
/// the runner still samples, refines (the tolerance is met: 2.8 % at the held-out poses, so no
/// grid warning joins the Mach one) and writes every file over the whole 0.4 s path, at 66,120
/// nodes against 267,546 (set-up in Release 1.1 s against 2.7 s). The checks below are
/// qualitative (events, signs, theta's peak, the files' consistency) and hold on either grid
/// (Release, coarse: cut-offs within 5 us and final theta within 0.03 deg of the full grid's).
std::filesystem::path flagship_case(const test::temp_dir& dir) {
  const std::filesystem::path file = std::filesystem::path(STORESEP_TEST_DATA_DIR) / "generic_store_release.json";
  if (!test::coarse_under_sanitizers) return file;
  json c = test::json_of(file);
  c["aero"]["flowfield"]["spacing"]["value"] = 0.2;
  c["aero"]["flowfield"]["path_tolerance"] = 0.04;
  return dir.write("generic_store_release_coarse.json", c.dump(2));
}
}  // namespace

TEST_CASE("A bad case is reported with its key path and nothing is written", "[case_file][runner]") {
  test::temp_dir dir;
  const std::filesystem::path out = dir.path() / "out";
  struct fault {
    const char* what;
    std::function<void(json&)> apply;
    const char* key;
  };
  const std::vector<fault> faults{
      {"missing field", [](json& c) { c["store"].erase("reference"); }, "store.reference"},
      {"bad unit", [](json& c) { c["termination"]["end_time"] = {{"value", 1}, {"unit", "h"}}; }, "termination.end_time.unit"},
      {"missing CSV", [](json& c) { c["aero"] = {{"model", "coefficient_history"}, {"csv", "x.csv"}}; }, "aero.csv"},
      {"illegal pair", [](json& c) { c["integrator"] = "dormand_prince54"; c["step_controller"] = {{"model", "odeint_step_control"}}; },
       "step_controller.model"},
      {"bad tensor", [](json& c) { c["store"]["inertia"]["Izz"] = 10; }, "store.inertia"},
  };
  for (const fault& f : faults) {
    INFO(f.what);
    json c = test::valid_case();
    f.apply(c);
    const auto file = dir.write("bad.json", c.dump(2));
    const test::run_outcome r = run(file, out);
    CHECK(r.code == output::bad_input);
    CHECK_THAT(r.err, Contains(f.key) && Contains("nothing was run and nothing was written"));
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("The flagship run writes its files with machine-readable headers, the piston cut-offs as "
          "events and the warning that M 0.95 is outside the aero model's validity (report 003 Table 1)",
          "[case_file][runner][coarse_under_sanitizers]") {
  test::temp_dir dir;
  const std::filesystem::path out = dir.path() / "flagship";
  const std::filesystem::path flagship = flagship_case(dir);
  const test::run_outcome r = run(flagship, out);
  INFO(r.out << r.err);
  REQUIRE(r.code == output::ok);
  CHECK_THAT(r.err, Contains("WARNING: M 0.95 exceeds the configuration's estimated critical Mach"));
  for (const char* f : {"trajectory.csv", "loads.csv", "summary.json", "case_resolved.json"})
    CHECK(std::filesystem::exists(out / f));

  const auto traj = lines_of(out / "trajectory.csv");
  REQUIRE(traj.size() > 10);
  CHECK(traj[1] == "# units: ft-slug-lbf");
  CHECK(traj[2] == "# column_units: s,ft,ft,ft,deg,deg,deg,ft/s,ft/s,ft/s,deg/s,deg/s,deg/s");
  const auto header = std::find(traj.begin(), traj.end(), "t,x,y,z,phi,theta,psi,u,v,w,p,q,r");
  REQUIRE(header != traj.end());
  CHECK(lines_of(out / "loads.csv")[1] == "# units: ft-slug-lbf");

  json s;
  std::ifstream(out / "summary.json") >> s;
  CHECK(s["status"] == "reached_end_time");
  CHECK(s["aero_model"] == "slender_body");
  CHECK_FALSE(s.contains("notice"));
  REQUIRE(s["warnings"].size() == 1);
  CHECK_THAT(s["warnings"][0].get<std::string>(), Contains("outside its validity"));
  CHECK(s["partial_output"] == false);
  REQUIRE(s["events"].size() == 2);
  // Report 003 appendix C: the aft piston (9600 lbf) cuts off before the forward one (2400 lbf).
  CHECK(s["events"][0]["name"] == "aft piston cut-off");
  CHECK(s["events"][1]["name"] == "forward piston cut-off");
  const double t_aft = s["events"][0]["t"], t_fwd = s["events"][1]["t"];
  CHECK(t_aft < t_fwd);
  CHECK(t_fwd < s["t_final"].get<double>());
  // The summary's final state is the trajectory's last row.
  std::istringstream last(traj.back());
  std::vector<double> row;
  for (std::string cell; std::getline(last, cell, ',');) row.push_back(std::stod(cell));
  REQUIRE(row.size() == 13);
  CHECK(row[0] == Approx(s["t_final"].get<double>()).epsilon(1e-12));
  CHECK(row[3] == Approx(s["final_state"]["z"].get<double>()).epsilon(1e-9));  // 10 digits in the CSV
  CHECK(row[5] == Approx(s["final_state"]["theta"].get<double>()).epsilon(1e-9));
  // The store falls (z down > 0); the aft piston's moment pitches it nose up first, then the
  // nose-down aerodynamic moment at carriage (report 003: "nose-down pitching moment")
  // reverses the motion: theta peaks and ends below its peak.
  CHECK(row[3] > 0);
  double theta_max = 0;
  for (std::size_t i = header - traj.begin() + 1; i < traj.size(); ++i) {
    std::istringstream in(traj[i]);
    std::string cell;
    for (int k = 0; k <= 5; ++k) std::getline(in, cell, ',');
    theta_max = std::max(theta_max, std::stod(cell));
  }
  CHECK(theta_max > 1.0);
  CHECK(row[5] < theta_max - 1.0);

  // The resolved case reads back as the same setup.
  CHECK(case_file::parse_case_file(out / "case_resolved.json") == case_file::parse_case_file(flagship));
}

TEST_CASE("A run that fails writes its files marked partial, with the failure in the summary",
          "[case_file][runner]") {
  test::temp_dir dir;
  json c = test::valid_case();
  // Tabulated loads up to 0.05 s only, and out_of_range "error": the run must stop at 0.05 s.
  c["aero"] = {{"model", "coefficient_history"}, {"t", {0, 0.05}}, {"Cm", {0.1, 0.1}}, {"out_of_range", "error"}};
  const auto file = dir.write("fails.json", c.dump(2));
  const std::filesystem::path out = dir.path() / "fails";
  const test::run_outcome r = run(file, out);
  CHECK(r.code == output::run_failed);
  CHECK_THAT(r.err, Contains("FAILED"));
  json s;
  std::ifstream(out / "summary.json") >> s;
  CHECK(s["status"] == "failed");
  CHECK(s["partial_output"] == true);
  CHECK(s["failure"]["reason"] == "table out of range");
  CHECK(s["failure"]["t"].get<double>() == Approx(0.05).margin(2e-4));  // within a step of the table's end
  const auto traj = lines_of(out / "trajectory.csv");
  REQUIRE_FALSE(traj.empty());
  CHECK_THAT(traj[0], Contains("# PARTIAL"));
}

}  // namespace STORESEP_UNITY_ID
