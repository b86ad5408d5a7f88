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
/// limits are ±½): the caller adds the side it wants. "On the plane" means |(P − c)·n| ≤
/// 1e-12 (diameter + max|c_i|), the round-off of a point computed in another frame. On the plane
/// outside the edges φ_μ is exactly 0 and the normal source velocity 0 (exactly in the panel
/// frame; its global components carry the frame's round-off). Points on an edge are not evaluated
/// (the edge logarithm is infinite there).
///
/// Near field: exact closed forms in the panel frame (l, m, n), per edge k from corner a to b
/// with ξ, η the in-plane components of Q − P, r_k = |Q_k − P|, d the edge length,
/// L_k = ln((r_a + r_b + d)/(r_a + r_b − d)) = ∫_edge ds/r:
///   ∫ dS/r = Σ_k a_k L_k − z Ω  (a_k the distance of P's foot to the edge line, positive inside;
///            Hess & Smith; Katz & Plotkin eq. 10.89),
///   ∇φ_σ = (1/4π) (Σ ν_x L_k, Σ ν_y L_k, Ω)  (ν the edge's outward in-plane normal; K&P 10.90),
///   Ω by the fan of triangles about P's foot (van Oosterom & Strackee 1983), one atan2 per panel,
///   ∇φ_μ = the vortex ring of circulation −1 counter-clockwise about n (Biot–Savart of the edges;
///   K&P §10.4.2 with this sign convention).
/// Near an edge r_a + r_b − d and the vortex segment's r_a r_b + q_a·q_b are formed from
/// |q_a × q_b|² without cancellation: full precision (measured ≤ 2e-14) down to 1e-8 edge lengths
/// from an edge, where the textbook difference would have lost all digits.
/// Far field, |P − c| > far_field_factor × diameter: the multipole expansion about the centroid c
/// to the quadrupole (the dipole term vanishes about c): point source A and point doublet A n
/// plus the second moments' terms. The switch distance and its error are documented on
/// `default_far_field_factor`.
///
/// Cost (benchmarks/aero_panel_kernel_bench.cpp, GCC 12 -O3, one core of a 2.1 GHz Xeon, CPU
/// time; the machine was shared, so ±50 %): near field potential_at ≈ 80 ns, velocity_at ≈ 100 ns
/// (the 4 logarithms and the atan2 are 2/3 of it); far field ≈ 7 ns and 15 ns; a 3,000-panel
/// potential matrix pair (9e6 calls, 7 % near) 0.2 s (quiet) to 0.7 s (loaded) on one core.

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
  /// Second moments of area about the centroid in (l, m): (∫l² dS, ∫lm dS, ∫m² dS) [m⁴], for the
  /// far field's quadrupole term (zero: the far field is the monopole alone).
  Eigen::Vector3d second_moments = Eigen::Vector3d::Zero();

  /// A flat panel from 3 or 4 corners: a non-planar quadrilateral is projected onto its mean
  /// plane (normal along the cross product of the diagonals, through the corners' mean), as
  /// Hess and Smith do; the centroid is the area centroid of the projected polygon, l the unit
  /// direction of the first edge of non-zero length (corner 0 to 1 unless they coincide),
  /// m = n × l. A quadrilateral with two equal corners is its triangle. Throws invalid_input for
  /// a count other than 3 or 4, non-finite corners or a zero area.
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

/// The multipole switch distance in panel diameters. At 5 diameters the monopole + quadrupole
/// differs from the closed forms by at most (measured over 2,000 directions; square / slender
/// 10:1 quad / triangle, tests/aero_panel/influence_test.cpp "the multipole switch"):
///   φ_σ: 5.5e-6 / 1.9e-5 / 4.5e-5 relative;
///   φ_μ: 2.0e-5 / 4.0e-5 / 9.6e-5 of A/(4πR²) (its largest value at that distance);
///   ∇φ_σ: 2.8e-5 / 9.5e-5 / 1.8e-4 relative;  ∇φ_μ: 7.1e-5 / 1.5e-4 / 2.4e-4 of 2A/(4πR³).
/// The error falls as (diameter/R)³ (triangle) to (diameter/R)⁴ (centro-symmetric quads). The
/// monopole alone errs by 1e-3 to 3e-3 in φ_σ there (20 to 300 times more) and would save only
/// the quadrupole's ~25 flops per call.
inline constexpr double default_far_field_factor = 5.0;

/// Potentials at `point` of panel `p` (exact inside far_field_factor × diameter, else multipole;
/// far_field_factor = ∞: always exact).
STORESEP_DECL potential_influence potential_at(const panel_geometry& p, const Eigen::Vector3d& point,
                                               double far_field_factor = default_far_field_factor);

/// Velocities at `point` of panel `p`.
STORESEP_DECL velocity_influence velocity_at(const panel_geometry& p, const Eigen::Vector3d& point,
                                             double far_field_factor = default_far_field_factor);

}  // namespace storesep::aero::panel

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/panel/impl/influence.ipp"
#endif
