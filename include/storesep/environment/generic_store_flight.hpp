#pragma once
/// @file
/// The flight condition of the generic store's release (report 003 D.5, the WL/AD test of
/// report 001): M 0.95, V∞ = 961.3 ft/s, ρ∞ = 0.0010292 slug/ft³, level flight at α = β = 0.

#include "storesep/core/units.hpp"
#include "storesep/environment/flight_condition.hpp"

namespace storesep {

/// Report 003 D.5's freestream, in SI.
template <class Scalar = double>
flight_condition<Scalar> generic_store_flight() {
  using namespace units;
  flight_condition<Scalar> f;
  f.density = Scalar(0.0010292 * slug_per_foot3);
  f.airspeed = Scalar(feet(961.3));
  f.speed_of_sound = f.airspeed / Scalar(0.95);
  return f;
}

}  // namespace storesep
