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

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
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
inline double body_station_fraction(int k, int n) {
  const double f = static_cast<double>(k) / n;
  return f - std::sin(2.0 * std::numbers::pi * f) / (4.0 * std::numbers::pi);
}

/// Axial segments of every body (`body_station_fraction` spacing).
inline std::vector<body_segment> discretise_bodies(const std::vector<geometry::placed_body>& bodies,
                                                   int segments_per_body) {
  std::vector<body_segment> out;
  for (std::size_t ib = 0; ib < bodies.size(); ++ib) {
    const geometry::placed_body& B = bodies[ib];
    const double L = B.shape.length();
    for (int k = 0; k < segments_per_body; ++k) {
      body_segment s;
      s.body = static_cast<int>(ib);
      s.station_a = L * body_station_fraction(k, segments_per_body);
      s.station_b = L * body_station_fraction(k + 1, segments_per_body);
      s.a = B.axis_point(s.station_a);
      s.b = B.axis_point(s.station_b);
      // 3-point Gauss–Legendre mean of S over the segment
      const double m = 0.5 * (s.station_a + s.station_b), h = 0.5 * (s.station_b - s.station_a);
      const double g = std::sqrt(0.6);
      s.mean_area = (5.0 * B.shape.area(m - g * h) + 8.0 * B.shape.area(m) +
                     5.0 * B.shape.area(m + g * h)) / 18.0;
      s.area_change = B.shape.area(s.station_b) - B.shape.area(s.station_a);
      out.push_back(s);
    }
  }
  return out;
}

/// A unit vector perpendicular to a (unit) axis.
inline Eigen::Vector3d perpendicular_to(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d t = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  return axis.cross(t).normalized();
}

/// Line-source strengths (per unit stretched length) of every segment for the three unit
/// freestreams u∞ = x̂, ŷ, ẑ (columns); the strengths for any u∞ are `result * u∞`.
/// `sources` must hold the segments' stretched geometry (element k = segment k).
inline Eigen::MatrixXd body_source_strengths(const std::vector<geometry::placed_body>& bodies,
                                             const std::vector<body_segment>& segments,
                                             const detail::line_source_elements& sources,
                                             const gothert_frame& frame, body_source_method method) {
  const Eigen::Index n = static_cast<Eigen::Index>(segments.size());
  Eigen::MatrixXd unit(n, 3);
  if (method == body_source_method::slender_body) {
    for (Eigen::Index k = 0; k < n; ++k) {
      const body_segment& s = segments[static_cast<std::size_t>(k)];
      const Eigen::Vector3d aft = bodies[static_cast<std::size_t>(s.body)].aft_direction_A();
      unit.row(k) = (s.area_change / (s.station_b - s.station_a)) * aft.transpose();
    }
    return unit;
  }
  // surface tangency: least squares over 3 stations × 4 azimuths per segment, regularised
  // towards the slender-body strengths (Tikhonov, see the file comment)
  const int azimuths = 4, stations = 3;
  const int per_segment = azimuths * stations;
  Eigen::MatrixXd A(per_segment * n + n, n);
  Eigen::MatrixXd rhs(per_segment * n + n, 3);
  Eigen::VectorXd row(sources.padded());
  for (Eigen::Index k = 0; k < n; ++k) {
    const body_segment& s = segments[static_cast<std::size_t>(k)];
    const geometry::placed_body& B = bodies[static_cast<std::size_t>(s.body)];
    const Eigen::Vector3d aft = B.aft_direction_A();
    const Eigen::Vector3d e1 = perpendicular_to(aft), e2 = aft.cross(e1);
    for (int st = 0; st < stations; ++st) {
      const double xi = s.station_a + (st + 0.5) / stations * (s.station_b - s.station_a);
      const double r = B.shape.radius(xi), slope = B.shape.slope(xi);
      for (int j = 0; j < azimuths; ++j) {
        const double phi = 2.0 * std::numbers::pi * j / azimuths;
        const Eigen::Vector3d radial = std::cos(phi) * e1 + std::sin(phi) * e2;
        const Eigen::Vector3d p = B.axis_point(xi) + r * radial;
        const Eigen::Vector3d normal = (radial - slope * aft) / std::sqrt(1.0 + slope * slope);
        detail::normal_wash_row(sources, frame.to_stretched(p), frame.normal_weight(normal), row.data());
        const Eigen::Index i = per_segment * k + stations * j + st;
        A.row(i) = row.head(n).transpose();
        rhs.row(i) = -(aft.dot(normal)) * aft.transpose();
      }
    }
  }
  const Eigen::MatrixXd prior = body_source_strengths(bodies, segments, sources, frame, body_source_method::slender_body);
  const double lambda = 1e-3 * A.topRows(per_segment * n).cwiseAbs().colwise().maxCoeff().mean();
  A.bottomRows(n) = lambda * Eigen::MatrixXd::Identity(n, n);
  rhs.bottomRows(n) = lambda * prior;
  unit = A.colPivHouseholderQr().solve(rhs);
  return unit;
}

}  // namespace storesep::aero::aircraft
