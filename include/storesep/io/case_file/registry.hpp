#pragma once
/// @file
/// The compiled integrator × step-controller pairs a case file can name: every legal pair of
/// `integrator_list.hpp` × `controller_list.hpp` (`legal_pair_count()`), for the case programs (storesep_run, storesep_compare,
/// storesep_dt_study, storesep_compare_aero) and for any program that runs case files
/// (`output::run_case(req, case_registry(), ...)`). The simulator instantiations are spread over
/// three implementation files, compiled in parallel and in bounded memory (src/registry_*.cpp);
/// in the header-only form a program that includes this header compiles all of them.

#include "storesep/core/config.hpp"
#include "storesep/io/case_file/policy_catalogue.hpp"
#include "storesep/io/case_file/policy_registry.hpp"

namespace storesep::io::case_file {

/// Integrators 0-3 of the list (classic_rk4 ... dormand_prince54) with every controller.
STORESEP_DECL void add_native_basic_pairs(policy_registry& reg);
/// Integrators 4-6 (lie_dormand_prince54, sixdof_split, adams_bashforth_moulton4).
STORESEP_DECL void add_native_adaptive_pairs(policy_registry& reg);
/// Integrators 7 onwards (Boost.Odeint's, and any added at the end of the list).
STORESEP_DECL void add_odeint_pairs(policy_registry& reg);

/// All of them, built and checked once (at the first call).
/// @throws std::logic_error if the number of runners differs from `legal_pair_count()`.
STORESEP_DECL const policy_registry& case_registry();

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/registry.ipp"
#  include "storesep/io/case_file/impl/registry_native_basic.ipp"
#  include "storesep/io/case_file/impl/registry_native_adaptive.ipp"
#  include "storesep/io/case_file/impl/registry_odeint.ipp"
#endif
