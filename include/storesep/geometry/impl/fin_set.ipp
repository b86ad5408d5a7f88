#pragma once
/// @file
/// Definitions of `fin_set.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/fin_set.hpp"

#include <cmath>

namespace storesep::geometry {

STORESEP_DECL void fin_set::validate(const std::string& field) const {
  require(count >= 1 && count <= 8, field + ".count", count, "1 to 8 fins");
  const auto& p = planform;
  require(std::isfinite(p.root_chord) && p.root_chord > 0, field + ".root_chord", p.root_chord,
          "a root chord > 0 m");
  require(std::isfinite(p.tip_chord) && p.tip_chord >= 0, field + ".tip_chord", p.tip_chord,
          "a tip chord >= 0 m");
  require(p.tip_chord <= p.root_chord * 1.0000001, field + ".tip_chord", p.tip_chord,
          "a tip chord no longer than the root chord");
  require(std::isfinite(p.semispan) && p.semispan > 0, field + ".semispan", p.semispan,
          "a semispan > 0 m");
  require(std::abs(p.leading_edge_sweep) < 1.5, field + ".leading_edge_sweep",
          p.leading_edge_sweep, "|sweep| < 86 deg (radians)");
  require(root_leading_edge_station >= 0, field + ".root_leading_edge_station",
          root_leading_edge_station, "a station >= 0 m aft of the nose");
}

}  // namespace storesep::geometry
