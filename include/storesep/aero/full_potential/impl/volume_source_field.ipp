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

STORESEP_DECL volume_direct_sum::volume_direct_sum(const cartesian_box& b, std::span<const double> source, double near_cells) {
  require(source.size() == b.cell_count(), "volume_field.source", source.size(),
          "one value per cell of the box (" + std::to_string(b.cell_count()) + ")");
  require(std::isfinite(near_cells) && near_cells >= 2.0, "volume_field.near_cells", near_cells, ">= 2 cells");
  spacing_ = b.spacing;
  volume_ = b.spacing.prod();
  near_ = near_cells * b.spacing.maxCoeff();
  constexpr int B = 4;  // block edge in cells
  const Eigen::Matrix3d own = (b.spacing.array().square() / 12.0).matrix().asDiagonal();
  for (int K = 0; K < b.cells[2]; K += B)
    for (int J = 0; J < b.cells[1]; J += B)
      for (int I = 0; I < b.cells[0]; I += B) {
        block bl;
        bl.first = static_cast<int>(cells_.size());
        const int ie = std::min(I + B, b.cells[0]), je = std::min(J + B, b.cells[1]), ke = std::min(K + B, b.cells[2]);
        const Eigen::Vector3d lo = b.origin + b.spacing.cwiseProduct(Eigen::Vector3d(I, J, K)),
                              hi = b.origin + b.spacing.cwiseProduct(Eigen::Vector3d(ie, je, ke));
        bl.centre = 0.5 * (lo + hi);
        bl.radius = 0.5 * (hi - lo).norm();
        for (int k = K; k < ke; ++k)
          for (int j = J; j < je; ++j)
            for (int i = I; i < ie; ++i) {
              const double g = source[b.index(i, j, k)];
              require(std::isfinite(g), "volume_field.source", b.index(i, j, k), "finite sources (cell index)");
              if (g == 0.0) continue;
              const Eigen::Vector3d c = b.centre(i, j, k), s = c - bl.centre;
              cells_.push_back({c, g});
              const double q = g * volume_;
              bl.monopole += q;
              bl.dipole += q * s;
              bl.quadrupole += q * (s * s.transpose() + own);
            }
        bl.count = static_cast<int>(cells_.size()) - bl.first;
        if (bl.count > 0) blocks_.push_back(bl);
      }
}

STORESEP_DECL Eigen::Vector3d volume_direct_sum::gradient(const Eigen::Vector3d& q) const {
  constexpr double opening = 4.0;  // block half-diagonals beyond which a block's expansion answers
  Eigen::Vector3d grad = Eigen::Vector3d::Zero(), far = Eigen::Vector3d::Zero();
  for (const block& bl : blocks_) {
    const Eigen::Vector3d r = q - bl.centre;
    const double r2 = r.squaredNorm();
    if (r2 > opening * opening * bl.radius * bl.radius) {
      // ∇[Q/r + D·r/r³ + ½ (3 rᵀM r − r² tr M)/r⁵] (then × −1/4π)
      const double r1 = std::sqrt(r2), r3 = r2 * r1, r5 = r3 * r2, r7 = r5 * r2;
      const double dr = bl.dipole.dot(r), rMr = r.dot(bl.quadrupole * r), tr = bl.quadrupole.trace();
      far += -bl.monopole * r / r3 + bl.dipole / r3 - 3.0 * dr * r / r5 +
             0.5 * ((6.0 * (bl.quadrupole * r) - 2.0 * tr * r) / r5 - 5.0 * (3.0 * rMr - r2 * tr) * r / r7);
      continue;
    }
    for (int m = bl.first; m < bl.first + bl.count; ++m) {
      const cell& c = cells_[static_cast<std::size_t>(m)];
      const Eigen::Vector3d d = q - c.centre;
      const double dd = d.squaredNorm();
      // ∇(−V/(4π r)) = V d/(4π r³); the closed-form cube within near_
      grad += c.source * (dd <= near_ * near_ ? box_potential_and_gradient(d, spacing_).gradient
                                              : Eigen::Vector3d(volume_ / (4.0 * std::numbers::pi * dd * std::sqrt(dd)) * d));
    }
  }
  return grad - 0.25 * std::numbers::inv_pi * far;
}

STORESEP_DECL volume_source_field::volume_source_field(const volume_integral& integral, std::span<const double> source,
                                                       std::span<const double> cell_potential, double stretch,
                                                       double near_cells) {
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
  d->direct = volume_direct_sum(b, source, near_cells);
  for (std::size_t i = 0; i < n; ++i) d->monopole += source[i] * b.spacing.prod();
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

STORESEP_DECL bool volume_source_field::in_lookup(const Eigen::Vector3d& p_S) const {
  if (!d_) return false;
  const cartesian_box& b = d_->box;
  const Eigen::Vector3d q(p_S.x() / d_->beta, p_S.y(), p_S.z());
  const Eigen::Vector3d u = (q - b.origin).cwiseQuotient(b.spacing);
  for (int a = 0; a < 3; ++a)
    if (!(u[a] >= 0.5 && u[a] <= b.cells[static_cast<std::size_t>(a)] - 0.5)) return false;
  return true;
}

STORESEP_DECL Eigen::Vector3d volume_source_field::velocity(const Eigen::Vector3d& p_S) const {
  if (!d_) return Eigen::Vector3d::Zero();
  const data& d = *d_;
  const cartesian_box& b = d.box;
  const Eigen::Vector3d q(p_S.x() / d.beta, p_S.y(), p_S.z());
  Eigen::Vector3d g;
  if (in_lookup(p_S)) {
    // Tricubic Lagrange interpolation on the 4 × 4 × 4 centres around the point (shifted
    // inward at the box's edges).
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
    g = d.direct.gradient(q);  // the direct sum (the file comment, "Outside")
  }
  return {g.x() / d.beta, g.y(), g.z()};
}

}  // namespace storesep::aero::full_potential
