#pragma once
/// @file
/// The time-step controller concept, shaped like odeint's ErrorChecker + StepAdjuster pair:
/// the engine owns the loop, takes one attempt with the integrator, and asks the controller
/// whether to accept it and which step to try next.
///
/// | expression                  | type               | meaning |
/// |-----------------------------|--------------------|---------|
/// | `C::policy_kind`            | `time_step_controller_tag` | opt-in |
/// | `c.initial_step(start)`     | `S`                | first step [s] from a `controller_start<S>` |
/// | `c.decide(attempt)`         | `step_decision<S>` | accept or reject a `step_attempt<S>`; next step [s] |
///
/// Optional traits (static constexpr bool, false when absent):
/// - `requires_error_estimate`: needs an integrator with `has_error_estimate`;
/// - `requires_self_adapting`: wraps an integrator that adapts its own step (odeint controlled);
/// - `needs_loads`: the attempt carries the load breakdown at its end state (costs one
///   evaluation per attempt; Q(t)-based controllers use the coefficients).

#include <concepts>

#include "storesep/core/concepts.hpp"
#include "storesep/core/state.hpp"
#include "storesep/dynamics/mass_properties.hpp"
#include "storesep/environment/flight_condition.hpp"
#include "storesep/loads/load_breakdown.hpp"

namespace storesep {

/// What a controller sees before the first step.
template <class Scalar>
struct controller_start {
  Scalar t;
  const rigid_body_state<Scalar>& state;
  const load_breakdown<Scalar>& loads;   ///< loads at carriage (t = t0)
  const mass_properties<Scalar>& store;
  const flight_condition<Scalar>& flight;
  Scalar reference_area = Scalar(1);      ///< the aero model's S [m²]
};

/// One step attempt, as the controller judges it.
template <class Scalar>
struct step_attempt {
  Scalar t;                                ///< start of the attempt [s]
  Scalar dt;                               ///< step attempted [s]
  const rigid_body_state<Scalar>& before;
  const rigid_body_state<Scalar>& after;
  const state_error<Scalar>* error = nullptr;  ///< local error estimate, or null
  int error_order = 0;                     ///< order of the error estimate (p of O(h^(p+1)))
  bool accepted_by_integrator = true;      ///< for self-adapting integrators
  Scalar suggested_dt = Scalar(0);         ///< ditto
  const load_breakdown<Scalar>* loads_after = nullptr;  ///< when the controller `needs_loads`
  bool previous_rejected = false;          ///< the last attempt was rejected
};

template <class Scalar>
struct step_decision {
  bool accept = true;
  Scalar next_dt = Scalar(0);
};

template <class C>
concept DeclaredTimeStepController = DeclaresPolicyKind<C, time_step_controller_tag>;

template <class C, class Scalar>
concept ProposesAndJudgesSteps =
    requires(C& c, const controller_start<Scalar>& s, const step_attempt<Scalar>& a) {
      { c.initial_step(s) } -> std::convertible_to<Scalar>;
      { c.decide(a) } -> std::same_as<step_decision<Scalar>>;
    };

template <class C, class Scalar>
concept TimeStepController = DeclaredTimeStepController<C> && ProposesAndJudgesSteps<C, Scalar>;

namespace detail {
template <class C>
constexpr bool controller_needs_loads() {
  if constexpr (requires { C::needs_loads; })
    return C::needs_loads;
  else
    return false;
}
template <class C>
constexpr bool controller_requires_error_estimate() {
  if constexpr (requires { C::requires_error_estimate; })
    return C::requires_error_estimate;
  else
    return false;
}
template <class C>
constexpr bool controller_requires_self_adapting() {
  if constexpr (requires { C::requires_self_adapting; })
    return C::requires_self_adapting;
  else
    return false;
}
}  // namespace detail

}  // namespace storesep
