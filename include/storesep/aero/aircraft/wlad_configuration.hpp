#pragma once
/// @file
/// The WL/AD generic wing/pylon configuration of the Eglin CTS test (report 003 §3.2.1:
/// clipped-delta wing, 45° leading-edge sweep, NACA 64A010 section; pylon with a symmetric
/// section with sharp tangent-ogive leading and trailing edges and constant thickness), at full
/// scale (the CTS test modelled a store 20 times the model's size).
///
/// The dimensions are approximations from the open literature, not the test article's
/// drawings. Every assumed value is listed here (full scale; model scale = ÷ 20):
///
/// | item | value | source / assumption |
/// |------|-------|---------------------|
/// | wing root chord c_r | 7.62 m (model 15 in) | open literature on the WL/AD model |
/// | wing tip chord c_t | 1.016 m (2 in), taper 0.133 | idem |
/// | wing semispan s | 6.604 m (13 in) | idem |
/// | leading-edge sweep | 45° | report 003 §3.2.1 (the trailing edge is then unswept: c_r = c_t + s tan 45°) |
/// | section | NACA 64A010, no camber, twist or dihedral | report 003 §3.2.1 |
/// | A-axes origin | wing apex (root leading edge), wing chord plane z = 0 | choice |
/// | pylon station | y = 3.302 m (mid-semispan) | assumed |
/// | pylon chord | 2.032 m (4 in), leading edge 0.838 m aft of the local wing leading edge | assumed |
/// | pylon depth | 0.3556 m (0.7 in) from the wing chord plane to the pylon's lower edge | assumed |
/// | pylon section | tangent-ogive/flat/tangent-ogive, 0.2032 m thick (t/c 0.10), ogive portions 25 % of the chord each | assumed (report 003: "no change in the section thickness along the pylon") |
/// | store | 3.02 m long, 0.508 m diameter, CG 1.417 m aft of its nose | report 003 Table 1 (the store is modelled elsewhere) |
/// | store carriage | store top on the pylon's lower edge, CG under the pylon's mid-chord | assumed |
/// | port dummy store (optional) | tangent-ogive nose 0.762 m, cylinder, conical boattail 0.508 m to a 0.127 m radius base | approximation of the generic store body |
/// The wing at this scale has S = 2 × 28.5 m², aspect ratio 3.06.

#include <Eigen/Core>
#include <cmath>

#include "storesep/aero/aircraft/aircraft_configuration.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/units.hpp"
#include "storesep/geometry/airfoil_section.hpp"
#include "storesep/geometry/lifting_surface.hpp"

namespace storesep::aero::aircraft {

/// Dimensions of the WL/AD configuration (full scale, SI) — see the table above.
struct wlad_dimensions {
  double root_chord = 7.62;
  double tip_chord = 1.016;
  double semispan = 6.604;
  double leading_edge_sweep = 45.0 * units::degree;
  double wing_thickness_ratio = 0.10;
  double pylon_station = 3.302;
  double pylon_chord = 2.032;
  double pylon_offset_from_wing_leading_edge = 0.8382;
  double pylon_depth = 0.3556;
  double pylon_thickness = 0.2032;
  double store_length = 3.02;
  double store_diameter = 0.508;
  double store_cg_from_nose = 1.417;

  /// Local wing leading-edge x at span station y (the leading edge runs aft at 45°) [m].
  double wing_leading_edge_x(double y) const { return -y * std::tan(leading_edge_sweep); }
  double pylon_leading_edge_x() const {
    return wing_leading_edge_x(pylon_station) - pylon_offset_from_wing_leading_edge;
  }
  /// Store CG at carriage in A: under the pylon mid-chord, store top on the pylon's lower edge.
  Eigen::Vector3d store_cg_at_carriage_A() const {
    return {pylon_leading_edge_x() - 0.5 * pylon_chord, pylon_station,
            pylon_depth + 0.5 * store_diameter};
  }
  /// Store nose tip at carriage in A.
  Eigen::Vector3d store_nose_at_carriage_A() const {
    return store_cg_at_carriage_A() + Eigen::Vector3d(store_cg_from_nose, 0.0, 0.0);
  }
};

struct wlad_options {
  bool mirrored = true;          ///< full span (the test article is a full-span wing)
  bool pylon = true;             ///< include the pylon(s)
  bool port_dummy_store = false; ///< the fixed dummy store at the mirrored carriage position
  int wing_chordwise_panels = 8;
  int wing_spanwise_panels = 20;  ///< per side
  int pylon_chordwise_panels = 6;
  int pylon_spanwise_panels = 4;
};

/// The WL/AD wing (and pylon) in A axes. The wing has a section at the pylon station so that
/// the pylon's root is a lattice edge of the wing.
STORESEP_DECL aircraft_configuration wlad_wing_pylon(const wlad_options& options = {},
                                                     const wlad_dimensions& d = {});

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/wlad_configuration.ipp"
#endif
