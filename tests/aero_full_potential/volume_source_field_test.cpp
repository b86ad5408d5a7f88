// The volume potential's velocity as a lookup (volume_source_field.hpp) and the coupled
// method's flowfield (field_panel_flowfield.hpp), against the exact field of a Gaussian source
// blob: for a radial density G(ρ) = A exp(−ρ²/σ²), Gauss's theorem gives
//   ∇φ = M(ρ)/(4π ρ²) ρ̂,  M(ρ) = 4πA [σ³ √π/4 erf(ρ/σ) − σ² ρ/2 exp(−ρ²/σ²)]
// (the enclosed source; K = −1/(4π r), ∇²φ = G). The box's cells hold G at their centres, so
// the field differs from the exact one by the cell-constant representation, O(h²), and by the
// lookup's differences and interpolation, O(h²): both fall fourfold when h halves.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <memory>
#include <vector>

#include "aero_panel/solver_meshes.hpp"
#include "storesep/aero/full_potential/field_panel_flowfield.hpp"
#include "storesep/aero/full_potential/volume_source_field.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::full_potential;
using storesep::test::full_or_coarse;

namespace {

struct gaussian_blob {
  double amplitude = 1.0, sigma = 0.1;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< stretched coordinates
  double density(const Eigen::Vector3d& q) const { return amplitude * std::exp(-(q - centre).squaredNorm() / (sigma * sigma)); }
  /// ∂φ/∂q (stretched) at q.
  Eigen::Vector3d gradient(const Eigen::Vector3d& q) const {
    const Eigen::Vector3d r = q - centre;
    const double rho = r.norm(), s = sigma;
    const double enclosed = 4.0 * std::numbers::pi * amplitude *
                            (s * s * s * std::sqrt(std::numbers::pi) / 4.0 * std::erf(rho / s) -
                             s * s * rho / 2.0 * std::exp(-rho * rho / (s * s)));
    return enclosed / (4.0 * std::numbers::pi * rho * rho * rho) * r;
  }
};

/// A cubic box of n cells a side, edge L, lower corner `origin` (stretched coordinates), with the
/// blob sampled at the centres, and its lookup.
struct blob_field {
  cartesian_box box;
  std::vector<double> source, potential;
  std::shared_ptr<const volume_integral> integral;
  volume_source_field field;
  blob_field(const gaussian_blob& blob, int n, double L, const Eigen::Vector3d& origin, double beta) {
    box.cells = {n, n, n};
    box.spacing = Eigen::Vector3d::Constant(L / n);
    box.origin = origin;
    integral = std::make_shared<const volume_integral>(box);
    const volume_integral& vi = *integral;
    volume_integral_workspace ws(vi);
    source.assign(box.cell_count(), 0.0);
    potential.assign(box.cell_count(), 0.0);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) source[box.index(i, j, k)] = blob.density(box.centre(i, j, k));
    vi.compute_cell_potential(source, potential, ws);
    field = volume_source_field(vi, source, potential, beta);
  }
};

/// The exact physical velocity in S at p_S (x_S = β ξ).
Eigen::Vector3d exact_velocity(const gaussian_blob& blob, const Eigen::Vector3d& p_S, double beta) {
  const Eigen::Vector3d g = blob.gradient(Eigen::Vector3d(p_S.x() / beta, p_S.y(), p_S.z()));
  return {g.x() / beta, g.y(), g.z()};
}

}  // namespace

TEST_CASE("volume_source_field: the Gaussian blob's exact velocity inside the box converges at second order",
          "[aero_full_potential][volume_field]") {
  // Box [−1, 1]³ (stretched), blob σ = 0.2 at the centre (G ≈ e⁻²⁵ at the faces), β = 0.6
  // (M 0.8). Points: a fixed scatter at ρ = 0.05–0.7, inside and outside the blob's core.
  const double beta = 0.6;
  gaussian_blob blob;
  blob.sigma = 0.2;
  std::vector<Eigen::Vector3d> points_S;
  for (int m = 0; m < 40; ++m) {
    const double t = 0.37 * m, rho = 0.05 + 0.65 * std::fmod(0.618034 * m, 1.0);
    const Eigen::Vector3d dir(std::cos(t) * std::sin(1.3 * t + 0.4), std::sin(t) * std::sin(1.3 * t + 0.4), std::cos(1.3 * t + 0.4));
    const Eigen::Vector3d q = rho * dir.normalized();
    points_S.emplace_back(beta * q.x(), q.y(), q.z());
  }
  const int coarse = full_or_coarse(24, 16);
  double errors[2] = {0.0, 0.0}, reference_errors[2] = {0.0, 0.0}, scale = 0.0;
  for (int level = 0; level < 2; ++level) {
    const blob_field f(blob, coarse << level, 2.0, Eigen::Vector3d::Constant(-1.0), beta);
    for (const Eigen::Vector3d& p : points_S) {
      const Eigen::Vector3d exact = exact_velocity(blob, p, beta);
      scale = std::max(scale, exact.norm());
      errors[level] = std::max(errors[level], (f.field.velocity(p) - exact).norm());
      CHECK(f.field.in_box(p));
      const Eigen::Vector3d q(p.x() / beta, p.y(), p.z());
      const point_potential pp = f.integral->potential_at(q, f.source, f.potential);
      reference_errors[level] = std::max(reference_errors[level], (Eigen::Vector3d(pp.gradient.x() / beta, pp.gradient.y(), pp.gradient.z()) - exact).norm());
    }
  }
  // Measured (24 → 48 cells, σ/h = 2.4 → 4.8): 4.6 % → 0.95 % of the peak velocity (ratio 4.8),
  // as `potential_at`'s gradient (closed-form near field + tricubic far part: 5.7 % → 1.2 %):
  // the cell-constant representation's O(h²) dominates. Asserted: ratio above 3, fine level
  // within 1.5 %. (Central differences + trilinear lookup: 14 % → 5 %, ratio 2.9: fails.)
  WARN("volume_source_field, blob sigma/h " << 0.2 / (2.0 / coarse) << ": max velocity error / peak " << errors[0] / scale
                                            << " -> " << errors[1] / scale << " (ratio " << errors[0] / errors[1] << "); potential_at's gradient "
                                            << reference_errors[0] / scale << " -> " << reference_errors[1] / scale);
  CHECK(errors[0] / errors[1] > 3.0);
  CHECK(errors[1] / scale < full_or_coarse(0.015, 0.03));  // sanitizers: 16 → 32 cells, measured 2.5 %
}

TEST_CASE("volume_source_field: outside the lookup the direct sum of an off-centre blob",
          "[aero_full_potential][volume_field]") {
  // Blob at (0.3, −0.2, 0.1) in the box [−1, 1]³, outside points at r = 1.8–4 from the box
  // centre. Reference: the exact field of the Gaussian (Gauss's theorem). The direct sum is exact
  // for the cell-constant sources in its near cells, errs by O((h/d)⁴) in its point sources and by
  // about (1/4)³ of a distant block's share in the block expansions, so what is left is the cells'
  // representation of the blob, O(h²) (h/σ = 0.42: measured 1.5e-4 relative at worst).
  // Asserted: 2e-3 (the previous box-quadrupole expansion erred by 2.7 % at r = 1.8, and fails).
  const double beta = 0.8;
  gaussian_blob blob;
  blob.sigma = 0.15;
  blob.centre = Eigen::Vector3d(0.3, -0.2, 0.1);
  const blob_field f(blob, full_or_coarse(32, 20), 2.0, Eigen::Vector3d::Constant(-1.0), beta);
  int checked = 0;
  double worst = 0.0;
  for (double r : {1.8, 2.5, 4.0})
    for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-0.6, 0.8, 0), Eigen::Vector3d(0.3, -0.4, -0.866),
                                      Eigen::Vector3d(0, 0, 1)}) {
      const Eigen::Vector3d q = r * dir.normalized(), p(beta * q.x(), q.y(), q.z());
      REQUIRE_FALSE(f.field.in_box(p));
      const Eigen::Vector3d exact = exact_velocity(blob, p, beta);
      const double err = (f.field.velocity(p) - exact).norm() / exact.norm();
      INFO("r " << r << ", dir " << dir.transpose() << ": relative error " << err);
      worst = std::max(worst, err);
      CHECK(err < full_or_coarse(2e-3, 5e-3));  // sanitizers: 20 cells, h/σ 0.67
      ++checked;
    }
  CHECK(checked == 12);
  WARN("volume_source_field: direct sum outside the box, worst relative error " << worst);
}

TEST_CASE("volume_source_field: continuous where the lookup hands over to the direct sum, and across the box face",
          "[aero_full_potential][volume_field][coarse_under_sanitizers]") {
  // The blob close to the +x face (its core 1.7 σ from it: the worst case, sources reaching the
  // face, as a shock or the pylon's layer can), a 7 × 7 lattice of points on each of the six
  // switch surfaces (the outer cells' centres) and on the box faces, ±1e-6 either side. Reference
  // for the jump: the exact blob's field there. The jump is the lookup's error against the direct
  // sum (exact for the cells), so it is bounded by the lookup's error against the exact field
  // plus the direct sum's (the cells' representation); both measured here. Measured (32 cells,
  // σ/h 2.4): jump at the switch 4.1 % of the peak velocity (the lookup's one-sided differences
  // next to the face at this coarse σ/h: its error there is of the same size), across the box
  // face 1.1e-5 (the direct sum on both sides: round-off of the closed-form cells on their face
  // planes). The previous box-quadrupole expansion outside the box jumped by ~6 % at the face
  // with the source 0.7 from it (the blob test above, then). Asserted: the jump within
  // 1.1 × (lookup error + direct-sum error) + 1e-3 of the peak, and 1e-4 across the face.
  const double beta = 0.7;
  gaussian_blob blob;
  blob.sigma = 0.15;
  blob.centre = Eigen::Vector3d(0.75, 0.1, -0.05);
  const int n = full_or_coarse(32, 20);
  const blob_field f(blob, n, 2.0, Eigen::Vector3d::Constant(-1.0), beta);
  const double h = 2.0 / n, eps = 1e-6;
  double peak = 0.0;
  for (int m = 0; m < 200; ++m) {  // the peak speed, on the blob's radius of maximum |∇φ| (≈ σ)
    const Eigen::Vector3d dir(std::cos(0.7 * m), std::sin(0.7 * m) * std::cos(1.1 * m), std::sin(1.1 * m));
    const Eigen::Vector3d q = blob.centre + 0.15 * dir.normalized();
    peak = std::max(peak, blob.gradient(q).norm());
  }
  double switch_jump = 0.0, face_jump = 0.0, lookup_error = 0.0, direct_error = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int side : {-1, 1})
      for (int u = 0; u < 7; ++u)
        for (int v = 0; v < 7; ++v) {
          Eigen::Vector3d q;
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          q[b] = -1.0 + h + (2.0 - 2.0 * h) * u / 6.0;
          q[c] = -1.0 + h + (2.0 - 2.0 * h) * v / 6.0;
          auto at = [&](double x) {
            Eigen::Vector3d r = q;
            r[a] = x;
            return f.field.velocity(Eigen::Vector3d(beta * r.x(), r.y(), r.z()));
          };
          auto lookup = [&](double x) {
            Eigen::Vector3d r = q;
            r[a] = x;
            return f.field.in_lookup(Eigen::Vector3d(beta * r.x(), r.y(), r.z()));
          };
          const double centre = side * (1.0 - 0.5 * h), face = side * 1.0;
          REQUIRE(lookup(centre - side * eps));
          REQUIRE_FALSE(lookup(centre + side * eps));
          switch_jump = std::max(switch_jump, (at(centre - side * eps) - at(centre + side * eps)).norm());
          Eigen::Vector3d r = q;
          r[a] = centre;
          const Eigen::Vector3d exact = blob.gradient(r), p_S(beta * r.x(), r.y(), r.z());
          const Eigen::Vector3d exact_S(exact.x() / beta, exact.y(), exact.z());
          lookup_error = std::max(lookup_error, (at(centre - side * eps) - exact_S).norm());
          direct_error = std::max(direct_error, (at(centre + side * eps) - exact_S).norm());
          face_jump = std::max(face_jump, (at(face - side * eps) - at(face + side * eps)).norm());
        }
  WARN("volume_source_field, blob near the +x face: jump where the lookup hands over " << switch_jump / peak
                                                                                      << " of the peak velocity, across the box face "
                                                                                      << face_jump / peak << "; lookup error there "
                                                                                      << lookup_error / peak << ", direct sum's "
                                                                                      << direct_error / peak);
  CHECK(switch_jump <= 1.1 * (lookup_error + direct_error) + 1e-3 * peak);
  // Sanitizers: 20 cells, σ/h 1.5, where the cells' piecewise-constant representation of the blob
  // errs by 5.8 % of the peak (Release, 32 cells, σ/h 2.4: 0.63 %).
  CHECK(direct_error / peak < full_or_coarse(1e-2, 8e-2));
  CHECK(face_jump / peak < 1e-4);
}

TEST_CASE("volume_source_field: bad input and the empty field", "[aero_full_potential][volume_field]") {
  cartesian_box box;
  box.cells = {6, 6, 6};
  box.spacing = Eigen::Vector3d::Constant(0.1);
  const volume_integral vi(box);
  std::vector<double> g(box.cell_count(), 0.0), phi(box.cell_count(), 0.0), short_one(5, 0.0);
  CHECK_THROWS_AS(volume_source_field(vi, short_one, phi, 1.0), invalid_input);
  CHECK_THROWS_AS(volume_source_field(vi, g, short_one, 1.0), invalid_input);
  CHECK_THROWS_AS(volume_source_field(vi, g, phi, 0.0), invalid_input);
  CHECK_THROWS_AS(volume_source_field(vi, g, phi, 1.5), invalid_input);
  g[7] = std::nan("");
  CHECK_THROWS_AS(volume_source_field(vi, g, phi, 1.0), invalid_input);
  const volume_source_field empty;
  CHECK(empty.empty());
  CHECK(empty.velocity(Eigen::Vector3d(0.3, 0.2, 0.1)) == Eigen::Vector3d::Zero());
}

TEST_CASE("field_panel_flowfield: the panels' field plus the volume field rotated into A",
          "[aero_full_potential][volume_field][field_panel_flowfield]") {
  // A sphere of radius 0.5 m at M 0.5, α 4°, β 2°: without sources the flowfield is the panel
  // flowfield of the same solution bit for bit; with the blob, the difference is V∞ R v_vol(R^T p)
  // (to round-off: the frames), and a batch on two threads equals the single points.
  const double R = 0.5, V = 170.0, mach = 0.5, alpha = 4.0 * units::degree, sideslip = 2.0 * units::degree;
  const int rings = full_or_coarse(12, 8);
  auto pm = std::make_shared<const aero::panel::panel_method>(
      test::solver_meshes::spheroid(R, R, rings, 2 * rings, Eigen::Vector3d::Zero()), mach);
  aero::panel::onset_flow on;
  on.freestream_A = aero::freestream_in_aircraft_axes(V, alpha, sideslip);
  const aero::panel::panel_solution s = pm->solve(on);
  const aero::panel::panel_flowfield panels(pm, s, V, alpha, sideslip);
  const solver_placement placement = solver_placement::for_flight(alpha, sideslip, Eigen::Vector3d::Zero());
  const double beta = std::sqrt(1.0 - mach * mach);
  gaussian_blob blob;
  blob.sigma = 0.3;
  blob.centre = Eigen::Vector3d(0.2, 0.0, 0.8);
  const blob_field f(blob, full_or_coarse(24, 16), 4.0, Eigen::Vector3d::Constant(-2.0), beta);
  const field_panel_flowfield alone(panels, volume_source_field{}, placement);
  const field_panel_flowfield both(panels, f.field, placement, {1.1, true}, 2);
  Eigen::Matrix3Xd pts(3, 300);
  for (Eigen::Index c = 0; c < pts.cols(); ++c) {
    const double t = 0.21 * static_cast<double>(c);
    pts.col(c) = (0.8 + 0.004 * static_cast<double>(c)) * Eigen::Vector3d(std::cos(t), std::sin(1.7 * t), std::sin(t) * std::cos(1.7 * t)).normalized();
  }
  Eigen::Matrix3Xd a, b, reference;
  alone.perturbation_velocities(pts, a);
  panels.perturbation_velocities(pts, reference);
  CHECK(a == reference);
  both.perturbation_velocities(pts, b);
  double worst = 0.0, peak = 0.0;
  for (Eigen::Index c = 0; c < pts.cols(); ++c) {
    CHECK(both.perturbation_velocity(pts.col(c)) == b.col(c));
    const Eigen::Vector3d p_S = placement.axes_A.transpose() * pts.col(c);
    const Eigen::Vector3d expected = V * (placement.axes_A * f.field.velocity(p_S));
    peak = std::max(peak, expected.norm());
    worst = std::max(worst, (b.col(c) - a.col(c) - expected).norm());
  }
  INFO("the volume part against V R v_vol: max error " << worst << " m/s, peak " << peak << " m/s");
  CHECK(worst < 1e-12 * peak);
  CHECK(peak > 1.0);
  CHECK(flowfield_validity_warnings(both, mach).empty());
  CHECK(flowfield_validity_warnings(both, 0.7).size() == 1);
  const field_panel_flowfield strong(panels, f.field, placement, {1.4, false});
  CHECK(flowfield_validity_warnings(strong, mach).size() == 2);
  CHECK_THROWS_AS(field_panel_flowfield(panels, f.field, solver_placement{}), invalid_input);
}

}  // namespace STORESEP_UNITY_ID
