#pragma once
/// @file
/// Clearance of a carried store from the aircraft's lifting surfaces (pylon lower edge, wing):
/// a store whose body reaches into a pylon or a wing at carriage is a geometry input error
/// (report 002 places the store below its pylon; the WL/AD store's top touches the pylon's
/// lower edge, `aero/aircraft/wlad_configuration.hpp`).
///
/// Method: each surface (both sides of a mirrored one) is sampled on its chord surface and on
/// its two thickness surfaces, p ± z_t n̂ (n̂ = chord × span direction, z_t the lofted
/// half-thickness), at `span_samples` × `chord_samples` stations; a sample inside the body of
/// revolution (axial station ξ ∈ (0, l), distance from the axis below r(ξ)) penetrates it by
/// r(ξ) − distance. The largest penetration is reported. Touching (penetration within the
/// tolerance) is clearance. The fins are not checked (they are thin and, on a tail-finned
/// store, usually aft of the pylon), nor are bodies (fuselage, racks).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/core/error.hpp"
#include "storesep/geometry/body_of_revolution.hpp"
#include "storesep/geometry/lifting_surface.hpp"

namespace storesep::geometry {

/// The store's body placed in A: nose tip and the unit vector pointing aft along its axis.
struct placed_store_body {
  const body_of_revolution* body = nullptr;
  Eigen::Vector3d nose_A = Eigen::Vector3d::Zero();
  Eigen::Vector3d aft_A = Eigen::Vector3d(-1.0, 0.0, 0.0);

  /// How deep point p lies inside the body [m] (≤ 0: outside).
  double penetration(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - nose_A;
    const double xi = d.dot(aft_A);
    if (!(xi > 0.0 && xi < body->length())) return -1.0;
    return body->radius(xi) - (d - xi * aft_A).norm();
  }
};

struct clearance_report {
  double penetration = -1.0;  ///< largest depth of a surface sample inside the body [m]
  std::string surface;        ///< the surface it belongs to
  bool mirrored_side = false;
  Eigen::Vector3d point_A = Eigen::Vector3d::Zero();
};

/// The deepest penetration of any sample of `surfaces` into the store body.
inline clearance_report carriage_interference(const placed_store_body& store,
                                              const std::vector<lifting_surface>& surfaces,
                                              int span_samples = 64, int chord_samples = 48) {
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

/// @throws invalid_input naming `field` (the carriage position) when a surface reaches more than
///         `tolerance` [m] into the store body at carriage.
inline void require_carriage_clearance(const placed_store_body& store, const std::vector<lifting_surface>& surfaces,
                                       const std::string& field, double tolerance = 1e-3) {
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
