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

#include "storesep/core/config.hpp"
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
  double penetration(const Eigen::Vector3d& p) const;
};

struct clearance_report {
  double penetration = -1.0;  ///< largest depth of a surface sample inside the body [m]
  std::string surface;        ///< the surface it belongs to
  bool mirrored_side = false;
  Eigen::Vector3d point_A = Eigen::Vector3d::Zero();
};

/// The deepest penetration of any sample of `surfaces` into the store body.
STORESEP_DECL clearance_report carriage_interference(const placed_store_body& store,
                                                     const std::vector<lifting_surface>& surfaces,
                                                     int span_samples = 64, int chord_samples = 48);

/// @throws invalid_input naming `field` (the carriage position) when a surface reaches more than
///         `tolerance` [m] into the store body at carriage.
STORESEP_DECL void require_carriage_clearance(const placed_store_body& store, const std::vector<lifting_surface>& surfaces,
                                              const std::string& field, double tolerance = 1e-3);

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/carriage_clearance.ipp"
#endif
