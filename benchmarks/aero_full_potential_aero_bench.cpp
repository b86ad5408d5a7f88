// The full-potential store-load model (aero/full_potential/full_potential_aero.hpp) on the grid of
// examples/cases/generic_store_release_m06_fp_aero.json (WL/AD wing and pylon, both sides, the
// finned store, M 0.6; its coarse paneling and the default field box in 0.5 m stretched cells):
//   BM_FpAeroSetup          the model from the case: the aircraft and store blocks factorised,
//                           the box and its FFT kernel, the carriage solve from G = 0;
//   BM_FpAeroCarriageCold   the coupled loop at carriage from G = 0 (the pose's blocks filled
//                           again each time: a fresh pose);
//   BM_FpAeroNewPose        a query at a new pose (0.3 m down, pitched, moving) from the carriage
//                           G: the pose's blocks, the band, the loop, the loads;
//   /0 the example's grid, /1 (and BM_FpAeroFineSetup) the goal's size: the default paneling and
//   0.25 m stretched cells.
// Threads: the case's (all cores); results are bit-identical for any count.
// Goals (the issue): <= 60 s for the carriage at ~3,000 panels / 2e5 cells, <= 2 s a new pose.
// Measured (Release, the shared 2-core build machine, load ~1.3, 2026-12-18, fpaero helper; one
// iteration each, wall):
//   example grid (960 panels, 7,533 cells):  setup 0.88 s, carriage cold 0.79 s (8 outer
//     iterations), new pose 0.67 s (7 outer iterations from the carriage G);
//   goal size (2,424 panels, 59,292 cells at 0.25 m): setup 6.8 s, carriage cold 5.95 s (8),
//     new pose 6.4 s (10 outer iterations from the carriage G).
// Against the goals (<= 60 s carriage at ~3,000 panels / 2e5 cells, <= 2 s a new pose): the
// carriage at 2,424 panels / 5.9e4 cells is 6 s (the cells cost about linearly: ~20 s expected
// at 2e5, inside the goal); a new pose is 3.2x over its 2 s. perf (new pose, goal size): 45 % is
// the panels' potential at the field's Dirichlet points (field_panel_solver::total_potentials,
// the direct sum over every panel per point and outer iteration: potential_at, log, atan),
// 18 % the band's solve (IncompleteCholesky, CG), 10 % volume_integral::potentials_at (u_vol at
// the centroids). A cluster far field for the potential (cluster_field.hpp has velocities only)
// is the next step.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>

#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_full_potential.hpp"
#include "storesep/io/case_file/parse.hpp"

namespace {
// Its own namespace: the unoptimised check compiles every benchmark file as one unity unit.
namespace fp_aero_bench {

using namespace storesep;
namespace fp = storesep::aero::full_potential;

const std::filesystem::path& example() {
  static const std::filesystem::path p = std::filesystem::path(__FILE__).parent_path().parent_path() / "examples" /
                                         "cases" / "generic_store_release_m06_fp_aero.json";
  return p;
}

struct fp_case {
  io::case_file::case_spec spec;
  flight_condition<double> flight;
};
const fp_case& the_case() {
  static const fp_case c = [] {
    fp_case out{io::case_file::parse_case_file(example()), {}};
    out.flight = io::case_file::build_flight(out.spec.flight);
    return out;
  }();
  return c;
}

const fp::full_potential_aero& model() {
  static const std::shared_ptr<const fp::full_potential_aero> m =
      io::case_file::make_full_potential_aero(the_case().spec, the_case().flight);
  return *m;
}

/// The example at the goal's size: the default paneling (body 40 x 24, surfaces 12 chordwise,
/// fins 6 x 4: about 3,000 panels with both wing sides) and 0.25 m stretched cells.
io::case_file::case_spec fine_spec() {
  io::case_file::case_spec c = the_case().spec;
  auto& a = std::get<io::case_file::full_potential_aero_spec>(c.aero);
  a.solver.paneling = {};
  io::case_file::full_potential_spec fs = a.full_potential_settings();
  fs.spacing = 0.25;
  a.full_potential = fs;
  return c;
}
const fp::full_potential_aero& fine_model() {
  static const std::shared_ptr<const fp::full_potential_aero> m =
      io::case_file::make_full_potential_aero(fine_spec(), the_case().flight);
  return *m;
}

void counters(benchmark::State& state, const fp::full_potential_aero& m) {
  state.counters["panels"] = static_cast<double>(m.system().aircraft_panels() + m.system().store_panels());
  state.counters["cells"] = static_cast<double>(m.box().grid().cell_count());
}

void BM_FpAeroSetup(benchmark::State& state) {
  for (auto _ : state) {
    const auto m = io::case_file::make_full_potential_aero(the_case().spec, the_case().flight);
    state.counters["outer_iterations"] = m->carriage_diagnostics().outer_iterations;
    counters(state, *m);
  }
}
BENCHMARK(BM_FpAeroSetup)->Unit(benchmark::kSecond)->Iterations(1);

void BM_FpAeroFineSetup(benchmark::State& state) {
  for (auto _ : state) {
    const auto m = io::case_file::make_full_potential_aero(fine_spec(), the_case().flight);
    state.counters["outer_iterations"] = m->carriage_diagnostics().outer_iterations;
    counters(state, *m);
  }
}
BENCHMARK(BM_FpAeroFineSetup)->Unit(benchmark::kSecond)->Iterations(1);

const fp::full_potential_aero& model_of(int fine) { return fine ? fine_model() : model(); }

void BM_FpAeroCarriageCold(benchmark::State& state) {
  const fp::full_potential_aero& m = model_of(static_cast<int>(state.range(0)));
  aero::panel::onset_flow onset;
  const flight_condition<double>& f = the_case().flight;
  onset.freestream_A = aero::freestream_in_aircraft_axes(f.airspeed, f.angle_of_attack, f.sideslip);
  onset.store_cg_A = m.carriage().cg_A;
  aero::panel::aircraft_store_system::workspace ws;
  int iterations = 0;
  for (auto _ : state) {
    ws.filled_by = 0;  // a fresh pose: the blocks filled again
    const fp::field_panel_result r = m.solve_pose(m.carriage_pose(), onset, nullptr, ws);
    iterations = r.diagnostics.outer_iterations;
    benchmark::DoNotOptimize(r.loads.data());
  }
  state.counters["outer_iterations"] = iterations;
  counters(state, m);
}
BENCHMARK(BM_FpAeroCarriageCold)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FpAeroNewPose(benchmark::State& state) {
  const fp::full_potential_aero& m = model_of(static_cast<int>(state.range(0)));
  rigid_body_state<double> x;
  x.p_WB_W = Eigen::Vector3d(-0.05, 0.0, 0.3);
  x.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-0.08, Eigen::Vector3d::UnitY()));
  x.v_WB_W = Eigen::Vector3d(0.0, 0.0, 4.0);
  x.w_WB_B = Eigen::Vector3d(0.0, -0.5, 0.0);
  const flight_condition<double>& f = the_case().flight;
  const store_airflow<double> air = compute_airflow(x, f);
  const mass_properties<double> mp(907.0, Eigen::Matrix3d::Identity(),
                                   Eigen::Vector3d(-the_case().spec.store.cg_from_nose, 0, 0));
  const load_query<double> q{0.0, x, air, f, mp};
  fp::full_potential_aero::workspace ws = m.make_workspace();
  (void)m.coefficients(q, ws);  // the workspace's first touch outside the timing
  for (auto _ : state) {
    ws.system.filled_by = 0;  // a new pose: the blocks filled again
    benchmark::DoNotOptimize(m.coefficients(q, ws));
  }
  state.counters["outer_iterations"] = ws.last.outer_iterations;
  counters(state, m);
}
BENCHMARK(BM_FpAeroNewPose)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace fp_aero_bench
}  // namespace
