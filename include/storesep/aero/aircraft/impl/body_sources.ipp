#pragma once
/// @file
/// Definitions of `body_sources.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/body_sources.hpp"

#include <Eigen/QR>
#include <cmath>
#include <numbers>

namespace storesep::aero::aircraft {

STORESEP_DECL double body_station_fraction(int k, int n) {
  const double f = static_cast<double>(k) / n;
  return f - std::sin(2.0 * std::numbers::pi * f) / (4.0 * std::numbers::pi);
}

STORESEP_DECL std::vector<body_segment> discretise_bodies(const std::vector<geometry::placed_body>& bodies,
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

STORESEP_DECL Eigen::Vector3d perpendicular_to(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d t = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  return axis.cross(t).normalized();
}

STORESEP_DECL Eigen::MatrixXd body_source_strengths(const std::vector<geometry::placed_body>& bodies,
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
