#pragma once
/// @file
/// Influence integrals of a flat panel of constant source density σ and constant doublet
/// density μ (Hess & Smith, Prog. Aero. Sci. 8, 1967; Katz & Plotkin, "Low-Speed
/// Aerodynamics", 2nd ed., §10.4.1–10.4.2; report 000 eq. 11's B and C).
///
/// Definitions (per unit strength; r = |P − Q|, Q on the panel S, n its unit normal):
///   source potential   φ_σ(P) = −(1/4π) ∫_S dS / r                        (report 000 K_σ)
///   doublet potential  φ_μ(P) = +(1/4π) ∫_S n·(P − Q) / r³ dS             (= Ω/4π, the signed
///                                                                           solid angle)
/// and their gradients (velocities). A positive σ is an outflow; φ_μ jumps by +1 from the back
/// (−n) side to the front (+n) side. On the panel's own plane inside its edges the functions
/// return principal values: φ_μ = 0 (the limits are ±½) and the normal source velocity 0 (the
/// limits are ±½): the caller adds the side it wants. Points on an edge are not evaluated.
///
/// Near field: exact closed forms (Katz & Plotkin eqs. 10.89–10.90, 10.105, 10.107–10.109 with
/// the Hess–Smith arctangent form of the solid angle). Far field, |P − c| > far_field_factor ×
/// diameter: point source of strength A and point doublet A n at the centroid c (first term of
/// the multipole expansion about c, whose dipole term vanishes); the switch distance and the
/// error it costs are documented on `default_far_field_factor`.

#include <Eigen/Core>
#include <array>

#include "storesep/core/config.hpp"

namespace storesep::aero::panel {

/// Geometry of one flat panel, in the frame the influence is evaluated in (the Göthert-stretched
/// frame when compressible).
struct panel_geometry {
  std::array<Eigen::Vector3d, 4> corners{};  ///< counter-clockwise seen from +n; a triangle uses 3
  int corner_count = 4;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit
  Eigen::Vector3d tangent_l = Eigen::Vector3d::UnitX();  ///< unit, in the panel plane
  Eigen::Vector3d tangent_m = Eigen::Vector3d::UnitY();  ///< n × l
  double area = 0.0;
  double diameter = 0.0;  ///< twice the largest corner distance from the centroid

  /// A flat panel from 3 or 4 corners: a non-planar quadrilateral is projected onto its mean
  /// plane (normal along the cross product of the diagonals, through the corners' mean), as
  /// Hess and Smith do; the centroid is the area centroid of the projected polygon.
  STORESEP_DECL static panel_geometry from_corners(const Eigen::Vector3d* corners, int count);
};

struct potential_influence {
  double source = 0.0;   ///< φ_σ per unit σ
  double doublet = 0.0;  ///< φ_μ per unit μ
};

struct velocity_influence {
  Eigen::Vector3d source = Eigen::Vector3d::Zero();   ///< ∇φ_σ per unit σ
  Eigen::Vector3d doublet = Eigen::Vector3d::Zero();  ///< ∇φ_μ per unit μ (a vortex ring)
};

/// The multipole switch distance in panel diameters.
inline constexpr double default_far_field_factor = 5.0;

/// Potentials at `point` of panel `p` (exact inside far_field_factor × diameter, else multipole).
STORESEP_DECL potential_influence potential_at(const panel_geometry& p, const Eigen::Vector3d& point,
                                               double far_field_factor = default_far_field_factor);

/// Velocities at `point` of panel `p`.
STORESEP_DECL velocity_influence velocity_at(const panel_geometry& p, const Eigen::Vector3d& point,
                                             double far_field_factor = default_far_field_factor);

}  // namespace storesep::aero::panel

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/panel/impl/influence.ipp"
#endif
