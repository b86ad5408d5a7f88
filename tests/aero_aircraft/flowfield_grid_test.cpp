// The precomputed flowfield grid: its trilinear interpolation error against direct evaluation,
// bounded by its own estimate and second order in the spacing; the store-path box.
#include <catch2/catch.hpp>
#include <random>

#include "lattice_cases.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"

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
