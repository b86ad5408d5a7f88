#pragma once
/// @file
/// Observers and monitors.
///
/// An observer is any callable `obs(const step_sample<S>&)`; it sees each accepted step (and the
/// initial state as step 0) and must not change anything. A *monitor* is an observer that
/// returns `monitor_verdict`: `stop` ends the run (status `stopped_by_monitor`: a user
/// predicate), `collision` ends it as a collision (status `collision`: the store hit the
/// aircraft), with the time and state in the result. A verdict on the initial sample (step 0)
/// ends the run at carriage, before any step (that sample's `is_last` is still false).
///
/// Optional members, detected when present:
/// - `static constexpr bool needs_loads = true;` the sample then carries the load breakdown (a
///   near miss of the name, `need_loads`, `requires_loads`, ..., or a `needs_loads` that is not a
///   `static constexpr bool`, does not compile: the observer would read a null `loads`);
/// - `bool wants(std::size_t step, double t) const;` decimation: when false the observer is not
///   called and nothing is computed for it.
/// Observers are passed to `run` as a pack and composed statically, so an unused feature costs
/// nothing.

#include <cstddef>
#include <type_traits>
#include <utility>

#include "storesep/core/policy_hooks.hpp"
#include "storesep/core/state.hpp"
#include "storesep/loads/load_breakdown.hpp"

namespace storesep {

enum class monitor_verdict { proceed, stop, collision };

template <class Scalar>
struct step_sample {
  Scalar t;                              ///< time [s]
  Scalar dt;                             ///< step that led here [s] (0 for the initial sample)
  std::size_t step;                      ///< accepted steps so far (0: initial state)
  const rigid_body_state<Scalar>& state;
  const load_breakdown<Scalar>* loads;   ///< non-null when the observer `needs_loads`
  bool at_event = false;                 ///< this step ended on a located event
  bool is_last = false;                  ///< the run ends here
};

namespace detail {
namespace observer_probes {
STORESEP_MEMBER_PROBE(needs_loads)
STORESEP_MEMBER_PROBE(need_loads)
STORESEP_MEMBER_PROBE(needs_load)
STORESEP_MEMBER_PROBE(requires_loads)
STORESEP_MEMBER_PROBE(wants_loads)
STORESEP_MEMBER_PROBE(uses_loads)
}  // namespace observer_probes

/// The observer's `needs_loads` trait, checked as the controllers' traits are
/// (stepping/concepts.hpp): spelt so, and a `static constexpr bool`.
template <class O>
constexpr bool observer_needs_loads() {
  using T = std::remove_cvref_t<O>;
  namespace p = observer_probes;
  static_assert(!hooks::detail::names_any<T, p::names_need_loads, p::names_needs_load, p::names_requires_loads,
                                          p::names_wants_loads, p::names_uses_loads>(),
                "an observer has `need_loads`, `needs_load`, `requires_loads` or a similar name, which the engine "
                "never reads: the trait is spelt `static constexpr bool needs_loads = true;` (the samples then "
                "carry `loads`).");
  if constexpr (requires { T::needs_loads; }) {
    static_assert(std::is_same_v<decltype(T::needs_loads), const bool> &&
                      requires { typename std::bool_constant<T::needs_loads>; },
                  "an observer's `needs_loads` must be `static constexpr bool needs_loads = ...;`.");
    return T::needs_loads;
  } else {
    static_assert(!hooks::names<T, p::names_needs_loads>(),
                  "an observer's `needs_loads` must be `static constexpr bool needs_loads = ...;`.");
    return false;
  }
}
template <class O>
bool observer_wants(const O& o, std::size_t step, double t) {
  if constexpr (requires { o.wants(step, t); })
    return o.wants(step, t);
  else
    return true;
}
template <class O, class Scalar>
monitor_verdict call_observer(O& o, const step_sample<Scalar>& s) {
  if constexpr (std::is_same_v<std::invoke_result_t<O&, const step_sample<Scalar>&>,
                               monitor_verdict>)
    return o(s);
  else {
    o(s);
    return monitor_verdict::proceed;
  }
}
}  // namespace detail

/// A monitor from a user predicate `pred(t, state) -> bool`: stops the run when it is true.
template <class Pred>
struct stop_when {
  Pred pred;
  template <class Scalar>
  monitor_verdict operator()(const step_sample<Scalar>& s) const {
    return pred(s.t, s.state) ? monitor_verdict::stop : monitor_verdict::proceed;
  }
};
template <class Pred>
stop_when(Pred) -> stop_when<Pred>;

}  // namespace storesep
