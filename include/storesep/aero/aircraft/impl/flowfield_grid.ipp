#pragma once
/// @file
/// Definitions of `flowfield_grid.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/flowfield_grid.hpp"

#include <cmath>

namespace storesep::aero::aircraft {

STORESEP_DECL grid_box store_path_box(const Eigen::Vector3d& carriage_cg_A, double store_length,
                                      double drop_distance, double lateral_half_width,
                                      double aft_drift, double margin) {
  require(carriage_cg_A.allFinite(), "grid.carriage_cg_A", "non-finite", "finite coordinates [m]");
  require(std::isfinite(store_length) && store_length > 0.0, "grid.store_length", store_length,
          "a store length > 0 m");
  require(std::isfinite(drop_distance) && drop_distance > 0.0, "grid.drop_distance", drop_distance,
          "an expected drop distance > 0 m");
  require(std::isfinite(lateral_half_width) && lateral_half_width >= 0.0, "grid.lateral_half_width",
          lateral_half_width, "a lateral half-width >= 0 m");
  require(std::isfinite(aft_drift) && aft_drift >= 0.0, "grid.aft_drift", aft_drift, "an aft drift >= 0 m");
  require(std::isfinite(margin) && margin >= 0.0, "grid.margin", margin, "a margin >= 0 m");
  grid_box b;
  b.lower_A = carriage_cg_A +
              Eigen::Vector3d(-store_length - aft_drift - margin, -lateral_half_width - margin, -margin);
  b.upper_A = carriage_cg_A +
              Eigen::Vector3d(store_length + margin, lateral_half_width + margin, drop_distance + margin);
  return b;
}

}  // namespace storesep::aero::aircraft
