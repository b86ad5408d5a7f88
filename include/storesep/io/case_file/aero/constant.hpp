#pragma once
/// @file
/// Aero model "constant" of a case file: fixed coefficients (aero/constant_coefficients.hpp),
/// `"coefficients": {"CA", "CY", "CN", "Cl", "Cm", "Cn"}` (each 0 when absent), optional damping.

#include <optional>

#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

/// CA, CY, CN, Cl, Cm, Cn as named keys (report 003 conventions).
struct coefficient_set {
  coefficient_row values{};
  bool operator==(const coefficient_set&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    for (std::size_t i = 0; i < values.size(); ++i)
      a.optional(coefficient_names[i], values[i], schema::dimension::dimensionless, schema::finite,
                 "a finite coefficient");
  }
};

struct constant_aero_spec {
  coefficient_set coefficients{};
  std::optional<damping_spec> damping;
  bool operator==(const constant_aero_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.required_object("coefficients", coefficients, "an object with CA, CY, CN, Cl, Cm, Cn");
    list_damping(a, damping);
  }
};

struct constant_model {
  using settings_type = constant_aero_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
};

}  // namespace storesep::io::case_file
