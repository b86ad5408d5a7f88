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
inline std::vector<lattice_panel> build_lattice_panels(const geometry::lifting_surface& s,
                                                       int surface_index) {
  const std::vector<double> eta = s.spanwise_nodes();
  const std::vector<double> f = s.chordwise_nodes();
  std::vector<lattice_panel> panels;
  panels.reserve((eta.size() - 1) * (f.size() - 1) * (s.mirrored ? 2 : 1));
  for (std::size_t k = 0; k + 1 < eta.size(); ++k) {
    const double e0 = eta[k], e1 = eta[k + 1], em = 0.5 * (e0 + e1);
    for (std::size_t r = 0; r + 1 < f.size(); ++r) {
      const double f0 = f[r], f1 = f[r + 1], df = f1 - f0;
      lattice_panel p;
      p.surface = surface_index;
      p.column = static_cast<int>(k);
      p.row = static_cast<int>(r);
      p.eta = em;
      const Eigen::Vector3d c00 = s.surface_point(e0, f0), c01 = s.surface_point(e1, f0);
      const Eigen::Vector3d c10 = s.surface_point(e0, f1), c11 = s.surface_point(e1, f1);
      p.bound_a = s.surface_point(e0, f0 + 0.25 * df);
      p.bound_b = s.surface_point(e1, f0 + 0.25 * df);
      const double fc = f0 + 0.75 * df;
      p.control_point = 0.5 * (s.surface_point(e0, fc) + s.surface_point(e1, fc));
      const Eigen::Vector3d chord_vec =
          0.5 * (c10 + c11) - 0.5 * (c00 + c01);  // mid-span, LE → TE of the panel
      p.chord = chord_vec.norm();
      p.chord_direction = chord_vec / p.chord;
      p.width = (p.bound_b - p.bound_a).norm();
      const Eigen::Vector3d n0 = (c11 - c00).cross(c01 - c10).normalized();
      p.normal = (n0 - s.camber_slope(em, fc) * p.chord_direction).normalized();
      const double fm = f0 + 0.5 * df;
      p.source_a = s.surface_point(e0, fm);
      p.source_b = s.surface_point(e1, fm);
      p.thickness_change = s.half_thickness(em, f1) - s.half_thickness(em, f0);
      panels.push_back(p);
    }
  }
  if (s.mirrored) {
    const std::size_t n = panels.size();
    for (std::size_t i = 0; i < n; ++i) {
      lattice_panel m = panels[i];
      m.mirrored = true;
      m.bound_a = mirror_in_y(panels[i].bound_b);
      m.bound_b = mirror_in_y(panels[i].bound_a);
      m.control_point = mirror_in_y(panels[i].control_point);
      m.normal = mirror_in_y(panels[i].normal);
      m.chord_direction = mirror_in_y(panels[i].chord_direction);
      m.source_a = mirror_in_y(panels[i].source_b);
      m.source_b = mirror_in_y(panels[i].source_a);
      panels.push_back(m);
    }
  }
  return panels;
}

}  // namespace storesep::aero::aircraft
