// The flagship release (examples/cases/generic_store_release.json) through the refined
// flowfield grid against direct evaluation of the vortex-lattice field, and the trajectory's
// sensitivity to the axial-force coefficient CA (the case note's drag build-up).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "support/coarse_settings.hpp"
#include "support/validation_figure.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/output/run_case.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {
using namespace storesep;
using namespace storesep::io;

const std::filesystem::path flagship = std::filesystem::path(STORESEP_TEST_DATA_DIR) / "generic_store_release.json";

struct end_state {
  Eigen::Vector3d p_m;
  euler_321<double> attitude_deg;
  std::string aero;
};

/// The flagship's 0.4 s; under the sanitizers the first 0.1 s (tests/support/coarse_settings.hpp:
/// the grid, the lattice and the loads are the same code, over a quarter of the path).
constexpr double end_time = test::full_or_coarse(0.4, 0.1);

/// Under the sanitizers (tests/support/coarse_settings.hpp) the refined grid of the first 0.1 s:
/// spacing 0.2 m instead of 0.1, a 0.5 m drop instead of 2 m (the CG falls 0.25 m in 0.1 s; the
/// box reaches drop + margin = 0.85 m below its carriage position) and path_tolerance 3 % of V
/// instead of 1 %. It is still sampled, refined along the path (one round) and interpolated, at
/// 60,320 nodes against 267,546 and a quarter of the set-up time (Release: 0.63 s against 2.7 s).
void coarse_grid_under_sanitizers(case_file::case_spec& c) {
  if (!test::coarse_under_sanitizers) return;
  case_file::flowfield_spec& f = std::get<case_file::slender_body_spec>(c.aero).flowfield;
  f.spacing = 0.2;
  f.drop_distance = 0.5;
  f.path_tolerance = 0.03;
}

/// The flagship at Δt = 1 ms (10× the case's step; RK4's step error at 1 ms is far below the
/// bounds checked here, report: BM_GenericRelease_StepConvergence) with `edit` applied.
template <class Edit>
end_state run_flagship(Edit edit) {
  case_file::case_spec c = case_file::parse_case_file(flagship);
  std::get<stepping::fixed_step_settings>(c.step_controller.value()).dt = 1e-3;
  REQUIRE(c.termination.end_time == 0.4);
  if (test::coarse_under_sanitizers) c.termination.end_time = end_time;
  edit(c);
  const case_file::case_setup s = case_file::build_case(c);
  case_file::case_observers none;
  const run_result<double> r =
      case_file::case_registry().find("classic_rk4", "fixed")(s, none);
  REQUIRE(r.status == run_status::reached_end_time);
  return {r.state.p_WB_W, to_degrees(euler_angles(r.state.q_WB)), s.aero_description};
}
}  // namespace

TEST_CASE("The flagship trajectory through the refined flowfield grid matches direct evaluation of the lattice field",
          "[case_file][grid][slow][coarse_under_sanitizers]") {
  // Direct evaluation is the reference (the grid only interpolates it). The refined grid's error
  // at the store's load points is at most ~1 % of V (printed in the description); the loads
  // depend on it smoothly, so over 0.4 s the attitude must agree to 0.1 deg and the CG to 1 mm.
  // Under the sanitizers the same bounds hold over 0.1 s on the coarse grid (3 % of V,
  // coarse_grid_under_sanitizers; Release at these settings: 0.007 deg and 0.02 mm).
  const end_state direct = run_flagship([](case_file::case_spec& c) {
    std::get<case_file::slender_body_spec>(c.aero).flowfield.model = case_file::flowfield_kind::vortex_lattice;
  });
  const end_state grid = run_flagship([](case_file::case_spec& c) { coarse_grid_under_sanitizers(c); });
  // The uniform 0.1 m grid of before (a tolerance it meets without refinement), for the printed
  // comparison only: not built under the sanitizers (a third grid; the refined one covers its code).
  const end_state uniform = test::coarse_under_sanitizers ? direct : run_flagship([](case_file::case_spec& c) {
    std::get<case_file::slender_body_spec>(c.aero).flowfield.path_tolerance = 0.5;
  });
  auto report = [&](const char* name, const end_state& e) {
    std::cout << name << ": x y z " << e.p_m.transpose() << " m, psi theta phi " << e.attitude_deg.psi << " "
              << e.attitude_deg.theta << " " << e.attitude_deg.phi << " deg; minus direct: dp "
              << (e.p_m - direct.p_m).transpose() * 1e3 << " mm, dpsi dtheta dphi "
              << e.attitude_deg.psi - direct.attitude_deg.psi << " " << e.attitude_deg.theta - direct.attitude_deg.theta
              << " " << e.attitude_deg.phi - direct.attitude_deg.phi << " deg\n";
  };
  report("direct ", direct);
  report("refined", grid);
  if (!test::coarse_under_sanitizers) report("uniform", uniform);
  std::cout << grid.aero << "\n";
  for (auto [name, g, d] : {std::tuple{"theta at 0.4 s", grid.attitude_deg.theta, direct.attitude_deg.theta},
                             std::tuple{"psi at 0.4 s", grid.attitude_deg.psi, direct.attitude_deg.psi},
                             std::tuple{"phi at 0.4 s", grid.attitude_deg.phi, direct.attitude_deg.phi}})
    storesep::test::validation_figure("flowfield grid: flagship trajectory vs direct evaluation", name, g, d, 0.1, "deg",
                                      "the same run with the lattice evaluated directly");
  storesep::test::validation_figure("flowfield grid: flagship trajectory vs direct evaluation", "max |position difference|",
                                    (grid.p_m - direct.p_m).cwiseAbs().maxCoeff(), 0.0, 1e-3, "m",
                                    "the same run with the lattice evaluated directly");
  CHECK(std::abs(grid.attitude_deg.theta - direct.attitude_deg.theta) < 0.1);
  CHECK(std::abs(grid.attitude_deg.psi - direct.attitude_deg.psi) < 0.1);
  CHECK(std::abs(grid.attitude_deg.phi - direct.attitude_deg.phi) < 0.1);
  CHECK((grid.p_m - direct.p_m).cwiseAbs().maxCoeff() < 1e-3);
}

TEST_CASE("The flagship's trajectory responds to CA as the axial force's impulse predicts", "[case_file][grid][slow][coarse_under_sanitizers]") {
  // x at 0.4 s must move by ΔCA q S t² / (2 m) between two CA values (the axial force along the
  // body axis, which stays within 10 deg of the flight direction: cos ≥ 0.985; the aircraft's
  // perturbation of the local dynamic pressure is a few %): within 5 % of that.
  const case_file::case_spec base = case_file::parse_case_file(flagship);
  const double CA = std::get<case_file::slender_body_spec>(base.aero).axial_force_coefficient;
  const double q = 0.5 * base.flight.density * base.flight.airspeed * base.flight.airspeed;
  const double S = base.store.reference_area, m = base.store.mass, t = end_time;
  std::vector<std::pair<double, end_state>> runs;
  for (double ca : {0.3, 0.5 * CA, CA, 1.5 * CA}) {
    // The uniform 0.1 m grid (path_tolerance 0.5: no refinement): the axial impulse does not
    // depend on the grid's few-% error near the pylon, and four refined grids would cost
    // minutes under the sanitizers. Under the sanitizers the lattice is evaluated directly (the
    // reference the grid interpolates; the test above builds and refines the grid): any grid's
    // set-up evaluates the field directly at the load points of 1200 path poses
    // (build_slender_body.hpp path_poses), 3x the 0.1 s trajectory's own evaluations.
    runs.emplace_back(ca, run_flagship([ca](case_file::case_spec& c) {
                        std::get<case_file::slender_body_spec>(c.aero).axial_force_coefficient = ca;
                        std::get<case_file::slender_body_spec>(c.aero).flowfield.path_tolerance = 0.5;
                        if (test::coarse_under_sanitizers)
                          std::get<case_file::slender_body_spec>(c.aero).flowfield.model = case_file::flowfield_kind::vortex_lattice;
                      }));
    const end_state& e = runs.back().second;
    std::cout << "CA " << ca << ": x " << e.p_m.x() << " m, z " << e.p_m.z() << " m, theta " << e.attitude_deg.theta
              << " deg, psi " << e.attitude_deg.psi << " deg, phi " << e.attitude_deg.phi << " deg at " << end_time << " s\n";
  }
  for (std::size_t i = 1; i < runs.size(); ++i) {
    const double dCA = runs[i].first - runs[0].first;
    const double predicted = dCA * q * S * t * t / (2 * m);
    const double dx = std::abs(runs[i].second.p_m.x() - runs[0].second.p_m.x());
    INFO("CA " << runs[i].first << " vs 0.3: |dx| " << dx << " m, predicted " << predicted << " m");
    CHECK(dx == Approx(std::abs(predicted)).epsilon(0.05));
  }
}

}  // namespace STORESEP_UNITY_ID
