#pragma once
/// @file
/// Definitions of `compressibility.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/compressibility.hpp"

namespace storesep::aero::aircraft {

STORESEP_DECL double prandtl_glauert_factor(double mach) {
  require(std::isfinite(mach) && mach >= 0.0 && mach < 1.0, "mach", mach,
          "a subsonic Mach number 0 <= M < 1 (Prandtl-Glauert / Goethert rule)");
  return std::sqrt(1.0 - mach * mach);
}

}  // namespace storesep::aero::aircraft
