#pragma once
/// @file
/// The policy set a simulator is composed from, and the checks that say in plain words what a
/// policy lacks.
///
/// A policy set is a struct of nested type names. Start from `default_policies<S>` and replace
/// what you need:
///
///   struct my_policies : storesep::default_policies<double> {
///     using integrator = storesep::integrators::lie_rk4<double>;
///     using step_controller = storesep::stepping::angular_rate_limit<double>;
///   };
///   using my_simulator = storesep::simulator<my_policies>;
///
/// An integrator that controls its own step (odeint's controlled and dense-output steppers,
/// `integrators/concepts.hpp`) takes no step controller: `using step_controller = void;`.

#include <type_traits>

#include "storesep/aero/concepts.hpp"
#include "storesep/aero/no_aero.hpp"
#include "storesep/constraints/concepts.hpp"
#include "storesep/constraints/free_flight.hpp"
#include "storesep/ejectors/concepts.hpp"
#include "storesep/ejectors/no_ejector.hpp"
#include "storesep/integrators/concepts.hpp"
#include "storesep/integrators/explicit_runge_kutta.hpp"
#include "storesep/loads/concepts.hpp"
#include "storesep/loads/user_loads.hpp"
#include "storesep/stepping/concepts.hpp"
#include "storesep/stepping/fixed_step.hpp"

namespace storesep {

template <class Scalar>
struct default_policies {
  using scalar_type = Scalar;
  using integrator = integrators::classic_rk4<Scalar>;
  using step_controller = stepping::fixed_step<Scalar>;
  using aero_model = aero::no_aero<Scalar>;
  using ejector = ejectors::no_ejector<Scalar>;
  using constraint = constraints::free_flight<Scalar>;
  using user_loads = loads::no_user_loads<Scalar>;
};

namespace detail {

template <class I>
constexpr bool integrator_has_error_estimate() {
  if constexpr (requires { I::has_error_estimate; })
    return I::has_error_estimate;
  else
    return false;
}

/// The controller the simulator holds when the integrator controls its own step (the policy
/// set says `using step_controller = void;`): nothing, no hooks.
struct no_step_controller {};

template <class I, class C>
using held_step_controller = std::conditional_t<std::is_void_v<C>, no_step_controller, C>;

/// One sentence per self-controlled integrator requirement.
template <class I, class S>
constexpr bool check_self_controlled() {
  if constexpr (SelfControlled<I>) {
  static_assert(ControlsItsSteps<I, S>,
                "policies::integrator is self-controlled (`stepper_category = self_controlled_stepper_tag`) and needs `S initial_step() const`, `controlled_step_outcome<S> try_step(System&, const rigid_body_state<S>&, S t, S dt)` and `void reset()`.");
  static_assert(LocatesWithinStep<I, S>,
                "policies::integrator is self-controlled and needs `step_outcome<S> step_exact(System&, x, t, dt)` or `rigid_body_state<S> interpolate(S t) const`: the engine locates events with one of them.");
  }
  return true;
}

/// One static_assert per piece, each a sentence (STYLE section 2, "mandates").
template <class P>
struct policy_mandates {
  using S = typename P::scalar_type;
  using I = typename P::integrator;
  using C = typename P::step_controller;
  using A = typename P::aero_model;
  using E = typename P::ejector;
  using K = typename P::constraint;
  using U = typename P::user_loads;

  static_assert(Scalar<S>, "policies::scalar_type must be a floating-point type or an Eigen AutoDiff scalar.");

  static_assert(DeclaredIntegrator<I>,
                "policies::integrator is not declared as an integrator: add `using policy_kind = storesep::integrator_tag;`.");
  static_assert(StatesItsOrder<I>,
                "policies::integrator must state `static constexpr int order` and `static constexpr bool has_error_estimate`.");
  static_assert(SelfControlled<I> || StepsRigidBody<I, S>,
                "policies::integrator needs `step_outcome<S> step(System&, const rigid_body_state<S>&, S t, S dt)` and `void reset()`.");
  static_assert(check_self_controlled<I, S>());

  static_assert(!SelfControlled<I> || std::is_void_v<C>,
                "policies::integrator controls its own step (odeint controlled or dense output): it takes no step controller, so write `using step_controller = void;`.");
  static_assert(SelfControlled<I> || !std::is_void_v<C>,
                "policies::step_controller is void, but policies::integrator does not control its own step: choose a controller (stepping::fixed_step, error_controlled, angular_rate_limit, ...).");
  static_assert(std::is_void_v<C> || DeclaredTimeStepController<held_step_controller<I, C>>,
                "policies::step_controller is not declared as a time-step controller: add `using policy_kind = storesep::time_step_controller_tag;`.");
  static_assert(std::is_void_v<C> || ProposesAndJudgesSteps<held_step_controller<I, C>, S>,
                "policies::step_controller needs `S initial_step(const controller_start<S>&)` and `step_decision<S> decide(const step_attempt<S>&)`.");
  static_assert(std::is_void_v<C> || !controller_requires_error_estimate<held_step_controller<I, C>>() ||
                    integrator_has_error_estimate<I>(),
                "policies::step_controller controls the embedded error, but policies::integrator has no error estimate: use dormand_prince54, lie_dormand_prince54 or an odeint error stepper.");

  static_assert(DeclaredAeroModel<A>,
                "policies::aero_model is not declared as an aero model: add `using policy_kind = storesep::aero_model_tag;`.");
  static_assert(ReturnsAeroCoefficients<A, S>,
                "policies::aero_model needs `aero_coefficients<S> coefficients(const load_query<S>&) const`.");
  static_assert(HasReferenceGeometry<A, S>,
                "policies::aero_model needs `reference_geometry<S> reference() const` (the S and L of its coefficients).");

  static_assert(DeclaredEjector<E>,
                "policies::ejector is not declared as an ejector: add `using policy_kind = storesep::ejector_tag;`.");
  static_assert(ReturnsEjectorWrench<E, S>,
                "policies::ejector needs `body_wrench<S> wrench(const load_query<S>&) const`.");

  static_assert(Constraint<K, S>,
                "policies::constraint needs `using policy_kind = storesep::constraint_tag;` and `void apply(S t, const rigid_body_state<S>&, state_rate<S>&) const`.");
  static_assert(LoadSource<U, S>,
                "policies::user_loads needs `using policy_kind = storesep::load_source_tag;` and `body_wrench<S> wrench(const load_query<S>&) const`.");
  static constexpr bool ok = true;
};

}  // namespace detail
}  // namespace storesep
