#pragma once
/// @file
/// The integrators a case file names (`"integrator": "lie_rk4"`): one line each. Their traits
/// are the types' own: `has_error_estimate` (what `error_controlled` needs) and the category
/// (a self-controlled integrator takes no step controller and reads `self_control_settings`:
/// `{"name": ..., "tolerance": {"absolute", "relative"}, "initial_dt"}`). Adding an integrator
/// to case files: its header, and one line here. This header includes Boost.Odeint: the
/// compiled-once form includes it only in src/.

#include "storesep/integrators/adams_bashforth_moulton.hpp"
#include "storesep/integrators/explicit_runge_kutta.hpp"
#include "storesep/integrators/odeint.hpp"
#include "storesep/integrators/sixdof_split.hpp"
#include "storesep/io/case_file/policy_list.hpp"

namespace storesep::io::case_file {

// clang-format off
using integrator_list = policy_list<
    named_policy<integrators::classic_rk4<double>,                  "classic_rk4",                   "classic RK4, quaternion renormalised (report 001, 003)">,
    named_policy<integrators::three_quarter_rk2<double>,            "three_quarter_rk2",             "two-stage RK2 with a 3/4 stage (report 004 eq. 5)">,
    named_policy<integrators::lie_rk4<double>,                      "lie_rk4",                       "RK4 with the attitude on SO(3) (exponential map)">,
    named_policy<integrators::dormand_prince54<double>,             "dormand_prince54",              "Dormand-Prince 5(4) with error estimate">,
    named_policy<integrators::lie_dormand_prince54<double>,         "lie_dormand_prince54",          "Dormand-Prince 5(4) on SO(3) with error estimate">,
    named_policy<integrators::sixdof_split<double>,                 "sixdof_split",                  "report 003 SIXDOF split scheme (A-17, A-18)">,
    named_policy<integrators::adams_bashforth_moulton4<double>,     "adams_bashforth_moulton4",      "ABM4 predictor-corrector, RK4 start (report 000)">,
    named_policy<integrators::odeint_rk4<double>,                   "odeint_rk4",                    "Boost.Odeint runge_kutta4">,
    named_policy<integrators::odeint_cash_karp54<double>,           "odeint_cash_karp54",            "Boost.Odeint Cash-Karp 5(4) error stepper">,
    named_policy<integrators::odeint_dopri5<double>,                "odeint_dopri5",                 "Boost.Odeint Dormand-Prince 5(4) error stepper">,
    named_policy<integrators::odeint_controlled_dopri5<double>,     "odeint_controlled_dopri5",      "Boost.Odeint controlled Dormand-Prince 5(4), self-controlled">,
    named_policy<integrators::odeint_controlled_cash_karp54<double>, "odeint_controlled_cash_karp54", "Boost.Odeint controlled Cash-Karp 5(4), self-controlled">,
    named_policy<integrators::odeint_dense_dopri5<double>,          "odeint_dense_dopri5",           "Boost.Odeint dense-output Dormand-Prince 5(4), self-controlled">>;
// clang-format on

}  // namespace storesep::io::case_file
