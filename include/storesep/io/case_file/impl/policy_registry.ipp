#pragma once
// The definitions of case_file/policy_registry.hpp (core/config.hpp): included by the header in
// the header-only form, compiled once in src/case_file_output.cpp otherwise.

#include "storesep/io/case_file/policy_registry.hpp"

namespace storesep::io::case_file {

STORESEP_DECL std::vector<std::string> policy_registry::missing() const {
  std::vector<std::string> m;
  for (const integrator_name& i : integrator_names)
    for (const controller_name& c : controller_names)
      if (incompatibility(i, c).empty() && !find(i.name, c.kind))
        m.push_back(std::string(i.name) + " x " + std::string(c.name));
  return m;
}

}  // namespace storesep::io::case_file
