#pragma once
// The definitions of case_file/policy_names.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_parse.cpp otherwise.

#include "storesep/io/case_file/policy_names.hpp"

namespace storesep::io::case_file {
STORESEP_DECL const integrator_name* find_integrator(std::string_view name) {
  for (const integrator_name& i : integrator_names)
    if (i.name == name) return &i;
  return nullptr;
}

STORESEP_DECL const controller_name* find_controller(std::string_view name) {
  for (const controller_name& c : controller_names)
    if (c.name == name) return &c;
  return nullptr;
}

STORESEP_DECL std::string_view name_of(controller_kind k) {
  for (const controller_name& c : controller_names)
    if (c.kind == k) return c.name;
  return "unknown";
}

STORESEP_DECL std::string incompatibility(const integrator_name& i, const controller_name& c) {
  if (c.requires_error_estimate && !i.has_error_estimate)
    return "step_controller \"" + std::string(c.name) + "\" controls the embedded error, but "
           "integrator \"" + std::string(i.name) + "\" has no error estimate";
  if (c.requires_self_adapting && !i.adapts_own_step)
    return "step_controller \"odeint_step_control\" goes only with an integrator that adapts its "
           "own step, and \"" + std::string(i.name) + "\" does not";
  if (!c.requires_self_adapting && i.adapts_own_step)
    return "integrator \"" + std::string(i.name) + "\" adapts its own step and goes only with "
           "step_controller \"odeint_step_control\"";
  return {};
}

STORESEP_DECL std::string compatible_alternatives(const integrator_name& i, const controller_name& c) {
  std::string ints, ctrls;
  for (const integrator_name& j : integrator_names)
    if (incompatibility(j, c).empty()) ints += (ints.empty() ? "" : ", ") + std::string(j.name);
  for (const controller_name& d : controller_names)
    if (incompatibility(i, d).empty()) ctrls += (ctrls.empty() ? "" : ", ") + std::string(d.name);
  return "with \"" + std::string(c.name) + "\" use one of: " + ints + "; with \"" +
         std::string(i.name) + "\" use one of: " + ctrls;
}

}  // namespace storesep::io::case_file
