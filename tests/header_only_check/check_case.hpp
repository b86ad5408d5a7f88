#pragma once
// The case both translation units evaluate: a flat-plate rectangular wing of aspect ratio 6
// (both sides), 4 × 12 panels per side, at M = 0.3.

#include "headers.hpp"

namespace storesep::header_only_check {

inline aero::aircraft::aircraft_model rectangular_wing_model() {
  aero::aircraft::aircraft_configuration c;
  geometry::lifting_surface w = geometry::lifting_surface::trapezoidal_wing(
      "wing", Eigen::Vector3d::Zero(), 1.0, 1.0, 3.0, 0.0, 0.0, geometry::airfoil_section::flat_plate(), true);
  w.chordwise_panels = 4;
  w.spanwise_panels = 12;
  c.surfaces.push_back(w);
  return aero::aircraft::aircraft_model(c, 0.3);
}

constexpr double airspeed = 100.0;  // [m/s]
constexpr double alpha = 0.07;      // [rad]

/// Defined in b.cpp: C_L and the perturbation velocity 1 m below the wing's mid-chord.
double lift_coefficient_in_b();
Eigen::Vector3d velocity_below_wing_in_b();

}  // namespace storesep::header_only_check
