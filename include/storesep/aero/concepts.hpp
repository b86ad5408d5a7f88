#pragma once
/// @file
/// The aero-model concept.
///
/// | expression                 | type                      | meaning |
/// |----------------------------|---------------------------|---------|
/// | `A::policy_kind`           | `aero_model_tag`          | opt-in |
/// | `a.coefficients(q)`        | `aero_coefficients<S>`    | CA..Cn at the query (`load_query<S>`), report 003 conventions, about the CG |
/// | `a.reference()`            | `reference_geometry<S>`   | S [m²] and L [m] of those coefficients |
///
/// Optional hooks, detected when present (see `storesep/core/policy_hooks.hpp`):
/// - `void initialise(const run_context<S>&)`: once before the run, e.g. to evaluate and factorise
///   an aircraft flowfield for this flight condition, which every later query then reuses;
/// - `void on_step_accepted(S t, const rigid_body_state<S>&)`: commit internal state of a stateful
///   (unsteady, time-history) model; `coefficients` is called on trial stages and must not
///   change the model, so history is advanced here only;
/// - the event interface (`event_count`, `event_name`, `event_function`, `on_event`), e.g. for
///   fins that open at a given time (report 004);
/// - `template <class Archive> void serialize_state(Archive&)` for restart files;
/// - `std::vector<std::string> validity_warnings(const run_context<S>&) const`: warnings
///   for this run (outside the method's validity), returned in `run_result::warnings`.
///
/// `coefficients` is const: several stores can be evaluated against one shared model, and the
/// simulator may call it at any stage point. A model is immutable after `initialise`: one model
/// serves many trajectories on many threads. A model that needs scratch memory (STYLE section 4)
/// declares it, and the system owns one per trajectory (`simulator/system.hpp`):
///
/// | expression                 | type                      | meaning |
/// |----------------------------|---------------------------|---------|
/// | `A::workspace`             | a copyable type           | scratch for one evaluation at a time |
/// | `a.make_workspace()`       | `A::workspace`            | sized for this model |
/// | `a.coefficients(q, ws)`    | `aero_coefficients<S>`    | the same coefficients as `a.coefficients(q)`, with the scratch in `ws` |
///
/// `aero::evaluate_coefficients(a, q, ws)` calls the form the model has (`ws` is an
/// `aero::workspace_t<A>`, empty for a model without scratch).

#include <concepts>
#include <type_traits>

#include "storesep/loads/aero_coefficients.hpp"
#include "storesep/core/concepts.hpp"
#include "storesep/loads/load_query.hpp"

namespace storesep {

template <class A>
concept DeclaredAeroModel = DeclaresPolicyKind<A, aero_model_tag>;

template <class A, class Scalar>
concept ReturnsAeroCoefficients = requires(const A& a, const load_query<Scalar>& q) {
  { a.coefficients(q) } -> std::same_as<aero_coefficients<Scalar>>;
};

template <class A, class Scalar>
concept HasReferenceGeometry = requires(const A& a) {
  { a.reference() } -> std::convertible_to<reference_geometry<Scalar>>;
};

template <class A, class Scalar>
concept AeroModel =
    DeclaredAeroModel<A> && ReturnsAeroCoefficients<A, Scalar> && HasReferenceGeometry<A, Scalar>;

namespace aero {
/// The scratch of a model that needs none.
struct no_workspace {};
}  // namespace aero

namespace detail {
template <class A>
struct aero_workspace_of {
  using type = aero::no_workspace;
};
template <class A>
  requires requires { typename A::workspace; }
struct aero_workspace_of<A> {
  using type = typename A::workspace;
};
}  // namespace detail

namespace aero {

/// The scratch an aero model evaluates in (`no_workspace` when it declares none).
template <class A>
using workspace_t = typename storesep::detail::aero_workspace_of<std::remove_cvref_t<A>>::type;

template <class A>
constexpr bool has_workspace() {
  return !std::is_same_v<workspace_t<A>, no_workspace>;
}

/// A workspace sized for `a`.
template <class A>
workspace_t<A> make_workspace(const A& a) {
  if constexpr (has_workspace<A>()) {
    static_assert(requires { { a.make_workspace() } -> std::same_as<workspace_t<A>>; },
                  "an aero model that declares `using workspace = ...;` needs "
                  "`workspace make_workspace() const` (scratch sized for the model).");
    return a.make_workspace();
  } else {
    return {};
  }
}

/// `a.coefficients(q, ws)` for a model with a workspace, `a.coefficients(q)` otherwise.
template <class A, class Scalar>
aero_coefficients<Scalar> evaluate_coefficients(const A& a, const load_query<Scalar>& q,
                                                workspace_t<A>& ws) {
  if constexpr (has_workspace<A>()) {
    static_assert(requires { { a.coefficients(q, ws) } -> std::same_as<aero_coefficients<Scalar>>; },
                  "an aero model that declares `using workspace = ...;` needs "
                  "`aero_coefficients<S> coefficients(const load_query<S>&, workspace&) const`.");
    return a.coefficients(q, ws);
  } else {
    (void)ws;
    return a.coefficients(q);
  }
}

}  // namespace aero
}  // namespace storesep
