#pragma once
/// @file
/// A store's external shape: a body of revolution, any number of fin sets (tail fins, canards),
/// and the reference area and length its aerodynamic coefficients are referred to.
///
/// Stations x are measured aft from the nose tip along the body axis (`body_of_revolution`);
/// the nose tip is the store's reference point, so a store's `mass_properties` must give its
/// CG relative to the nose tip (`cg_from_reference_B`, body axes: x forward, hence negative).
///
/// Reference quantities (report 002 Nomenclature): S_r = π d² / 4 and ℓ_r = d with d the
/// maximum body diameter, unless given explicitly (report 003 Table 1 lists the generic store's
/// as 2.18166 ft² and 1.6667 ft).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/geometry/body_of_revolution.hpp"
#include "storesep/geometry/fin_set.hpp"

namespace storesep::geometry {

struct store_geometry {
  body_of_revolution body{};
  std::vector<fin_set> fins{};  ///< empty: a finless store
  double reference_area = 0;    ///< S_r [m²]; 0: π d_max² / 4
  double reference_length = 0;  ///< ℓ_r [m]; 0: d_max

  /// S_r [m²] (the explicit value, or π d_max² / 4).
  double reference_area_or_default() const {
    return reference_area > 0 ? reference_area
                              : std::numbers::pi * body.max_radius() * body.max_radius();
  }
  /// ℓ_r [m] (the explicit value, or d_max).
  double reference_length_or_default() const {
    return reference_length > 0 ? reference_length : 2.0 * body.max_radius();
  }

  /// Checks the body, every fin set, that each fin's root chord lies on the body (between the
  /// nose tip and the base, where the body has a non-zero radius) and the reference values.
  /// @throws invalid_input naming the field, e.g. "store.fins[0].root_chord".
  void validate(const std::string& field = "store") const;
};

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/store_geometry.ipp"
#endif
