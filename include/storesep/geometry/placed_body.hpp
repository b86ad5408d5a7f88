#pragma once
/// @file
/// A body of revolution (fuselage, rack, neighbouring store) placed in aircraft axes A.
/// The profile's station ξ (metres aft of the nose tip, `body_of_revolution`) maps to the axis
/// point p(ξ) = nose_A − ξ n̂, where n̂ = `nose_direction_A` is the unit vector pointing from
/// the base towards the nose (the body's own +x axis; (1, 0, 0) for a body aligned with the
/// aircraft).

#include <Eigen/Core>
#include <string>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/geometry/body_of_revolution.hpp"

namespace storesep::geometry {

enum class body_kind { fuselage, rack, store };

struct placed_body {
  std::string name = "body";
  body_kind kind = body_kind::store;
  body_of_revolution shape{};
  Eigen::Vector3d nose_A = Eigen::Vector3d::Zero();                  ///< nose tip [m], A axes
  Eigen::Vector3d nose_direction_A = Eigen::Vector3d(1.0, 0.0, 0.0);  ///< base → nose (unit)
  /// Model the body's incidence to the local crossflow with axial doublets (report 002 does
  /// this for the fuselage; applying it to racks and stores is the same slender-body term).
  bool incidence_doublets = true;

  /// Unit axis vector pointing aft (direction of increasing station ξ).
  Eigen::Vector3d aft_direction_A() const { return -nose_direction_A.normalized(); }
  /// Axis point at station ξ [m].
  Eigen::Vector3d axis_point(double station) const {
    return nose_A + station * aft_direction_A();
  }

  void validate(const std::string& path) const;
};

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/placed_body.ipp"
#endif
