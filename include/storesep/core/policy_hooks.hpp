#pragma once
/// @file
/// Optional hooks a policy may provide; each is called only when the policy has it, so a simple
/// policy stays simple and costs nothing. The simulator calls them at fixed points of the run:
///
/// | hook                                   | when |
/// |----------------------------------------|------|
/// | `initialise(ctx)`                      | once, before the first step (`ctx` is a `run_context<S>`) |
/// | `adjust_initial_state(x)`              | once, after `initialise`: e.g. an initial ejection velocity |
/// | `validity_warnings(ctx) const`         | once, after `initialise`: `std::vector<std::string>`, returned in `run_result::warnings` |
/// | `on_step_accepted(t, x)`               | after every accepted step: commit internal history |
/// | `event_count()`, `event_name(i)`, `event_function(i, t, x)` | event functions g_i(t, x); an event happens where g_i goes from > 0 to ≤ 0 |
/// | `on_event(i, t, x)`                    | at a located event; may change the policy's mode and the state |
/// | `serialize_state(archive)`             | restart files: read or write the mutable state only |
/// | `constrain_rate(t, x, rate)`           | ejectors only: mask the state rate after the constraint (an imposed stroke) |
/// | `prescribed_state(t, x)`               | ejectors only: `std::optional` state at time t that replaces integration (report 003 E.2) |
///
/// And one optional trait: `static constexpr bool reads_airflow = false;` on a load policy
/// (aero model, ejector, user loads) that never reads `load_query::airflow`; when no policy
/// reads it, derivative calls skip computing it (`reads_airflow(p)`, true when absent). A policy
/// that holds another (a decorator, an erased holder) states it as `bool reads_airflow() const`.
///
/// Hooks cannot fail silently: a policy with a member of a hook's name that the engine cannot
/// call as the table says (wrong parameters, a missing `const`, a `double` where the engine
/// passes `const S&` with S a dual number), with a near-miss of a hook's or trait's name
/// (`on_step_accept`, `initialize`, `read_airflow`), with only half of the event interface, or
/// with a trait that is not a `static constexpr bool`, does not compile: a `static_assert`
/// says which hook and what the engine calls; the compiler's "required from" line names the
/// policy type.

#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "storesep/core/state.hpp"

namespace storesep::hooks {

namespace detail {

/// `names_<member>::value<P>()`: true when class P has a member (function, template, data,
/// type) of that name, callable or not. Found by ambiguity: P and a probe that has the member
/// are both bases of one class, and naming the member there is ambiguous exactly when P has it.
#define STORESEP_MEMBER_PROBE(member)                                                    \
  struct names_##member {                                                                \
    struct probe {                                                                       \
      int member;                                                                        \
    };                                                                                   \
    template <class C>                                                                   \
    struct both : C, probe {};                                                           \
    template <class P>                                                                   \
    static constexpr bool value() {                                                      \
      using C = std::remove_cvref_t<P>;                                                  \
      if constexpr (!std::is_class_v<C>)                                                 \
        return false;                                                                    \
      else if constexpr (std::is_final_v<C>)                                             \
        return requires { &C::member; };                                                 \
      else                                                                               \
        return !requires { &both<C>::member; };                                          \
    }                                                                                    \
  };

// The hooks and traits.
STORESEP_MEMBER_PROBE(initialise)
STORESEP_MEMBER_PROBE(adjust_initial_state)
STORESEP_MEMBER_PROBE(validity_warnings)
STORESEP_MEMBER_PROBE(on_step_accepted)
STORESEP_MEMBER_PROBE(event_count)
STORESEP_MEMBER_PROBE(event_name)
STORESEP_MEMBER_PROBE(event_function)
STORESEP_MEMBER_PROBE(on_event)
STORESEP_MEMBER_PROBE(serialize_state)
STORESEP_MEMBER_PROBE(constrain_rate)
STORESEP_MEMBER_PROBE(prescribed_state)
STORESEP_MEMBER_PROBE(reads_airflow)
// Near misses of their names: a policy that has one meant the hook and would never be called.
STORESEP_MEMBER_PROBE(initialize)
STORESEP_MEMBER_PROBE(on_initialise)
STORESEP_MEMBER_PROBE(on_initialize)
STORESEP_MEMBER_PROBE(adjust_initial_conditions)
STORESEP_MEMBER_PROBE(adjust_initial)
STORESEP_MEMBER_PROBE(validity_warning)
STORESEP_MEMBER_PROBE(on_step_accept)
STORESEP_MEMBER_PROBE(on_accept_step)
STORESEP_MEMBER_PROBE(on_accepted_step)
STORESEP_MEMBER_PROBE(on_step_accepted_)
STORESEP_MEMBER_PROBE(step_accepted)
STORESEP_MEMBER_PROBE(events_count)
STORESEP_MEMBER_PROBE(num_events)
STORESEP_MEMBER_PROBE(number_of_events)
STORESEP_MEMBER_PROBE(event_names)
STORESEP_MEMBER_PROBE(event_functions)
STORESEP_MEMBER_PROBE(event_func)
STORESEP_MEMBER_PROBE(on_events)
STORESEP_MEMBER_PROBE(handle_event)
STORESEP_MEMBER_PROBE(serialise_state)
STORESEP_MEMBER_PROBE(serialize_states)
STORESEP_MEMBER_PROBE(constrain_rates)
STORESEP_MEMBER_PROBE(prescribe_state)
STORESEP_MEMBER_PROBE(read_airflow)
STORESEP_MEMBER_PROBE(reads_air_flow)
STORESEP_MEMBER_PROBE(uses_airflow)
STORESEP_MEMBER_PROBE(needs_airflow)

template <class P, class... Probes>
constexpr bool names_any() {
  return (Probes::template value<P>() || ...);
}

}  // namespace detail

/// True when `P` has a member named `Probe` names (see `STORESEP_MEMBER_PROBE`).
template <class P, class Probe>
constexpr bool names() {
  return Probe::template value<P>();
}

template <class P, class Context>
void initialise(P& p, const Context& ctx) {
  static_assert(!detail::names_any<P, detail::names_initialize, detail::names_on_initialise,
                                   detail::names_on_initialize>(),
                "a policy has `initialize` or `on_initialise`, which the engine never calls: the "
                "hook is spelt `void initialise(const run_context<S>& ctx)`.");
  if constexpr (requires { p.initialise(ctx); })
    p.initialise(ctx);
  else
    static_assert(!names<P, detail::names_initialise>(),
                  "a policy has a member `initialise` that the engine cannot call: it calls "
                  "`p.initialise(ctx)` with `const run_context<S>& ctx` (S the policy set's "
                  "scalar_type) once before the run.");
}

template <class P, class Scalar>
void adjust_initial_state(P& p, rigid_body_state<Scalar>& x) {
  static_assert(!detail::names_any<P, detail::names_adjust_initial_conditions,
                                   detail::names_adjust_initial>(),
                "a policy has `adjust_initial_conditions` or `adjust_initial`, which the engine "
                "never calls: the hook is spelt `void adjust_initial_state(rigid_body_state<S>& x)`.");
  if constexpr (requires { p.adjust_initial_state(x); })
    p.adjust_initial_state(x);
  else
    static_assert(!names<P, detail::names_adjust_initial_state>(),
                  "a policy has a member `adjust_initial_state` that the engine cannot call: it "
                  "calls `p.adjust_initial_state(x)` with `rigid_body_state<S>& x` once after "
                  "`initialise`.");
}

/// The policy's validity warnings for this run (empty when it has none).
template <class P, class Context>
std::vector<std::string> validity_warnings(const P& p, const Context& ctx) {
  static_assert(!names<P, detail::names_validity_warning>(),
                "a policy has `validity_warning`, which the engine never calls: the hook is spelt "
                "`std::vector<std::string> validity_warnings(const run_context<S>& ctx) const`.");
  if constexpr (requires { { p.validity_warnings(ctx) } -> std::convertible_to<std::vector<std::string>>; }) {
    return p.validity_warnings(ctx);
  } else {
    static_assert(!names<P, detail::names_validity_warnings>(),
                  "a policy has a member `validity_warnings` that the engine cannot call: it calls "
                  "`p.validity_warnings(ctx)` on a const policy with `const run_context<S>& ctx` "
                  "and takes a `std::vector<std::string>`.");
    return {};
  }
}

template <class P, class Scalar>
void on_step_accepted(P& p, const Scalar& t, const rigid_body_state<Scalar>& x) {
  static_assert(!detail::names_any<P, detail::names_on_step_accept, detail::names_on_accept_step,
                                   detail::names_on_accepted_step, detail::names_on_step_accepted_,
                                   detail::names_step_accepted>(),
                "a policy has `on_step_accept`, `on_accepted_step` or `step_accepted`, which the "
                "engine never calls: the hook is spelt `void on_step_accepted(const S& t, const "
                "rigid_body_state<S>& x)`.");
  if constexpr (requires { p.on_step_accepted(t, x); })
    p.on_step_accepted(t, x);
  else
    static_assert(!names<P, detail::names_on_step_accepted>(),
                  "a policy has a member `on_step_accepted` that the engine cannot call: it calls "
                  "`p.on_step_accepted(t, x)` with `const S& t` and `const rigid_body_state<S>& x` "
                  "(S the policy set's scalar_type) after every accepted step.");
}

namespace detail {
/// The event interface is all or nothing: event_count without event_function never fires, and
/// event_function without event_count is never evaluated.
template <class P>
constexpr void check_event_interface() {
  static_assert(!names_any<P, names_events_count, names_num_events, names_number_of_events,
                           names_event_names, names_event_functions, names_event_func,
                           names_on_events, names_handle_event>(),
                "a policy has `num_events`, `events_count`, `event_func`, `on_events` or "
                "`handle_event`, which the engine never calls: the event hooks are spelt "
                "`event_count()`, `event_name(i)`, `event_function(i, t, x)` and `on_event(i, t, x)`.");
  static_assert(names<P, names_event_count>() == names<P, names_event_function>(),
                "a policy has only one of `event_count()` and `event_function(i, t, x)`: events "
                "need both (the count says how many g_i there are, the function evaluates them).");
}
}  // namespace detail

template <class P>
std::size_t event_count(const P& p) {
  detail::check_event_interface<P>();
  if constexpr (requires { { p.event_count() } -> std::convertible_to<std::size_t>; }) {
    return p.event_count();
  } else {
    static_assert(!names<P, detail::names_event_count>(),
                  "a policy has a member `event_count` that the engine cannot call: it calls "
                  "`p.event_count()` on a const policy and takes a std::size_t.");
    return 0;
  }
}

template <class P>
std::string_view event_name(const P& p, std::size_t i) {
  if constexpr (requires { { p.event_name(i) } -> std::convertible_to<std::string_view>; }) {
    return p.event_name(i);
  } else {
    static_assert(!names<P, detail::names_event_name>(),
                  "a policy has a member `event_name` that the engine cannot call: it calls "
                  "`p.event_name(i)` on a const policy with `std::size_t i` and takes a "
                  "std::string_view.");
    return "event";
  }
}

template <class P, class Scalar>
Scalar event_function(const P& p, std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) {
  if constexpr (requires { { p.event_function(i, t, x) } -> std::convertible_to<Scalar>; }) {
    return p.event_function(i, t, x);
  } else {
    static_assert(!names<P, detail::names_event_function>(),
                  "a policy has a member `event_function` that the engine cannot call: it calls "
                  "`p.event_function(i, t, x)` on a const policy with `std::size_t i`, `const S& t` "
                  "and `const rigid_body_state<S>& x`, and takes an S.");
    return Scalar(1);
  }
}

template <class P, class Scalar>
void on_event(P& p, std::size_t i, const Scalar& t, rigid_body_state<Scalar>& x) {
  if constexpr (requires { p.on_event(i, t, x); })
    p.on_event(i, t, x);
  else
    static_assert(!names<P, detail::names_on_event>(),
                  "a policy has a member `on_event` that the engine cannot call: it calls "
                  "`p.on_event(i, t, x)` with `std::size_t i`, `const S& t` and "
                  "`rigid_body_state<S>& x` at a located event.");
}

template <class P, class Archive>
void serialize_state(P& p, Archive& ar) {
  static_assert(!detail::names_any<P, detail::names_serialise_state, detail::names_serialize_states>(),
                "a policy has `serialise_state`, which the engine never calls: the hook is spelt "
                "`template <class Archive> void serialize_state(Archive& ar)`.");
  if constexpr (requires { p.serialize_state(ar); })
    p.serialize_state(ar);
  else
    static_assert(!names<P, detail::names_serialize_state>(),
                  "a policy has a member `serialize_state` that the engine cannot call: it calls "
                  "`p.serialize_state(ar)` with an `io::restart_archive& ar` for restart files.");
}

template <class P, class Scalar>
void constrain_rate(const P& p, const Scalar& t, const rigid_body_state<Scalar>& x,
                    state_rate<Scalar>& r) {
  static_assert(!names<P, detail::names_constrain_rates>(),
                "a policy has `constrain_rates`, which the engine never calls: the hook is spelt "
                "`void constrain_rate(const S& t, const rigid_body_state<S>& x, state_rate<S>& r) const`.");
  if constexpr (requires { p.constrain_rate(t, x, r); })
    p.constrain_rate(t, x, r);
  else
    static_assert(!names<P, detail::names_constrain_rate>(),
                  "a policy has a member `constrain_rate` that the engine cannot call: it calls "
                  "`p.constrain_rate(t, x, r)` on a const ejector with `const S& t`, "
                  "`const rigid_body_state<S>& x` and `state_rate<S>& r` in every derivative call.");
}

namespace detail {
template <class P>
constexpr void check_reads_airflow_trait() {
  static_assert(!names_any<P, names_read_airflow, names_reads_air_flow, names_uses_airflow,
                           names_needs_airflow>(),
                "a load policy has `read_airflow`, `uses_airflow` or `needs_airflow`, which the "
                "engine never reads: the trait is spelt `static constexpr bool reads_airflow`.");
}
template <class P>
constexpr bool has_static_reads_airflow() {
  if constexpr (requires { P::reads_airflow; }) {
    if constexpr (requires { typename std::bool_constant<P::reads_airflow>; })
      return std::is_same_v<decltype(P::reads_airflow), const bool>;
    else
      return false;
  } else {
    return false;
  }
}
template <class P>
constexpr bool has_runtime_reads_airflow() {
  return requires(const P& p) {
    { p.reads_airflow() } -> std::same_as<bool>;
  };
}
}  // namespace detail

/// False only when `P` declares, at compile time, that it never reads `load_query::airflow`.
/// (True for a policy that states it at run time: `reads_airflow(p)` reads that.)
template <class P>
constexpr bool reads_airflow() {
  detail::check_reads_airflow_trait<P>();
  if constexpr (detail::has_static_reads_airflow<P>()) {
    return P::reads_airflow;
  } else {
    static_assert(detail::has_runtime_reads_airflow<P>() || !names<P, detail::names_reads_airflow>(),
                  "a load policy's `reads_airflow` must be `static constexpr bool reads_airflow = "
                  "...;` (or, for a policy that holds another, `bool reads_airflow() const`).");
    return true;
  }
}

/// Whether this policy object reads `load_query::airflow`: the static trait, or the run-time
/// one of a policy that holds another (an erased holder reports what it holds).
template <class P>
bool reads_airflow(const P& p) {
  if constexpr (detail::has_runtime_reads_airflow<P>())
    return p.reads_airflow();
  else
    return reads_airflow<P>();
}

/// True when `P` can prescribe the motion (replace integration) for part of the run.
template <class P, class Scalar>
constexpr bool can_prescribe_motion() {
  constexpr bool callable = requires(const P& p, const Scalar& t, const rigid_body_state<Scalar>& x) {
    p.prescribed_state(t, x);
  };
  static_assert(!names<P, detail::names_prescribe_state>(),
                "an ejector has `prescribe_state`, which the engine never calls: the hook is spelt "
                "`std::optional<rigid_body_state<S>> prescribed_state(const S& t, const rigid_body_state<S>& x) const`.");
  static_assert(callable || !names<P, detail::names_prescribed_state>(),
                "an ejector has a member `prescribed_state` that the engine cannot call: it calls "
                "`p.prescribed_state(t, x)` on a const ejector with `const S& t` and "
                "`const rigid_body_state<S>& x`, and takes a std::optional<rigid_body_state<S>>.");
  return callable;
}

}  // namespace storesep::hooks
