#pragma once
/// @file
/// The mass properties of the WL/AD generic store (report 003 Table 1; report 001 Table 1),
/// converted from the report's imperial numbers: weight 2000 lbf, Ixx = 20 and Iyy = Izz = 360
/// slug ft², no products of inertia, CG 4.65 ft aft of the nose.
///
/// The reference point is the nose on the store axis (`cg_from_reference_B` = (−4.65 ft, 0, 0)),
/// the point `ejectors::generic_store_ejector()` and `aero::generic_store_geometry()` give their
/// stations from, so the three go together.

#include <Eigen/Core>

#include "storesep/core/units.hpp"
#include "storesep/dynamics/mass_properties.hpp"

namespace storesep {

/// The generic store of report 003 Table 1, in SI, with the nose as reference point.
template <class Scalar = double>
mass_properties<Scalar> generic_store_mass_properties() {
  using namespace units;
  const double m = lbf(2000.0) / standard_gravity;  // 2000 lbf / g0 = 62.16 slug = 907.2 kg
  return mass_properties<Scalar>::from_products(Scalar(m), Scalar(slug_ft2(20)), Scalar(slug_ft2(360)),
                                                Scalar(slug_ft2(360)), Scalar(0), Scalar(0), Scalar(0),
                                                vec3<Scalar>(Scalar(-feet(4.65)), Scalar(0), Scalar(0)));
}

}  // namespace storesep
