#pragma once
/// @file
/// Ejector racks (TER, MER) as report 002 models them: the rack's beam "approximated by a body of
/// revolution" (report 002, "Flowfields and Loading Prediction for TER Configurations"), and the
/// carriage stations of the stores it holds, so that the beam and the neighbouring stores enter
/// the aircraft flowfield as `placed_body`s (axial source–sink distributions, `body_sources.hpp`).
///
/// Layout (A axes, x forward, y starboard, z down; the beam axis parallel to x_A). A triplet of
/// stations sits at one axial position. The bottom store hangs straight below the beam, its axis
/// d_b = r_beam + c + R below the beam axis (r_beam the beam's largest radius, R the store's, c
/// the clearance: stores touching for c = 0), ejected straight down. The two shoulder stores are
/// ejected down and to the side at ±φ_s from the vertical (report 003 §3.3: "down and to the side
/// of the pylon at a 45-deg angle"), ê(φ) = (0, sin φ, cos φ), φ > 0 towards starboard; each sits
/// beside the bottom store, touching it (with the clearance), displaced from the bottom store's
/// axis by (2R + c)(0, ±cos φ_s, −sin φ_s) — up and to its side, perpendicular to its own
/// ejection direction (0, ±sin φ_s, cos φ_s), so that a shoulder store moves past the bottom store
/// tangentially. A TER is one triplet; a MER is two triplets in tandem, the aft one
/// `tandem_spacing` behind the forward one.
///
/// Validation: positive radii and lengths, a clearance >= 0, φ_s in (0°, 90°), shoulder stores
/// outside the beam (axis at least r_beam + R from the beam axis) and clear of each other
/// (2 (2R + c) cos φ_s >= 2R), tandem triplets at least a store length apart.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/geometry/body_of_revolution.hpp"
#include "storesep/geometry/placed_body.hpp"

namespace storesep::geometry {

enum class rack_kind { ter, mer };

/// One carriage station of a rack.
struct rack_station {
  std::string name;  ///< "bottom", "outboard shoulder", "inboard shoulder" ("forward "/"aft " for a MER)
  double roll_angle = 0.0;  ///< φ: ejection direction from +z_A about +x_A, > 0 towards +y [rad]
  Eigen::Vector3d ejection_direction_A = Eigen::Vector3d::UnitZ();  ///< ê = (0, sin φ, cos φ)
  Eigen::Vector3d store_nose_A = Eigen::Vector3d::Zero();           ///< nose tip of the store here [m]
};

struct ejector_rack {
  std::string name = "rack";
  rack_kind kind = rack_kind::ter;
  body_of_revolution beam{};                           ///< the beam's radius profile
  Eigen::Vector3d nose_A = Eigen::Vector3d::Zero();    ///< the beam's nose tip [m], axis along −x_A aft
  double store_radius = 0.0;        ///< R, the largest radius of the stores carried [m]
  double store_length = 0.0;        ///< length of the stores carried [m]
  double store_nose_station = 0.0;  ///< the (forward) triplet's store noses, metres aft of the beam nose
  double tandem_spacing = 0.0;      ///< MER: aft triplet behind the forward one [m]
  double clearance = 0.0;           ///< gap between the beam's and a store's surfaces [m]
  double shoulder_angle = 0.25 * std::numbers::pi;  ///< φ_s [rad] (report 003 §3.3: 45°)

  /// d_b = r_beam + clearance + R: the bottom store's axis below the beam axis [m].
  double store_axis_distance() const { return beam.max_radius() + clearance + store_radius; }
  /// (y, z) of a shoulder store's axis from the beam axis, outboard y > 0 [m].
  Eigen::Vector2d shoulder_offset() const {
    const double s = 2.0 * store_radius + clearance;
    return {s * std::cos(shoulder_angle), store_axis_distance() - s * std::sin(shoulder_angle)};
  }

  /// The stations: bottom, then the outboard and inboard shoulders (outboard is the side of the
  /// rack away from y = 0; +y for a rack on the centre line); a MER lists the forward triplet
  /// first. @throws invalid_input as `validate`.
  std::vector<rack_station> stations(const std::string& path = "rack") const;

  /// The beam as a placed body (kind `rack`, axis along x_A).
  placed_body beam_body() const;

  /// The stores at the given stations (indices into `stations()`) as placed bodies of kind
  /// `store` with profile `store_shape` (its length and largest radius must be the rack's).
  std::vector<placed_body> stores(const body_of_revolution& store_shape, const std::vector<std::size_t>& which,
                                  const std::string& path = "rack") const;

  /// Throws `invalid_input` naming the field under `path`.
  void validate(const std::string& path = "rack") const;
};

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/ejector_rack.ipp"
#endif
