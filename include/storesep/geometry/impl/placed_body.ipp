#pragma once
/// @file
/// Definitions of `placed_body.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/placed_body.hpp"

namespace storesep::geometry {

STORESEP_DECL void placed_body::validate(const std::string& path) const {
  require(!shape.segments().empty() && shape.length() > 0.0, path + ".shape", shape.length(),
          "a profile with at least one segment (length > 0 m)");
  require(nose_A.allFinite(), path + ".nose_A", "non-finite", "finite coordinates [m]");
  require(nose_direction_A.allFinite() && nose_direction_A.norm() > 1e-12,
          path + ".nose_direction_A", nose_direction_A.norm(), "a non-zero direction vector");
}

}  // namespace storesep::geometry
