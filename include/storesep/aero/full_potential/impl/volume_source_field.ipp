#pragma once
/// @file
/// Definitions of `volume_source_field.hpp` (the compiled-once form:
/// src/aero_full_potential_volume_source_field.cpp; see core/config.hpp).

#include "storesep/aero/full_potential/volume_source_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "storesep/core/error.hpp"

namespace storesep::aero::full_potential {

STORESEP_DECL volume_source_field::volume_source_field(const volume_integral& integral, std::span<const double> source,
                                                       std::span<const double> cell_potential, double stretch) {
  const cartesian_box& b = integral.box();
  const std::size_t n = b.cell_count();
  require(source.size() == n, "volume_field.source", source.size(), "one value per cell of the box (" + std::to_string(n) + ")");
  require(cell_potential.size() == n, "volume_field.cell_potential", cell_potential.size(),
          "one value per cell of the box (" + std::to_string(n) + ")");
  require(std::isfinite(stretch) && stretch > 0.0 && stretch <= 1.0, "volume_field.stretch", stretch,
          "beta of the box's x stretch, in (0, 1]");
  for (std::size_t i = 0; i < n; ++i)
    require(std::isfinite(source[i]) && std::isfinite(cell_potential[i]), "volume_field.source", i,
            "finite sources and potentials (cell index)");
  auto d = std::make_shared<data>();
  d->box = b;
  d->beta = stretch;
  d->gradient.assign(n, Eigen::Vector3d::Zero());
  const std::array<int, 3> N = b.cells;
  // ∂φ/∂q_a at the centres: fourth-order central differences, (−φ₊₂ + 8φ₊₁ − 8φ₋₁ + φ₋₂)/(12h),
  // and the fourth-order one-sided forms on the two outer cells of each side (Fornberg, Math.
  // Comp. 51, 1988, Table 1).
  for (int k = 0; k < N[2]; ++k)
    for (int j = 0; j < N[1]; ++j)
      for (int i = 0; i < N[0]; ++i) {
        const std::array<int, 3> c{i, j, k};
        Eigen::Vector3d g;
        for (int a = 0; a < 3; ++a) {
          auto at = [&](int offset) {
            std::array<int, 3> m = c;
            m[static_cast<std::size_t>(a)] += offset;
            return cell_potential[b.index(m[0], m[1], m[2])];
          };
          const int ca = c[static_cast<std::size_t>(a)], na = N[static_cast<std::size_t>(a)];
          const double h = b.spacing[a];
          if (ca == 0) g[a] = (-25.0 * at(0) + 48.0 * at(1) - 36.0 * at(2) + 16.0 * at(3) - 3.0 * at(4)) / (12.0 * h);
          else if (ca == 1) g[a] = (-3.0 * at(-1) - 10.0 * at(0) + 18.0 * at(1) - 6.0 * at(2) + at(3)) / (12.0 * h);
          else if (ca == na - 1) g[a] = (25.0 * at(0) - 48.0 * at(-1) + 36.0 * at(-2) - 16.0 * at(-3) + 3.0 * at(-4)) / (12.0 * h);
          else if (ca == na - 2) g[a] = (3.0 * at(1) + 10.0 * at(0) - 18.0 * at(-1) + 6.0 * at(-2) - at(-3)) / (12.0 * h);
          else g[a] = (-at(2) + 8.0 * at(1) - 8.0 * at(-1) + at(-2)) / (12.0 * h);
        }
        d->gradient[b.index(i, j, k)] = g;
      }
  // Multipoles about the box centre (stretched coordinates).
  const double V = b.spacing.prod();
  d->centre = b.origin + 0.5 * Eigen::Vector3d(N[0] * b.spacing.x(), N[1] * b.spacing.y(), N[2] * b.spacing.z());
  const Eigen::Matrix3d own = (b.spacing.array().square() / 12.0).matrix().asDiagonal();
  for (int k = 0; k < N[2]; ++k)
    for (int j = 0; j < N[1]; ++j)
      for (int i = 0; i < N[0]; ++i) {
        const double q = source[b.index(i, j, k)] * V;
        if (q == 0.0) continue;
        const Eigen::Vector3d s = b.centre(i, j, k) - d->centre;
        d->monopole += q;
        d->dipole += q * s;
        d->quadrupole += q * (s * s.transpose() + own);
      }
  d_ = std::move(d);
}

STORESEP_DECL bool volume_source_field::in_box(const Eigen::Vector3d& p_S) const {
  if (!d_) return false;
  const cartesian_box& b = d_->box;
  const Eigen::Vector3d q(p_S.x() / d_->beta, p_S.y(), p_S.z());
  const Eigen::Vector3d u = (q - b.origin).cwiseQuotient(b.spacing);
  for (int a = 0; a < 3; ++a)
    if (!(u[a] >= 0.0 && u[a] <= b.cells[static_cast<std::size_t>(a)])) return false;
  return true;
}

STORESEP_DECL Eigen::Vector3d volume_source_field::velocity(const Eigen::Vector3d& p_S) const {
  if (!d_) return Eigen::Vector3d::Zero();
  const data& d = *d_;
  const cartesian_box& b = d.box;
  const Eigen::Vector3d q(p_S.x() / d.beta, p_S.y(), p_S.z());
  Eigen::Vector3d g;
  if (in_box(p_S)) {
    // Tricubic Lagrange interpolation on the 4 × 4 × 4 centres around the point (shifted
    // inward at the box's edges, so the outer half cells are extrapolated).
    std::array<int, 3> c{};
    std::array<std::array<double, 4>, 3> w{};
    for (int a = 0; a < 3; ++a) {
      const std::size_t A = static_cast<std::size_t>(a);
      const double s = (q[a] - b.origin[a]) / b.spacing[a] - 0.5;  // centre coordinate
      c[A] = std::clamp(static_cast<int>(std::floor(s)) - 1, 0, b.cells[A] - 4);
      const double t = s - c[A];
      w[A] = {-(t - 1.0) * (t - 2.0) * (t - 3.0) / 6.0, t * (t - 2.0) * (t - 3.0) / 2.0, -t * (t - 1.0) * (t - 3.0) / 2.0,
              t * (t - 1.0) * (t - 2.0) / 6.0};
    }
    g.setZero();
    for (int kz = 0; kz < 4; ++kz)
      for (int ky = 0; ky < 4; ++ky) {
        Eigen::Vector3d line = Eigen::Vector3d::Zero();
        const std::size_t row = b.index(c[0], c[1] + ky, c[2] + kz);
        for (int kx = 0; kx < 4; ++kx) line += w[0][static_cast<std::size_t>(kx)] * d.gradient[row + static_cast<std::size_t>(kx)];
        g += (w[1][static_cast<std::size_t>(ky)] * w[2][static_cast<std::size_t>(kz)]) * line;
      }
  } else {
    // −(1/4π) ∇[Q/r + D·r/r³ + ½ (3 rᵀM r − r² tr M)/r⁵].
    const Eigen::Vector3d r = q - d.centre;
    const double r2 = r.squaredNorm(), r1 = std::sqrt(r2), r3 = r2 * r1, r5 = r3 * r2, r7 = r5 * r2;
    const double dr = d.dipole.dot(r), rMr = r.dot(d.quadrupole * r), tr = d.quadrupole.trace();
    const Eigen::Vector3d grad = -d.monopole * r / r3 + d.dipole / r3 - 3.0 * dr * r / r5 +
                                 0.5 * ((6.0 * (d.quadrupole * r) - 2.0 * tr * r) / r5 - 5.0 * (3.0 * rMr - r2 * tr) * r / r7);
    g = -0.25 * std::numbers::inv_pi * grad;
  }
  return {g.x() / d.beta, g.y(), g.z()};
}

}  // namespace storesep::aero::full_potential
