#pragma once
/// @file
/// The compiled integrator × step-controller pairs a case file can name: every legal pair of
/// `policy_names.hpp` (47), for the case programs (storesep_run, storesep_compare,
/// storesep_dt_study, storesep_compare_aero) and for any program that runs case files
/// (`output::run_case(req, case_registry(), ...)`). The simulator instantiations are spread over
/// three implementation files, compiled in parallel and in bounded memory (src/registry_*.cpp);
/// in the header-only form a program that includes this header compiles all of them.

#include "storesep/core/config.hpp"
#include "storesep/io/case_file/policy_registry.hpp"

namespace storesep::io::case_file {

/// Native integrators with the fixed and angular-rate-limit controllers.
STORESEP_DECL void add_native_basic_pairs(policy_registry& reg);
/// Native integrators with the coefficient-rate (fuzzy, K/Q) and embedded-error controllers.
STORESEP_DECL void add_native_adaptive_pairs(policy_registry& reg);
/// Boost.Odeint integrators with every controller that goes with them.
STORESEP_DECL void add_odeint_pairs(policy_registry& reg);

/// All of them, built and checked once (at the first call).
/// @throws std::logic_error if a legal pair of policy_names.hpp has no runner, or a compiled
///         pair is illegal by policy_names.hpp.
STORESEP_DECL const policy_registry& case_registry();

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/registry.ipp"
#  include "storesep/io/case_file/impl/registry_native_basic.ipp"
#  include "storesep/io/case_file/impl/registry_native_adaptive.ipp"
#  include "storesep/io/case_file/impl/registry_odeint.ipp"
#endif
