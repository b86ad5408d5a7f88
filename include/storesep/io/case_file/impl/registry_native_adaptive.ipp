#pragma once
// Native integrators x {fuzzy_logic, inverse_rate_law, error_controlled} (error_controlled only
// with the embedded-error Dormand-Prince pair: add_legal_pairs skips the rest)
// (case_file/registry.hpp, core/config.hpp): compiled once in src/registry_native_adaptive.cpp.

#include "storesep/io/case_file/native_integrators.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/case_file/run_with.hpp"

namespace storesep::io::case_file {

STORESEP_DECL void add_native_adaptive_pairs(policy_registry& reg) {
  add_legal_pairs(reg, native_integrators(),
                  std::tuple{named_controller<stepping::fuzzy_logic_controller<double>>{controller_kind::fuzzy_logic},
                             named_controller<stepping::inverse_rate_law<double>>{controller_kind::inverse_rate_law},
                             named_controller<stepping::error_controlled<double>>{controller_kind::error_controlled}});
}

}  // namespace storesep::io::case_file
