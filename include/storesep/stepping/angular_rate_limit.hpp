#pragma once
/// @file
/// Report 003's rule of thumb (appendix B.3): keep |ω| Δt ≤ 0.05 rad "to avoid the dissipative
/// effects of the Runge–Kutta algorithm". The next step is min(dt_max, ratio / |ω|) with ω the
/// body rate at the end of the accepted step; every attempt is accepted.

#include <algorithm>
#include <cmath>

#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/stepping/concepts.hpp"

namespace storesep::stepping {

/// Its settings (schema: core/schema.hpp; a plain `ratio` in a case file is in degrees).
struct angular_rate_limit_settings {
  double ratio = 0.05;   ///< maximum rotation per step [rad] (report 003: 0.05)
  double dt_max = 1e-3;  ///< step when the store hardly rotates [s]
  bool operator==(const angular_rate_limit_settings&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.optional("ratio", ratio, schema::dimension::angle, schema::positive, "a rotation per step > 0");
    a.optional("dt_max", dt_max, schema::dimension::time, schema::positive, "a step > 0 s");
  }
};

template <class Scalar>
class angular_rate_limit {
 public:
  using policy_kind = time_step_controller_tag;
  using settings_type = angular_rate_limit_settings;
  explicit angular_rate_limit(const angular_rate_limit_settings& s) : angular_rate_limit(s.ratio, s.dt_max) {}

  /// @param ratio   maximum rotation per step [rad] (report 003: 0.05)
  /// @param dt_max  step when the store hardly rotates [s]
  /// @throws invalid_input for non-positive parameters.
  explicit angular_rate_limit(double ratio = 0.05, double dt_max = 1e-3)
      : ratio_(ratio), dt_max_(dt_max) {
    require(ratio > 0.0 && std::isfinite(ratio), "step_controller.ratio", ratio,
            "a rotation per step > 0 rad");
    require(dt_max > 0.0 && std::isfinite(dt_max), "step_controller.dt_max", dt_max,
            "a step > 0 s");
  }

  Scalar initial_step(const controller_start<Scalar>& s) const { return Scalar(next(s.state)); }
  step_decision<Scalar> decide(const step_attempt<Scalar>& a) const {
    return {true, Scalar(next(a.after))};
  }

  double ratio() const { return ratio_; }

 private:
  double next(const rigid_body_state<Scalar>& x) const {
    const double w = std::sqrt(value_of(x.w_WB_B.squaredNorm()));
    return w > 0.0 ? std::min(dt_max_, ratio_ / w) : dt_max_;
  }
  double ratio_, dt_max_;
};

}  // namespace storesep::stepping
