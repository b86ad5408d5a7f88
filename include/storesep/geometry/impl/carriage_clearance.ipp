#pragma once
/// @file
/// Definitions of `carriage_clearance.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/carriage_clearance.hpp"

#include <sstream>

namespace storesep::geometry {

STORESEP_DECL double placed_store_body::penetration(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - nose_A;
  const double xi = d.dot(aft_A);
  if (!(xi > 0.0 && xi < body->length())) return -1.0;
  return body->radius(xi) - (d - xi * aft_A).norm();
}

STORESEP_DECL clearance_report carriage_interference(const placed_store_body& store,
                                                     const std::vector<lifting_surface>& surfaces,
                                                     int span_samples, int chord_samples) {
  clearance_report worst;
  for (const lifting_surface& w : surfaces) {
    std::vector<double> etas;
    for (int k = 0; k <= span_samples; ++k) etas.push_back(static_cast<double>(k) / span_samples);
    for (double e : w.section_stations()) etas.push_back(e);
    for (double eta : etas) {
      std::size_t strip;
      double t;
      w.locate(eta, strip, t);
      const Eigen::Vector3d span = w.strip_direction(strip);
      const Eigen::Vector3d chord = w.surface_point(eta, 1.0) - w.surface_point(eta, 0.0);
      const Eigen::Vector3d n = chord.cross(span).normalized();
      for (int k = 0; k <= chord_samples; ++k) {
        const double f = static_cast<double>(k) / chord_samples;
        const Eigen::Vector3d c = w.surface_point(eta, f);
        const double zt = w.half_thickness(eta, f);
        for (int side = 0; side < (w.mirrored ? 2 : 1); ++side)
          for (double s : {0.0, 1.0, -1.0}) {
            Eigen::Vector3d p = c + s * zt * n;
            if (side == 1) p.y() = -p.y();
            const double depth = store.penetration(p);
            if (depth > worst.penetration) worst = {depth, w.name, side == 1, p};
          }
      }
    }
  }
  return worst;
}

STORESEP_DECL void require_carriage_clearance(const placed_store_body& store, const std::vector<lifting_surface>& surfaces,
                                              const std::string& field, double tolerance) {
  const clearance_report r = carriage_interference(store, surfaces);
  if (r.penetration <= tolerance) return;
  const Eigen::Vector3d& p = r.point_A;
  std::ostringstream v;
  v.precision(4);
  v << "a store body that surface '" << r.surface << "'" << (r.mirrored_side ? " (mirrored side)" : "")
    << " reaches " << r.penetration << " m into, at (" << p.x() << ", " << p.y() << ", " << p.z() << ") m in A";
  std::ostringstream e;
  e.precision(4);
  e << "a store clear of the pylon and wing at carriage (its top at or below the pylon's lower edge, within "
    << tolerance << " m)";
  throw invalid_input(field, v.str(), e.str(), "the store is inside the aircraft: move the carriage position down (z is down in A)");
}

}  // namespace storesep::geometry
