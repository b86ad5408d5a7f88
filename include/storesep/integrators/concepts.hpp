#pragma once
/// @file
/// The integrator concept and what an integrator sees of the simulation.
///
/// An integrator advances one rigid-body state by one step. It sees the composed loads and
/// dynamics only through a *system* with three calls (built by the simulator from its policies,
/// see `simulator/system.hpp`; any type with these members works, e.g. in unit tests):
///
/// | expression                       | type               | meaning |
/// |----------------------------------|--------------------|---------|
/// | `sys.rate(t, x)`                 | `state_rate<S>`    | full derivative: loads, EOM, constraints |
/// | `sys.loads(t, x)`                | `body_wrench<S>`   | total wrench about the CG, body axes |
/// | `sys.rate_with_loads(t, x, w)`   | `state_rate<S>`    | EOM and constraints for a given wrench (the SIXDOF split freezes the loads) |
///
/// Integrators come in two categories, as odeint's steppers do (`I::stepper_category`):
///
/// 1. **Steppers** (`stepper_tag`, the default when `stepper_category` is absent): one attempt
///    of exactly dt; a time-step controller (stepping/concepts.hpp) judges it and proposes the
///    next dt.
///
///    | expression              | type              | meaning |
///    |-------------------------|-------------------|---------|
///    | `I::policy_kind`        | `integrator_tag`  | opt-in |
///    | `I::order`              | `int`             | design order of the global error |
///    | `I::has_error_estimate` | `bool`            | `step` fills `outcome.error` |
///    | `i.step(sys, x, t, dt)` | `step_outcome<S>` | one attempt from (t, x) with step dt |
///    | `i.reset()`             | `void`            | forget history (multistep, FSAL): called after events and discontinuities |
///
/// 2. **Self-controlled integrators** (`self_controlled_stepper_tag`: odeint's controlled and
///    dense-output steppers): they accept or reject their own attempts and propose the next
///    step, so the policy set has no step controller (`using step_controller = void;`).
///
///    | expression                  | type                         | meaning |
///    |-----------------------------|------------------------------|---------|
///    | `I::policy_kind`, `I::order`, `i.reset()` | as above       | |
///    | `i.initial_step()`          | `S`                          | first step tried [s] |
///    | `i.try_step(sys, x, t, dt)` | `controlled_step_outcome<S>` | one attempt of at most dt: accepted or not, and the next dt |
///    | `i.step_exact(sys, x, t, dt)` or `i.interpolate(t)` | `step_outcome<S>` / state | exactly dt without control, or dense output: the engine locates events with one of them |

#include <concepts>

#include "storesep/core/concepts.hpp"
#include "storesep/core/schema.hpp"
#include "storesep/core/state.hpp"
#include "storesep/dynamics/wrench.hpp"

namespace storesep {

/// The integrator categories (`I::stepper_category`).
struct stepper_tag {};
struct self_controlled_stepper_tag {};

/// Result of one step attempt of a stepper.
template <class Scalar>
struct step_outcome {
  rigid_body_state<Scalar> state;  ///< state at t + dt_taken
  Scalar dt_taken = Scalar(0);     ///< the step taken [s] (= dt)
  state_error<Scalar> error{};     ///< local error estimate, when has_error_estimate
};

/// Result of one attempt of a self-controlled integrator.
template <class Scalar>
struct controlled_step_outcome {
  rigid_body_state<Scalar> state;  ///< state at t + dt_taken (the start state when rejected)
  Scalar dt_taken = Scalar(0);     ///< the step taken [s], at most the dt offered
  bool accepted = true;            ///< the integrator's own verdict
  Scalar next_dt = Scalar(0);      ///< its next step [s]; 0: none, keep dt_taken
};

/// The settings of a self-controlled integrator (odeint's error checker and the first step);
/// schema: core/schema.hpp.
struct self_control_settings {
  struct tolerances {
    double absolute = 1e-6, relative = 1e-6;
    bool operator==(const tolerances&) const = default;
    template <class Archive>
    void serialize(Archive& a) {
      a.required("absolute", absolute, schema::dimension::dimensionless, schema::positive, "a tolerance > 0");
      a.required("relative", relative, schema::dimension::dimensionless, schema::positive, "a tolerance > 0");
    }
  };
  tolerances tolerance{};
  double initial_dt = 1e-4;  ///< first step tried [s]; the integrator shrinks it when its check fails
  bool operator==(const self_control_settings&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.optional_object("tolerance", tolerance, "{\"absolute\", \"relative\"}");
    a.optional("initial_dt", initial_dt, schema::dimension::time, schema::positive, "a step > 0 s");
  }
};

namespace detail {
/// A minimal system used only to check integrator signatures (an archetype).
template <class Scalar>
struct system_archetype {
  state_rate<Scalar> rate(const Scalar&, const rigid_body_state<Scalar>&) const { return {}; }
  body_wrench<Scalar> loads(const Scalar&, const rigid_body_state<Scalar>&) const { return {}; }
  state_rate<Scalar> rate_with_loads(const Scalar&, const rigid_body_state<Scalar>&,
                                     const body_wrench<Scalar>&) const {
    return {};
  }
};
}  // namespace detail

template <class I>
concept DeclaredIntegrator = DeclaresPolicyKind<I, integrator_tag>;

/// An integrator that controls its own step (category 2 above).
template <class I>
concept SelfControlled = requires { typename I::stepper_category; } &&
                         std::same_as<typename I::stepper_category, self_controlled_stepper_tag>;

template <class I>
concept StatesItsOrder = requires {
  { I::order } -> std::convertible_to<int>;
  { I::has_error_estimate } -> std::convertible_to<bool>;
};

template <class I, class Scalar>
concept StepsRigidBody = requires(I& i, detail::system_archetype<Scalar>& sys,
                                  const rigid_body_state<Scalar>& x, const Scalar& t) {
  { i.step(sys, x, t, t) } -> std::same_as<step_outcome<Scalar>>;
  i.reset();
};

template <class I, class Scalar>
concept ControlsItsSteps = requires(I& i, const I& ci, detail::system_archetype<Scalar>& sys,
                                    const rigid_body_state<Scalar>& x, const Scalar& t) {
  { ci.initial_step() } -> std::convertible_to<Scalar>;
  { i.try_step(sys, x, t, t) } -> std::same_as<controlled_step_outcome<Scalar>>;
  i.reset();
};

/// The engine can find a state inside a self-controlled step (event location).
template <class I, class Scalar>
concept LocatesWithinStep = requires(I& i, detail::system_archetype<Scalar>& sys,
                                     const rigid_body_state<Scalar>& x, const Scalar& t) {
  { i.step_exact(sys, x, t, t) } -> std::same_as<step_outcome<Scalar>>;
} || requires(const I& i, const Scalar& t) {
  { i.interpolate(t) } -> std::same_as<rigid_body_state<Scalar>>;
};

template <class I, class Scalar>
concept Integrator = DeclaredIntegrator<I> && StatesItsOrder<I> &&
                     (SelfControlled<I> ? ControlsItsSteps<I, Scalar> : StepsRigidBody<I, Scalar>);

template <class I, class Scalar>
concept ErrorEstimatingIntegrator = Integrator<I, Scalar> && I::has_error_estimate;

}  // namespace storesep
