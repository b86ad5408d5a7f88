#pragma once
/// @file
/// The two ejector pistons of the WL/AD generic store (report 003 Table 1 and D.5; report 001
/// Table 1 in SI), built from the report's imperial numbers:
///
/// | piston          | station (aft of nose) | height above the axis | force (down) |
/// |-----------------|-----------------------|-----------------------|--------------|
/// | forward piston  | 4.06 ft               | 0.8333 ft (top of the store) | 2400 lbf |
/// | aft piston      | 5.73 ft               | 0.8333 ft             | 9600 lbf |
///
/// stroke 0.33 ft in pylon z (report 003 D.5: ZEJCT = 0.33; appendix C also uses 0.40 and
/// 0.42 ft). In report 003 D.5's CFD Body axes relative to the CG (4.65 ft aft of the nose) the
/// same data read XE1B = −0.59, ZE1B = 0.8333, EFZ1B = −2400; XE2B = 1.08, ZE2B = 0.8333,
/// EFZ2B = −9600 (x rearward, z up).
///
/// The points are given relative to the nose on the store axis, so the store's mass properties
/// must use the nose as their reference point (`cg_from_reference_B` = (−4.65 ft, 0, 0)), as
/// `generic_store_mass_properties()` (dynamics/generic_store_mass_properties.hpp) does.

#include "storesep/core/units.hpp"
#include "storesep/ejectors/piston_ejector.hpp"

namespace storesep::ejectors {

/// The generic store's pistons; events "forward piston cut-off" and "aft piston cut-off".
/// @param[in] stroke_ft  stroke length [ft] (report 003: 0.33; appendix C: 0.40, 0.42)
template <class Scalar, class Motion = environment::steady_flight<Scalar>>
piston_ejector<Scalar, Motion> generic_store_ejector(double stroke_ft = 0.33, Motion motion = {}) {
  using namespace units;
  using P = piston<Scalar>;
  const Scalar top = Scalar(-feet(0.8333333));  // body z is down: the top of the store is at −r
  const Scalar stroke = Scalar(feet(stroke_ft));
  std::vector<P> pistons{
      P::constant_force("forward piston", vec3<Scalar>(Scalar(-feet(4.06)), Scalar(0), top),
                        vec3<Scalar>(Scalar(0), Scalar(0), Scalar(lbf(2400.0))), stroke),
      P::constant_force("aft piston", vec3<Scalar>(Scalar(-feet(5.73)), Scalar(0), top),
                        vec3<Scalar>(Scalar(0), Scalar(0), Scalar(lbf(9600.0))), stroke)};
  return piston_ejector<Scalar, Motion>(std::move(pistons), std::move(motion));
}

}  // namespace storesep::ejectors
