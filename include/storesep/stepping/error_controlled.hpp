#pragma once
/// @file
/// Embedded-error step control with absolute and relative tolerances (Hairer, Nørsett & Wanner,
/// Solving ODE I, sec. II.4): with the local error estimate e of each tangent component,
///
///   err = max_i |e_i| / (atol_i + rtol · max(|x_i|, |x̃_i|)),
///
/// the step is accepted when err ≤ 1 and the next one is h · clamp(safety · err^(−1/(p+1)),
/// shrink_limit, grow_limit), with p the order of the error estimate; after a rejection it does
/// not grow. Absolute tolerances are per quantity, in SI: position [m], velocity [m/s],
/// attitude [rad] (|q| = 1 is its scale), body rate [rad/s].

#include <algorithm>
#include <cmath>

#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/stepping/concepts.hpp"

namespace storesep::stepping {

struct error_tolerances {
  double relative = 1e-6;
  double position = 1e-6;          ///< [m]
  double velocity = 1e-6;          ///< [m/s]
  double attitude = 1e-6;          ///< [rad]
  double angular_velocity = 1e-6;  ///< [rad/s]

  /// The same absolute tolerance for every quantity.
  static error_tolerances uniform(double absolute, double relative) {
    return {relative, absolute, absolute, absolute, absolute};
  }
  bool operator==(const error_tolerances&) const = default;

  /// Schema: {"relative", "position", "velocity", "attitude", "angular_velocity"}; a reader
  /// also takes {"relative", "absolute"} (one absolute tolerance, SI, for every quantity).
  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.required("relative", relative, dimension::dimensionless, schema::non_negative, "a relative tolerance >= 0");
    if constexpr (Archive::reading) {
      if (a.has("absolute")) {
        double absolute = 0.0;
        a.required("absolute", absolute, dimension::dimensionless, schema::positive,
                   "an absolute tolerance > 0 (SI units of each quantity)");
        position = velocity = attitude = angular_velocity = absolute;
        return;
      }
    }
    a.required("position", position, dimension::length, schema::positive, "a tolerance > 0");
    a.required("velocity", velocity, dimension::velocity, schema::positive, "a tolerance > 0");
    a.required("attitude", attitude, dimension::angle, schema::positive, "a tolerance > 0");
    a.required("angular_velocity", angular_velocity, dimension::angular_velocity, schema::positive,
               "a tolerance > 0");
  }
};

/// Everything the controller is made of (schema: core/schema.hpp).
struct error_controlled_settings {
  error_tolerances tolerance{};
  double initial_dt = 1e-4;  ///< first step tried [s]
  double safety = 0.9, shrink_limit = 0.2, grow_limit = 5.0;
  bool operator==(const error_controlled_settings&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.required_object("tolerance", tolerance,
                      "an object: {\"relative\", \"absolute\"} or {\"relative\", \"position\", "
                      "\"velocity\", \"attitude\", \"angular_velocity\"}");
    a.optional("initial_dt", initial_dt, dimension::time, schema::positive, "a step > 0 s");
    a.optional("safety", safety, dimension::dimensionless, [](double v) { return v > 0 && v <= 1; },
               "0 < safety <= 1");
    a.optional("shrink_limit", shrink_limit, dimension::dimensionless,
               [](double v) { return v > 0 && v < 1; }, "0 < shrink_limit < 1");
    a.optional("grow_limit", grow_limit, dimension::dimensionless,
               [](double v) { return std::isfinite(v) && v > 1; }, "grow_limit > 1");
  }
};

template <class Scalar>
class error_controlled {
 public:
  using policy_kind = time_step_controller_tag;
  using settings_type = error_controlled_settings;
  static constexpr bool requires_error_estimate = true;

  explicit error_controlled(const error_controlled_settings& s)
      : error_controlled(s.tolerance, s.initial_dt, s.safety, s.shrink_limit, s.grow_limit) {}

  /// @throws invalid_input for non-positive tolerances or step.
  explicit error_controlled(const error_tolerances& tol = {}, double initial_dt = 1e-4,
                            double safety = 0.9, double shrink_limit = 0.2, double grow_limit = 5.0)
      : tol_(tol), initial_dt_(initial_dt), safety_(safety), shrink_(shrink_limit),
        grow_(grow_limit) {
    require(tol.relative >= 0.0, "step_controller.tolerance.relative", tol.relative, ">= 0");
    for (auto [name, v] : {std::pair{"position", tol.position}, {"velocity", tol.velocity},
                           {"attitude", tol.attitude}, {"angular_velocity", tol.angular_velocity}})
      require(v > 0.0 && std::isfinite(v),
              std::string("step_controller.tolerance.") + name, v, "an absolute tolerance > 0");
    require(initial_dt > 0.0 && std::isfinite(initial_dt), "step_controller.initial_dt",
            initial_dt, "a step > 0 s");
    require(safety > 0.0 && safety <= 1.0, "step_controller.safety", safety, "0 < safety <= 1");
    require(shrink_limit > 0.0 && shrink_limit < 1.0, "step_controller.shrink_limit",
            shrink_limit, "0 < shrink_limit < 1");
    require(grow_limit > 1.0, "step_controller.grow_limit", grow_limit, "grow_limit > 1");
  }

  Scalar initial_step(const controller_start<Scalar>&) const { return Scalar(initial_dt_); }

  /// Scaled error norm of an attempt (1 = exactly at tolerance).
  double error_norm(const step_attempt<Scalar>& a) const {
    const state_error<Scalar>& e = *a.error;
    double err = 0.0;
    auto group = [&](const vec3<Scalar>& ei, const vec3<Scalar>& x0, const vec3<Scalar>& x1,
                     double atol) {
      for (int i = 0; i < 3; ++i) {
        const double scale = atol + tol_.relative * std::max(std::abs(value_of(x0(i))),
                                                             std::abs(value_of(x1(i))));
        err = std::max(err, std::abs(value_of(ei(i))) / scale);
      }
    };
    group(e.position, a.before.p_WB_W, a.after.p_WB_W, tol_.position);
    group(e.velocity, a.before.v_WB_W, a.after.v_WB_W, tol_.velocity);
    const vec3<Scalar> one = vec3<Scalar>::Ones();
    group(e.attitude, one, one, tol_.attitude);
    group(e.angular_velocity, a.before.w_WB_B, a.after.w_WB_B, tol_.angular_velocity);
    return err;
  }

  step_decision<Scalar> decide(const step_attempt<Scalar>& a) const {
    const double err = error_norm(a);
    const double p = std::max(1, a.error_order);
    double factor = err > 0.0 ? safety_ * std::pow(err, -1.0 / (p + 1.0)) : grow_;
    factor = std::clamp(factor, shrink_, grow_);
    const bool accept = err <= 1.0;
    if (!accept || a.previous_rejected) factor = std::min(factor, 1.0);
    return {accept, a.dt * Scalar(factor)};
  }

  const error_tolerances& tolerances() const { return tol_; }

 private:
  error_tolerances tol_;
  double initial_dt_, safety_, shrink_, grow_;
};

}  // namespace storesep::stepping
