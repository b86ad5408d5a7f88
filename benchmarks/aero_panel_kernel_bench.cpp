// Hot path of the panel method (aero/panel/influence.hpp): one flat panel's source and doublet
// influence, near (closed forms) and far (multipole), and the fill of a 3,000 × 3,000 influence
// matrix pair (doublet and source potentials at the centroids) through parallel_for.
//
// Work per call (counted in impl/influence.ipp): near-field potential_at ≈ 220 flops + 8 sqrt +
// 8 div + 4 log + 1 atan2 for a quadrilateral, velocity_at ≈ 280 flops + 8 sqrt + 16 div + 4 log
// + 1 atan2; far field ≈ 55 flops (potential) or ≈ 110 (velocity) + 1 sqrt + 1 div.
// How close to the floor (2.1 GHz Xeon, one core, CPU time; the machine was shared, ±30 %):
// near potential_at ≈ 75-85 ns, of which the 4 glibc log and the atan2 are ≈ 50 ns (measured by
// removing them) and the rest ≈ 220 flops + 16 sqrt/div ≈ 60-70 cycles: within ~1.3× of that
// floor. Far field ≈ 7-9 ns (potential), 15 ns (velocity): the sqrt + division latency (≈ 40
// cycles) is most of it. The 3,000-panel fill (7 % near) ≈ 0.2 s on one core when the machine is
// quiet (≈ 20 ns per entry, the 144 MB of matrix writes included). items_per_second: calls
// (matrix entries) per second.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "storesep/aero/panel/influence.hpp"
#include "storesep/core/parallel_for.hpp"

namespace {

using namespace storesep::aero::panel;
using Eigen::Vector3d;

panel_geometry skewed_quad() {
  const Vector3d c[4] = {{0, 0, 0}, {1.3, 0.2, 0.03}, {0.9, 0.7, -0.03}, {0.2, 0.5, 0.03}};
  return panel_geometry::from_corners(c, 4);
}

/// 1,024 points at distances [lo, hi] × diameter from the panel's centroid, random directions.
std::vector<Vector3d> shell_points(const panel_geometry& p, double lo, double hi) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<Vector3d> pts;
  while (pts.size() < 1024) {
    const Vector3d d(2 * U(rng) - 1, 2 * U(rng) - 1, 2 * U(rng) - 1);
    if (d.norm() > 1.0 || d.norm() < 1e-3) continue;
    pts.push_back(p.centroid + p.diameter * (lo + (hi - lo) * U(rng)) * d.normalized());
  }
  return pts;
}

/// Arg 0: near field (0.05-5 diameters), Arg 1: far field (5-50 diameters).
void BM_PanelPotential(benchmark::State& state) {
  const panel_geometry p = skewed_quad();
  const std::vector<Vector3d> pts = state.range(0) == 0 ? shell_points(p, 0.05, 4.99) : shell_points(p, 5.01, 50.0);
  for (auto _ : state)
    for (const Vector3d& x : pts) {
      const potential_influence f = potential_at(p, x);
      benchmark::DoNotOptimize(f);
    }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pts.size()));
}
BENCHMARK(BM_PanelPotential)->Arg(0)->Arg(1);

void BM_PanelVelocity(benchmark::State& state) {
  const panel_geometry p = skewed_quad();
  const std::vector<Vector3d> pts = state.range(0) == 0 ? shell_points(p, 0.05, 4.99) : shell_points(p, 5.01, 50.0);
  for (auto _ : state)
    for (const Vector3d& x : pts) {
      const velocity_influence v = velocity_at(p, x);
      benchmark::DoNotOptimize(v);
    }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pts.size()));
}
BENCHMARK(BM_PanelVelocity)->Arg(0)->Arg(1);

/// A prolate spheroid (3 m × 0.5 m, the generic store's size) in 75 cosine-spaced stations × 40
/// meridians: 3,000 panels, triangles at the poles, normals outward.
const std::vector<panel_geometry>& spheroid_3000() {
  static const std::vector<panel_geometry> panels = [] {
    const int stations = 75, meridians = 40;
    auto point = [&](int i, int k) {
      const double t = std::numbers::pi * i / stations, f = 2.0 * std::numbers::pi * k / meridians;
      return Vector3d(1.5 * std::cos(t), 0.25 * std::sin(t) * std::cos(f), 0.25 * std::sin(t) * std::sin(f));
    };
    std::vector<panel_geometry> out;
    for (int i = 0; i < stations; ++i)
      for (int k = 0; k < meridians; ++k) {
        std::vector<Vector3d> c;
        for (const auto& [a, b] : {std::pair{i, k}, std::pair{i + 1, k}, std::pair{i + 1, k + 1}, std::pair{i, k + 1}})
          if (c.empty() || (point(a, b) - c.back()).norm() > 1e-12) c.push_back(point(a, b));
        if ((c.back() - c.front()).norm() < 1e-12) c.pop_back();
        out.push_back(panel_geometry::from_corners(c.data(), static_cast<int>(c.size())));
      }
    return out;
  }();
  return panels;
}

/// Arg: threads. One 3,000 × 3,000 doublet and source potential matrix pair (9e6 potential_at
/// calls), rows in parallel (parallel_for: deterministic chunks).
void BM_PanelMatrixFill3000(benchmark::State& state) {
  const std::vector<panel_geometry>& panels = spheroid_3000();
  const auto n = static_cast<std::ptrdiff_t>(panels.size());
  Eigen::MatrixXd doublet = Eigen::MatrixXd::Zero(n, n), source = Eigen::MatrixXd::Zero(n, n);  // pages touched
  Eigen::Matrix3Xd collocation(3, n);  // contiguous, as the solver keeps them (not strided through the panels)
  for (std::ptrdiff_t i = 0; i < n; ++i) collocation.col(i) = panels[static_cast<std::size_t>(i)].centroid;
  std::int64_t near = 0;
  for (std::ptrdiff_t j = 0; j < n; ++j)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const panel_geometry& p = panels[static_cast<std::size_t>(j)];
      near += (panels[static_cast<std::size_t>(i)].centroid - p.centroid).norm() <= default_far_field_factor * p.diameter;
    }
  for (auto _ : state) {
    storesep::parallel_for(n, static_cast<int>(state.range(0)), [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t j = 0; j < n; ++j) {  // column-major: the inner loop runs down a column
        const panel_geometry& p = panels[static_cast<std::size_t>(j)];
        for (std::ptrdiff_t i = begin; i < end; ++i) {
          const potential_influence f = potential_at(p, collocation.col(i));
          doublet(i, j) = f.doublet;
          source(i, j) = f.source;
        }
      }
    });
    benchmark::DoNotOptimize(doublet.data());
    benchmark::DoNotOptimize(source.data());
    benchmark::ClobberMemory();
  }
  state.counters["near_fraction"] = static_cast<double>(near) / static_cast<double>(n * n);
  state.SetItemsProcessed(state.iterations() * n * n);
}
BENCHMARK(BM_PanelMatrixFill3000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
