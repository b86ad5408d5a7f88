#pragma once
/// @file
/// Report 000's fuzzy-logic control of the time step ("Fuzzy-Logic Control of optimum time
/// step size"): three inputs, two static and one dynamic, one output Δt; triangular membership
/// functions, linguistic rules, Mamdani min/max inference and a centre-of-area defuzzifier
/// (stepping/fuzzy/). Open loop: every attempt is accepted and the next step proposed.
///
/// Report 000's three relations, which the default rule base encodes:
///  - Δt inversely with the lift-to-weight ratio at carriage (the more the aerodynamics
///    matters against the weight, the smaller the step);
///  - Δt directly with the store's static stability in freestream (a stable store damps errors
///    in the angular states, an unstable one amplifies them);
///  - Δt inversely with Q(t), the weighted rate of change of the aerodynamic coefficients
///    (coefficient_rate.hpp), which the classic law Δt = K/Q (inverse_rate_law.hpp) uses alone.
/// "The roles performed by user-specified constants like K are encapsulated in the definitions
/// of fuzzy associative rules": here in the universes, the terms and the rules, all data in
/// `fuzzy_controller_settings`.
///
/// Inputs and their universes (decisions of this implementation; report 000 gives no numbers):
///  - lift_to_weight: x = (L/W) / lift_to_weight_scale on [0, 1], with
///      L/W = |F_aero · ẑ_B| / (m g) = |CN| q∞ S / (m g)
///    the aerodynamic normal force at carriage (from the carriage load breakdown of
///    `controller_start`, so any aero model works and the reference area is not needed) over
///    the weight (g from the flight condition). Terms low / medium / high.
///  - stability: x = −Cmα / stability_scale on [−1, 1], Cmα [1/rad] the pitching-moment slope
///    in freestream, given by the user as data (from tunnel data or a freestream computation:
///    an aero model in freestream is not always at hand); negative Cmα = stable. For an
///    axisymmetric store Cnβ = −Cmα, so one number stands for both planes. Default 0 (neutral:
///    the stability input then shifts nothing). Terms unstable / neutral / stable.
///  - coefficient_rate: x = log10(Q / rate_low) / log10(rate_high / rate_low) on [0, 1] (Q ≤
///    rate_low → 0). Q spans decades in one release (an interference increment decaying with
///    distance), so the universe is logarithmic: a linear one would resolve only the top decade.
///    Defaults 0.01 … 100 /s: below 0.01 /s a coefficient moves by less than 1e-4 in a largest
///    step; above 100 /s it moves by 1 in 10 ms. Terms slow / moderate / fast.
/// Output time_step: u on [0, 1], Δt = dt_min (dt_max/dt_min)^u, logarithmic for the same
/// reason: the step spans decades (report 000's study: 0.1 … 0.01 s; report 003: 1e-4 s), and
/// equal steps in u are equal ratios of Δt. Nine evenly spaced terms smallest … largest.
/// Note: a centre of area never reaches the universe ends (the end terms are shoulders with area
/// on one side only), so with the default terms Δt stays within [dt_min r^(1/24), dt_max
/// r^(−1/24)], r = dt_max/dt_min.
///
/// Default rule base (27 rules, all combinations): the consequent index (0 = smallest … 8 =
/// largest) is
///     (2 − i_LW) + i_stab + 2 (2 − i_Q),     i = 0, 1, 2 for low/unstable/slow … high/stable/fast,
/// so Δt falls monotonically with L/W and Q and rises with stability. Each static input moves
/// the output by a quarter of its universe, Q (which alone varies during a run) by half of it:
/// over Q's 4 decades Δt moves by about 1 decade (for the default r = 100), a log–log slope
/// s = −d log Δt / d log Q ≈ ½ log r / log(rate_high/rate_low) ≈ 1/4. Why about that: for a
/// p-th-order method driven by a coefficient of amplitude ΔC and time scale τ, the local error
/// goes like h^(p+1) ΔC/τ^p, and Q like ΔC/τ. Where the amplitude decays (an interference
/// increment fading away) the error goes like h^(p+1) Q, so with h ∝ Q^(−s) its spread over a
/// run is |1 − (p+1) s| times that of fixed steps: smaller for 0 < s < 2/(p+1) (0.4 for RK4),
/// zero at s = 1/(p+1). Where the time scale shrinks at fixed amplitude the error goes like
/// h^(p+1) Q^p and fixed steps are beaten for 0 < s < 2p/(p+1). The default s ≈ 1/4 is inside
/// both bands; the K/Q law's s = 1 is outside the first (it makes the error spread (p+1) − 1 = 4
/// times wider than fixed steps do there), one reason to prefer the rules to K.
/// A user who changes dt_min, dt_max or the rate universe should keep s below 2/(p+1).
///
/// Steps: the first one, before any Q is known, is `initial_dt` (default dt_min: the carriage
/// loads may change fastest). Every later one is the fuzzy output for Q over the attempt just
/// judged (computed from accepted states, see coefficient_rate.hpp for steps shortened by
/// events). Where no rule fires (`validate` rejects rule bases with a hole on a 41-point grid
/// per input, so only between grid points), where the attempt carries no loads, or where Q is
/// not finite (the engine then stops on the non-finite state anyway), the last proposal is kept.
///
/// Multistep integrators (adams_bashforth_moulton4) restart on every change of step, so with
/// this controller they take RK4 steps nearly throughout; use a one-step integrator with it.
///
/// The step sequence follows the `double` values (`value_of`): on dual numbers the steps carry
/// no derivatives (STYLE section 4).

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "storesep/core/error.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/stepping/coefficient_rate.hpp"
#include "storesep/stepping/concepts.hpp"
#include "storesep/stepping/fuzzy/inference.hpp"

namespace storesep::stepping {

/// The default input and output variables and rules (see the file comment).
namespace fuzzy_defaults {

inline fuzzy::linguistic_variable lift_to_weight() {
  return fuzzy::evenly_spaced_terms("lift_to_weight", 0.0, 1.0, {"low", "medium", "high"});
}
inline fuzzy::linguistic_variable stability() {
  return fuzzy::evenly_spaced_terms("stability", -1.0, 1.0, {"unstable", "neutral", "stable"});
}
inline fuzzy::linguistic_variable coefficient_rate() {
  return fuzzy::evenly_spaced_terms("coefficient_rate", 0.0, 1.0, {"slow", "moderate", "fast"});
}
/// The output terms, smallest step first.
inline const std::array<const char*, 9>& time_step_term_names() {
  static const std::array<const char*, 9> names{"smallest",     "very_small", "small",
                                                "medium_small", "medium",     "medium_large",
                                                "large",        "very_large", "largest"};
  return names;
}
inline fuzzy::linguistic_variable time_step() {
  const auto& n = time_step_term_names();
  return fuzzy::evenly_spaced_terms("time_step", 0.0, 1.0, {n.begin(), n.end()});
}

/// IF lift_to_weight is A AND stability is B AND coefficient_rate is C THEN time_step is
/// term[(2 − i_A) + i_B + 2 (2 − i_C)] (report 000's three monotone relations).
inline std::vector<fuzzy::fuzzy_rule> rules() {
  const std::array<const char*, 3> lw{"low", "medium", "high"};
  const std::array<const char*, 3> st{"unstable", "neutral", "stable"};
  const std::array<const char*, 3> q{"slow", "moderate", "fast"};
  const auto& dt = time_step_term_names();
  std::vector<fuzzy::fuzzy_rule> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        r.push_back({{lw[i], st[j], q[k]}, dt[(2 - i) + j + 2 * (2 - k)]});
  return r;
}

}  // namespace fuzzy_defaults

/// Everything the fuzzy controller is made of (SI); all of it data a user may change.
struct fuzzy_controller_settings {
  double dt_min = 1e-4;      ///< output universe lower end [s] (report 003's fixed step)
  double dt_max = 1e-2;      ///< output universe upper end [s] (report 000's finest studied step)
  double initial_dt = 1e-4;  ///< first step, before any Q is known [s]

  double cm_alpha = 0.0;                ///< freestream Cmα [1/rad], < 0 stable (user data)
  double stability_scale = 10.0;        ///< |Cmα| [1/rad] mapped to ±1: fully (un)stable
  double lift_to_weight_scale = 2.0;    ///< L/W mapped to 1: fully "high"
  double rate_low = 0.01;               ///< Q [1/s] mapped to 0: "slow" however much slower
  double rate_high = 100.0;             ///< Q [1/s] mapped to 1: "fast" however much faster
  coefficient_rate_weights weights{};   ///< Q's weights (Cm, Cn double)

  fuzzy::linguistic_variable lift_to_weight = fuzzy_defaults::lift_to_weight();
  fuzzy::linguistic_variable stability = fuzzy_defaults::stability();
  fuzzy::linguistic_variable coefficient_rate = fuzzy_defaults::coefficient_rate();
  fuzzy::linguistic_variable time_step = fuzzy_defaults::time_step();
  /// Antecedents in the order lift_to_weight, stability, coefficient_rate.
  std::vector<fuzzy::fuzzy_rule> rules = fuzzy_defaults::rules();
  bool operator==(const fuzzy_controller_settings&) const = default;

  /// Schema (core/schema.hpp): the bounds, scales and weights; the terms and rules are
  /// report 000's (`fuzzy_defaults`) and not in a case file. A reader's default `initial_dt`
  /// is the `dt_min` read.
  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension;
    a.optional("dt_min", dt_min, dimension::time, schema::positive, "a step > 0 s");
    a.optional("dt_max", dt_max, dimension::time, schema::positive, "a step > 0 s");
    if constexpr (Archive::reading) initial_dt = dt_min;
    a.optional("initial_dt", initial_dt, dimension::time, schema::positive, "a step > 0 s");
    a.optional("cm_alpha", cm_alpha, dimension::per_angle, schema::finite, "a finite freestream Cm_alpha");
    a.optional("stability_scale", stability_scale, dimension::per_angle, schema::positive, "a scale > 0");
    a.optional("lift_to_weight_scale", lift_to_weight_scale, dimension::dimensionless, schema::positive,
               "a scale > 0");
    a.optional("rate_low", rate_low, dimension::dimensionless, schema::positive, "a coefficient rate > 0 [1/s]");
    a.optional("rate_high", rate_high, dimension::dimensionless, schema::positive, "a coefficient rate > 0 [1/s]");
    a.optional_object("weights", weights, "an object with weights of CA, CY, CN, Cl, Cm, Cn");
  }

  /// @throws invalid_input naming the field: a bound, a scale, a weight, a term's triangle
  ///         (`field.coefficient_rate.terms[2].shape.a`), a rule (`field.rules[4].consequent`),
  ///         or `field.rules` for an empty rule base or one with a hole (no rule fires at some
  ///         point of a 41-per-input grid of the input universes).
  void validate(const std::string& field = "step_controller") const {
    require(std::isfinite(dt_min) && dt_min > 0.0, field + ".dt_min", dt_min, "a step > 0 s");
    require(std::isfinite(dt_max) && dt_max > dt_min, field + ".dt_max", dt_max,
            "dt_max > dt_min = " + detail::to_text(dt_min) + " s");
    require(std::isfinite(initial_dt) && initial_dt >= dt_min && initial_dt <= dt_max,
            field + ".initial_dt", initial_dt,
            "a first step in [dt_min, dt_max] = [" + detail::to_text(dt_min) + ", " +
                detail::to_text(dt_max) + "] s");
    require(std::isfinite(cm_alpha), field + ".cm_alpha", cm_alpha,
            "a finite freestream Cm_alpha [1/rad] (negative: stable)");
    require(std::isfinite(stability_scale) && stability_scale > 0.0, field + ".stability_scale",
            stability_scale, "a Cm_alpha scale > 0 [1/rad]");
    require(std::isfinite(lift_to_weight_scale) && lift_to_weight_scale > 0.0,
            field + ".lift_to_weight_scale", lift_to_weight_scale, "an L/W scale > 0");
    require(std::isfinite(rate_low) && rate_low > 0.0, field + ".rate_low", rate_low,
            "a coefficient rate > 0 [1/s] (the universe is logarithmic)");
    require(std::isfinite(rate_high) && rate_high > rate_low, field + ".rate_high", rate_high,
            "rate_high > rate_low = " + detail::to_text(rate_low) + " 1/s");
    weights.validate(field + ".weights");
    lift_to_weight.validate(field + ".lift_to_weight");
    stability.validate(field + ".stability");
    coefficient_rate.validate(field + ".coefficient_rate");
    time_step.validate(field + ".time_step");
    const std::vector<fuzzy::linguistic_variable> inputs{lift_to_weight, stability,
                                                         coefficient_rate};
    fuzzy::compile_rules(inputs, time_step, rules, field + ".rules");
    const fuzzy::mamdani_inference system(inputs, time_step, rules, field);
    if (const auto hole = system.uncovered_point())
      throw invalid_input(field + ".rules",
                          "no rule firing at lift_to_weight = " + detail::to_text((*hole)[0]) +
                              ", stability = " + detail::to_text((*hole)[1]) +
                              ", coefficient_rate = " + detail::to_text((*hole)[2]),
                          "a rule base that covers the input universes",
                          "add rules (or widen terms) so that some rule fires everywhere");
  }
};

/// The crisp inputs in physical units.
struct fuzzy_time_step_inputs {
  double lift_to_weight = 0.0;    ///< L/W at carriage [-]
  double cm_alpha = 0.0;          ///< freestream Cmα [1/rad]
  double coefficient_rate = 0.0;  ///< Q [1/s]
};

template <class Scalar>
class fuzzy_logic_controller {
 public:
  using policy_kind = time_step_controller_tag;
  using settings_type = fuzzy_controller_settings;
  static constexpr bool needs_loads = true;  ///< attempts carry the coefficients at their end

  /// @throws invalid_input for invalid settings (before any run).
  explicit fuzzy_logic_controller(const fuzzy_controller_settings& s = {})
      : settings_((s.validate("step_controller"), s)),
        system_({settings_.lift_to_weight, settings_.stability, settings_.coefficient_rate},
                settings_.time_step, settings_.rules, "step_controller"),
        rate_(settings_.weights),
        last_dt_(settings_.initial_dt) {}

  /// Evaluates the static inputs at carriage (L/W from the carriage loads; Cmα from the
  /// settings), starts Q(t) from the carriage coefficients; returns `initial_dt`.
  /// @throws invalid_input when the aero model's normal force at carriage is not finite.
  Scalar initial_step(const controller_start<Scalar>& start) {
    const double normal_force = std::abs(value_of(start.loads.aero.force_B.z()));
    require(std::isfinite(normal_force), "aero", normal_force,
            "a finite aerodynamic normal force at carriage (the fuzzy controller's L/W input)");
    const double weight = value_of(start.store.mass()) * value_of(start.flight.gravity);
    lift_to_weight_ = weight > 0.0 ? normal_force / weight
                                   : (normal_force > 0.0 ? std::numeric_limits<double>::infinity()
                                                         : 0.0);
    rate_.start(value_of(start.t), start.loads.coefficients);
    last_dt_ = settings_.initial_dt;
    return Scalar(last_dt_);
  }

  /// Accepts the attempt; the next step is the fuzzy output for Q over it.
  step_decision<Scalar> decide(const step_attempt<Scalar>& a) {
    if (a.loads_after) {
      const auto q = rate_.rate_to(value_of(a.t) + value_of(a.dt), a.loads_after->coefficients);
      if (q && std::isfinite(*q)) {
        if (const auto dt = step_for({lift_to_weight_, settings_.cm_alpha, *q})) last_dt_ = *dt;
      }
    }
    return {true, Scalar(last_dt_)};
  }

  /// Commits the attempt's coefficients when the accepted step ended where the attempt did.
  void on_step_accepted(const Scalar& t, const rigid_body_state<Scalar>&) {
    rate_.commit(value_of(t));
  }

  /// The inputs mapped onto their universes (file comment), in rule order.
  std::array<double, 3> normalised(const fuzzy_time_step_inputs& in) const {
    const double lw = in.lift_to_weight / settings_.lift_to_weight_scale;
    const double st = -in.cm_alpha / settings_.stability_scale;
    const double q = in.coefficient_rate > 0.0
                         ? std::log10(in.coefficient_rate / settings_.rate_low) /
                               std::log10(settings_.rate_high / settings_.rate_low)
                         : -std::numeric_limits<double>::infinity();
    return {settings_.lift_to_weight.clamp(lw), settings_.stability.clamp(st),
            settings_.coefficient_rate.clamp(q)};
  }

  /// The fuzzy step [s] for given inputs (nothing where no rule fires).
  std::optional<double> step_for(const fuzzy_time_step_inputs& in) const {
    const std::array<double, 3> x = normalised(in);
    const auto u = system_.evaluate(x);
    if (!u) return std::nullopt;
    const double t = (*u - settings_.time_step.lower) /
                     (settings_.time_step.upper - settings_.time_step.lower);
    return settings_.dt_min * std::pow(settings_.dt_max / settings_.dt_min, t);
  }

  template <class Archive>
  void serialize_state(Archive& ar) {
    rate_.serialize_state(ar);
    ar.value("fuzzy_logic_controller.lift_to_weight", lift_to_weight_);
    ar.value("fuzzy_logic_controller.last_dt", last_dt_);
  }

  const fuzzy_controller_settings& settings() const { return settings_; }
  const fuzzy::mamdani_inference& system() const { return system_; }
  /// L/W at carriage (after `initial_step`).
  double lift_to_weight() const { return lift_to_weight_; }
  /// The last Q [1/s] and proposal [s].
  double last_rate() const { return rate_.last_rate(); }
  double last_step() const { return last_dt_; }

 private:
  fuzzy_controller_settings settings_;
  fuzzy::mamdani_inference system_;
  coefficient_rate_tracker rate_;
  double lift_to_weight_ = 0.0;
  double last_dt_;
};

}  // namespace storesep::stepping
