#pragma once
/// @file
/// The composed right-hand side: the one place that says in which order one derivative call
/// evaluates the policies.
///
/// Evaluation order inside one derivative call:
///   1. kinematics: the store's air-relative velocity, incidence, Mach, q∞ (compute_airflow),
///      and the load query every source receives (in derivative calls the airflow is skipped,
///      all but q∞, when no load policy reads it: `hooks::reads_airflow`, a compile-time trait
///      or, for erased holders, a run-time property of what they hold, read once here);
///   2. ejector wrench (body axes, about the CG);
///   3. aerodynamic coefficients from the aero model → aero wrench, q∞ S and q∞ S L;
///   4. gravity, m g_W rotated into body axes;
///   5. user loads;
///   6. the total wrench, their sum;
///   7. the rigid-body equations of motion (dynamics/rigid_body.hpp);
///   8. the constraint masks the held degrees of freedom, then an ejector that imposes motion
///      (a stroke at imposed velocity, report 001) masks what it holds (`constrain_rate` hook).
/// Nothing in a derivative call changes a policy: trial stages are side-effect free, and
/// stateful policies commit in `on_step_accepted`. The aero model's scratch (`aero::workspace_t`,
/// aero/concepts.hpp) belongs to the system, one per trajectory, so one model serves many
/// systems on many threads at once.

#include <cstddef>
#include <span>

#include "storesep/aero/concepts.hpp"
#include "storesep/core/policy_hooks.hpp"
#include "storesep/dynamics/rigid_body.hpp"
#include "storesep/loads/load_breakdown.hpp"

namespace storesep {

template <class Scalar, class Aero, class Ejector, class UserLoads, class Constraint>
class composed_system {
 public:
  composed_system(const mass_properties<Scalar>& store, const flight_condition<Scalar>& flight,
                  const Aero& aero, const Ejector& ejector, const UserLoads& user,
                  const Constraint& constraint)
      : store_(store), flight_(flight), aero_(aero), ejector_(ejector), user_(user),
        constraint_(constraint), weight_W_(store.mass() * flight.gravity_W()),
        airflow_is_read_(hooks::reads_airflow(aero) || hooks::reads_airflow(ejector) ||
                         hooks::reads_airflow(user)),
        aero_workspace_(aero::make_workspace(aero)) {}

  /// Steps 1–8, everything kept (for observers and controllers; not counted as an evaluation).
  load_breakdown<Scalar> breakdown(const Scalar& t, const rigid_body_state<Scalar>& x) const {
    load_breakdown<Scalar> b;
    b.rate = rate_with_loads(t, x, evaluate_loads(t, x, &b));
    return b;
  }

  /// Steps 1–6: the total wrench about the CG in body axes (counted: `evaluations()`).
  body_wrench<Scalar> loads(const Scalar& t, const rigid_body_state<Scalar>& x) const {
    ++evaluations_;
    return evaluate_loads(t, x, nullptr);
  }

  /// Steps 7–8 for a given wrench.
  state_rate<Scalar> rate_with_loads(const Scalar& t, const rigid_body_state<Scalar>& x,
                                     const body_wrench<Scalar>& w) const {
    state_rate<Scalar> r = rigid_body_rate(x, store_, w);                           // 7
    constraint_.apply(t, x, r);                                                     // 8
    hooks::constrain_rate(ejector_, t, x, r);
    return r;
  }

  /// The full derivative, steps 1–8 (counted: `evaluations()`).
  state_rate<Scalar> rate(const Scalar& t, const rigid_body_state<Scalar>& x) const {
    return rate_with_loads(t, x, loads(t, x));
  }

  /// Number of load evaluations (right-hand-side calls) made by integrators so far.
  std::size_t evaluations() const { return evaluations_; }
  void reset_evaluations(std::size_t n = 0) { evaluations_ = n; }

  const mass_properties<Scalar>& store() const { return store_; }
  const flight_condition<Scalar>& flight() const { return flight_; }

 private:
  /// The airflow when no policy reads it: only q∞, which scales the aero coefficients.
  store_airflow<Scalar> freestream_only() const {
    store_airflow<Scalar> a;
    a.q_inf = flight_.dynamic_pressure();
    return a;
  }

  /// Steps 1–6; fills `keep` when it is not null.
  body_wrench<Scalar> evaluate_loads(const Scalar& t, const rigid_body_state<Scalar>& x,
                                     load_breakdown<Scalar>* keep) const {
    const store_airflow<Scalar> air = (keep || airflow_is_read_) ? compute_airflow(x, flight_)  // 1
                                                                 : freestream_only();
    const load_query<Scalar> q{t, x, air, flight_, store_, 0,
                               std::span<const rigid_body_state<Scalar>>(&x, 1)};
    const body_wrench<Scalar> ejector = ejector_.wrench(q);                          // 2
    const aero_coefficients<Scalar> c = aero::evaluate_coefficients(aero_, q, aero_workspace_);  // 3
    const body_wrench<Scalar> aero = wrench_from_coefficients(c, aero_.reference(), air.q_inf);
    body_wrench<Scalar> gravity;                                                     // 4
    gravity.force_B = x.q_WB.conjugate() * weight_W_;
    const body_wrench<Scalar> user = user_.wrench(q);                                // 5
    const body_wrench<Scalar> total = ejector + aero + gravity + user;               // 6
    if (keep) {
      keep->airflow = air;
      keep->coefficients = c;
      keep->aero = aero;
      keep->ejector = ejector;
      keep->gravity = gravity;
      keep->user = user;
      keep->total = total;
    }
    return total;
  }

  const mass_properties<Scalar>& store_;
  const flight_condition<Scalar>& flight_;
  const Aero& aero_;
  const Ejector& ejector_;
  const UserLoads& user_;
  const Constraint& constraint_;
  const vec3<Scalar> weight_W_;  ///< m g_W [N], constant over a run
  mutable std::size_t evaluations_ = 0;
  const bool airflow_is_read_;  ///< some load policy reads `load_query::airflow`
  mutable aero::workspace_t<Aero> aero_workspace_;  ///< this trajectory's aero scratch
};

}  // namespace storesep
