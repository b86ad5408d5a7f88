#pragma once
/// @file
/// The aero models a case file names (`"aero": {"model": ...}`): one line each. A model's header
/// (io/case_file/aero/) gives its spec (`settings_type`, with its one `serialize` listing) and its
/// descriptor (`build`, and optionally `check` against the whole case and `describe` for the
/// summary line); this line gives its name. Parsing, writing back, building and the printed
/// summary iterate the list. Adding an aero model to case files: its header, and one line here.

#include <string_view>
#include <variant>

#include "storesep/io/case_file/aero/coefficient_history.hpp"
#include "storesep/io/case_file/aero/constant.hpp"
#include "storesep/io/case_file/aero/full_potential.hpp"
#include "storesep/io/case_file/aero/grid_table.hpp"
#include "storesep/io/case_file/aero/none.hpp"
#include "storesep/io/case_file/aero/panel.hpp"
#include "storesep/io/case_file/aero/slender_body.hpp"
#include "storesep/io/case_file/aero/stability_derivatives.hpp"
#include "storesep/io/case_file/aero/synthesis.hpp"
#include "storesep/io/case_file/policy_list.hpp"

namespace storesep::io::case_file {

// clang-format off
using aero_list = policy_list<
    named_policy<no_aero_model,               "none",                  "no aerodynamic loads">,
    named_policy<constant_model,              "constant",              "fixed coefficients">,
    named_policy<stability_derivatives_model, "stability_derivatives", "static stability derivatives in alpha and beta">,
    named_policy<coefficient_history_model,   "coefficient_history",   "coefficients against time (CSV or inline)">,
    named_policy<grid_table_model,            "grid_table",            "coefficients on a grid of position, attitude, Mach (CSV or inline)">,
    named_policy<slender_body_model,          "slender_body",          "report 002's slender-body loads in the aircraft's flowfield">,
    named_policy<panel_model,                 "panel",                 "3-D panel method: store and aircraft solved together, surface pressure on the store">,
    named_policy<full_potential_model,        "full_potential",        "report 000's coupled full-potential method: panels plus the field's volume sources, surface pressure on the store">,
    named_policy<synthesis_model,             "synthesis",             "report 000's synthesis: tunnel data plus computed interference increments, tunnel data at carriage">>;
// clang-format on

/// A case's aero model: the spec of one entry of `aero_list` (the variant's index is the
/// entry's; the first, "none", is the default).
using aero_spec = settings_variant<aero_list>;

/// The case-file name of the aero model a spec holds.
inline std::string_view aero_model_name(const aero_spec& s) { return aero_list::names[s.index()]; }

/// The model's rate-damping derivatives, or null (none given, or a model without them).
inline const damping_spec* aero_damping(const aero_spec& s) {
  return std::visit(
      [](const auto& m) -> const damping_spec* {
        if constexpr (requires { m.damping; })
          return m.damping ? &*m.damping : nullptr;
        else
          return nullptr;
      },
      s);
}

/// No aerodynamic loads (model "none").
inline bool without_aero(const aero_spec& s) { return std::holds_alternative<no_aero_spec>(s); }

}  // namespace storesep::io::case_file
