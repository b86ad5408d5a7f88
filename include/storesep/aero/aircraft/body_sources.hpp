#pragma once
/// @file
/// Bodies of revolution (fuselage, racks, neighbouring stores) as axial singularity lines
/// (report 002, "Circular Fuselage, Stores, and Ejector Racks"):
///  - volume: piecewise-constant line sources on the axis. Their strengths come either from
///    flow tangency at points on the body surface (the report's method; `surface_tangency`) or
///    from slender-body theory (`slender_body`, m = U_a dS/dξ, Ward, "Linearized Theory of
///    Steady High-Speed Flow", 1955);
///  - incidence: piecewise-constant line doublets on the axis with the slender-body strength
///    μ = 2 S(ξ) U_c, U_c the crossflow (component of the freestream normal to the axis): far
///    from the segment ends this is the 2-D doublet a²U_c·ρ/ρ² that makes the circle of radius
///    a a streamline of the crossflow (report 002: "two-dimensional doublets placed on the axis
///    account for angle of incidence").
/// The segments are spaced half uniformly, half by cosine (`body_station_fraction`).
///
/// Surface tangency: for the axial flow U_a â (â the aft axis direction) the condition
/// (U_a â + q)·n = 0 with n = (ρ̂ − r′ â)/√(1 + r′²) is imposed in the least-squares sense at
/// three stations per segment (1/6, 1/2, 5/6 of its length) on four azimuths (0°, 90°, 180°,
/// 270°). An axial source line's tangency problem is an integral equation of the first kind
/// (ill-posed: bodies with slope or curvature jumps have no exact axial source distribution), so
/// the overdetermined least squares is regularised towards the slender-body strengths m_sb
/// (Tikhonov): minimise |A m − b|² + λ² |m − m_sb|² with λ = 10⁻³ × the mean of A's column
/// maxima. All bodies are solved together, so body–body interference in axial flow is included.
/// The lifting surfaces' influence on the body strengths is not fed back (one-way coupling: the
/// bodies' velocities enter the lattice's tangency, not the reverse). A truncated base leaves a
/// net source U_a S_base: the body continues as a semi-infinite cylindrical wake of the base
/// radius.
/// Accuracy of the tangency solve: see tests/aero_aircraft/body_sources_test.cpp.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
#include "storesep/core/config.hpp"
#include "storesep/geometry/placed_body.hpp"

namespace storesep::aero::aircraft {

enum class body_source_method { surface_tangency, slender_body };

/// One axial segment of a body (physical coordinates).
struct body_segment {
  int body = 0;
  double station_a = 0.0, station_b = 0.0;  ///< ξ at the ends [m]
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  ///< axis ends [m]
  double mean_area = 0.0;    ///< mean of S(ξ) over the segment [m²]
  double area_change = 0.0;  ///< S(ξ_b) − S(ξ_a) [m²]
};

/// Segment end k of n as a fraction of the body length: half uniform, half cosine
/// (η = k/n − sin(2πk/n)/(4π)), which halves the end segments without making them much
/// shorter than the local radius (very short segments make the tangency solve ill-conditioned).
STORESEP_DECL double body_station_fraction(int k, int n);

/// Axial segments of every body (`body_station_fraction` spacing).
STORESEP_DECL std::vector<body_segment> discretise_bodies(const std::vector<geometry::placed_body>& bodies,
                                                          int segments_per_body);

/// A unit vector perpendicular to a (unit) axis.
STORESEP_DECL Eigen::Vector3d perpendicular_to(const Eigen::Vector3d& axis);

/// Line-source strengths (per unit stretched length) of every segment for the three unit
/// freestreams u∞ = x̂, ŷ, ẑ (columns); the strengths for any u∞ are `result * u∞`.
/// `sources` must hold the segments' stretched geometry (element k = segment k).
STORESEP_DECL Eigen::MatrixXd body_source_strengths(const std::vector<geometry::placed_body>& bodies,
                                                    const std::vector<body_segment>& segments,
                                                    const detail::line_source_elements& sources,
                                                    const gothert_frame& frame, body_source_method method);

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/body_sources.ipp"
#endif
