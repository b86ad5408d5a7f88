#pragma once
/// @file
/// The time-step controller concept, shaped like odeint's ErrorChecker + StepAdjuster pair:
/// the engine owns the loop, takes one attempt with the integrator, and asks the controller
/// whether to accept it and which step to try next. Integrators that control their own step
/// (`self_controlled_stepper_tag`, integrators/concepts.hpp: odeint's controlled and
/// dense-output steppers) take no controller at all (`using step_controller = void;`).
///
/// | expression                  | type               | meaning |
/// |-----------------------------|--------------------|---------|
/// | `C::policy_kind`            | `time_step_controller_tag` | opt-in |
/// | `c.initial_step(start)`     | `S`                | first step [s] from a `controller_start<S>` |
/// | `c.decide(attempt)`         | `step_decision<S>` | accept or reject a `step_attempt<S>`; next step [s] |
///
/// Optional traits (static constexpr bool, false when absent):
/// - `requires_error_estimate`: needs an integrator with `has_error_estimate`;
/// - `needs_loads`: the attempt carries the load breakdown at its end state (costs one
///   evaluation per attempt; Q(t)-based controllers use the coefficients).
/// A trait that is not a `static constexpr bool`, or a near miss of a trait's name
/// (`need_loads`, `requires_loads`, ...), does not compile (`detail::check_controller_traits`).

#include <concepts>
#include <type_traits>

#include "storesep/core/concepts.hpp"
#include "storesep/core/policy_hooks.hpp"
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

namespace controller_probes {
STORESEP_MEMBER_PROBE(needs_loads)
STORESEP_MEMBER_PROBE(requires_error_estimate)
STORESEP_MEMBER_PROBE(requires_self_adapting)
// Near misses: a controller that has one meant a trait and would silently go without it (a
// Q(t) controller without `needs_loads` gets a null `loads_after`).
STORESEP_MEMBER_PROBE(need_loads)
STORESEP_MEMBER_PROBE(needs_load)
STORESEP_MEMBER_PROBE(requires_loads)
STORESEP_MEMBER_PROBE(require_loads)
STORESEP_MEMBER_PROBE(wants_loads)
STORESEP_MEMBER_PROBE(uses_loads)
STORESEP_MEMBER_PROBE(needs_loads_after)
STORESEP_MEMBER_PROBE(require_error_estimate)
STORESEP_MEMBER_PROBE(requires_error_estimates)
STORESEP_MEMBER_PROBE(needs_error_estimate)
STORESEP_MEMBER_PROBE(require_self_adapting)
STORESEP_MEMBER_PROBE(requires_self_adaptive)
STORESEP_MEMBER_PROBE(requires_adaptive)
}  // namespace controller_probes

/// A controller's traits are spelt as the table above says and are `static constexpr bool`.
template <class C>
constexpr bool check_controller_traits() {
  namespace p = controller_probes;
  static_assert(!hooks::detail::names_any<C, p::names_need_loads, p::names_needs_load,
                                          p::names_requires_loads, p::names_require_loads,
                                          p::names_wants_loads, p::names_uses_loads,
                                          p::names_needs_loads_after>(),
                "a time-step controller has `need_loads`, `needs_load`, `requires_loads` or a "
                "similar name, which the engine never reads: the trait is spelt `static constexpr "
                "bool needs_loads = true;` (the attempts then carry `loads_after`).");
  static_assert(!hooks::detail::names_any<C, p::names_require_error_estimate,
                                          p::names_requires_error_estimates,
                                          p::names_needs_error_estimate>(),
                "a time-step controller has `require_error_estimate`, `requires_error_estimates` "
                "or `needs_error_estimate`, which the engine never reads: the trait is spelt "
                "`static constexpr bool requires_error_estimate = true;`.");
  static_assert(!hooks::detail::names_any<C, p::names_requires_self_adapting,
                                          p::names_require_self_adapting,
                                          p::names_requires_self_adaptive,
                                          p::names_requires_adaptive>(),
                "a time-step controller has `requires_self_adapting` or a similar name: no "
                "controller wraps a self-controlled integrator any more (odeint's controlled and "
                "dense-output steppers control their own step and take `using step_controller = "
                "void;`), so the engine never reads it.");
  return true;
}

/// The trait `C::name` when C has a member of that name, which must be a `static constexpr bool`.
#define STORESEP_CONTROLLER_TRAIT(name)                                                        \
  template <class C>                                                                           \
  constexpr bool controller_##name() {                                                         \
    check_controller_traits<C>();                                                              \
    if constexpr (requires { C::name; }) {                                                     \
      static_assert(std::is_same_v<decltype(C::name), const bool> &&                           \
                        requires { typename std::bool_constant<C::name>; },                    \
                    "a time-step controller's `" #name "` must be `static constexpr bool " #name \
                    " = ...;`.");                                                              \
      return C::name;                                                                          \
    } else {                                                                                   \
      static_assert(!hooks::names<C, controller_probes::names_##name>(),                       \
                    "a time-step controller's `" #name "` must be `static constexpr bool " #name \
                    " = ...;`.");                                                              \
      return false;                                                                            \
    }                                                                                          \
  }
STORESEP_CONTROLLER_TRAIT(needs_loads)
STORESEP_CONTROLLER_TRAIT(requires_error_estimate)
#undef STORESEP_CONTROLLER_TRAIT

}  // namespace detail

}  // namespace storesep
