// Issue 4 §6: a whole 0.5 s generic-store release (generic_release.hpp: report 003 Table 1 store
// and pistons, WL/AD wing + pylon, M 0.95, classic RK4 at Δt = 1 ms) with slender-body store
// loads in the vortex-lattice flowfield, through the precomputed uniform grid, through the same
// grid refined along the store's path (flowfield_grid.hpp `refine`) and by direct evaluation;
// the one-off set-up (lattice assembly and LU factorisation, flowfield, grid build) apart; and,
// for ratios in the same run, the freestream-only slender-body and the no-aero trajectories.
// BM_GenericRelease_StepConvergence reports (as counters) the final θ and z at Δt and Δt/4.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "generic_release.hpp"
#include "storesep/aero/store_path_samples.hpp"

namespace {

using namespace storesep;
namespace rel = storesep::bench::release;
using aero::aircraft::aircraft_flowfield;
using aero::aircraft::flowfield_grid;
using grid_t = flowfield_grid<aircraft_flowfield>;

const aero::aircraft::aircraft_model& model() {
  static const aero::aircraft::aircraft_model m = rel::aircraft();
  return m;
}
std::shared_ptr<const aircraft_flowfield> direct_field() {
  static const auto f = std::make_shared<const aircraft_flowfield>(rel::aircraft_flowfield(model()));
  return f;
}
std::shared_ptr<const grid_t> grid_field() {
  static const auto g = std::make_shared<const grid_t>(rel::grid(*direct_field()));
  return g;
}

/// The uniform grid refined at the store's load points along the path to 1 % of V∞
/// (what the case runner does for `aero.flowfield.path_tolerance` 1 %, build_slender_body.hpp).
grid_t refine_for_path(grid_t g) {
  const auto probe = rel::store_aero(std::make_shared<const aero::uniform_flowfield>(rel::flight().airspeed));
  (void)aero::refine_along_path(g, probe, aero::generic_store_cg_station, rel::carriage(),
                                aero::store_path_extent{2.5, 0.5, 0.5}, 400, 0.01 * rel::flight().airspeed, 2000000);
  return g;
}
std::shared_ptr<const grid_t> refined_grid_field() {
  static const auto g = std::make_shared<const grid_t>(refine_for_path(rel::grid(*direct_field())));
  return g;
}

/// The grid, evaluating the direct field at the same points and keeping the largest
/// difference: the grid's interpolation error where the store actually samples the flowfield.
class checked_grid {
 public:
  explicit checked_grid(std::shared_ptr<const grid_t> g) : g_(std::move(g)) {}
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d u = g_->perturbation_velocity(p);
    const double e = (u - g_->direct().perturbation_velocity(p)).cwiseAbs().maxCoeff();
    if (e > s_->worst) s_->worst = e, s_->where = p;
    s_->sum2 += e * e;
    ++s_->n;
    return u;
  }
  void perturbation_velocities(const Eigen::Matrix3Xd& pts, Eigen::Matrix3Xd& out) const {
    out.resize(3, pts.cols());
    for (Eigen::Index i = 0; i < pts.cols(); ++i) out.col(i) = perturbation_velocity(pts.col(i));
  }
  double freestream_speed() const { return g_->freestream_speed(); }
  struct stats {
    double worst = 0.0, sum2 = 0.0;
    long n = 0;
    Eigen::Vector3d where = Eigen::Vector3d::Zero();
  };
  const stats& errors() const { return *s_; }

 private:
  std::shared_ptr<const grid_t> g_;
  std::shared_ptr<stats> s_ = std::make_shared<stats>();
};

template <class Sim>
void run_trajectory(benchmark::State& st, Sim& sim) {
  const rigid_body_state<double> x0;
  const run_options o = rel::options();
  run_result<double> r;
  for (auto _ : st) {
    r = sim.run(x0, o);
    benchmark::DoNotOptimize(r.state.p_WB_W.data());
  }
  st.counters["steps"] = static_cast<double>(r.accepted_steps);
  st.counters["rhs"] = static_cast<double>(r.rhs_evaluations);
  st.counters["z_end_m"] = r.state.p_WB_W.z();
  st.counters["theta_end_deg"] = rel::final_pitch(r) / units::degree;
  st.counters["dt_s"] = rel::step;
}

void BM_GenericRelease_Trajectory_LatticeGrid(benchmark::State& st) {
  auto sim = rel::make_simulator(rel::store_aero(grid_field()));
  run_trajectory(st, sim);
  st.counters["grid_nodes"] = static_cast<double>(grid_field()->nodes().prod());
}
BENCHMARK(BM_GenericRelease_Trajectory_LatticeGrid)->Unit(benchmark::kMillisecond);

void BM_GenericRelease_Trajectory_LatticeRefinedGrid(benchmark::State& st) {
  auto sim = rel::make_simulator(rel::store_aero(refined_grid_field()));
  run_trajectory(st, sim);
  st.counters["grid_nodes"] = static_cast<double>(refined_grid_field()->node_count());
}
BENCHMARK(BM_GenericRelease_Trajectory_LatticeRefinedGrid)->Unit(benchmark::kMillisecond);

void BM_GenericRelease_Trajectory_LatticeDirect(benchmark::State& st) {
  auto sim = rel::make_simulator(rel::store_aero(direct_field()));
  run_trajectory(st, sim);
  st.counters["panels"] = static_cast<double>(model().unknowns());
}
BENCHMARK(BM_GenericRelease_Trajectory_LatticeDirect)->Unit(benchmark::kMillisecond);

void BM_GenericRelease_Trajectory_Freestream(benchmark::State& st) {
  auto sim = rel::make_simulator(
      rel::store_aero(std::make_shared<const aero::uniform_flowfield>(rel::flight().airspeed)));
  run_trajectory(st, sim);
}
BENCHMARK(BM_GenericRelease_Trajectory_Freestream)->Unit(benchmark::kMillisecond);

void BM_GenericRelease_Trajectory_NoAero(benchmark::State& st) {
  auto sim = rel::make_no_aero_simulator();
  run_trajectory(st, sim);
}
BENCHMARK(BM_GenericRelease_Trajectory_NoAero)->Unit(benchmark::kMillisecond);

/// The one-off set-up, per flight condition: geometry, influence matrix and LU factorisation of
/// the WL/AD lattice (Arg 0: this only), then also the flowfield and the grid (Arg 1).
void BM_GenericRelease_Setup(benchmark::State& st) {
  for (auto _ : st) {
    const aero::aircraft::aircraft_model m = rel::aircraft();
    if (st.range(0) == 1) {
      const grid_t g = rel::grid(rel::aircraft_flowfield(m));
      benchmark::DoNotOptimize(&g);
    }
    if (st.range(0) == 2) {
      const grid_t g = refine_for_path(rel::grid(rel::aircraft_flowfield(m)));
      benchmark::DoNotOptimize(&g);
    }
    benchmark::DoNotOptimize(&m);
  }
  st.SetLabel(st.range(0) == 0 ? "lattice + LU" : st.range(0) == 1 ? "lattice + LU + grid" : "lattice + LU + refined grid");
  st.counters["panels"] = static_cast<double>(model().unknowns());
  st.counters["grid_nodes"] = static_cast<double>(grid_field()->nodes().prod());
}
BENCHMARK(BM_GenericRelease_Setup)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// Not a timing: the Δt study behind rel::step. Counters: final θ [deg] and z [m] at Δt and at
/// Δt/4 for the lattice-grid trajectory, their differences, and the grid-vs-direct difference
/// of the same trajectory at Δt (how much the grid's interpolation moves the result), the grid's
/// largest error against direct evaluation at the points the store queried along the path and
/// the grid's own error estimate (flowfield_grid.hpp). Also the largest excursion of the CG from
/// carriage, to show the path stays in the grid's box.
void BM_GenericRelease_StepConvergence(benchmark::State& st) {
  const rigid_body_state<double> x0;
  const run_options o = rel::options();
  auto coarse = rel::make_simulator(rel::store_aero(grid_field()), rel::step);
  auto fine = rel::make_simulator(rel::store_aero(grid_field()), rel::step / 4);
  auto direct = rel::make_simulator(rel::store_aero(direct_field()), rel::step);
  run_result<double> rc, rf, rd;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  for (auto _ : st) {
    rc = coarse.run(x0, o, [&](const step_sample<double>& s) {
      lo = lo.cwiseMin(s.state.p_WB_W);
      hi = hi.cwiseMax(s.state.p_WB_W);
    });
    rf = fine.run(x0, o);
    rd = direct.run(x0, o);
  }
  const double deg = units::degree;
  st.counters["theta_dt_deg"] = rel::final_pitch(rc) / deg;
  st.counters["theta_dt4_deg"] = rel::final_pitch(rf) / deg;
  st.counters["dtheta_dt_vs_dt4_deg"] = (rel::final_pitch(rc) - rel::final_pitch(rf)) / deg;
  st.counters["z_dt_m"] = rc.state.p_WB_W.z();
  st.counters["z_dt4_m"] = rf.state.p_WB_W.z();
  st.counters["dz_dt_vs_dt4_m"] = rc.state.p_WB_W.z() - rf.state.p_WB_W.z();
  st.counters["dtheta_grid_vs_direct_deg"] = (rel::final_pitch(rc) - rel::final_pitch(rd)) / deg;
  st.counters["dz_grid_vs_direct_m"] = rc.state.p_WB_W.z() - rd.state.p_WB_W.z();
  // the grid's largest error at the store's flowfield points along the trajectory [m/s]
  const auto checked = std::make_shared<const checked_grid>(grid_field());
  auto check = rel::make_simulator(rel::store_aero(checked), rel::step);
  (void)check.run(x0, o);
  const checked_grid::stats& e = checked->errors();
  st.counters["grid_max_error_on_path_mps"] = e.worst;
  st.counters["grid_rms_error_on_path_mps"] = std::sqrt(e.sum2 / static_cast<double>(std::max(1L, e.n)));
  st.counters["grid_worst_at_z_A_m"] = e.where.z();  // pylon lower edge at z_A = 0.356 m
  st.counters["grid_worst_at_x_A_m"] = e.where.x();
  st.counters["grid_error_estimate_mps"] = grid_field()->interpolation_error_estimate();
  // the same for the refined grid
  auto refined = rel::make_simulator(rel::store_aero(refined_grid_field()), rel::step);
  const run_result<double> rr = refined.run(x0, o);
  st.counters["dtheta_refined_vs_direct_deg"] = (rel::final_pitch(rr) - rel::final_pitch(rd)) / deg;
  st.counters["dz_refined_vs_direct_m"] = rr.state.p_WB_W.z() - rd.state.p_WB_W.z();
  const auto checked_refined = std::make_shared<const checked_grid>(refined_grid_field());
  auto check_refined = rel::make_simulator(rel::store_aero(checked_refined), rel::step);
  (void)check_refined.run(x0, o);
  const checked_grid::stats& er = checked_refined->errors();
  st.counters["refined_max_error_on_path_mps"] = er.worst;
  st.counters["refined_rms_error_on_path_mps"] = std::sqrt(er.sum2 / static_cast<double>(std::max(1L, er.n)));
  st.counters["refined_grid_nodes"] = static_cast<double>(refined_grid_field()->node_count());
  st.counters["x_range_m"] = hi.x() - lo.x();
  st.counters["y_max_m"] = std::max(-lo.y(), hi.y());
  st.counters["z_max_m"] = hi.z();
  st.counters["dt_s"] = rel::step;
}
BENCHMARK(BM_GenericRelease_StepConvergence)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
