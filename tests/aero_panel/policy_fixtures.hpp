#pragma once
// Shared fixtures of the panel-method policy tests (panel_flowfield, moving_store, panel_aero):
// the WL/AD wing and pylon (aero/aircraft/wlad_configuration.hpp, starboard half, few lattice
// strips so the paneling is coarse) and the generic finned store (aero/store/generic_store.hpp),
// paneled coarsely so that every solve takes milliseconds.

#include <Eigen/Geometry>
#include <cmath>

#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/store/generic_store.hpp"

namespace storesep::test {

inline aero::aircraft::aircraft_configuration coarse_wlad() {
  aero::aircraft::wlad_options o;
  o.mirrored = false;
  o.wing_spanwise_panels = 6;
  o.pylon_spanwise_panels = 2;
  return aero::aircraft::wlad_wing_pylon(o);
}

/// A coarse paneling: 4 chordwise panels per side, the surfaces' own spanwise counts, a 12 × 8
/// store body and thin fins of 2 × 1 panels.
inline aero::panel::paneling_options coarse_paneling() {
  aero::panel::paneling_options p;
  p.body.axial = 12;
  p.body.circumferential = 8;
  p.surface.chordwise = 4;
  p.surface.spanwise = 0;
  p.surface.tip_rings = 1;
  p.fins.chordwise = 2;
  p.fins.spanwise = 1;
  return p;
}

/// The store's CG at carriage under the pylon (wlad_dimensions::store_cg_at_carriage_A).
inline Eigen::Vector3d carriage_cg_A() { return aero::aircraft::wlad_dimensions{}.store_cg_at_carriage_A(); }

}  // namespace storesep::test
