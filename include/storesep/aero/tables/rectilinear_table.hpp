#pragma once
/// @file
/// N-dimensional table on a rectilinear grid (a strictly increasing node vector per axis) with
/// multilinear interpolation, for tabulated aerodynamic data: coefficient time histories
/// (report 003 appendix B.4, report 001 section 3.2), captive-trajectory grid surveys, and any
/// later model or case-file loader that tabulates something.
///
/// Interpolation. In the cell that holds the point, with weights w_d ∈ [0, 1] per axis
/// (`table_axis::locate`), the value is reduced one axis at a time by
///   f = f_lo + w_d (f_hi − f_lo),
/// which is the multilinear interpolant (tensor product of linear interpolants). Hence:
///  - at a node it returns the node's value (w = 0 exactly; at the last node w = 1 and the value
///    is f_lo + (f_hi − f_lo), equal to f_hi up to one rounding);
///  - constant data are returned bit-exactly (f_hi − f_lo = 0);
///  - any function that is linear in each variable separately (a multilinear function) is
///    reproduced exactly everywhere inside the grid (up to round-off);
///  - for a smooth function the error is O(h²): |e| ≤ Σ_d h_d²/8 max|∂²f/∂x_d²|.
/// The result is continuous everywhere and smooth inside each cell; its slope jumps across cell
/// faces. `gradient` gives the exact slope of the interpolant (the upper cell's on a face).
///
/// Scalar. The table's data and nodes are `double` (never differentiated); a lookup takes the
/// query point in any Scalar, and a dual number carries the derivative of the interpolant
/// through the weights (the cell search uses `value_of`).
///
/// Out of range: per axis, `out_of_range::clamp` (hold the edge value) or `out_of_range::error`
/// (`table_range_error`); never extrapolation (see `aero/tables/out_of_range.hpp`).
///
/// Data layout (`values` given to the constructor): the table holds `Components` numbers per
/// node, stored contiguously (component fastest). Nodes follow in the order `order` states:
///  - `axis_order::last_axis_fastest` (C, row-major): for axes (x0, x1, x2) of sizes (n0, n1, n2)
///    node (i0, i1, i2) starts at Components·((i0·n1 + i1)·n2 + i2);
///  - `axis_order::first_axis_fastest` (Fortran, column-major): at Components·(i0 + n0·(i1 + n1·i2)).
/// A CSV with one row per node and the leftmost column varying slowest is `last_axis_fastest`.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "storesep/aero/tables/table_axis.hpp"

namespace storesep::aero {

/// Order of the nodes in a flat value array.
enum class axis_order {
  last_axis_fastest,   ///< row-major (C): the last axis' index varies fastest
  first_axis_fastest,  ///< column-major (Fortran): the first axis' index varies fastest
};

/// Multilinear table of `Components` numbers per node on an N-dimensional rectilinear grid.
/// Invariant: 1 ≤ dimension ≤ max_dimensions; every axis valid (≥ 2 strictly increasing finite
/// nodes); values finite, size = Components · Π n_d, stored last-axis-fastest.
template <int Components = 1>
class rectilinear_table {
  static_assert(Components >= 1, "a table holds at least one number per node");

 public:
  static constexpr int components = Components;
  static constexpr std::size_t max_dimensions = 10;

  /// What `value` returns: a Scalar for one component, a column vector otherwise.
  template <class S>
  using value_type = std::conditional_t<Components == 1, S, Eigen::Matrix<S, Components, 1>>;
  /// What `gradient` returns: ∂value/∂x_d, column d; a vector (dimension) for one component,
  /// a Components × dimension matrix otherwise.
  template <class S>
  using gradient_type =
      std::conditional_t<Components == 1, Eigen::Matrix<S, Eigen::Dynamic, 1>,
                         Eigen::Matrix<S, Components, Eigen::Dynamic>>;

  /// @param name    the table's name (error messages; key path prefix of `invalid_input`)
  /// @param axes    the independent variables, in the order of a query point
  /// @param values  Components numbers per node, nodes in the order `order` states
  /// @throws invalid_input naming the field: no axes, too many, a bad axis (see `table_axis`),
  ///         a repeated axis name, a value count that does not match the axes, a non-finite value.
  rectilinear_table(std::string name, std::vector<table_axis> axes, std::vector<double> values,
                    axis_order order = axis_order::last_axis_fastest)
      : name_(std::move(name)), axes_(std::move(axes)) {
    require(!axes_.empty() && axes_.size() <= max_dimensions, name_ + ".axes.size", axes_.size(),
            "between 1 and " + std::to_string(max_dimensions) + " axes");
    for (std::size_t d = 0; d < axes_.size(); ++d)
      for (std::size_t e = 0; e < d; ++e)
        require(axes_[d].name() != axes_[e].name(),
                name_ + ".axes[" + std::to_string(d) + "].name", axes_[d].name(),
                "a name not used by another axis (axes[" + std::to_string(e) + "])");
    std::size_t nodes = 1;
    strides_.assign(axes_.size(), 1);
    for (std::size_t d = axes_.size(); d-- > 0;) {
      strides_[d] = nodes;
      nodes *= axes_[d].size();
    }
    std::string shape;
    for (std::size_t d = 0; d < axes_.size(); ++d)
      shape += (d ? " x " : "") + std::to_string(axes_[d].size()) + " (" + axes_[d].name() + ")";
    require(values.size() == nodes * Components, name_ + ".values.size", values.size(),
            std::to_string(nodes * Components) + " = " + std::to_string(Components) +
                " per node x " + shape,
            "one set of values per grid node, in " +
                std::string(order == axis_order::last_axis_fastest ? "last_axis_fastest"
                                                                   : "first_axis_fastest") +
                " order");
    values_.resize(values.size());
    std::vector<std::size_t> index(axes_.size(), 0);
    for (std::size_t k = 0; k < nodes; ++k) {
      // index = the k-th node in the given order; canonical offset from it.
      std::size_t rest = k;
      if (order == axis_order::last_axis_fastest) {
        for (std::size_t d = axes_.size(); d-- > 0;) {
          index[d] = rest % axes_[d].size();
          rest /= axes_[d].size();
        }
      } else {
        for (std::size_t d = 0; d < axes_.size(); ++d) {
          index[d] = rest % axes_[d].size();
          rest /= axes_[d].size();
        }
      }
      std::size_t canonical = 0;
      for (std::size_t d = 0; d < axes_.size(); ++d) canonical += index[d] * strides_[d];
      for (int c = 0; c < Components; ++c) {
        const double v = values[k * Components + static_cast<std::size_t>(c)];
        if (!std::isfinite(v))  // messages are built only on failure: tables can be large
          require(false, name_ + ".values[" + std::to_string(k * Components + c) + "]", v,
                  "a finite value", "node " + describe_node(index) + ", component " + std::to_string(c));
        values_[canonical * Components + static_cast<std::size_t>(c)] = v;
      }
    }
  }

  /// A table of `f` sampled at every node: `f(std::span<const double> point)` returns
  /// `value_type<double>` (a double, or an Eigen vector of Components numbers).
  template <class F>
  static rectilinear_table sample(std::string name, std::vector<table_axis> axes, F&& f) {
    std::size_t nodes = 1;
    for (const table_axis& a : axes) nodes *= a.size();
    std::vector<double> values;
    values.reserve(nodes * Components);
    std::vector<double> point(axes.size());
    std::vector<std::size_t> index(axes.size(), 0);
    for (std::size_t k = 0; k < nodes && !axes.empty(); ++k) {
      std::size_t rest = k;
      for (std::size_t d = axes.size(); d-- > 0;) {
        index[d] = rest % axes[d].size();
        rest /= axes[d].size();
        point[d] = axes[d].nodes()[index[d]];
      }
      const value_type<double> v = f(std::span<const double>(point));
      if constexpr (Components == 1)
        values.push_back(v);
      else
        for (int c = 0; c < Components; ++c) values.push_back(v(c));
    }
    return rectilinear_table(std::move(name), std::move(axes), std::move(values));
  }

  const std::string& name() const noexcept { return name_; }
  const std::vector<table_axis>& axes() const noexcept { return axes_; }
  std::size_t dimension() const noexcept { return axes_.size(); }
  /// Position of the axis called `axis_name`, if there is one.
  std::optional<std::size_t> axis_index(std::string_view axis_name) const {
    for (std::size_t d = 0; d < axes_.size(); ++d)
      if (axes_[d].name() == axis_name) return d;
    return std::nullopt;
  }
  /// Value of component `c` at node `index` (one index per axis).
  double node_value(std::span<const std::size_t> index, int c = 0) const {
    std::size_t off = 0;
    for (std::size_t d = 0; d < axes_.size(); ++d) off += index[d] * strides_[d];
    return values_[off * Components + static_cast<std::size_t>(c)];
  }
  /// All values, last axis fastest, Components per node.
  const std::vector<double>& values() const noexcept { return values_; }

  /// The multilinear interpolant at `point` (one coordinate per axis, in axis order, axis units).
  /// `point` is any sized range of Scalars (std::array, std::vector, std::span, braced list).
  /// @throws table_range_error for a coordinate outside an axis whose policy is `error`;
  ///         invalid_input ("<name>.query") for a point without one coordinate per axis.
  template <class Point>
  auto value(const Point& point) const {
    return evaluate(point);
  }
  template <class S>
  value_type<S> value(std::initializer_list<S> point) const {
    return evaluate(point);
  }

  /// ∂value/∂x_d of the interpolant at `point` (column d per axis; zero along an axis where the
  /// point is held at an edge). Same arguments and errors as `value`.
  template <class Point>
  auto gradient(const Point& point) const {
    return evaluate_gradient(point);
  }
  template <class S>
  gradient_type<S> gradient(std::initializer_list<S> point) const {
    return evaluate_gradient(point);
  }

 private:
  template <class S>
  using column = Eigen::Matrix<S, Components, 1>;

  template <class Point>
  auto evaluate(const Point& point) const {
    using S = std::remove_cvref_t<decltype(*std::begin(point))>;
    std::array<axis_location<S>, max_dimensions> at;
    const std::size_t base = locate_all(point, at);
    const column<S> v = reduce<S>(0, base, at, dimension());
    if constexpr (Components == 1)
      return S(v(0));
    else
      return v;
  }

  template <class Point>
  auto evaluate_gradient(const Point& point) const {
    using S = std::remove_cvref_t<decltype(*std::begin(point))>;
    std::array<axis_location<S>, max_dimensions> at;
    const std::size_t base = locate_all(point, at);
    const auto n = static_cast<Eigen::Index>(dimension());
    gradient_type<S> g;
    if constexpr (Components == 1)
      g.resize(n);
    else
      g.resize(Components, n);
    for (std::size_t d = 0; d < dimension(); ++d) {
      const column<S> gd = reduce<S>(0, base, at, d);
      if constexpr (Components == 1)
        g(static_cast<Eigen::Index>(d)) = gd(0);
      else
        g.col(static_cast<Eigen::Index>(d)) = gd;
    }
    return g;
  }

  template <class Point, class S>
  std::size_t locate_all(const Point& point, std::array<axis_location<S>, max_dimensions>& at) const {
    const std::size_t n = static_cast<std::size_t>(std::distance(std::begin(point), std::end(point)));
    if (n != dimension())
      throw invalid_input(name_ + ".query", storesep::detail::to_text(n) + " coordinates",
                          storesep::detail::to_text(dimension()) + " (one per axis)");
    std::size_t base = 0, d = 0;
    for (auto it = std::begin(point); d < dimension(); ++it, ++d) {
      at[d] = axes_[d].locate(S(*it), name_);
      base += at[d].cell * strides_[d];
    }
    return base;
  }

  /// Multilinear reduction over axes d..N−1 of the cell whose lower corner is at `offset`.
  /// Along axis `slope_axis` the slope (f_hi − f_lo)/h replaces the interpolation.
  template <class S>
  column<S> reduce(std::size_t d, std::size_t offset,
                   const std::array<axis_location<S>, max_dimensions>& at,
                   std::size_t slope_axis) const {
    if (d == dimension()) {
      column<S> v;
      for (int c = 0; c < Components; ++c)
        v(c) = S(values_[offset * Components + static_cast<std::size_t>(c)]);
      return v;
    }
    const bool held = at[d].inverse_spacing == 0.0;  // held at an edge: that node's value
    if (held && d == slope_axis) return column<S>::Zero();
    if (held && value_of(at[d].weight) == 1.0)
      return reduce<S>(d + 1, offset + strides_[d], at, slope_axis);
    const column<S> lo = reduce<S>(d + 1, offset, at, slope_axis);
    if (held) return lo;
    const column<S> hi = reduce<S>(d + 1, offset + strides_[d], at, slope_axis);
    if (d == slope_axis) return column<S>((hi - lo) * S(at[d].inverse_spacing));
    return column<S>(lo + at[d].weight * (hi - lo));
  }

  std::string describe_node(const std::vector<std::size_t>& index) const {
    std::string s;
    for (std::size_t d = 0; d < axes_.size(); ++d)
      s += (d ? ", " : "") + axes_[d].name() + " = " + storesep::detail::to_text(axes_[d].nodes()[index[d]]);
    return s;
  }

  std::string name_;
  std::vector<table_axis> axes_;
  std::vector<std::size_t> strides_;  ///< node stride per axis (last axis fastest)
  std::vector<double> values_;
};

}  // namespace storesep::aero
