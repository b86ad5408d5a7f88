#pragma once
/// @file
/// The roles of a policy set and the orders in which `simulator<Policies>::for_each_policy`
/// visits them. Each hook is called in one named order; the orders are those of the hand-written
/// calls they replace (issue 9, item 7), and each is part of the results: changing one changes
/// the restart text, the order of events within a step, or the state an adjustment sees.

#include <type_traits>

namespace storesep {

/// The parts of a policy set (`simulator/policies.hpp`).
enum class policy_role { integrator, step_controller, aero_model, ejector, constraint, user_loads };

/// An order of visit: the roles, first to last.
template <policy_role... Roles>
struct policy_order {};

/// A policy's role as a type, passed to the visitor next to the policy.
template <policy_role R>
using role_tag = std::integral_constant<policy_role, R>;

namespace policy_orders {

using enum policy_role;

/// `serialize_state`: the layout of the restart text (`simulator::checkpoint`), which must not
/// change: texts written before are read back with it.
using restart = policy_order<integrator, step_controller, aero_model, ejector, constraint, user_loads>;

/// `initialise` (the first bad configuration is the one reported) and `on_step_accepted`.
using commit = policy_order<aero_model, ejector, constraint, user_loads, step_controller>;

/// `validity_warnings`: the order of `run_result::warnings`.
using warnings = policy_order<aero_model, ejector, constraint, user_loads>;

/// The policies that may change the state: `adjust_initial_state` (each sees the state the one
/// before it adjusted: an ejector's initial velocity before a constraint's hold), and the event
/// catalogue with `on_event` (events of one step are recorded and fired in this order).
using state_changes = policy_order<ejector, aero_model, constraint, user_loads>;

}  // namespace policy_orders
}  // namespace storesep
