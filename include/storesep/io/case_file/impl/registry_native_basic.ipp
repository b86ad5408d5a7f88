#pragma once
// Integrators 0-3 of integrator_list.hpp x every controller they go with (case_file/registry.hpp,
// core/config.hpp): compiled once in src/registry_native_basic.cpp.

#include "storesep/io/case_file/integrator_list.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/case_file/run_with.hpp"

namespace storesep::io::case_file {

STORESEP_DECL void add_native_basic_pairs(policy_registry& reg) {
  add_legal_pairs(reg, integrator_list::slice<0, 4>{});
}

}  // namespace storesep::io::case_file
