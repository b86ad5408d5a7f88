#pragma once
// The definitions of case_file/units_spec.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_parse.cpp otherwise.

#include "storesep/io/case_file/units_spec.hpp"

namespace storesep::io::case_file {
STORESEP_DECL const char* to_string(unit_system u) { return u == unit_system::si ? "SI" : "ft-slug-lbf"; }

STORESEP_DECL unit_system unit_system_from_name(std::string_view name, const std::string& field) {
  if (name == "SI") return unit_system::si;
  if (name == "ft-slug-lbf") return unit_system::ft_slug_lbf;
  throw invalid_input(field, "\"" + std::string(name) + "\"", "\"SI\" or \"ft-slug-lbf\"");
}

namespace detail {
STORESEP_DECL const dimension_units& units_of(dimension d) {
  for (const dimension_units& u : unit_table)
    if (u.dim == d) return u;
  return unit_table.back();
}

/// "kg m^2" -> "kgm^2": drop blanks, '*', '.', and the UTF-8 middle dot.
STORESEP_DECL std::string normalise_unit(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '*' || c == '.') continue;
    if (static_cast<unsigned char>(c) == 0xC2 && i + 1 < s.size() &&
        static_cast<unsigned char>(s[i + 1]) == 0xB7) {
      ++i;
      continue;
    }
    out += c;
  }
  return out;
}

STORESEP_DECL double lookup(const dimension_units& u, std::string_view normalised) {
  for (const unit_entry& e : u.units)
    if (!e.name.empty() && e.name == normalised) return e.to_si;
  return 0.0;
}

}  // namespace detail
STORESEP_DECL std::string describe(dimension d) { return std::string(detail::units_of(d).description); }

STORESEP_DECL std::string accepted_units(dimension d) {
  std::string s;
  for (const detail::unit_entry& e : detail::units_of(d).units) {
    if (e.name.empty()) continue;
    if (!s.empty()) s += ", ";
    s += e.name == "kgm^2" ? "kg m^2" : e.name == "slugft^2" ? "slug ft^2" : std::string(e.name);
  }
  return s;
}

STORESEP_DECL std::optional<double> unit_factor(dimension d, std::string_view unit) {
  const double f = detail::lookup(detail::units_of(d), detail::normalise_unit(unit));
  if (f == 0.0) return std::nullopt;
  return f;
}

STORESEP_DECL double default_factor(dimension d, unit_system sys) {
  const detail::dimension_units& u = detail::units_of(d);
  return detail::lookup(u, sys == unit_system::si ? u.si_default : u.imperial_default);
}

STORESEP_DECL std::string default_unit_name(dimension d, unit_system sys) {
  switch (d) {
    case dimension::moment_of_inertia: return sys == unit_system::si ? "kg m^2" : "slug ft^2";
    default: break;
  }
  const detail::dimension_units& u = detail::units_of(d);
  return std::string(sys == unit_system::si ? u.si_default : u.imperial_default);
}

}  // namespace storesep::io::case_file
