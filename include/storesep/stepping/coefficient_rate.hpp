#pragma once
/// @file
/// Q(t), the weighted average rate of change of the aerodynamic coefficients (report 000,
/// "Fuzzy-Logic Control of optimum time step size": "the average (weighted — with higher values
/// to Cm and Cn) rate of change of coefficients at a certain time-step as Q(t)"), shared by the
/// fuzzy controller and the Δt = K/Q law:
///
///   Q = Σᵢ wᵢ |Cᵢ(t₁) − Cᵢ(t₀)| / (t₁ − t₀)  /  Σᵢ wᵢ      [1/s],   i ∈ (CA, CY, CN, Cl, Cm, Cn),
///
/// a backward difference between the last *accepted* state (t₀) and the end of the attempt being
/// judged (t₁). Default weights (1, 1, 1, 1, 2, 2): report 000 asks for higher weights on Cm and
/// Cn, and names no values; the moments drive the attitude, whose errors are the ones the report
/// fears amplify, so they count double.
///
/// How the engine's loop is followed (simulator.hpp): `decide` sees an attempt before an event
/// may shorten it, and `on_step_accepted(t, x)` sees the step that was kept. The tracker
/// therefore computes Q against the committed point and holds the attempt's end as *pending*;
/// `commit(t)` makes it the new committed point only when the accepted step ends where the
/// attempt ended. When an event shortened the step the pending coefficients (beyond the event)
/// are dropped and the committed point stays where it was, so the next Q is a backward
/// difference over a longer span, still between two accepted states (and it straddles the
/// event: a jump in the coefficients there shows as a high Q, a short next step). Steps the
/// controller never judged (prescribed motion) leave the committed point in place likewise.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "storesep/loads/aero_coefficients.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/core/scalar.hpp"

namespace storesep::stepping {

/// The weights wᵢ of the six coefficients in Q(t) (dimensionless, ≥ 0, not all zero).
struct coefficient_rate_weights {
  double axial = 1.0;     ///< CA
  double side = 1.0;      ///< CY
  double normal = 1.0;    ///< CN
  double rolling = 1.0;   ///< Cl
  double pitching = 2.0;  ///< Cm (report 000: higher)
  double yawing = 2.0;    ///< Cn (report 000: higher)
  bool operator==(const coefficient_rate_weights&) const = default;

  /// Schema (core/schema.hpp): `"weights": {"CA": 1, "CY": 1, "CN": 1, "Cl": 1, "Cm": 2, "Cn": 2}`.
  template <class Archive>
  void serialize(Archive& a) {
    for (auto [key, w] : {std::pair{"CA", &axial}, {"CY", &side}, {"CN", &normal}, {"Cl", &rolling},
                          {"Cm", &pitching}, {"Cn", &yawing}})
      a.optional(key, *w, schema::dimension::dimensionless, schema::non_negative, "a weight >= 0");
  }

  /// In the order CA, CY, CN, Cl, Cm, Cn (as `aero_coefficients::as_vector`).
  Eigen::Matrix<double, 6, 1> as_vector() const {
    Eigen::Matrix<double, 6, 1> w;
    w << axial, side, normal, rolling, pitching, yawing;
    return w;
  }

  /// @throws invalid_input naming the weight (e.g. "step_controller.weights.pitching").
  void validate(const std::string& field) const {
    const std::array<std::pair<const char*, double>, 6> named{{{"axial", axial},
                                                               {"side", side},
                                                               {"normal", normal},
                                                               {"rolling", rolling},
                                                               {"pitching", pitching},
                                                               {"yawing", yawing}}};
    double sum = 0.0;
    for (const auto& [name, w] : named) {
      require(std::isfinite(w) && w >= 0.0, field + "." + name, w, "a weight >= 0");
      sum += w;
    }
    require(sum > 0.0, field, "all weights zero", "at least one weight > 0");
  }
};

/// Q between two coefficient sets a time `dt` apart [1/s] (formula in the file comment).
/// @pre dt > 0, weights valid.
template <class Scalar>
double weighted_coefficient_rate(const aero_coefficients<Scalar>& from,
                                 const aero_coefficients<Scalar>& to, double dt,
                                 const coefficient_rate_weights& weights) {
  const Eigen::Matrix<double, 6, 1> w = weights.as_vector();
  const Eigen::Matrix<Scalar, 6, 1> d = to.as_vector() - from.as_vector();
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) sum += w(i) * std::abs(value_of(d(i)));
  return sum / (dt * w.sum());
}

/// Q(t) along the accepted trajectory: the committed point (t₀, C(t₀)), the pending attempt end,
/// and the last Q computed. Mutable state of the controllers that own it (restart files:
/// `serialize_state`).
class coefficient_rate_tracker {
 public:
  explicit coefficient_rate_tracker(coefficient_rate_weights weights = {}) : weights_(weights) {}

  /// The first committed point: the coefficients at carriage (`controller_start::loads`).
  template <class Scalar>
  void start(double t, const aero_coefficients<Scalar>& c) {
    t_committed_ = t;
    c_committed_ = to_values(c);
    started_ = true;
    pending_ = false;
  }

  /// Q from the committed point to an attempt that ends at `t_end` with coefficients `c`;
  /// remembers (t_end, c) as pending. Nothing when there is no committed point yet, or the
  /// attempt does not end after it.
  template <class Scalar>
  std::optional<double> rate_to(double t_end, const aero_coefficients<Scalar>& c) {
    t_pending_ = t_end;
    c_pending_ = to_values(c);
    pending_ = true;
    if (!started_ || !(t_end > t_committed_)) return std::nullopt;
    const Eigen::Matrix<double, 6, 1> w = weights_.as_vector();
    const double sum = w.dot((c_pending_ - c_committed_).cwiseAbs());
    last_rate_ = sum / ((t_end - t_committed_) * w.sum());
    return last_rate_;
  }

  /// After an accepted step that ends at t: the pending attempt becomes the committed point if
  /// the step ended where the attempt did (to 1e-9 of its span); otherwise (an event shortened
  /// it) the committed point stays. Either way nothing stays pending.
  void commit(double t) {
    if (pending_) {
      const double span = std::abs(t_pending_ - (started_ ? t_committed_ : t));
      if (std::abs(t - t_pending_) <= 1e-9 * std::max(span, 1e-300)) {
        t_committed_ = t;
        c_committed_ = c_pending_;
        started_ = true;
      }
    }
    pending_ = false;
  }

  /// The last Q computed [1/s] (0 before the first).
  double last_rate() const { return last_rate_; }
  bool started() const { return started_; }
  const coefficient_rate_weights& weights() const { return weights_; }

  /// Restart files: the committed point and the last Q (nothing is pending between steps).
  template <class Archive>
  void serialize_state(Archive& ar) {
    ar.value("coefficient_rate.started", started_);
    ar.value("coefficient_rate.t", t_committed_);
    ar.vector("coefficient_rate.coefficients", c_committed_);
    ar.value("coefficient_rate.last_rate", last_rate_);
    if (ar.reading()) pending_ = false;
  }

 private:
  template <class Scalar>
  static Eigen::Matrix<double, 6, 1> to_values(const aero_coefficients<Scalar>& c) {
    const Eigen::Matrix<Scalar, 6, 1> v = c.as_vector();
    Eigen::Matrix<double, 6, 1> d;
    for (int i = 0; i < 6; ++i) d(i) = value_of(v(i));
    return d;
  }

  coefficient_rate_weights weights_;
  bool started_ = false, pending_ = false;
  double t_committed_ = 0.0, t_pending_ = 0.0, last_rate_ = 0.0;
  Eigen::Matrix<double, 6, 1> c_committed_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> c_pending_ = Eigen::Matrix<double, 6, 1>::Zero();
};

}  // namespace storesep::stepping
