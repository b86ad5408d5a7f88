#pragma once
// The definition of case_registry() (case_file/registry.hpp, core/config.hpp): included by the
// header in the header-only form, compiled once in src/case_file_output.cpp otherwise. The pairs
// themselves are in registry_native_basic.ipp, registry_native_adaptive.ipp, registry_odeint.ipp.

#include "storesep/io/case_file/registry.hpp"

#include <stdexcept>
#include <string>

namespace storesep::io::case_file {

STORESEP_DECL const policy_registry& case_registry() {
  static const policy_registry reg = [] {
    policy_registry r;
    add_native_basic_pairs(r);
    add_native_adaptive_pairs(r);
    add_odeint_pairs(r);
    if (r.entries().size() != legal_pair_count())
      throw std::logic_error("case registry: " + std::to_string(r.entries().size()) + " compiled runners for " +
                             std::to_string(legal_pair_count()) + " legal integrator x controller pairs");
    return r;
  }();
  return reg;
}

}  // namespace storesep::io::case_file
