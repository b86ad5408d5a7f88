#pragma once
/// @file
/// One independent variable of a rectilinear table: its name, its strictly increasing nodes and
/// what a lookup outside [first node, last node] does.
///
/// `locate(x)` finds the cell [x_i, x_{i+1}] that holds x and the weight
/// w = (x − x_i)/(x_{i+1} − x_i) ∈ [0, 1], so that linear interpolation reads
/// f(x) = f_i + w (f_{i+1} − f_i). The cell index is found on `value_of(x)` (control flow never
/// looks at derivatives); the weight is computed in the query's Scalar, so a dual number carries
/// ∂w/∂x = 1/(x_{i+1} − x_i) through the lookup. At an interior node the cell above is taken
/// (w = 0), so a slope there is the upper cell's.
///
/// Outside the range: `out_of_range::clamp` holds the edge (w = 0 or 1 as a constant, slope
/// zero); `out_of_range::error` throws `table_range_error`. A value beyond an edge by no more
/// than 1e-12 of the axis span is round-off, not a departure, and is held at the edge under
/// either policy (a run's end time computed as a sum of steps can overshoot by an ulp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "storesep/aero/tables/out_of_range.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/scalar.hpp"

namespace storesep::aero {

/// Where a value lies on an axis: the cell's lower node index and the weight of its upper node.
template <class Scalar>
struct axis_location {
  std::size_t cell = 0;          ///< i: the value lies in [x_i, x_{i+1}]
  Scalar weight = Scalar(0);     ///< w = (x − x_i)/(x_{i+1} − x_i), in [0, 1]
  /// 1/(x_{i+1} − x_i); exactly 0 where the value is held at an edge (then w is 0 or 1 as a
  /// constant), NaN for a NaN value.
  double inverse_spacing = 0.0;
};

class table_axis {
 public:
  /// @param name   the variable's name, used in error messages and by models that map axes to
  ///               physical variables (e.g. "dz", "theta", "mach", "t")
  /// @param nodes  strictly increasing, finite, at least two (axis units: SI, radians)
  /// @param policy what a lookup outside [nodes.front(), nodes.back()] does
  /// @param field  key path of the nodes in `invalid_input` messages; empty: "axis.<name>.nodes"
  /// @throws invalid_input naming the field when the nodes are too few, not finite or not
  ///         strictly increasing, or the name is empty.
  table_axis(std::string name, std::vector<double> nodes, out_of_range policy = out_of_range::error,
             std::string field = {})
      : name_(std::move(name)), nodes_(std::move(nodes)), policy_(policy) {
    require(!name_.empty(), field.empty() ? std::string("axis.name") : field, "\"\"",
            "a non-empty variable name");
    if (field.empty()) field = "axis." + name_ + ".nodes";
    require(nodes_.size() >= 2, field + ".size", nodes_.size(), "at least 2 nodes",
            "a variable with a single value is left out of the table");
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const std::string at = field + "[" + std::to_string(i) + "]";
      require(std::isfinite(nodes_[i]), at, nodes_[i], "a finite node");
      if (i > 0 && !(nodes_[i] > nodes_[i - 1]))
        require(false, at, nodes_[i], "a node > the previous one, " + storesep::detail::to_text(nodes_[i - 1]),
                "axis nodes must be strictly increasing");
    }
    tolerance_ = 1e-12 * (nodes_.back() - nodes_.front());
  }

  const std::string& name() const noexcept { return name_; }
  const std::vector<double>& nodes() const noexcept { return nodes_; }
  std::size_t size() const noexcept { return nodes_.size(); }
  out_of_range policy() const noexcept { return policy_; }
  double lower() const noexcept { return nodes_.front(); }
  double upper() const noexcept { return nodes_.back(); }

  /// The cell and weight of `x`.
  /// @param table name of the owning table, for the error message
  /// @throws table_range_error when x is outside the range and the policy is `error`.
  /// A NaN value gives a NaN weight (the engine then reports a non-finite state).
  template <class Scalar>
  axis_location<Scalar> locate(const Scalar& x, const std::string& table) const {
    const double xv = value_of(x);
    const std::size_t last_cell = nodes_.size() - 2;
    if (std::isnan(xv)) return {0, x, xv};
    if (xv < nodes_.front() || xv > nodes_.back()) {
      const bool roundoff = xv >= nodes_.front() - tolerance_ && xv <= nodes_.back() + tolerance_;
      if (!roundoff && policy_ == out_of_range::error)
        throw table_range_error(table, name_, xv, nodes_.front(), nodes_.back());
      if (xv < nodes_.front()) return {0, Scalar(0), 0.0};
      return {last_cell, Scalar(1), 0.0};
    }
    // First node > x, minus one: x_i <= x < x_{i+1}; the last node belongs to the last cell.
    const auto above = std::upper_bound(nodes_.begin(), nodes_.end(), xv);
    std::size_t i = static_cast<std::size_t>(above - nodes_.begin());
    i = i == 0 ? 0 : i - 1;
    if (i > last_cell) i = last_cell;
    const double inv_h = 1.0 / (nodes_[i + 1] - nodes_[i]);
    return {i, Scalar((x - Scalar(nodes_[i])) * inv_h), inv_h};
  }

 private:
  std::string name_;
  std::vector<double> nodes_;
  out_of_range policy_;
  double tolerance_ = 0.0;
};

}  // namespace storesep::aero
