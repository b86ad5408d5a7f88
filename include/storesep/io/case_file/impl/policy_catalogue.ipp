#pragma once
// The definitions of case_file/policy_catalogue.hpp (core/config.hpp): included by the header in
// the header-only form, compiled once in src/case_file_parse.cpp otherwise. The only place
// where the two lists are read for their names and traits.

#include "storesep/io/case_file/policy_catalogue.hpp"

#include <array>

#include "storesep/io/case_file/controller_list.hpp"
#include "storesep/io/case_file/integrator_list.hpp"

namespace storesep::io::case_file {

namespace detail {
template <class... E>
constexpr auto integrator_infos(policy_list<E...>) {
  return std::array<integrator_info, sizeof...(E)>{
      integrator_info{E::name, E::description, E::type::has_error_estimate, SelfControlled<typename E::type>}...};
}
template <class... E>
constexpr auto controller_infos(policy_list<E...>) {
  return std::array<controller_info, sizeof...(E)>{controller_info{
      E::name, E::description, storesep::detail::controller_requires_error_estimate<typename E::type>()}...};
}
inline constexpr auto integrator_table = integrator_infos(integrator_list{});
inline constexpr auto controller_table = controller_infos(controller_list{});
}  // namespace detail

STORESEP_DECL std::span<const integrator_info> integrator_catalogue() { return detail::integrator_table; }
STORESEP_DECL std::span<const controller_info> controller_catalogue() { return detail::controller_table; }

STORESEP_DECL const integrator_info* find_integrator(std::string_view name) {
  for (const integrator_info& i : detail::integrator_table)
    if (i.name == name) return &i;
  return nullptr;
}

STORESEP_DECL const controller_info* find_controller(std::string_view name) {
  for (const controller_info& c : detail::controller_table)
    if (c.name == name) return &c;
  return nullptr;
}

STORESEP_DECL std::string incompatibility(const integrator_info& i, const controller_info* c) {
  if (i.self_controlled && c)
    return "integrator \"" + std::string(i.name) + "\" controls its own step and takes no step_controller, "
           "but the case gives step_controller \"" + std::string(c->name) + "\"";
  if (!i.self_controlled && !c)
    return "integrator \"" + std::string(i.name) + "\" needs a step_controller";
  if (c && c->requires_error_estimate && !i.has_error_estimate)
    return "step_controller \"" + std::string(c->name) + "\" controls the embedded error, but "
           "integrator \"" + std::string(i.name) + "\" has no error estimate";
  return {};
}

STORESEP_DECL std::string compatible_alternatives(const integrator_info& i, const controller_info* c) {
  if (i.self_controlled)
    return "remove \"step_controller\" (odeint's controlled and dense-output steppers judge their own steps; "
           "set integrator.tolerance and integrator.initial_dt instead)";
  std::string ints, ctrls;
  for (const integrator_info& j : detail::integrator_table)
    if (incompatibility(j, c).empty()) ints += (ints.empty() ? "" : ", ") + std::string(j.name);
  for (const controller_info& d : detail::controller_table)
    if (incompatibility(i, &d).empty()) ctrls += (ctrls.empty() ? "" : ", ") + std::string(d.name);
  if (!c) return "with \"" + std::string(i.name) + "\" give a step_controller, one of: " + ctrls;
  return "with \"" + std::string(c->name) + "\" use one of: " + ints + "; with \"" + std::string(i.name) +
         "\" use one of: " + ctrls;
}

STORESEP_DECL std::size_t legal_pair_count() {
  std::size_t n = 0;
  for (const integrator_info& i : detail::integrator_table) {
    if (incompatibility(i, nullptr).empty()) ++n;
    for (const controller_info& c : detail::controller_table) n += incompatibility(i, &c).empty() ? 1 : 0;
  }
  return n;
}

}  // namespace storesep::io::case_file
