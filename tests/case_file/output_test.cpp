// The output conventions: trajectory rows in the reporting axes of reports 000 and 004 (x aft,
// y starboard, z down), Euler angles in degrees, body-axis velocities (report 003 B.4), unit
// conversion; the throttled progress line; case text in CSV comments; where the output may go.

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "case_fixtures.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/io/output/csv_comments.hpp"
#include "storesep/io/output/output_directory.hpp"
#include "storesep/io/output/progress_line.hpp"
#include "storesep/io/output/trajectory_csv.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io::output;
}  // namespace

TEST_CASE("Trajectory rows report the CG displacement in the reporting axes: x aft, y starboard, z down "
          "(reports 000 and 004)",
          "[case_file][output]") {
  trajectory_record r;
  r.t = 0.25;
  r.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);  // W: x forward along the flight path, y right, z down
  const output_units si(unit_system::si);
  const trajectory_row row = make_trajectory_row(r, si);
  CHECK(row[0] == 0.25);
  CHECK(row[1] == -1.0);  // 1 m forward is -1 m aft
  CHECK(row[2] == 2.0);
  CHECK(row[3] == 3.0);

  const output_units ft(unit_system::ft_slug_lbf);
  const trajectory_row row_ft = make_trajectory_row(r, ft);
  CHECK(row_ft[3] == Approx(3.0 / 0.3048).epsilon(1e-15));  // 1 ft = 0.3048 m exactly
}

TEST_CASE("Trajectory rows give 3-2-1 Euler angles in degrees and the CG velocity in body axes "
          "(report 003 B.4)",
          "[case_file][output]") {
  // Nose 10 deg up, moving straight down at 5 m/s relative to W, pitching at 0.2 rad/s.
  const double theta = 10.0 * units::degree;
  const Eigen::Quaterniond q = quaternion_from_euler(0.0, theta, 0.0);
  trajectory_record r;
  r.euler = Eigen::Vector3d(0.0, theta, 0.0);  // (psi, theta, phi), as the recorder stores them
  r.q_WB = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  r.v_W = Eigen::Vector3d(0.0, 0.0, 5.0);
  r.w_B = Eigen::Vector3d(0.0, 0.2, 0.0);
  const trajectory_row row = make_trajectory_row(r, output_units(unit_system::si));
  CHECK(row[4] == Approx(0.0).margin(1e-12));   // phi
  CHECK(row[5] == Approx(10.0).epsilon(1e-14)); // theta [deg]
  CHECK(row[6] == Approx(0.0).margin(1e-12));   // psi
  // Down in W is, in nose-up body axes, partly along -x_B (the nose points up and away from it):
  // v_B = R_BW (0, 0, 5) = (-5 sin(theta), 0, 5 cos(theta)).
  CHECK(row[7] == Approx(-5.0 * std::sin(theta)).epsilon(1e-14));
  CHECK(row[8] == Approx(0.0).margin(1e-14));
  CHECK(row[9] == Approx(5.0 * std::cos(theta)).epsilon(1e-14));
  CHECK(row[11] == Approx(0.2 / units::degree).epsilon(1e-14));  // q [deg/s]
}

TEST_CASE("The progress line is silent for short runs and throttled for long ones", "[case_file][output]") {
  std::ostringstream quiet;
  progress_line slow_to_start(1.0, quiet, 0.0, 3600.0);  // first update only after an hour
  CHECK_FALSE(slow_to_start.due());
  slow_to_start.finish();
  CHECK(quiet.str().empty());

  std::ostringstream os;
  progress_line p(0.4, os, 0.0, 0.0);
  REQUIRE(p.due());
  p.update(0.1, 1000);
  CHECK(os.str().find("t = 0.1000 / 0.4000 s ( 25 %), 1000 steps") != std::string::npos);
  CHECK(os.str().front() == '\r');  // rewritten in place
  p.finish();
  CHECK(os.str().back() == '\n');

  std::ostringstream throttled;
  progress_line t(1.0, throttled, 3600.0, 0.0);  // at most one update an hour
  CHECK(t.due());
  t.update(0.5, 10);
  CHECK_FALSE(t.due());
}

TEST_CASE("Text for a CSV comment line stays on one line, control characters escaped reversibly",
          "[case_file][output]") {
  CHECK(comment_safe("store release, M 0.95") == "store release, M 0.95");
  CHECK(comment_safe("a\nb\r\tc") == "a\\nb\\r\\tc");
  CHECK(comment_safe(std::string("x\x1b[2Jy\x7f") + '\0') == "x\\x1b[2Jy\\x7f\\x00");
  CHECK(comment_safe("C:\\n") == "C:\\\\n");  // a backslash is doubled, so "\\n" is not a newline
  CHECK(comment_safe("\xc3\xa9t\xc3\xa9") == "\xc3\xa9t\xc3\xa9");  // UTF-8 is kept
}

TEST_CASE("A case's output directory stays below the working directory, and its name is one path component",
          "[case_file][output]") {
  CHECK(case_output_directory("flagship", "out/flagship") == std::filesystem::path("out/flagship"));
  CHECK(case_output_directory("flagship", "results/run 1") == std::filesystem::path("results/run 1"));
  CHECK(case_output_directory("a/b", "out/elsewhere") == std::filesystem::path("out/elsewhere"));  // name unused
  for (const char* name : {"../x", "a/b", "a\\b", "..", ".", "a\nb"}) {
    INFO(name);
    const invalid_input e = test::thrown_by([&] { (void)case_output_directory(name, std::string("out/") + name); });
    CHECK(e.field() == "name");
    CHECK(e.value().find('\n') == std::string::npos);
  }
  for (const char* dir : {"/tmp/x", "../x", "out/../../x", ".", "./", "out/\x01"}) {
    INFO(dir);
    const invalid_input e = test::thrown_by([&] { (void)case_output_directory("n", dir); });
    CHECK(e.field() == "output.directory");
    CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("--out"));
  }
}

TEST_CASE("The runner removes from an output directory exactly the PNG files the plot scripts write there",
          "[case_file][output]") {
  // scripts/plot.sh runs examples/plots/trajectory.gp and loads.gp: `set output dir . "/X.png"`.
  const std::filesystem::path plots = std::filesystem::path(STORESEP_TEST_DATA_DIR).parent_path() / "plots";
  std::set<std::string> written;
  for (const char* gp : {"trajectory.gp", "loads.gp"}) {
    std::ifstream in(plots / gp);
    REQUIRE(in);
    const std::regex output_line(R"re(^set output dir \. "/([A-Za-z_]+\.png)")re");
    for (std::string l; std::getline(in, l);) {
      std::smatch m;
      if (std::regex_search(l, m, output_line)) written.insert(m[1]);
    }
  }
  std::set<std::string> removed;
  for (const char* n : runner_file_names)
    if (std::string(n).ends_with(".png")) removed.insert(n);
  CHECK(written == std::set<std::string>{"trajectory.png", "velocities.png", "loads.png"});
  CHECK(removed == written);
}

}  // namespace STORESEP_UNITY_ID
