// The full-potential field as an AircraftFlowfield (aero/full_potential/full_potential_flowfield.hpp):
// the cost of one perturbation_velocity and of a batch, against the panel flowfield of the same
// body at the same points in the same run. The body is tests/aero_full_potential/flowfield_test.cpp's
// sphere "aircraft" (R = 1 m, M 0.3): the FP at R/8 in the quarter box 2.5 R (16,000 cells), the
// panel method at 24 × 48 panels (1,152); the points lie in the store's region below it (the
// box x ∈ [−1.6, 1.4] m, z ∈ [1.3, 1.9] m, |y| ≤ 0.2 m), inside the FP box.
//   BM_FullPotentialFlowfieldPoint      one point per call (the slender-body model's pattern)
//   BM_FullPotentialFlowfieldBatch/t    4,096 points per call on t threads
//   BM_PanelSphereFlowfieldPoint, BM_PanelSphereFlowfieldBatch   the same with the panel field
//   BM_FullPotentialFlowfieldBuild      solve + copy into the flowfield (the set-up)
//   BM_VolumeSourceFieldLookup          the coupled method's volume part (volume_source_field.hpp):
//                                       one velocity lookup in a 48³ box holding a Gaussian source
//   BM_VolumePotentialAtPoint           the same point by volume_integral::potential_at (the
//                                       closed-form near field + tricubic far part: its reference)
// Items are points: items_per_second is points per second.
// Measured (2-core build machine, shared, Release, fpflow helper): FP 53 ns a point, a batch of
// 4,096 in 233 µs (1 thread) and 176 µs (2); the panel field 9.9 µs a point, 5.1 ms a batch (its
// own threads: all cores); the FP set-up (cut cells, solve, copy) 184 ms. The volume lookup
// 106 ns a point against potential_at's 90 µs CPU (850×, the same accuracy on the blob of
// tests/aero_full_potential/volume_source_field_test.cpp), lead, 2026-12-18.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/full_potential/volume_source_field.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/aero/panel/paneling.hpp"

namespace {

using namespace storesep::aero;

constexpr double mach = 0.3, airspeed = 0.3 * 340.294;

full_potential::full_potential_flowfield build_fp(int threads) {
  full_potential::box_grid_settings g;
  g.spacing = 1.0 / 8.0;
  g.lower = Eigen::Vector3d(-2.5, 0.0, 0.0);
  g.upper = Eigen::Vector3d(2.5, 2.5, 2.5);
  g.symmetry_y = g.symmetry_z = true;
  const full_potential::cut_cells cells(full_potential::box_grid(g),
                                        full_potential::implicit_body::sphere(Eigen::Vector3d::Zero(), 1.0));
  full_potential::field_solver_settings s;
  s.mach = mach;
  full_potential::field_solver solver(cells, s);
  const full_potential::field_diagnostics d = solver.solve();
  full_potential::full_potential_flowfield_options o;
  o.threads = threads;
  return {solver, d, full_potential::solver_placement::for_flight(0.0, 0.0, Eigen::Vector3d::Zero()), airspeed, o};
}

const full_potential::full_potential_flowfield& fp_field(int threads) {
  static const full_potential::full_potential_flowfield one = build_fp(1), two = build_fp(2);
  return threads == 1 ? one : two;
}

const panel::panel_flowfield& panel_field() {
  static const panel::panel_flowfield f = [] {
    const auto profile = panel::spheroid_profile(1.0, 1.0, 24);
    const auto mesh = panel::mesh_revolution("sphere", panel::component_role::fuselage, profile.station, profile.radius,
                                             48, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(-1.0, 0.0, 0.0));
    return panel::panel_flowfield(std::make_shared<const panel::panel_method>(mesh, mach), airspeed, 0.0);
  }();
  return f;
}

Eigen::Matrix3Xd store_points(int n) {
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i)
    p.col(i) = Eigen::Vector3d(-1.6 + 3.0 * ((i * 37) % n) / n, 0.2 * std::sin(0.7 * i), 1.6 + 0.3 * std::cos(1.3 * i));
  return p;
}

template <class Field>
void point_loop(benchmark::State& state, const Field& f) {
  const Eigen::Matrix3Xd points = store_points(1024);
  Eigen::Index i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.perturbation_velocity(points.col(i)));
    i = (i + 1) % points.cols();
  }
  state.SetItemsProcessed(state.iterations());
}

template <class Field>
void batch_loop(benchmark::State& state, const Field& f) {
  const Eigen::Matrix3Xd points = store_points(4096);
  Eigen::Matrix3Xd out;
  for (auto _ : state) {
    f.perturbation_velocities(points, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * points.cols());
}

void BM_FullPotentialFlowfieldPoint(benchmark::State& state) { point_loop(state, fp_field(1)); }
BENCHMARK(BM_FullPotentialFlowfieldPoint)->Unit(benchmark::kNanosecond);

void BM_FullPotentialFlowfieldBatch(benchmark::State& state) {
  batch_loop(state, fp_field(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_FullPotentialFlowfieldBatch)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_PanelSphereFlowfieldPoint(benchmark::State& state) { point_loop(state, panel_field()); }
BENCHMARK(BM_PanelSphereFlowfieldPoint)->Unit(benchmark::kNanosecond);

void BM_PanelSphereFlowfieldBatch(benchmark::State& state) { batch_loop(state, panel_field()); }
BENCHMARK(BM_PanelSphereFlowfieldBatch)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_FullPotentialFlowfieldBuild(benchmark::State& state) {
  for (auto _ : state) {
    const auto f = build_fp(1);
    benchmark::DoNotOptimize(&f);
  }
}
BENCHMARK(BM_FullPotentialFlowfieldBuild)->Unit(benchmark::kMillisecond);

struct volume_bench_case {
  full_potential::cartesian_box box;
  std::shared_ptr<const full_potential::volume_integral> integral;
  std::vector<double> source, potential;
  full_potential::volume_source_field field;
  std::vector<Eigen::Vector3d> points;  // stretched = physical (β = 1)
  volume_bench_case() {
    box.cells = {48, 48, 48};
    box.spacing = Eigen::Vector3d::Constant(2.0 / 48.0);
    box.origin = Eigen::Vector3d::Constant(-1.0);
    integral = std::make_shared<const full_potential::volume_integral>(box);
    full_potential::volume_integral_workspace ws(*integral);
    source.assign(box.cell_count(), 0.0);
    potential.assign(box.cell_count(), 0.0);
    for (int k = 0; k < 48; ++k)
      for (int j = 0; j < 48; ++j)
        for (int i = 0; i < 48; ++i) source[box.index(i, j, k)] = std::exp(-box.centre(i, j, k).squaredNorm() / 0.04);
    integral->compute_cell_potential(source, potential, ws);
    field = full_potential::volume_source_field(*integral, source, potential, 1.0);
    for (int m = 0; m < 1024; ++m)
      points.emplace_back(0.7 * std::sin(0.37 * m), 0.7 * std::cos(0.53 * m), 0.7 * std::sin(0.91 * m + 0.2));
  }
};

const volume_bench_case& volume_case() {
  static const volume_bench_case c;
  return c;
}

void BM_VolumeSourceFieldLookup(benchmark::State& state) {
  const volume_bench_case& c = volume_case();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.field.velocity(c.points[i]));
    i = (i + 1) % c.points.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VolumeSourceFieldLookup)->Unit(benchmark::kNanosecond);

void BM_VolumePotentialAtPoint(benchmark::State& state) {
  const volume_bench_case& c = volume_case();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.integral->potential_at(c.points[i], c.source, c.potential));
    i = (i + 1) % c.points.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VolumePotentialAtPoint)->Unit(benchmark::kMicrosecond);

}  // namespace
