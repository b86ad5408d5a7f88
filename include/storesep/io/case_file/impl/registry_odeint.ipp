#pragma once
// Integrators 7 onwards of integrator_list.hpp (Boost.Odeint's, and any added at the end) x every
// controller they go with; the self-controlled ones without a controller (case_file/registry.hpp,
// core/config.hpp): compiled once in src/registry_odeint.cpp.

#include "storesep/io/case_file/integrator_list.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/case_file/run_with.hpp"

namespace storesep::io::case_file {

STORESEP_DECL void add_odeint_pairs(policy_registry& reg) {
  add_legal_pairs(reg, integrator_list::slice<7, integrator_list::size>{});
}

}  // namespace storesep::io::case_file
