#pragma once
/// @file
/// The classic open-loop time-step law of report 000 ("Fuzzy-Logic Control of optimum time step
/// size": "Δt(t) may be controlled in a classical sense using the simple open-loop transfer
/// function Δt = K/Q, K being an user-specified constant"), the baseline of the fuzzy controller:
///
///   Δt_next = clamp(K / Q, dt_min, dt_max),     Δt_next = dt_max where Q = 0,
///
/// with Q [1/s] the weighted rate of change of the aerodynamic coefficients over the step just
/// taken (coefficient_rate.hpp), so K is the weighted coefficient change allowed per step
/// (dimensionless). Open loop: every attempt is accepted.
///
/// The first step, before any Q is known, is `initial_dt` (default dt_min: the carriage loads
/// may change fastest). Where Q cannot be formed (no loads in the attempt) or is not finite
/// (the engine then stops on the non-finite state anyway) the last proposal is kept. Q is computed from accepted states only; see coefficient_rate.hpp for how a step
/// shortened by an event is handled.
///
/// The step sequence follows the `double` values of the coefficients (`value_of`): on dual
/// numbers the steps carry no derivatives (STYLE section 4: replay the `double` run's steps).

#include <algorithm>
#include <cmath>
#include <string>

#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/stepping/coefficient_rate.hpp"
#include "storesep/stepping/concepts.hpp"

namespace storesep::stepping {

/// Everything the K/Q law is made of (SI).
struct inverse_rate_settings {
  double gain = 0.01;        ///< K: weighted coefficient change per step [-]
  double dt_min = 1e-4;      ///< smallest step [s] (report 003's fixed step)
  double dt_max = 1e-2;      ///< largest step [s] (report 000's finest converged step)
  double initial_dt = 1e-4;  ///< first step, before any Q is known [s]
  coefficient_rate_weights weights{};
  bool operator==(const inverse_rate_settings&) const = default;

  /// Schema (core/schema.hpp); a reader's default `initial_dt` is the `dt_min` read.
  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.optional("gain", gain, dimension::dimensionless, schema::positive, "K > 0");
    a.optional("dt_min", dt_min, dimension::time, schema::positive, "a step > 0 s");
    a.optional("dt_max", dt_max, dimension::time, schema::positive, "a step > 0 s");
    if constexpr (Archive::reading) initial_dt = dt_min;
    a.optional("initial_dt", initial_dt, dimension::time, schema::positive, "a step > 0 s");
    a.optional_object("weights", weights, "an object with weights of CA, CY, CN, Cl, Cm, Cn");
  }

  /// @throws invalid_input naming the field (`field.gain`, `field.dt_min`, …).
  void validate(const std::string& field = "step_controller") const {
    require(std::isfinite(gain) && gain > 0.0, field + ".gain", gain,
            "K > 0 (a weighted coefficient change per step)");
    require(std::isfinite(dt_min) && dt_min > 0.0, field + ".dt_min", dt_min, "a step > 0 s");
    require(std::isfinite(dt_max) && dt_max > dt_min, field + ".dt_max", dt_max,
            "dt_max > dt_min = " + detail::to_text(dt_min) + " s");
    require(std::isfinite(initial_dt) && initial_dt >= dt_min && initial_dt <= dt_max,
            field + ".initial_dt", initial_dt,
            "a first step in [dt_min, dt_max] = [" + detail::to_text(dt_min) + ", " +
                detail::to_text(dt_max) + "] s");
    weights.validate(field + ".weights");
  }
};

template <class Scalar>
class inverse_rate_law {
 public:
  using policy_kind = time_step_controller_tag;
  using settings_type = inverse_rate_settings;
  static constexpr bool needs_loads = true;  ///< attempts carry the coefficients at their end

  /// @throws invalid_input for invalid settings (before any run).
  explicit inverse_rate_law(const inverse_rate_settings& s = {}) : settings_(s), rate_(s.weights) {
    settings_.validate("step_controller");
    last_dt_ = settings_.initial_dt;
  }

  /// Starts Q(t) from the coefficients at carriage; returns `initial_dt`.
  Scalar initial_step(const controller_start<Scalar>& start) {
    rate_.start(value_of(start.t), start.loads.coefficients);
    last_dt_ = settings_.initial_dt;
    return Scalar(last_dt_);
  }

  /// Accepts the attempt; the next step is K/Q from Q over it, clamped.
  step_decision<Scalar> decide(const step_attempt<Scalar>& a) {
    if (a.loads_after) {
      const auto q = rate_.rate_to(value_of(a.t) + value_of(a.dt), a.loads_after->coefficients);
      if (q && std::isfinite(*q)) last_dt_ = step_for_rate(*q);
    }
    return {true, Scalar(last_dt_)};
  }

  /// Commits the attempt's coefficients when the accepted step ended where the attempt did.
  void on_step_accepted(const Scalar& t, const rigid_body_state<Scalar>&) {
    rate_.commit(value_of(t));
  }

  /// Δt = clamp(K/Q, dt_min, dt_max); dt_max for Q = 0 [s].
  double step_for_rate(double q) const {
    if (!(q > 0.0)) return settings_.dt_max;
    return std::clamp(settings_.gain / q, settings_.dt_min, settings_.dt_max);
  }

  template <class Archive>
  void serialize_state(Archive& ar) {
    rate_.serialize_state(ar);
    ar.value("inverse_rate_law.last_dt", last_dt_);
  }

  const inverse_rate_settings& settings() const { return settings_; }
  /// The last Q [1/s] and proposal [s].
  double last_rate() const { return rate_.last_rate(); }
  double last_step() const { return last_dt_; }

 private:
  inverse_rate_settings settings_;
  coefficient_rate_tracker rate_;
  double last_dt_ = 0.0;
};

}  // namespace storesep::stepping
