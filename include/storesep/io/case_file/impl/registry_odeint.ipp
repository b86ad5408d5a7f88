#pragma once
// Boost.Odeint integrators x every controller that goes with them: the plain and error steppers
// with storesep's controllers, the controlled and dense-output steppers with odeint_step_control
// (case_file/registry.hpp, core/config.hpp): compiled once in src/registry_odeint.cpp.

#include "storesep/integrators/odeint.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/case_file/run_with.hpp"

namespace storesep::io::case_file {

STORESEP_DECL void add_odeint_pairs(policy_registry& reg) {
  using namespace integrators;
  add_legal_pairs(
      reg,
      std::tuple{named_integrator<odeint_rk4<double>>{"odeint_rk4"},
                 named_integrator<odeint_cash_karp54<double>>{"odeint_cash_karp54"},
                 named_integrator<odeint_dopri5<double>>{"odeint_dopri5"},
                 named_integrator<odeint_controlled_dopri5<double>>{"odeint_controlled_dopri5"},
                 named_integrator<odeint_controlled_cash_karp54<double>>{"odeint_controlled_cash_karp54"},
                 named_integrator<odeint_dense_dopri5<double>>{"odeint_dense_dopri5"}},
      std::tuple{named_controller<stepping::fixed_step<double>>{controller_kind::fixed},
                 named_controller<stepping::angular_rate_limit<double>>{controller_kind::angular_rate_limit},
                 named_controller<stepping::fuzzy_logic_controller<double>>{controller_kind::fuzzy_logic},
                 named_controller<stepping::inverse_rate_law<double>>{controller_kind::inverse_rate_law},
                 named_controller<stepping::error_controlled<double>>{controller_kind::error_controlled},
                 named_controller<stepping::odeint_step_control<double>>{controller_kind::odeint_step_control}});
}

}  // namespace storesep::io::case_file
