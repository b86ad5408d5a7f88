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
/// Optional hooks, detected when present (see `storesep/simulator/hooks.hpp`):
/// - `void initialise(const run_context<S>&)`: once before the run, e.g. to evaluate and factorise
///   an aircraft flowfield for this flight condition, which every later query then reuses;
/// - `void on_step_accepted(S t, const rigid_body_state<S>&)`: commit internal state of a stateful
///   (unsteady, time-history) model; `coefficients` is called on trial stages and must not
///   change the model, so history is advanced here only;
/// - the event interface (`event_count`, `event_name`, `event_function`, `on_event`), e.g. for
///   fins that open at a given time (report 004);
/// - `template <class Archive> void serialize_state(Archive&)` for restart files.
///
/// `coefficients` is const: several stores can be evaluated against one shared model, and the
/// simulator may call it at any stage point.

#include <concepts>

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

}  // namespace storesep
