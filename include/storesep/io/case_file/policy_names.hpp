#pragma once
/// @file
/// The names a case file gives integrators and time-step controllers, with the traits that
/// decide which pairs are legal (the mandates of `simulator/policies.hpp`):
///  - `error_controlled` needs an integrator with an embedded error estimate;
///  - `odeint_step_control` goes with an integrator that adapts its own step (odeint controlled
///    or dense output), and such an integrator only with it.
/// The case reader rejects other pairs; the runner's registry compiles exactly the legal ones
/// and checks at compile time that these traits are the types' own.

#include <array>
#include <string>
#include <string_view>

#include "storesep/core/config.hpp"
#include "storesep/io/case_file/case_spec.hpp"

namespace storesep::io::case_file {

struct integrator_name {
  std::string_view name;
  bool has_error_estimate;
  bool adapts_own_step;
  bool odeint;
  std::string_view description;
};

// clang-format off
inline constexpr std::array<integrator_name, 13> integrator_names{{
  {"classic_rk4",                  false, false, false, "classic RK4, quaternion renormalised (report 001, 003)"},
  {"three_quarter_rk2",            false, false, false, "two-stage RK2 with a 3/4 stage (report 004 eq. 5)"},
  {"lie_rk4",                      false, false, false, "RK4 with the attitude on SO(3) (exponential map)"},
  {"dormand_prince54",             true,  false, false, "Dormand-Prince 5(4) with error estimate"},
  {"lie_dormand_prince54",         true,  false, false, "Dormand-Prince 5(4) on SO(3) with error estimate"},
  {"sixdof_split",                 false, false, false, "report 003 SIXDOF split scheme (A-17, A-18)"},
  {"adams_bashforth_moulton4",     false, false, false, "ABM4 predictor-corrector, RK4 start (report 000)"},
  {"odeint_rk4",                   false, false, true,  "Boost.Odeint runge_kutta4"},
  {"odeint_cash_karp54",           true,  false, true,  "Boost.Odeint Cash-Karp 5(4) error stepper"},
  {"odeint_dopri5",                true,  false, true,  "Boost.Odeint Dormand-Prince 5(4) error stepper"},
  {"odeint_controlled_dopri5",     false, true,  true,  "Boost.Odeint controlled Dormand-Prince 5(4)"},
  {"odeint_controlled_cash_karp54", false, true, true,  "Boost.Odeint controlled Cash-Karp 5(4)"},
  {"odeint_dense_dopri5",          false, true,  true,  "Boost.Odeint dense-output Dormand-Prince 5(4)"},
}};
// clang-format on

struct controller_name {
  std::string_view name;
  controller_kind kind;
  bool requires_error_estimate;
  bool requires_self_adapting;
};

inline constexpr std::array<controller_name, 6> controller_names{{
    {"fixed", controller_kind::fixed, false, false},
    {"error_controlled", controller_kind::error_controlled, true, false},
    {"angular_rate_limit", controller_kind::angular_rate_limit, false, false},
    {"fuzzy_logic", controller_kind::fuzzy_logic, false, false},
    {"inverse_rate_law", controller_kind::inverse_rate_law, false, false},
    {"odeint_step_control", controller_kind::odeint_step_control, false, true},
}};

STORESEP_DECL const integrator_name* find_integrator(std::string_view name);

STORESEP_DECL const controller_name* find_controller(std::string_view name);

STORESEP_DECL std::string_view name_of(controller_kind k);

/// Why an integrator and a controller cannot go together; empty when they can.
STORESEP_DECL std::string incompatibility(const integrator_name& i, const controller_name& c);

/// What to use instead, for the message of an illegal pair.
STORESEP_DECL std::string compatible_alternatives(const integrator_name& i, const controller_name& c);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/policy_names.ipp"
#endif
