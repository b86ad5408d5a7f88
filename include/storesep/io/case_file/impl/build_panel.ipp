#pragma once
// The definitions of case_file/build_panel.hpp (core/config.hpp): included by the header in the
// header-only form, compiled once in src/case_file_panel.cpp otherwise.

#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_panel.hpp"

namespace storesep::io::case_file {

STORESEP_DECL aero_build panel_model::build(const settings_type&, const case_spec&, const flight_condition<double>&) {
  throw invalid_input("aero.model", "\"panel\"", "a model this build provides (the panel solver is not merged yet)");
}

}  // namespace storesep::io::case_file
