#pragma once
/// @file
/// A precomputed flowfield on a uniform 3-D grid over a box of A (the region the store sweeps
/// in its first second), with trilinear interpolation: a query is constant time regardless of
/// the lattice size. Outside the box the query falls back to the direct flowfield, so the grid
/// is a drop-in `AircraftFlowfield`.
///
/// Error: for tensor-product linear interpolation on cells of size h_x × h_y × h_z,
///   |f − I f| ≤ (1/8)(h_x² max|f_xx| + h_y² max|f_yy| + h_z² max|f_zz|)
/// (each 1-D linear interpolation errs by at most h²/8 max|f''| and is stable in the max norm;
/// e.g. de Boor, "A Practical Guide to Splines", 2001, ch. III). `interpolation_error_estimate()`
/// evaluates this bound with the maxima of |h_k² f_kk| replaced by the largest second
/// differences of the node values along each axis (an estimate: second differences sample f_kk
/// at the nodes only). The error is second order in the spacing.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "storesep/aero/flowfield/concepts.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::aircraft {

/// An axis-aligned box of A [m].
struct grid_box {
  Eigen::Vector3d lower_A = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_A = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lower_A.array()).all() && (p.array() <= upper_A.array()).all();
  }
};

/// The box a store's path can occupy in its first second: around the carriage CG, the store's
/// length fore and aft plus `aft_drift` further aft (the store falls behind the aircraft under
/// drag), ± `lateral_half_width` sideways, and from `margin` above the carriage CG to
/// `drop_distance` + `margin` below it (z is down). All lengths [m]. Points outside the box are
/// evaluated directly. The choice of `margin` is a trade-off: below the store radius the box
/// stays clear of the pylon's lower edge, whose trailing vortex (a concentrated filament of the
/// lattice) no grid resolves within about a panel width, but the upper fins then start outside
/// the box and cross into it, a small jump in the loads that fixed-step integration feels;
/// a margin that keeps every station inside (0.35 m for the WL/AD store) gives a continuous
/// right-hand side at the price of a larger interpolation error next to the pylon (measured:
/// 1.6 % of V∞ at carriage, `benchmarks/aero_trajectory_bench.cpp`).
inline grid_box store_path_box(const Eigen::Vector3d& carriage_cg_A, double store_length,
                               double drop_distance, double lateral_half_width,
                               double aft_drift = 0.0, double margin = 0.1) {
  require(carriage_cg_A.allFinite(), "grid.carriage_cg_A", "non-finite", "finite coordinates [m]");
  require(std::isfinite(store_length) && store_length > 0.0, "grid.store_length", store_length,
          "a store length > 0 m");
  require(std::isfinite(drop_distance) && drop_distance > 0.0, "grid.drop_distance", drop_distance,
          "an expected drop distance > 0 m");
  require(std::isfinite(lateral_half_width) && lateral_half_width >= 0.0, "grid.lateral_half_width",
          lateral_half_width, "a lateral half-width >= 0 m");
  require(std::isfinite(aft_drift) && aft_drift >= 0.0, "grid.aft_drift", aft_drift, "an aft drift >= 0 m");
  require(std::isfinite(margin) && margin >= 0.0, "grid.margin", margin, "a margin >= 0 m");
  grid_box b;
  b.lower_A = carriage_cg_A +
              Eigen::Vector3d(-store_length - aft_drift - margin, -lateral_half_width - margin, -margin);
  b.upper_A = carriage_cg_A +
              Eigen::Vector3d(store_length + margin, lateral_half_width + margin, drop_distance + margin);
  return b;
}

template <class Flowfield>
  requires AircraftFlowfield<Flowfield>
class flowfield_grid {
 public:
  /// Samples `direct` on a grid over `box` with node spacing at most `spacing` [m] per axis.
  flowfield_grid(Flowfield direct, const grid_box& box, double spacing)
      : flowfield_grid(std::move(direct), box, nodes_for(box, spacing)) {}

  /// Samples `direct` on `nodes` (≥ 2 per axis) nodes over `box`.
  flowfield_grid(Flowfield direct, const grid_box& box, const Eigen::Array3i& nodes)
      : direct_(std::move(direct)), box_(box), n_(nodes) {
    require(box.lower_A.allFinite() && box.upper_A.allFinite() &&
                (box.upper_A.array() > box.lower_A.array()).all(),
            "grid.box", "an empty or non-finite box", "upper_A > lower_A on every axis");
    require((nodes >= 2).all() && static_cast<double>(nodes.prod()) <= 5e7, "grid.nodes",
            nodes.transpose(), "at least 2 nodes per axis and at most 5e7 nodes");
    h_ = (box.upper_A - box.lower_A).array() / (n_ - 1).cast<double>();
    Eigen::Matrix3Xd points(3, n_.prod());
    for (int k = 0; k < n_.z(); ++k)
      for (int j = 0; j < n_.y(); ++j)
        for (int i = 0; i < n_.x(); ++i)
          points.col(index(i, j, k)) = box.lower_A + Eigen::Vector3d(i * h_.x(), j * h_.y(), k * h_.z());
    direct_.perturbation_velocities(points, values_);
  }

  /// Trilinear interpolation inside the box, the direct flowfield outside [m/s].
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p_A) const {
    if (!box_.contains(p_A)) return direct_.perturbation_velocity(p_A);
    const Eigen::Array3d t = (p_A - box_.lower_A).array() / h_;
    Eigen::Array3i c;
    Eigen::Array3d f;
    for (int a = 0; a < 3; ++a) {
      c[a] = std::clamp(static_cast<int>(std::floor(t[a])), 0, n_[a] - 2);
      f[a] = t[a] - c[a];
    }
    const auto v = [&](int di, int dj, int dk) {
      return values_.col(index(c.x() + di, c.y() + dj, c.z() + dk));
    };
    const Eigen::Vector3d x00 = (1 - f.x()) * v(0, 0, 0) + f.x() * v(1, 0, 0);
    const Eigen::Vector3d x10 = (1 - f.x()) * v(0, 1, 0) + f.x() * v(1, 1, 0);
    const Eigen::Vector3d x01 = (1 - f.x()) * v(0, 0, 1) + f.x() * v(1, 0, 1);
    const Eigen::Vector3d x11 = (1 - f.x()) * v(0, 1, 1) + f.x() * v(1, 1, 1);
    const Eigen::Vector3d y0 = (1 - f.y()) * x00 + f.y() * x10;
    const Eigen::Vector3d y1 = (1 - f.y()) * x01 + f.y() * x11;
    return (1 - f.z()) * y0 + f.z() * y1;
  }
  void perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const {
    out_A.resize(3, points_A.cols());
    for (Eigen::Index i = 0; i < points_A.cols(); ++i) out_A.col(i) = perturbation_velocity(points_A.col(i));
  }
  double freestream_speed() const { return direct_.freestream_speed(); }

  /// (1/8) Σ_k max |second difference of the node values along axis k| [m/s] (see the file
  /// comment): an estimate of the largest interpolation error inside the box.
  double interpolation_error_estimate() const {
    double bound = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      double m = 0.0;
      for (int k = 0; k < n_.z(); ++k)
        for (int j = 0; j < n_.y(); ++j)
          for (int i = 0; i < n_.x(); ++i) {
            Eigen::Array3i c(i, j, k);
            if (c[axis] == 0 || c[axis] == n_[axis] - 1) continue;
            Eigen::Array3i lo = c, hi = c;
            lo[axis] -= 1;
            hi[axis] += 1;
            const Eigen::Vector3d d2 = values_.col(index(hi.x(), hi.y(), hi.z())) -
                                       2.0 * values_.col(index(i, j, k)) +
                                       values_.col(index(lo.x(), lo.y(), lo.z()));
            m = std::max(m, d2.cwiseAbs().maxCoeff());
          }
      bound += m / 8.0;
    }
    return bound;
  }

  const grid_box& box() const { return box_; }
  const Eigen::Array3i& nodes() const { return n_; }
  Eigen::Vector3d spacing() const { return h_.matrix(); }
  const Flowfield& direct() const { return direct_; }

 private:
  static Eigen::Array3i nodes_for(const grid_box& box, double spacing) {
    require(std::isfinite(spacing) && spacing > 0.0, "grid.spacing", spacing, "a node spacing > 0 m");
    Eigen::Array3i n;
    for (int a = 0; a < 3; ++a)
      n[a] = std::max(2, static_cast<int>(std::ceil((box.upper_A[a] - box.lower_A[a]) / spacing - 1e-9)) + 1);
    return n;
  }
  Eigen::Index index(int i, int j, int k) const {
    return static_cast<Eigen::Index>(i) + static_cast<Eigen::Index>(n_.x()) *
                                              (static_cast<Eigen::Index>(j) + static_cast<Eigen::Index>(n_.y()) * k);
  }

  Flowfield direct_;
  grid_box box_;
  Eigen::Array3i n_;
  Eigen::Array3d h_;
  Eigen::Matrix3Xd values_;
};

}  // namespace storesep::aero::aircraft
