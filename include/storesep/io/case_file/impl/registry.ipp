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
    const auto missing = r.missing();
    if (!missing.empty()) {
      std::string m;
      for (const std::string& s : missing) m += (m.empty() ? "" : ", ") + s;
      throw std::logic_error("case registry: legal pairs without a compiled runner: " + m);
    }
    for (const registry_entry& e : r.entries()) {
      const auto* i = find_integrator(e.integrator);
      const auto* c = find_controller(name_of(e.controller));
      if (!i || !c || !incompatibility(*i, *c).empty())
        throw std::logic_error("case registry: compiled pair " + std::string(e.integrator) + " x " +
                               std::string(name_of(e.controller)) + " is illegal by policy_names.hpp");
    }
    return r;
  }();
  return reg;
}

}  // namespace storesep::io::case_file
