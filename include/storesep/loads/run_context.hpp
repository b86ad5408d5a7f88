#pragma once
/// @file
/// What policies see once, before the first step (`initialise` hook).

#include "storesep/core/state.hpp"
#include "storesep/dynamics/mass_properties.hpp"
#include "storesep/environment/flight_condition.hpp"

namespace storesep {

template <class Scalar>
struct run_context {
  const flight_condition<Scalar>& flight;
  const mass_properties<Scalar>& store;
  /// State at carriage, before any policy adjusts it (W origin = CG at carriage).
  const rigid_body_state<Scalar>& carriage;
  Scalar start_time = Scalar(0);
};

}  // namespace storesep
