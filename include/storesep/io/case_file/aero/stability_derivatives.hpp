#pragma once
/// @file
/// Aero model "stability_derivatives" of a case file (aero/stability_derivatives.hpp):
/// `"derivatives": {"CA0", "CA_alpha2", "CN0", "CN_alpha", ...}` (each 0 when absent),
/// optional damping.

#include <optional>

#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

struct stability_spec {
  double CA0 = 0, CA_alpha2 = 0, CN0 = 0, CN_alpha = 0, Cm0 = 0, Cm_alpha = 0;  ///< [1/rad, 1/rad²]
  double CY_beta = 0, Cn_beta = 0, Cl0 = 0, Cl_beta = 0;
  bool operator==(const stability_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    using schema::dimension, schema::finite;
    a.optional("CA0", CA0, dimension::dimensionless, finite, "a finite number");
    a.optional("CA_alpha2", CA_alpha2, dimension::per_angle_squared, finite, "a finite number [1/rad^2]");
    a.optional("CN0", CN0, dimension::dimensionless, finite, "a finite number");
    a.optional("CN_alpha", CN_alpha, dimension::per_angle, finite, "a finite number [1/rad]");
    a.optional("Cm0", Cm0, dimension::dimensionless, finite, "a finite number");
    a.optional("Cm_alpha", Cm_alpha, dimension::per_angle, finite, "a finite number [1/rad]");
    a.optional("CY_beta", CY_beta, dimension::per_angle, finite, "a finite number [1/rad]");
    a.optional("Cn_beta", Cn_beta, dimension::per_angle, finite, "a finite number [1/rad]");
    a.optional("Cl0", Cl0, dimension::dimensionless, finite, "a finite number");
    a.optional("Cl_beta", Cl_beta, dimension::per_angle, finite, "a finite number [1/rad]");
  }
};

struct stability_derivatives_spec {
  stability_spec derivatives{};
  std::optional<damping_spec> damping;
  bool operator==(const stability_derivatives_spec&) const = default;
  template <class Archive>
  void serialize(Archive& a) {
    a.required_object("derivatives", derivatives,
                      "an object of stability derivatives (CA0, CN_alpha, Cm_alpha, ...)");
    list_damping(a, damping);
  }
};

struct stability_derivatives_model {
  using settings_type = stability_derivatives_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
};

}  // namespace storesep::io::case_file
