#pragma once
/// @file
/// Aero model "none" of a case file: no aerodynamic loads (aero/no_aero.hpp); no keys.

#include "storesep/io/case_file/aero/shared.hpp"

namespace storesep::io::case_file {

struct no_aero_spec {
  bool operator==(const no_aero_spec&) const = default;
  template <class Archive>
  void serialize(Archive&) {}
};

struct no_aero_model {
  using settings_type = no_aero_spec;
  STORESEP_DECL static aero_build build(const settings_type& s, const case_spec& c, const flight_condition<double>& fc);
};

}  // namespace storesep::io::case_file
