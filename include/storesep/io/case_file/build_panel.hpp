#pragma once
/// @file
/// From the case file's aero model "panel" (aero/panel.hpp) to the library objects: the store
/// and aircraft paneled with the case's paneling, the aircraft block and the store block
/// factorised once at the flight Mach number (aero/panel/moving_store.hpp), and the store-load
/// model `aero::panel::panel_aero` on them, held as `any_aero_model`. Every error names the key
/// path ("aero.paneling.…", "aircraft.…", "carriage.cg_A", "flight.mach").

#include "storesep/core/config.hpp"
#include "storesep/io/case_file/case_spec.hpp"

namespace storesep::io::case_file {}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/build_panel.ipp"
#endif
