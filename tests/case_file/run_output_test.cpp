// How the runner (io/output/run_case.hpp) leaves its output directory when a run is
// interrupted, fails to write, runs out of memory or exhausts a budget, and how it treats a
// case name and an output location: the exit code, the message and what is (and is not) on
// disk in each case. Runs that must be signalled or limited run in a child process (fork).

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <new>
#include <thread>

#include <sys/resource.h>

#include "runner_fixtures.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io;
using nlohmann::json;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

/// The staging directory of a run by process `pid` into `dir` (output_directory.hpp).
fs::path staging_of(const fs::path& dir, long pid) {
  return dir.parent_path() / (dir.filename().string() + ".tmp-" + std::to_string(pid));
}

/// An earlier run's files, and a file of the user's, in `dir`.
void plant_earlier_run(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << R"({"status": "reached_end_time", "t_final": 0.4})" << "\n";
  std::ofstream(dir / "trajectory.csv") << "# earlier run\nt,x\n0,0\n";
  for (const char* png : {"trajectory.png", "velocities.png", "loads.png"}) std::ofstream(dir / png) << "PNG";
  std::ofstream(dir / "notes.txt") << "the user's notes";
}

/// Checks that an output CSV is whole: it ends with a newline, every data row has `columns`
/// numbers; returns the rows.
std::vector<std::vector<double>> whole_csv(const fs::path& p, std::size_t columns) {
  const std::string text = test::text_of(p);
  INFO(p.string());
  REQUIRE_FALSE(text.empty());
  CHECK(text.back() == '\n');
  const auto rows = test::csv_rows(p);
  for (const auto& r : rows) REQUIRE(r.size() == columns);
  return rows;
}

/// Stops the run (as the termination callback does) once the recorder has passed t = 0.02 s,
/// then reports an allocation failure, as if the run had run out of memory there.
run_result<double> run_then_bad_alloc(const case_file::case_setup& s, case_file::case_observers& obs) {
  case_file::case_observers first_part = obs;
  first_part.stop_requested = [&obs] { return obs.record->last() && obs.record->last()->t >= 0.02; };
  (void)case_file::case_registry().find("classic_rk4", "fixed")(s, first_part);
  throw std::bad_alloc();
}
}  // namespace

TEST_CASE("SIGTERM stops the run at the next step: complete files marked interrupted replace the earlier "
          "run's, exit code 130",
          "[case_file][runner][interrupt]") {
  test::temp_dir tmp;
  json c = test::valid_case();
  // 9e6 steps (some 30 s): long enough to be interrupted, but it ends anyway (within the
  // default step budget of 1e7, and before the falling store's |p| reaches the divergence
  // limit of 1e5 m at about 140 s).
  c["termination"]["end_time"] = 90.0;
  c["step_controller"]["dt"] = 1e-5;
  c["output"] = {{"every_n_steps", 500}};
  const fs::path file = tmp.write("long.json", c.dump(2));
  const fs::path dir = tmp.path() / "long";
  plant_earlier_run(dir);

  test::child_run child(file, dir, tmp.path() / "child.err");
  // Wait for the run to be under way: rows in the staging directory's trajectory.csv.
  const fs::path staged = staging_of(dir, child.pid()) / "trajectory.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::error_code ec;
  while (!(fs::exists(staged, ec) && fs::file_size(staged, ec) > 5000) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(fs::exists(staged));
  // Mid-run, the output directory still holds the earlier run, untouched.
  CHECK(test::json_of(dir / "summary.json")["status"] == "reached_end_time");
  child.signal(SIGTERM);
  const int code = child.wait();
  const std::string err = test::text_of(tmp.path() / "child.err");
  INFO(err);
  CHECK(code == output::interrupted);
  CHECK(code == 130);
  CHECK_THAT(err, Contains("the run stopped early (interrupted: interrupted by SIGTERM) at t = ") &&
                      Contains("last state: x y z = "));

  const json s = test::json_of(dir / "summary.json");
  CHECK(s["status"] == "interrupted");
  CHECK(s["stop_reason"] == "interrupted by SIGTERM");
  CHECK(s["partial_output"] == true);
  const double t_final = s["t_final"];
  CHECK(t_final > 0.0);
  CHECK(t_final < 90.0);
  // Complete files: every row has all its columns, the last row is where the run stopped, and
  // both files hold the same samples.
  const auto traj = whole_csv(dir / "trajectory.csv", 13);
  const auto loads = whole_csv(dir / "loads.csv", 31);
  REQUIRE(traj.size() > 10);
  CHECK(loads.size() == traj.size());
  CHECK(traj.back()[0] == Approx(t_final).epsilon(1e-9));  // 10 significant digits in the CSV
  CHECK(loads.back()[0] == traj.back()[0]);
  CHECK(traj.back()[3] == Approx(s["final_state"]["z"].get<double>()).epsilon(1e-9));
  CHECK_THAT(test::lines_of(dir / "trajectory.csv")[0], Contains("# PARTIAL: the run stopped early"));
  CHECK(test::json_of(dir / "case_resolved.json")["termination"]["end_time"] == 90.0);
  // The earlier run's files are gone (its plots too), the user's file stays, no staging left.
  for (const char* png : {"trajectory.png", "velocities.png", "loads.png"}) CHECK_FALSE(fs::exists(dir / png));
  CHECK(test::text_of(dir / "notes.txt") == "the user's notes");
  CHECK_FALSE(fs::exists(staging_of(dir, child.pid())));
}

TEST_CASE("A write that fails during the run (file size limit) publishes nothing: the earlier run's files stay "
          "intact",
          "[case_file][runner]") {
  test::temp_dir tmp;
  json c = test::valid_case();  // 1000 steps, every one recorded: some 650 kB of CSV
  const fs::path file = tmp.write("case.json", c.dump(2));
  const fs::path dir = tmp.path() / "out";
  REQUIRE(test::run_in_process(file, dir).code == output::ok);
  std::ofstream(dir / "notes.txt") << "the user's notes";
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(dir)) before[e.path().filename().string()] = test::text_of(e.path());

  // The child may write files of 40 kB at most (even as root); past that a write fails (EFBIG).
  test::child_run child(file, dir, tmp.path() / "child.err", [] {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{40000, 40000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  });
  const int code = child.wait();
  const std::string err = test::text_of(tmp.path() / "child.err");
  INFO(err);
  CHECK(code == output::run_failed);
  CHECK_THAT(err, Contains("cannot write the output to " + dir.string()) && Contains("nothing was published"));
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(dir)) after[e.path().filename().string()] = test::text_of(e.path());
  CHECK(after == before);
  CHECK_FALSE(fs::exists(staging_of(dir, child.pid())));
}

TEST_CASE("An output location that cannot be written is reported with its path before the run (exit code 2)",
          "[case_file][runner]") {
  test::temp_dir tmp;
  const fs::path file = tmp.write("case.json", test::valid_case().dump(2));

  SECTION("the parent is a file") {
    const fs::path blocker = tmp.write("a_file", "not a directory");
    const test::run_outcome r = test::run_in_process(file, blocker / "out");
    CHECK(r.code == output::bad_input);
    CHECK_THAT(r.err, Contains("cannot write the output to " + (blocker / "out").string()) &&
                          Contains("nothing was run and nothing was written"));
    CHECK(r.out.empty());  // not even the description of the case: no work started
    CHECK(test::text_of(blocker) == "not a directory");
  }
  SECTION("the output directory is a file") {
    const fs::path blocker = tmp.write("out", "a file");
    const test::run_outcome r = test::run_in_process(file, blocker);
    CHECK(r.code == output::bad_input);
    CHECK_THAT(r.err, Contains(blocker.string() + " exists and is not a directory"));
    CHECK(test::text_of(blocker) == "a file");
  }
  SECTION("a staging directory of the same name is in the way: reported, not removed") {
    const fs::path dir = tmp.path() / "out";
    plant_earlier_run(dir);
    const fs::path in_the_way = staging_of(dir, ::getpid());
    std::ofstream(in_the_way) << "someone's file";
    const test::run_outcome r = test::run_in_process(file, dir);
    CHECK(r.code == output::bad_input);
    CHECK_THAT(r.err, Contains(in_the_way.string() + " already exists"));
    CHECK(test::text_of(in_the_way) == "someone's file");
    CHECK(test::json_of(dir / "summary.json")["status"] == "reached_end_time");
    CHECK(fs::exists(dir / "trajectory.png"));
  }
}

TEST_CASE("A run over an earlier one replaces only the runner's own files, summary last", "[case_file][runner]") {
  test::temp_dir tmp;
  const fs::path file = tmp.write("case.json", test::valid_case().dump(2));
  const fs::path dir = tmp.path() / "out";
  plant_earlier_run(dir);
  fs::create_directories(dir / "subdir");
  const test::run_outcome r = test::run_in_process(file, dir);
  INFO(r.err);
  REQUIRE(r.code == output::ok);
  CHECK(test::json_of(dir / "summary.json")["status"] == "reached_end_time");
  CHECK(test::json_of(dir / "summary.json")["partial_output"] == false);
  // 0.1 s at 1e-4 s, the initial state, and the two steps the piston cut-off events split
  // (located events are landed on: the step budget test counts them too)
  CHECK(whole_csv(dir / "trajectory.csv", 13).size() == 1003);
  CHECK(whole_csv(dir / "loads.csv", 31).size() == 1003);
  for (const char* png : {"trajectory.png", "velocities.png", "loads.png"}) CHECK_FALSE(fs::exists(dir / png));
  CHECK(test::text_of(dir / "notes.txt") == "the user's notes");
  CHECK(fs::is_directory(dir / "subdir"));
  CHECK_FALSE(fs::exists(staging_of(dir, ::getpid())));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(tmp.path())) entries += e.is_directory() ? 1 : 0;
  CHECK(entries == 1);  // no staging directory left beside "out"
}

TEST_CASE("Running out of memory writes what finished, marked \"failed: out of memory\" with the time and the "
          "last state (exit code 1)",
          "[case_file][runner]") {
  test::temp_dir tmp;
  case_file::policy_registry reg;
  reg.add({"classic_rk4", "fixed", &run_then_bad_alloc});
  const fs::path file = tmp.write("case.json", test::valid_case().dump(2));
  const fs::path dir = tmp.path() / "out";
  const test::run_outcome r = test::run_in_process(file, dir, reg);
  INFO(r.err);
  CHECK(r.code == output::run_failed);
  CHECK_THAT(r.err, Contains("the run FAILED: out of memory (std::bad_alloc) at t = 0.020") &&
                        Contains("last recorded state: x y z = "));
  const json s = test::json_of(dir / "summary.json");
  CHECK(s["status"] == "failed: out of memory");
  CHECK(s["partial_output"] == true);
  CHECK(s["failure"]["reason"] == "out of memory");
  // The first step at or after 0.02 s (steps of 1e-4 s): 0.02 within round-off.
  CHECK(s["failure"]["t"].get<double>() == Approx(0.02).margin(1.5e-4));
  CHECK(s["t_final"] == s["failure"]["t"]);
  CHECK_THAT(s["failure"]["last_state"].get<std::string>(), Contains("[p_W "));
  const auto traj = whole_csv(dir / "trajectory.csv", 13);
  CHECK(traj.back()[0] == Approx(s["t_final"].get<double>()).epsilon(1e-9));
  CHECK(traj.back()[3] == Approx(s["final_state"]["z"].get<double>()).epsilon(1e-9));
  CHECK_THAT(test::lines_of(dir / "trajectory.csv")[0], Contains("# PARTIAL: the run FAILED"));
}

TEST_CASE("A case name is written on one line, control characters escaped, in the CSV headers and on the terminal",
          "[case_file][runner]") {
  test::temp_dir tmp;
  json c = test::valid_case();
  c["name"] = "evil\n# injected line\x1b[2J";
  const fs::path file = tmp.write("case.json", c.dump(2));
  const fs::path dir = tmp.path() / "out";
  const test::run_outcome r = test::run_in_process(file, dir);
  INFO(r.err);
  REQUIRE(r.code == output::ok);
  for (const char* csv : {"trajectory.csv", "loads.csv"}) {
    const auto lines = test::lines_of(dir / csv);
    REQUIRE_FALSE(lines.empty());
    CHECK_THAT(lines[0], Contains("case: evil\\n# injected line\\x1b[2J"));
    for (const std::string& l : lines) CHECK(l.rfind("# injected", 0) == std::string::npos);
    CHECK(lines[1].rfind("# units: ", 0) == 0);
  }
  CHECK_THAT(r.out, Contains("case \"evil\\n# injected line\\x1b[2J\""));
  CHECK(r.out.find('\x1b') == std::string::npos);
  CHECK(test::json_of(dir / "summary.json")["case"]["name"] == c["name"]);  // JSON escapes it itself
}

TEST_CASE("A case name or output.directory that would leave the working directory is refused before the run "
          "(exit code 2); --out is taken as written",
          "[case_file][runner]") {
  test::temp_dir tmp;
  const fs::path work = tmp.path() / "work";
  fs::create_directories(work);
  struct cwd_guard {
    fs::path old = fs::current_path();
    ~cwd_guard() { fs::current_path(old); }
  } restore;
  fs::current_path(work);

  struct bad_location {
    const char* what;
    std::function<void(json&)> apply;
    const char* key;
  };
  const std::vector<bad_location> cases{
      {"name with ../", [](json& c) { c["name"] = "../escape"; }, "name: got \"../escape\""},
      {"name with a separator", [](json& c) { c["name"] = "a/b"; }, "name: got \"a/b\""},
      {"name ..", [](json& c) { c["name"] = ".."; }, "name: got \"..\""},
      {"absolute directory", [&](json& c) { c["output"] = {{"directory", (tmp.path() / "abs").string()}}; },
       "output.directory"},
      {"directory with ..", [](json& c) { c["output"] = {{"directory", "x/../../escape"}}; }, "output.directory"},
      {"directory .", [](json& c) { c["output"] = {{"directory", "."}}; }, "output.directory"},
  };
  for (const bad_location& b : cases) {
    INFO(b.what);
    json c = test::valid_case();
    b.apply(c);
    const fs::path file = tmp.write("case.json", c.dump(2));
    const test::run_outcome r = test::run_in_process(file, std::nullopt);
    CHECK(r.code == output::bad_input);
    CHECK_THAT(r.err, Contains(b.key) && Contains("nothing was run and nothing was written"));
    CHECK(r.out.empty());
    CHECK(fs::is_empty(work));
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path())) ++entries;
    CHECK(entries == 2);  // work/ and case.json: nothing escaped
  }

  // The same absolute directory, given on the command line, is used.
  json c = test::valid_case();
  c["name"] = "../escape";
  const fs::path file = tmp.write("case.json", c.dump(2));
  const test::run_outcome r = test::run_in_process(file, tmp.path() / "chosen");
  CHECK(r.code == output::ok);
  CHECK(fs::exists(tmp.path() / "chosen" / "summary.json"));
  // A plain name under the default out/<name>, relative to the working directory.
  c["name"] = "plain name";
  tmp.write("case.json", c.dump(2));
  CHECK(test::run_in_process(file, std::nullopt).code == output::ok);
  CHECK(fs::exists(work / "out" / "plain name" / "summary.json"));
}

TEST_CASE("The step budget ends the run with status reached_step_limit, the time and the last state in the "
          "summary and on stderr (exit code 1)",
          "[case_file][runner]") {
  test::temp_dir tmp;
  json c = test::valid_case();
  // 0.1 s at 1e-4 s is 1000 steps, and the two piston cut-offs shorten two of them (events are
  // landed on): 1002 steps. A budget of 1000 (what the load-time check allows) ends 2 short.
  c["termination"]["max_steps"] = 1000;
  const fs::path file = tmp.write("case.json", c.dump(2));
  const fs::path dir = tmp.path() / "out";
  const test::run_outcome r = test::run_in_process(file, dir);
  INFO(r.err);
  CHECK(r.code == output::run_failed);
  CHECK_THAT(r.err, Contains("the run stopped early (reached_step_limit: termination.max_steps = 1000 accepted "
                             "steps reached) at t = 0.09") &&
                        Contains("last state: x y z = "));
  const json s = test::json_of(dir / "summary.json");
  CHECK(s["status"] == "reached_step_limit");
  CHECK(s["partial_output"] == true);
  CHECK(s["accepted_steps"] == 1000);
  const double t_final = s["t_final"];
  // 1000 steps of 1e-4 s less the two parts cut off at the events (each less than a step).
  CHECK(t_final > 0.1 - 2e-4);
  CHECK(t_final < 0.1);
  const auto traj = whole_csv(dir / "trajectory.csv", 13);
  CHECK(traj.size() == 1001);  // every step recorded, and the initial state
  CHECK(traj.back()[0] == Approx(t_final).epsilon(1e-9));
  CHECK(traj.back()[3] == Approx(s["final_state"]["z"].get<double>()).epsilon(1e-9));
  CHECK_THAT(test::lines_of(dir / "trajectory.csv")[0], Contains("# PARTIAL: the run stopped early at t = 0.09"));
}

TEST_CASE("The output budget ends the run with status output_budget_exhausted, the CSV files within it "
          "(exit code 1)",
          "[case_file][runner]") {
  test::temp_dir tmp;
  json c = test::valid_case();
  // 5000 steps, every one recorded: some 3 MB of CSV; the budget is the smallest allowed, 1 MiB.
  c["termination"]["end_time"] = 0.5;
  c["output"] = {{"max_bytes", 1 << 20}};
  const fs::path file = tmp.write("case.json", c.dump(2));
  const fs::path dir = tmp.path() / "out";
  const test::run_outcome r = test::run_in_process(file, dir);
  INFO(r.err);
  CHECK(r.code == output::run_failed);
  CHECK_THAT(r.err, Contains("the run stopped early (output_budget_exhausted: output.max_bytes = 1048576 bytes") &&
                        Contains("last state: x y z = "));
  const json s = test::json_of(dir / "summary.json");
  CHECK(s["status"] == "output_budget_exhausted");
  CHECK(s["partial_output"] == true);
  const double t_final = s["t_final"];
  CHECK(t_final > 0.05);
  CHECK(t_final < 0.5);
  const auto bytes = fs::file_size(dir / "trajectory.csv") + fs::file_size(dir / "loads.csv");
  CHECK(bytes <= (1u << 20));
  CHECK(bytes > (1u << 20) - 3 * 1024);  // stopped within a row or so of the budget
  const auto traj = whole_csv(dir / "trajectory.csv", 13);
  CHECK(whole_csv(dir / "loads.csv", 31).size() == traj.size());
  CHECK(traj.back()[0] == Approx(t_final).epsilon(1e-9));
  CHECK(s["accepted_steps"].get<std::size_t>() + 1 == traj.size());  // every step recorded up to the stop
}

}  // namespace STORESEP_UNITY_ID
