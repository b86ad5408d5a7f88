#pragma once
/// @file
/// Vortex-lattice panels of a lifting surface (physical geometry, A axes).
///
/// Each panel of the ruled chord surface carries (report 002 "Wing-Pylon"; Margason & Lamar,
/// NASA TN D-6142, 1971; Katz & Plotkin, "Low-Speed Aerodynamics", 2nd ed., ch. 12):
///  - a horseshoe vortex whose bound segment lies on the panel's quarter-chord line, from its
///    root-side edge (A) to its tip-side edge (B), with trailing legs parallel to −x_A;
///  - a control point at the three-quarter-chord point of the panel's mid-span line;
///  - the unit normal at the control point: the panel normal (diagonal cross product, which
///    carries dihedral and twist) tilted by the local mean-line slope, n = n₀ − (dz_c/dx) ĉ,
///    normalised (ĉ the unit chord direction);
///  - a thickness source line along the panel's mid-chord line (a source panel narrow in the
///    streamwise direction), with the change Δz_t of the half-thickness across the panel.
/// The normal points to the suction side of positive lift (up, −z, for a wing; +y for a
/// starboard pylon hanging down, ŝ = +z); a positive circulation gives a Kutta–Joukowski force
/// along it. Mirrored panels are reflected in y = 0 with their spanwise orientation reversed
/// (A ↔ B), so that their normals are the reflected normals and symmetric flight gives equal
/// circulations on both sides.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/geometry/lifting_surface.hpp"

namespace storesep::aero::aircraft {

struct lattice_panel {
  int surface = 0;        ///< index into the configuration's surfaces
  bool mirrored = false;  ///< on the image (port) side
  int column = 0;         ///< spanwise index, 0 at the root
  int row = 0;            ///< chordwise index, 0 at the leading edge
  Eigen::Vector3d bound_a = Eigen::Vector3d::Zero();        ///< [m]
  Eigen::Vector3d bound_b = Eigen::Vector3d::Zero();        ///< [m]
  Eigen::Vector3d control_point = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();        ///< unit, with camber
  Eigen::Vector3d chord_direction = -Eigen::Vector3d::UnitX();  ///< unit, LE → TE
  double chord = 0.0;  ///< panel chord (mid-span) [m]
  double width = 0.0;  ///< length of the bound segment [m]
  Eigen::Vector3d source_a = Eigen::Vector3d::Zero();  ///< thickness line, mid-chord [m]
  Eigen::Vector3d source_b = Eigen::Vector3d::Zero();
  double thickness_change = 0.0;  ///< Δz_t across the panel, trailing minus leading edge [m]
  double eta = 0.0;               ///< span station of the panel's mid-span line (0 root, 1 tip)
};

inline Eigen::Vector3d mirror_in_y(const Eigen::Vector3d& p) { return {p.x(), -p.y(), p.z()}; }

/// Panels of surface `s` (index `surface_index`), real side first (column-major, root to tip,
/// leading to trailing edge), then the mirrored side in the same order.
STORESEP_DECL std::vector<lattice_panel> build_lattice_panels(const geometry::lifting_surface& s,
                                                              int surface_index);

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/lattice_mesh.ipp"
#endif
