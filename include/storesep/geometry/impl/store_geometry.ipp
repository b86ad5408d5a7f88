#pragma once
/// @file
/// Definitions of `store_geometry.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/store_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::geometry {

STORESEP_DECL void store_geometry::validate(const std::string& field) const {
  require(!body.empty(), field + ".body", "no segments", "a body with a nose and at least one segment");
  require(body.max_radius() > 0, field + ".body.max_radius", body.max_radius(), "a radius > 0 m");
  const double l = body.length();
  for (std::size_t i = 0; i < fins.size(); ++i) {
    const std::string f = field + ".fins[" + std::to_string(i) + "]";
    const fin_set& fs = fins[i];
    fs.validate(f);
    require(fs.root_leading_edge_station < l, f + ".root_leading_edge_station",
            fs.root_leading_edge_station,
            "a root leading edge on the body (station < body length " + detail::to_text(l) + " m)",
            "the fins lie aft of the body's end");
    require(fs.root_trailing_edge_station() <= l * (1.0 + 1e-12), f + ".root_chord",
            fs.planform.root_chord,
            "a root chord that ends on the body (x_le + c_r <= " + detail::to_text(l) + " m)",
            "the fin overhangs the base: its root would not reach the body");
    // The root must sit on body surface, not on the nose tip or a closed tail.
    for (double x : {fs.root_leading_edge_station, fs.root_mid_chord_station(),
                     fs.root_trailing_edge_station()})
      require(body.radius(std::min(x, l)) > 0.0, f + ".root_leading_edge_station",
              fs.root_leading_edge_station,
              "a root chord where the body radius is > 0 (station " + detail::to_text(x) + " m)",
              "the fins do not reach the body there");
  }
  if (reference_area != 0)
    require(std::isfinite(reference_area) && reference_area > 0, field + ".reference_area",
            reference_area, "a reference area > 0 m^2 (or 0 for pi d^2 / 4)");
  if (reference_length != 0)
    require(std::isfinite(reference_length) && reference_length > 0,
            field + ".reference_length", reference_length,
            "a reference length > 0 m (or 0 for the maximum diameter)");
}

}  // namespace storesep::geometry
