#pragma once
/// @file
/// A precomputed flowfield on a rectilinear (tensor-product, possibly non-uniform) 3-D grid over
/// a box of A (the region the store sweeps in its first second), with trilinear interpolation:
/// a query is constant time regardless of the lattice size (a per-axis bin table finds the cell
/// in at most a step or two). Outside the box the query falls back to the direct flowfield, so
/// the grid is a drop-in `AircraftFlowfield`.
///
/// Error: for tensor-product linear interpolation on cells of size h_x × h_y × h_z,
///   |f − I f| ≤ (1/8)(h_x² max|f_xx| + h_y² max|f_yy| + h_z² max|f_zz|)
/// (each 1-D linear interpolation errs by at most h²/8 max|f''| and is stable in the max norm;
/// e.g. de Boor, "A Practical Guide to Splines", 2001, ch. III). `interpolation_error_estimate()`
/// evaluates this bound with f_kk replaced by the divided second differences of the node values
/// (an estimate over the WHOLE box: second differences sample f_kk at the nodes only, and next to
/// the pylon's lower edge and its trailing filaments, which the box may contain, it is
/// dominated by fields the store never samples).
///
/// What matters is the error where the store's loads are evaluated: `measure` compares the grid
/// with the direct field at given points (the load stations of many store poses along the path,
/// `store_path_samples.hpp`), and `refine` inserts node lines (midpoints of the cells that
/// hold the worst points, on the axes whose local second differences dominate) until that
/// measured error meets a tolerance or a node budget is reached. A tensor grid suits this
/// field: its singular lines (the pylon's lower edge, the trailing filaments behind it, the
/// wing's) run along x, so clustering y and z node lines resolves them at a cost of one plane
/// per line, while the query stays as cheap as on a uniform grid. Refinement adapts to whatever
/// the field is (only the measured errors and the node values steer it), not to tuned positions.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "storesep/aero/flowfield/concepts.hpp"
#include "storesep/core/config.hpp"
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
/// right-hand side at the price of a larger interpolation error next to the pylon, which
/// `flowfield_grid::refine` then removes where the store samples the field (the uniform 0.1 m
/// grid errs by up to ~20 % of V∞ at the flagship's load points; refined, below 1 %).
STORESEP_DECL grid_box store_path_box(const Eigen::Vector3d& carriage_cg_A, double store_length,
                                      double drop_distance, double lateral_half_width,
                                      double aft_drift = 0.0, double margin = 0.1);

/// The grid's error at a set of points against the direct field, |grid − direct| (vector norm)
/// [m/s]: the largest, the RMS, and where the largest occurs.
struct grid_error {
  double max = 0.0, rms = 0.0;
  Eigen::Vector3d worst_point_A = Eigen::Vector3d::Zero();
  std::size_t points = 0;  ///< points inside the box (outside, the grid is the direct field)
};

/// What `refine` did.
struct grid_refinement {
  grid_error error;          ///< at the samples, after refinement
  grid_error initial_error;  ///< at the samples, before
  bool tolerance_met = false;
  bool budget_reached = false;  ///< stopped because another node line would exceed the budget
  int passes = 0;
};

template <class Flowfield>
  requires AircraftFlowfield<Flowfield>
class flowfield_grid {
 public:
  /// The node counts per axis of the uniform grid the spacing constructor builds (checked; see
  /// `nodes_for`): lets a caller check a node budget before any flowfield evaluation.
  static Eigen::Array3i uniform_nodes(const grid_box& box, double spacing) { return nodes_for(box, spacing); }

  /// Samples `direct` on a uniform grid over `box` with node spacing at most `spacing` [m] per axis.
  flowfield_grid(Flowfield direct, const grid_box& box, double spacing)
      : flowfield_grid(std::move(direct), box, nodes_for(box, spacing)) {}

  /// Samples `direct` on `nodes` (≥ 2 per axis) uniformly spaced nodes over `box`.
  flowfield_grid(Flowfield direct, const grid_box& box, const Eigen::Array3i& nodes)
      : direct_(std::move(direct)), box_(box) {
    check_box(box);
    require((nodes >= 2).all() && static_cast<double>(nodes.cast<double>().prod()) <= 5e7, "grid.nodes",
            nodes.transpose(), "at least 2 nodes per axis and at most 5e7 nodes");
    std::array<std::vector<double>, 3> axes;
    for (int a = 0; a < 3; ++a) {
      const double h = (box.upper_A[a] - box.lower_A[a]) / (nodes[a] - 1);
      for (int i = 0; i < nodes[a]; ++i) axes[a].push_back(i + 1 == nodes[a] ? box.upper_A[a] : box.lower_A[a] + i * h);
    }
    set_nodes(std::move(axes), nullptr);
  }

  /// Samples `direct` at the given node coordinates per axis (each increasing, ≥ 2 nodes, from
  /// the box's lower to its upper face).
  flowfield_grid(Flowfield direct, const grid_box& box, std::array<std::vector<double>, 3> axes)
      : direct_(std::move(direct)), box_(box) {
    check_box(box);
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& x = axes[a];
      bool ok = x.size() >= 2 && x.front() == box.lower_A[a] && x.back() == box.upper_A[a];
      for (std::size_t i = 0; ok && i + 1 < x.size(); ++i) ok = x[i + 1] > x[i];
      require(ok, "grid.axes", a, "increasing node coordinates (>= 2) from the box's lower to its upper face");
    }
    set_nodes(std::move(axes), nullptr);
  }

  /// Trilinear interpolation inside the box, the direct flowfield outside [m/s].
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p_A) const {
    if (!box_.contains(p_A)) return direct_.perturbation_velocity(p_A);
    Eigen::Array3i c;
    Eigen::Array3d f;
    for (int a = 0; a < 3; ++a) locate(a, p_A[a], c[a], f[a]);
    const Eigen::Index i0 = index(c.x(), c.y(), c.z());
    const Eigen::Index sx = 1, sy = n_.x(), sz = static_cast<Eigen::Index>(n_.x()) * n_.y();
    const auto v = [&](Eigen::Index o) { return values_.col(i0 + o); };
    const Eigen::Vector3d x00 = (1 - f.x()) * v(0) + f.x() * v(sx);
    const Eigen::Vector3d x10 = (1 - f.x()) * v(sy) + f.x() * v(sy + sx);
    const Eigen::Vector3d x01 = (1 - f.x()) * v(sz) + f.x() * v(sz + sx);
    const Eigen::Vector3d x11 = (1 - f.x()) * v(sz + sy) + f.x() * v(sz + sy + sx);
    const Eigen::Vector3d y0 = (1 - f.y()) * x00 + f.y() * x10;
    const Eigen::Vector3d y1 = (1 - f.y()) * x01 + f.y() * x11;
    return (1 - f.z()) * y0 + f.z() * y1;
  }
  void perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const {
    out_A.resize(3, points_A.cols());
    for (Eigen::Index i = 0; i < points_A.cols(); ++i) out_A.col(i) = perturbation_velocity(points_A.col(i));
  }
  double freestream_speed() const { return direct_.freestream_speed(); }

  /// (1/8) Σ_k max over the nodes of h_k² |divided second difference along axis k| [m/s], h_k the
  /// larger of the two adjacent intervals (see the file comment; on a uniform grid this is
  /// (1/8) Σ_k max |Δ²_k f|): an estimate of the largest interpolation error anywhere in the box.
  double interpolation_error_estimate() const {
    double bound = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      double m = 0.0;
      for (int k = 0; k < n_.z(); ++k)
        for (int j = 0; j < n_.y(); ++j)
          for (int i = 0; i < n_.x(); ++i) {
            const Eigen::Array3i c(i, j, k);
            if (c[axis] == 0 || c[axis] == n_[axis] - 1) continue;
            m = std::max(m, local_second_difference(c, axis));
          }
      bound += m / 8.0;
    }
    return bound;
  }

  /// The grid against the direct field at `points_A` (the direct values given, one column each).
  grid_error measure(const Eigen::Matrix3Xd& points_A, const Eigen::Matrix3Xd& direct_A) const {
    require(points_A.cols() == direct_A.cols(), "grid.samples", direct_A.cols(), "one direct value per point");
    grid_error e;
    double sum2 = 0.0;
    for (Eigen::Index i = 0; i < points_A.cols(); ++i) {
      if (!box_.contains(points_A.col(i))) continue;
      const double d = (perturbation_velocity(points_A.col(i)) - direct_A.col(i)).norm();
      sum2 += d * d;
      ++e.points;
      if (d > e.max) e.max = d, e.worst_point_A = points_A.col(i);
    }
    if (e.points > 0) e.rms = std::sqrt(sum2 / static_cast<double>(e.points));
    return e;
  }
  grid_error measure(const Eigen::Matrix3Xd& points_A) const {
    Eigen::Matrix3Xd d;
    direct_.perturbation_velocities(points_A, d);
    return measure(points_A, d);
  }

  /// Inserts node lines until the error at `points_A` (vector norm, against the direct field) is
  /// at most `tolerance` [m/s], or until the next pass would exceed `max_nodes` nodes. Each pass
  /// bisects, on each axis, the intervals of the cells holding points above the tolerance, where
  /// that axis's local h² |f''| (divided second differences of the node values at the cell's
  /// corners) is at least a quarter of the largest of the three; the worst cells first when the
  /// budget allows only some. Node values are kept and only the new nodes evaluated. Intervals
  /// are not split below `min_spacing` [m].
  grid_refinement refine(const Eigen::Matrix3Xd& points_A, double tolerance, std::size_t max_nodes,
                         double min_spacing = 1e-3, int max_passes = 20) {
    require(std::isfinite(tolerance) && tolerance > 0.0, "grid.tolerance", tolerance, "a tolerance > 0 m/s");
    require(max_nodes >= node_count(), "grid.max_nodes", static_cast<double>(max_nodes),
            "a node budget >= the starting grid's " + storesep::detail::to_text(static_cast<double>(node_count())) + " nodes");
    Eigen::Matrix3Xd direct_A;
    direct_.perturbation_velocities(points_A, direct_A);
    grid_refinement r;
    r.initial_error = r.error = measure(points_A, direct_A);
    for (; r.passes < max_passes && r.error.max > tolerance; ++r.passes) {
      // candidate intervals per axis with the worst point error in them
      std::array<std::vector<double>, 3> worst;
      for (int a = 0; a < 3; ++a) worst[a].assign(static_cast<std::size_t>(n_[a] - 1), 0.0);
      for (Eigen::Index i = 0; i < points_A.cols(); ++i) {
        const Eigen::Vector3d p = points_A.col(i);
        if (!box_.contains(p)) continue;
        const double d = (perturbation_velocity(p) - direct_A.col(i)).norm();
        if (d <= tolerance) continue;
        Eigen::Array3i c;
        Eigen::Array3d f;
        for (int a = 0; a < 3; ++a) locate(a, p[a], c[a], f[a]);
        Eigen::Array3d indicator;
        for (int a = 0; a < 3; ++a) indicator[a] = cell_indicator(c, a);
        const double top = indicator.maxCoeff();
        for (int a = 0; a < 3; ++a) {
          const auto s = static_cast<std::size_t>(c[a]);
          const double width = x_[a][s + 1] - x_[a][s];
          if ((top <= 0.0 || indicator[a] >= 0.25 * top) && width >= 2.0 * min_spacing)
            worst[a][s] = std::max(worst[a][s], d);
        }
      }
      // all candidates, worst first; take them while the node count stays within the budget
      struct candidate {
        double error;
        int axis;
        std::size_t interval;
      };
      std::vector<candidate> cand;
      for (int a = 0; a < 3; ++a)
        for (std::size_t s = 0; s < worst[a].size(); ++s)
          if (worst[a][s] > 0.0) cand.push_back({worst[a][s], a, s});
      if (cand.empty()) break;  // every offending interval is at min_spacing
      std::sort(cand.begin(), cand.end(), [](const candidate& l, const candidate& m) { return l.error > m.error; });
      Eigen::Array3d count = n_.cast<double>();
      std::array<std::vector<double>, 3> added;
      for (const candidate& c : cand) {
        Eigen::Array3d next = count;
        next[c.axis] += 1;
        if (next.prod() > static_cast<double>(max_nodes)) {
          r.budget_reached = true;
          continue;
        }
        count = next;
        const auto& xa = x_[c.axis];
        added[c.axis].push_back(0.5 * (xa[c.interval] + xa[c.interval + 1]));
      }
      if (added[0].empty() && added[1].empty() && added[2].empty()) break;
      std::array<std::vector<double>, 3> axes = x_;
      for (int a = 0; a < 3; ++a) {
        axes[a].insert(axes[a].end(), added[a].begin(), added[a].end());
        std::sort(axes[a].begin(), axes[a].end());
      }
      set_nodes(std::move(axes), &values_);
      r.error = measure(points_A, direct_A);
    }
    r.tolerance_met = r.error.max <= tolerance;
    return r;
  }

  const grid_box& box() const { return box_; }
  const Eigen::Array3i& nodes() const { return n_; }
  std::size_t node_count() const { return static_cast<std::size_t>(n_.x()) * n_.y() * n_.z(); }
  /// The node coordinates along axis 0 (x), 1 (y) or 2 (z) of A [m].
  const std::vector<double>& axis_nodes(int axis) const { return x_[axis]; }
  /// The largest node spacing on each axis [m].
  Eigen::Vector3d spacing() const { return extreme_spacing(true); }
  /// The smallest node spacing on each axis [m].
  Eigen::Vector3d smallest_spacing() const { return extreme_spacing(false); }
  const Flowfield& direct() const { return direct_; }

 private:
  static void check_box(const grid_box& box) {
    require(box.lower_A.allFinite() && box.upper_A.allFinite() &&
                (box.upper_A.array() > box.lower_A.array()).all(),
            "grid.box", "an empty or non-finite box", "upper_A > lower_A on every axis");
  }
  /// Node counts per axis of a uniform grid over `box` with spacing at most `spacing` [m].
  /// The counts are computed in floating point and checked (each ≤ 1e6, product ≤ 5e7)
  /// before any conversion to int, so a huge box or a tiny spacing is an input error, never an
  /// overflow (found by the case-file fuzzer, tests/fuzz/regressions/grid_*).
  static Eigen::Array3i nodes_for(const grid_box& box, double spacing) {
    require(std::isfinite(spacing) && spacing > 0.0, "grid.spacing", spacing, "a node spacing > 0 m");
    check_box(box);
    Eigen::Array3d counts;
    for (int a = 0; a < 3; ++a)
      counts[a] = std::max(2.0, std::ceil((box.upper_A[a] - box.lower_A[a]) / spacing - 1e-9) + 1.0);
    require((counts <= 1e6).all() && counts.prod() <= 5e7, "grid.spacing", spacing,
            "a spacing that gives at most 5e7 grid nodes over the box (it gives " +
                storesep::detail::to_text(counts.prod()) + ")",
            "raise the spacing or shrink the box");
    return counts.cast<int>();
  }
  Eigen::Index index(int i, int j, int k) const {
    return static_cast<Eigen::Index>(i) + static_cast<Eigen::Index>(n_.x()) *
                                              (static_cast<Eigen::Index>(j) + static_cast<Eigen::Index>(n_.y()) * k);
  }

  /// Cell c (0 … n−2) and fraction f in it of coordinate t along `axis` (t inside the box).
  void locate(int axis, double t, int& c, double& f) const {
    const std::vector<double>& x = x_[axis];
    const int last = static_cast<int>(x.size()) - 2;
    const int bin = std::clamp(static_cast<int>((t - x.front()) * inverse_bin_[axis]), 0,
                               static_cast<int>(bin_cell_[axis].size()) - 1);
    c = bin_cell_[axis][static_cast<std::size_t>(bin)];
    while (c < last && t >= x[static_cast<std::size_t>(c) + 1]) ++c;
    f = (t - x[static_cast<std::size_t>(c)]) / (x[static_cast<std::size_t>(c) + 1] - x[static_cast<std::size_t>(c)]);
  }

  /// h² |f''| along `axis` at node c (interior on that axis), h the larger adjacent interval.
  double local_second_difference(const Eigen::Array3i& c, int axis) const {
    Eigen::Array3i lo = c, hi = c;
    lo[axis] -= 1;
    hi[axis] += 1;
    const auto& x = x_[axis];
    const double hl = x[static_cast<std::size_t>(c[axis])] - x[static_cast<std::size_t>(lo[axis])];
    const double hr = x[static_cast<std::size_t>(hi[axis])] - x[static_cast<std::size_t>(c[axis])];
    const Eigen::Vector3d f0 = values_.col(index(lo.x(), lo.y(), lo.z()));
    const Eigen::Vector3d f1 = values_.col(index(c.x(), c.y(), c.z()));
    const Eigen::Vector3d f2 = values_.col(index(hi.x(), hi.y(), hi.z()));
    const Eigen::Vector3d fxx = 2.0 * ((f2 - f1) / hr - (f1 - f0) / hl) / (hl + hr);
    const double h = std::max(hl, hr);
    return h * h * fxx.cwiseAbs().maxCoeff();
  }

  /// The refinement indicator of cell c along `axis`: w² |f''| at the cell's 8 corners (f''
  /// from the nearest interior node on that axis), w the cell's width along it.
  double cell_indicator(const Eigen::Array3i& c, int axis) const {
    if (n_[axis] < 3) return 0.0;
    const auto s = static_cast<std::size_t>(c[axis]);
    const double w = x_[axis][s + 1] - x_[axis][s];
    double m = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Array3i q = c + Eigen::Array3i(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
      q[axis] = std::clamp(q[axis], 1, n_[axis] - 2);
      Eigen::Array3i lo = q, hi = q;
      lo[axis] -= 1;
      hi[axis] += 1;
      const auto& x = x_[axis];
      const double hl = x[static_cast<std::size_t>(q[axis])] - x[static_cast<std::size_t>(lo[axis])];
      const double hr = x[static_cast<std::size_t>(hi[axis])] - x[static_cast<std::size_t>(q[axis])];
      const Eigen::Vector3d fxx = 2.0 *
                                  ((values_.col(index(hi.x(), hi.y(), hi.z())) - values_.col(index(q.x(), q.y(), q.z()))) / hr -
                                   (values_.col(index(q.x(), q.y(), q.z())) - values_.col(index(lo.x(), lo.y(), lo.z()))) / hl) /
                                  (hl + hr);
      m = std::max(m, fxx.cwiseAbs().maxCoeff());
    }
    return w * w * m;
  }

  /// Sets the node coordinates and the values: copied from `old` (on the previous axes) where a
  /// node existed before, evaluated directly for the new ones.
  void set_nodes(std::array<std::vector<double>, 3> axes, const Eigen::Matrix3Xd* old) {
    const std::array<std::vector<double>, 3> previous = std::move(x_);
    const Eigen::Array3i n_old = n_;
    x_ = std::move(axes);
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(x_[a].size());
    require(static_cast<double>(n_.cast<double>().prod()) <= 5e7, "grid.nodes", n_.transpose(), "at most 5e7 nodes");
    // new index -> old index per axis (-1: a new node line)
    std::array<std::vector<int>, 3> from;
    for (int a = 0; a < 3; ++a) {
      from[a].assign(x_[a].size(), -1);
      if (!old) continue;
      std::size_t o = 0;
      for (std::size_t i = 0; i < x_[a].size(); ++i) {
        while (o < previous[a].size() && previous[a][o] < x_[a][i]) ++o;
        if (o < previous[a].size() && previous[a][o] == x_[a][i]) from[a][i] = static_cast<int>(o);
      }
    }
    Eigen::Matrix3Xd values(3, static_cast<Eigen::Index>(node_count()));
    std::vector<Eigen::Index> fresh;
    for (int k = 0; k < n_.z(); ++k)
      for (int j = 0; j < n_.y(); ++j)
        for (int i = 0; i < n_.x(); ++i) {
          const int oi = from[0][static_cast<std::size_t>(i)], oj = from[1][static_cast<std::size_t>(j)],
                    ok = from[2][static_cast<std::size_t>(k)];
          if (old && oi >= 0 && oj >= 0 && ok >= 0)
            values.col(index(i, j, k)) =
                old->col(oi + static_cast<Eigen::Index>(n_old.x()) * (oj + static_cast<Eigen::Index>(n_old.y()) * ok));
          else
            fresh.push_back(index(i, j, k));
        }
    if (!fresh.empty()) {
      Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(fresh.size())), v;
      for (std::size_t m = 0; m < fresh.size(); ++m) {
        const Eigen::Index id = fresh[m];
        const int i = static_cast<int>(id % n_.x()), j = static_cast<int>((id / n_.x()) % n_.y()),
                  k = static_cast<int>(id / (static_cast<Eigen::Index>(n_.x()) * n_.y()));
        points.col(static_cast<Eigen::Index>(m)) = Eigen::Vector3d(x_[0][static_cast<std::size_t>(i)],
                                                                   x_[1][static_cast<std::size_t>(j)],
                                                                   x_[2][static_cast<std::size_t>(k)]);
      }
      direct_.perturbation_velocities(points, v);
      for (std::size_t m = 0; m < fresh.size(); ++m) values.col(fresh[m]) = v.col(static_cast<Eigen::Index>(m));
    }
    values_ = std::move(values);
    // bins no wider than the smallest interval (capped), so `locate` steps at most once or twice
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& x = x_[a];
      double smallest = x.back() - x.front();
      for (std::size_t i = 0; i + 1 < x.size(); ++i) smallest = std::min(smallest, x[i + 1] - x[i]);
      const double length = x.back() - x.front();
      const auto bins = static_cast<std::size_t>(std::clamp(std::ceil(length / smallest), 1.0, 65536.0));
      inverse_bin_[a] = static_cast<double>(bins) / length;
      bin_cell_[a].assign(bins, 0);
      int c = 0;
      for (std::size_t b = 0; b < bins; ++b) {
        const double t = x.front() + static_cast<double>(b) / inverse_bin_[a];
        while (c < static_cast<int>(x.size()) - 2 && t >= x[static_cast<std::size_t>(c) + 1]) ++c;
        bin_cell_[a][b] = c;
      }
    }
  }

  Eigen::Vector3d extreme_spacing(bool largest) const {
    Eigen::Vector3d h;
    for (int a = 0; a < 3; ++a) {
      double m = largest ? 0.0 : x_[a].back() - x_[a].front();
      for (std::size_t i = 0; i + 1 < x_[a].size(); ++i)
        m = largest ? std::max(m, x_[a][i + 1] - x_[a][i]) : std::min(m, x_[a][i + 1] - x_[a][i]);
      h[a] = m;
    }
    return h;
  }

  Flowfield direct_;
  grid_box box_;
  Eigen::Array3i n_ = Eigen::Array3i::Zero();
  std::array<std::vector<double>, 3> x_;
  std::array<std::vector<int>, 3> bin_cell_;
  Eigen::Array3d inverse_bin_ = Eigen::Array3d::Ones();
  Eigen::Matrix3Xd values_;
};

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/flowfield_grid.ipp"
#endif
