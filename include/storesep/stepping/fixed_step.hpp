#pragma once
/// @file
/// Fixed Δt (report 003: 1e-4 s; report 000's study: 0.1, 0.05, 0.025, 0.01 s).

#include <cmath>

#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/stepping/concepts.hpp"

namespace storesep::stepping {

/// Its settings (schema: core/schema.hpp).
struct fixed_step_settings {
  double dt = 1e-4;  ///< [s]
  bool operator==(const fixed_step_settings&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.required("dt", dt, schema::dimension::time, schema::positive, "a step > 0 s");
  }
};

template <class Scalar>
class fixed_step {
 public:
  using policy_kind = time_step_controller_tag;
  using settings_type = fixed_step_settings;
  explicit fixed_step(const fixed_step_settings& s) : fixed_step(s.dt) {}
  /// @throws invalid_input unless dt is finite and > 0.
  explicit fixed_step(double dt = 1e-4) : dt_(dt) {
    require(std::isfinite(dt) && dt > 0.0, "step_controller.dt", dt, "a step > 0 s");
  }
  Scalar initial_step(const controller_start<Scalar>&) const { return Scalar(dt_); }
  step_decision<Scalar> decide(const step_attempt<Scalar>&) const { return {true, Scalar(dt_)}; }
  double dt() const { return dt_; }

 private:
  double dt_;
};

}  // namespace storesep::stepping
