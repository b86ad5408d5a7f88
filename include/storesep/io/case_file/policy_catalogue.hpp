#pragma once
/// @file
/// What the case-file layer knows of the integrators and step controllers, read from the
/// types of `integrator_list.hpp` and `controller_list.hpp` (no table of its own): names,
/// traits, and which pairs go together. This header includes no policy: the lists are
/// instantiated once, in its implementation file.
///
/// The pairing rules (the simulator's mandates, `simulator/policies.hpp`):
///  - a controller with `requires_error_estimate` needs an integrator with `has_error_estimate`;
///  - a self-controlled integrator (odeint controlled, dense output) takes no controller, and
///    every other integrator takes one.

#include <span>
#include <string>
#include <string_view>

#include "storesep/core/config.hpp"

namespace storesep::io::case_file {

struct integrator_info {
  std::string_view name;
  std::string_view description;
  bool has_error_estimate;
  bool self_controlled;
};

struct controller_info {
  std::string_view name;
  std::string_view description;
  bool requires_error_estimate;
};

/// Every entry of `integrator_list`, in order.
STORESEP_DECL std::span<const integrator_info> integrator_catalogue();
/// Every entry of `controller_list`, in order.
STORESEP_DECL std::span<const controller_info> controller_catalogue();

STORESEP_DECL const integrator_info* find_integrator(std::string_view name);
STORESEP_DECL const controller_info* find_controller(std::string_view name);

/// Why the integrator and the controller (none: nullptr) cannot go together; empty when they can.
STORESEP_DECL std::string incompatibility(const integrator_info& i, const controller_info* c);

/// What to use instead, for the message of an illegal pair.
STORESEP_DECL std::string compatible_alternatives(const integrator_info& i, const controller_info* c);

/// The number of legal pairs (a self-controlled integrator counts once, without a controller).
STORESEP_DECL std::size_t legal_pair_count();

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/policy_catalogue.ipp"
#endif
