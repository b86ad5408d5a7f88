// Hot paths of the aircraft flowfield (report 002's engineering method): the induced velocity at
// field points by direct summation over all singularities and from the precomputed grid, and
// the lattice set-up (geometry, influence matrix, LU factorisation, unit right-hand sides).
// Items are field points: items_per_second is points per second.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"

namespace {

using namespace storesep::aero::aircraft;

/// The WL/AD wing without pylon at 20 × 50 panels per side: 2000 horseshoes and 2000
/// thickness source lines.
aircraft_configuration lattice_2000_panels() {
  wlad_options o;
  o.pylon = false;
  o.wing_chordwise_panels = 20;
  o.wing_spanwise_panels = 50;
  return wlad_wing_pylon(o);
}

const aircraft_model& wlad_model() {
  static const aircraft_model m(wlad_wing_pylon(), 0.5);
  return m;
}
const aircraft_model& model_2000() {
  static const aircraft_model m(lattice_2000_panels(), 0.5);
  return m;
}

/// `n` random points in the store's path region below the WL/AD pylon.
Eigen::Matrix3Xd store_region_points(Eigen::Index n) {
  const wlad_dimensions d;
  const grid_box b = store_path_box(d.store_cg_at_carriage_A(), d.store_length, 3.0, 0.5, 1.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Eigen::Matrix3Xd p(3, n);
  for (Eigen::Index i = 0; i < n; ++i)
    p.col(i) = b.lower_A + (b.upper_A - b.lower_A).cwiseProduct(Eigen::Vector3d(U(rng), U(rng), U(rng)));
  return p;
}

/// Arg 0: WL/AD wing + pylon (default panelling); Arg 1: the 2000-panel lattice.
void BM_InducedVelocity_Direct(benchmark::State& state) {
  const aircraft_model& m = state.range(0) == 0 ? wlad_model() : model_2000();
  const aircraft_flowfield f = m.flowfield(170.0, 0.07);
  const Eigen::Matrix3Xd points = store_region_points(256);
  Eigen::Matrix3Xd out;
  for (auto _ : state) {
    f.perturbation_velocities(points, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * points.cols());
  state.counters["panels"] = static_cast<double>(m.unknowns());
  state.SetLabel(state.range(0) == 0 ? "WL/AD wing+pylon" : "2000-panel wing");
}
BENCHMARK(BM_InducedVelocity_Direct)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_InducedVelocity_Grid(benchmark::State& state) {
  const wlad_dimensions d;
  const aircraft_flowfield f = wlad_model().flowfield(170.0, 0.07);
  static const flowfield_grid<aircraft_flowfield> grid(
      f, store_path_box(d.store_cg_at_carriage_A(), d.store_length, 3.0, 0.5, 1.0), 0.2);
  const Eigen::Matrix3Xd points = store_region_points(4096);
  Eigen::Matrix3Xd out;
  for (auto _ : state) {
    grid.perturbation_velocities(points, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * points.cols());
}
BENCHMARK(BM_InducedVelocity_Grid)->Unit(benchmark::kMicrosecond);

void BM_Lattice_SetupAndFactorise_2000Panels(benchmark::State& state) {
  const aircraft_configuration c = lattice_2000_panels();
  for (auto _ : state) {
    const aircraft_model m(c, 0.5);
    benchmark::DoNotOptimize(&m);
  }
}
BENCHMARK(BM_Lattice_SetupAndFactorise_2000Panels)->Unit(benchmark::kMillisecond);

}  // namespace
