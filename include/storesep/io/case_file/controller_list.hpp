#pragma once
/// @file
/// The time-step controllers a case file names (`"step_controller": {"model": ...}`): one line
/// each. A controller's header gives its `settings_type` (with its `serialize` listing) and a
/// constructor from it; this line gives its name. Adding a controller to case files: its
/// header, and one line here.

#include <string_view>
#include <variant>

#include "storesep/io/case_file/policy_list.hpp"
#include "storesep/stepping/angular_rate_limit.hpp"
#include "storesep/stepping/error_controlled.hpp"
#include "storesep/stepping/fixed_step.hpp"
#include "storesep/stepping/fuzzy_logic_controller.hpp"
#include "storesep/stepping/inverse_rate_law.hpp"

namespace storesep::io::case_file {

// clang-format off
using controller_list = policy_list<
    named_policy<stepping::fixed_step<double>,             "fixed",              "fixed dt (report 003: 1e-4 s)">,
    named_policy<stepping::error_controlled<double>,       "error_controlled",   "embedded-error control (Hairer, Norsett & Wanner II.4)">,
    named_policy<stepping::angular_rate_limit<double>,     "angular_rate_limit", "|w| dt <= ratio (report 003 B.3)">,
    named_policy<stepping::fuzzy_logic_controller<double>, "fuzzy_logic",        "report 000's fuzzy-logic time step">,
    named_policy<stepping::inverse_rate_law<double>,       "inverse_rate_law",   "report 000's open-loop dt = K/Q">>;
// clang-format on

/// A case's step controller: the settings of one entry of `controller_list` (the variant's
/// index is the entry's).
using controller_spec = settings_variant<controller_list>;

/// The case-file name of the controller a spec holds.
inline std::string_view controller_name(const controller_spec& s) { return controller_list::names[s.index()]; }

}  // namespace storesep::io::case_file
