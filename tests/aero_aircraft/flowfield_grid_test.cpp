// The precomputed flowfield grid: its trilinear interpolation error against direct evaluation,
// bounded by its own estimate and second order in the spacing; the store-path box.
#include <catch2/catch.hpp>
#include <random>

#include "lattice_cases.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/store_path_samples.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;
using aero::aircraft::aircraft_flowfield;
using aero::aircraft::flowfield_grid;

namespace {
/// 1500 random points in the box and the direct field there (evaluated once for both grids).
struct samples {
  Eigen::Matrix3Xd points, direct;
};
samples sample_box(const aero::aircraft::grid_box& b, const aircraft_flowfield& f) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  samples s;
  s.points.resize(3, 1500);
  for (Eigen::Index i = 0; i < s.points.cols(); ++i)
    s.points.col(i) = b.lower_A + (b.upper_A - b.lower_A).cwiseProduct(Eigen::Vector3d(U(rng), U(rng), U(rng)));
  f.perturbation_velocities(s.points, s.direct);
  return s;
}
double max_error(const flowfield_grid<aircraft_flowfield>& g, const samples& s) {
  Eigen::Matrix3Xd interpolated;
  g.perturbation_velocities(s.points, interpolated);
  return (interpolated - s.direct).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("The grid's interpolation error is below its trilinear bound estimate and second order in the spacing (de Boor ch. III)",
          "[aero_aircraft][grid]") {
  // WL/AD wing and pylon at M 0.5, α 4°; box below the pylon for a 1.5 m drop. The estimate
  // (1/8) Σ max|Δ²_k f| samples f_kk at the nodes only, so it is an estimate, not a strict
  // bound; on these grids it exceeds the measured error by 5–8×. Halving the spacing must
  // cut the error by more than 2.5 (4 for a smooth field; the pylon's near field, 0.15 m above
  // the box, is not yet in the asymptotic range at h = 0.2 m).
  const aero::aircraft::wlad_dimensions d;
  // A coarser lattice than the default (wing 6 × 12 per side, pylon 4 × 3) keeps the 10⁴ direct
  // evaluations of the grid nodes cheap under ASan; the field has the same singular structure.
  aero::aircraft::wlad_options o;
  o.wing_chordwise_panels = 6;
  o.wing_spanwise_panels = 12;
  o.pylon_chordwise_panels = 4;
  o.pylon_spanwise_panels = 3;
  const aircraft_model m(aero::aircraft::wlad_wing_pylon(o), 0.5);
  const aircraft_flowfield f = m.flowfield(170.0, 4.0 * units::degree);
  const auto box = aero::aircraft::store_path_box(d.store_cg_at_carriage_A(), d.store_length, 1.5, 0.3);
  const flowfield_grid<aircraft_flowfield> coarse(f, box, 0.2), fine(f, box, 0.1);
  const samples s = sample_box(box, f);
  const double e_coarse = max_error(coarse, s), e_fine = max_error(fine, s);
  INFO("max error h = 0.2: " << e_coarse << " m/s (estimate " << coarse.interpolation_error_estimate()
                             << "), h = 0.1: " << e_fine << " m/s (estimate " << fine.interpolation_error_estimate() << ")");
  CHECK(e_coarse <= coarse.interpolation_error_estimate());
  CHECK(e_fine <= fine.interpolation_error_estimate());
  CHECK(e_coarse / e_fine > 2.5);
  CHECK(e_fine < 0.01 * 170.0);  // below 1 % of V∞ at 0.1 m spacing
  // nodes are exact, and outside the box the grid falls back to the direct field
  CHECK((fine.perturbation_velocity(box.lower_A) - f.perturbation_velocity(box.lower_A)).norm() < 1e-12);
  const Eigen::Vector3d outside = box.upper_A + Eigen::Vector3d(1.0, 0.0, 0.0);
  CHECK((fine.perturbation_velocity(outside) - f.perturbation_velocity(outside)).norm() == 0.0);
  CHECK(fine.freestream_speed() == 170.0);
}

TEST_CASE("The store-path box spans the store length, the drop and the drift from the carriage point",
          "[aero_aircraft][grid]") {
  const Eigen::Vector3d cg(-5.0, 3.3, 0.6);
  const auto b = aero::aircraft::store_path_box(cg, 3.0, 2.0, 0.5, 1.0, 0.1);
  CHECK(b.lower_A.isApprox(Eigen::Vector3d(-5.0 - 3.0 - 1.0 - 0.1, 3.3 - 0.6, 0.5)));
  CHECK(b.upper_A.isApprox(Eigen::Vector3d(-5.0 + 3.0 + 0.1, 3.3 + 0.6, 0.6 + 2.1)));
  CHECK(b.contains(cg));
  CHECK_THROWS_AS(aero::aircraft::store_path_box(cg, -1.0, 2.0, 0.5), invalid_input);
  const aircraft_model m(single_surface(flat_wing(1.0, 1.0, 3.0, 0.0, 2, 4)), 0.0);
  CHECK_THROWS_AS(flowfield_grid<aircraft_flowfield>(m.flowfield(1.0, 0.0), b, Eigen::Array3i(1, 2, 2)), invalid_input);
}

namespace {
/// An affine field v = A p + b: trilinear interpolation reproduces it exactly on any rectilinear
/// grid (each 1-D linear interpolation is exact for linear functions), so a wrong cell, fraction
/// or node value after refinement shows as a difference far above rounding.
struct affine_field {
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p) const { return A * p + b; }
  void perturbation_velocities(const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd& out) const {
    out = (A * p).colwise() + b;
  }
  double freestream_speed() const { return 100.0; }
};
/// ... plus a steep bump at a point, which makes the refinement cluster node lines there.
struct bumped_field : affine_field {
  Eigen::Vector3d centre;
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p) const {
    return affine_field::perturbation_velocity(p) + Eigen::Vector3d(0, 0, 10.0 / (1.0 + 400.0 * (p - centre).squaredNorm()));
  }
  void perturbation_velocities(const Eigen::Matrix3Xd& p, Eigen::Matrix3Xd& out) const {
    out.resize(3, p.cols());
    for (Eigen::Index i = 0; i < p.cols(); ++i) out.col(i) = perturbation_velocity(p.col(i));
  }
};
}  // namespace

TEST_CASE("A refined non-uniform grid interpolates exactly what trilinear interpolation must, and refines where the field is steep",
          "[aero_aircraft][grid]") {
  bumped_field f;
  f.A << 1, 2, 3, -1, 0.5, 0.25, 4, -2, 1;
  f.b = Eigen::Vector3d(1, 2, 3);
  f.centre = Eigen::Vector3d(0.3, -0.2, 0.45);
  aero::aircraft::grid_box box;
  box.lower_A = Eigen::Vector3d(-1, -1, 0);
  box.upper_A = Eigen::Vector3d(1, 0.5, 1);
  flowfield_grid<bumped_field> g(f, box, 0.25);
  // samples on a line through the bump (a "store" crossing it)
  Eigen::Matrix3Xd samples(3, 400);
  for (int i = 0; i < 400; ++i)
    samples.col(i) = f.centre + Eigen::Vector3d(-0.6 + 1.2 * i / 399.0, 0.02 * std::sin(i), 0.03 * std::cos(i));
  const auto r = g.refine(samples, 0.01, 200000);
  INFO("nodes " << g.nodes().transpose() << ", error before " << r.initial_error.max << ", after " << r.error.max);
  CHECK(r.initial_error.max > 0.5);  // the uniform 0.25 grid misses the bump
  CHECK(r.tolerance_met);
  CHECK(r.error.max <= 0.01);
  CHECK(r.error.points == 400);
  // node lines cluster at the bump: the smallest y and z spacing lies within 0.1 of it
  for (int a : {1, 2}) {
    const std::vector<double>& x = g.axis_nodes(a);
    std::size_t smallest = 0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
      if (x[i + 1] - x[i] < x[smallest + 1] - x[smallest]) smallest = i;
    CHECK(std::abs(0.5 * (x[smallest] + x[smallest + 1]) - f.centre[a]) < 0.1);
    CHECK(g.smallest_spacing()[a] < 0.25 / 8);
  }
  // exactness for an affine field on the refined (non-uniform) axes: a wrong cell or fraction
  // would err by O(|A| h) ~ 0.1, rounding by ~1e-14
  const affine_field lin{f.A, f.b};
  const flowfield_grid<affine_field> same_axes(lin, box, {g.axis_nodes(0), g.axis_nodes(1), g.axis_nodes(2)});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p = box.lower_A + (box.upper_A - box.lower_A).cwiseProduct(Eigen::Vector3d(U(rng), U(rng), U(rng)));
    worst = std::max(worst, (same_axes.perturbation_velocity(p) - lin.perturbation_velocity(p)).norm());
  }
  CHECK(worst < 1e-12);
  CHECK((same_axes.perturbation_velocity(box.upper_A) - lin.perturbation_velocity(box.upper_A)).norm() < 1e-12);
  // the budget: a budget that allows no node line leaves the grid as it is and says so
  flowfield_grid<bumped_field> tight(f, box, 0.25);
  const auto t = tight.refine(samples, 0.01, tight.node_count());
  CHECK(t.budget_reached);
  CHECK_FALSE(t.tolerance_met);
  CHECK(tight.node_count() == 9 * 7 * 5);
  CHECK_THROWS_AS(tight.refine(samples, 0.01, 10), invalid_input);
  CHECK_THROWS_AS(tight.refine(samples, -1.0, 100000), invalid_input);
}

TEST_CASE("Refined at the store's load points along the path, the grid meets the tolerance at other poses too",
          "[aero_aircraft][grid]") {
  // WL/AD wing and pylon (coarse lattice as above) at M 0.5, α 4°, the generic store at
  // carriage with its top on the pylon's lower edge and the box's margin 0.35 m taking in the
  // edge and its trailing filaments: the uniform 0.1 m grid errs by several % of V there.
  // Refined along the path (cross-checked rounds of 200 poses, to 1 % of V), the error at 400
  // further poses, never used to steer, must stay within 1 % of V.
  const aero::aircraft::wlad_dimensions d;
  aero::aircraft::wlad_options o;
  o.wing_chordwise_panels = 6;
  o.wing_spanwise_panels = 12;
  o.pylon_chordwise_panels = 4;
  o.pylon_spanwise_panels = 3;
  const aircraft_model m(aero::aircraft::wlad_wing_pylon(o), 0.5);
  const double V = 170.0;
  const aircraft_flowfield f = m.flowfield(V, 4.0 * units::degree);
  aero::carriage_placement carriage;
  carriage.cg_A = d.store_cg_at_carriage_A();
  const aero::slender_body_aero<double, aero::uniform_flowfield> store(aero::generic_store_geometry(), 0.3, carriage,
                                                                       aero::uniform_flowfield(V));
  const aero::store_path_extent extent{1.5, 0.3, 0.5};
  const auto box = aero::aircraft::store_path_box(carriage.cg_A, d.store_length, 1.5, 0.3, 0.5, 0.35);
  flowfield_grid<aircraft_flowfield> g(f, box, 0.1);
  const std::size_t start = g.node_count();
  const aero::path_refinement r =
      aero::refine_along_path(g, store, aero::generic_store_cg_station, carriage, extent, 200, 0.01 * V, 2000000);
  // a further 400 poses, never seen by the refinement
  const aero::aircraft::grid_error after = g.measure(
      aero::store_path_samples(store, aero::generic_store_cg_station, carriage, extent, 200 * (5 + 1) + 400).rightCols(
          400 * static_cast<Eigen::Index>(aero::store_load_points(store, aero::generic_store_cg_station, carriage.cg_A,
                                                                  Eigen::Matrix3d::Identity())
                                              .cols())));
  INFO("nodes " << start << " -> " << g.node_count() << " in " << r.rounds << " rounds; uniform grid max "
                << 100 * r.initial.max / V << " %, held out " << 100 * r.held_out.max / V << " %, fresh poses max "
                << 100 * after.max / V << " %, RMS " << 100 * after.rms / V << " % of V; smallest spacing "
                << g.smallest_spacing().transpose());
  CHECK(r.initial.max > 0.02 * V);  // the uniform grid fails the 1 % target (so the test can fail)
  CHECK(r.tolerance_met);
  CHECK(after.max <= 0.01 * V);
  CHECK(after.points > 5000);
  CHECK(g.node_count() < 10 * start);
}

}  // namespace STORESEP_UNITY_ID
