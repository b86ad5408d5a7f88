#pragma once
// Native integrators x {fixed, angular_rate_limit} (case_file/registry.hpp, core/config.hpp):
// compiled once in src/registry_native_basic.cpp.

#include "storesep/io/case_file/native_integrators.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/case_file/run_with.hpp"

namespace storesep::io::case_file {

STORESEP_DECL void add_native_basic_pairs(policy_registry& reg) {
  add_legal_pairs(reg, native_integrators(),
                  std::tuple{named_controller<stepping::fixed_step<double>>{controller_kind::fixed},
                             named_controller<stepping::angular_rate_limit<double>>{controller_kind::angular_rate_limit}});
}

}  // namespace storesep::io::case_file
