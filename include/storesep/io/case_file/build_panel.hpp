#pragma once
/// @file
/// From the case file's panel-method settings (aero/panel.hpp) to the library objects:
///  - aero model "panel": the store and aircraft paneled with the case's paneling, the aircraft
///    block and the store block factorised once at the flight Mach number
///    (aero/panel/moving_store.hpp), and the store-load model `aero::panel::panel_aero` on them,
///    held as `any_aero_model`, with the supercritical warning (panel_flowfield.hpp) of the
///    carriage solution;
///  - the slender-body flowfield "panel" and the grid with "source": "panel" use the same
///    settings conversions (build_slender_body.ipp).
/// Every error names the key path ("aero.paneling.…", "aircraft.…", "carriage.cg_A", "flight.mach").

#include <memory>

#include "storesep/aero/panel/panel_aero.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/core/config.hpp"
#include "storesep/environment/flight_condition.hpp"
#include "storesep/io/case_file/case_spec.hpp"

namespace storesep::io::case_file {

/// The paneling of a case's panel settings.
STORESEP_DECL aero::panel::paneling_options make_paneling_options(const panel_solver_spec& s);

/// The solver options of a case's panel settings.
STORESEP_DECL aero::panel::panel_method_options make_panel_method_options(const panel_solver_spec& s);

/// The store-load model of a case with aero model "panel" (checked by the parser).
/// @throws invalid_input naming the key path (see the file comment).
STORESEP_DECL std::shared_ptr<const aero::panel::panel_aero> make_panel_aero(const case_spec& c,
                                                                             const flight_condition<double>& fc);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/build_panel.ipp"
#endif
