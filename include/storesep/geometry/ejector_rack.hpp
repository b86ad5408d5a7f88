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
  std::vector<rack_station> stations(const std::string& path = "rack") const {
    validate(path);
    const double out = nose_A.y() >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d sh = shoulder_offset();
    std::vector<rack_station> s;
    const int triplets = kind == rack_kind::mer ? 2 : 1;
    for (int t = 0; t < triplets; ++t) {
      const std::string prefix = triplets == 1 ? "" : (t == 0 ? "forward " : "aft ");
      const Eigen::Vector3d axis = nose_A - Eigen::Vector3d(store_nose_station + t * tandem_spacing, 0.0, 0.0);
      struct layout {
        const char* name;
        double phi;
        Eigen::Vector3d offset;
      };
      const layout l[] = {{"bottom", 0.0, Eigen::Vector3d(0.0, 0.0, store_axis_distance())},
                          {"outboard shoulder", out * shoulder_angle, Eigen::Vector3d(0.0, out * sh.x(), sh.y())},
                          {"inboard shoulder", -out * shoulder_angle, Eigen::Vector3d(0.0, -out * sh.x(), sh.y())}};
      for (const layout& k : l) {
        rack_station r;
        r.name = prefix + k.name;
        r.roll_angle = k.phi;
        r.ejection_direction_A = Eigen::Vector3d(0.0, std::sin(k.phi), std::cos(k.phi));
        r.store_nose_A = axis + k.offset;
        s.push_back(r);
      }
    }
    return s;
  }

  /// The beam as a placed body (kind `rack`, axis along x_A).
  placed_body beam_body() const {
    placed_body b;
    b.name = name;
    b.kind = body_kind::rack;
    b.shape = beam;
    b.nose_A = nose_A;
    return b;
  }

  /// The stores at the given stations (indices into `stations()`) as placed bodies of kind
  /// `store` with profile `store_shape` (its length and largest radius must be the rack's).
  std::vector<placed_body> stores(const body_of_revolution& store_shape, const std::vector<std::size_t>& which,
                                  const std::string& path = "rack") const {
    const std::vector<rack_station> s = stations(path);
    require(std::abs(store_shape.length() - store_length) <= 1e-9 * std::max(1.0, store_length) &&
                std::abs(store_shape.max_radius() - store_radius) <= 1e-9 * std::max(1.0, store_radius),
            path + ".store_shape", store_shape.length(),
            "a store profile of the rack's store_length and store_radius");
    std::vector<placed_body> out;
    for (std::size_t i : which) {
      require(i < s.size(), path + ".stations", i, "a station index below " + std::to_string(s.size()));
      placed_body b;
      b.name = name + " " + s[i].name + " store";
      b.kind = body_kind::store;
      b.shape = store_shape;
      b.nose_A = s[i].store_nose_A;
      out.push_back(b);
    }
    return out;
  }

  /// Throws `invalid_input` naming the field under `path`.
  void validate(const std::string& path = "rack") const {
    require(!beam.empty() && beam.length() > 0.0 && beam.max_radius() > 0.0, path + ".beam",
            beam.length(), "a beam profile with a length and a radius > 0 m");
    require(nose_A.allFinite(), path + ".nose_A", "non-finite", "finite coordinates [m]");
    require(std::isfinite(store_radius) && store_radius > 0.0, path + ".store_radius", store_radius,
            "a store radius > 0 m");
    require(std::isfinite(store_length) && store_length > 0.0, path + ".store_length", store_length,
            "a store length > 0 m");
    require(std::isfinite(store_nose_station), path + ".store_nose_station", store_nose_station,
            "a finite station [m]");
    require(std::isfinite(clearance) && clearance >= 0.0, path + ".clearance", clearance,
            "a clearance >= 0 m (a store cannot be inside the beam)");
    require(std::isfinite(shoulder_angle) && shoulder_angle > 0.0 && shoulder_angle < 0.5 * std::numbers::pi,
            path + ".shoulder_angle", shoulder_angle, "a shoulder angle in (0, 90) deg");
    const Eigen::Vector2d sh = shoulder_offset();
    require(sh.norm() >= (beam.max_radius() + store_radius) * (1.0 - 1e-12), path + ".store_radius",
            store_radius,
            "shoulder stores outside the beam: their axes are " + detail::to_text(sh.norm()) +
                " m from the beam axis, the beam and store radii add to " +
                detail::to_text(beam.max_radius() + store_radius) + " m",
            "a larger clearance or shoulder angle, or a slimmer beam");
    require(sh.x() >= store_radius * (1.0 - 1e-12), path + ".shoulder_angle", shoulder_angle,
            "shoulder stores clear of each other: (2R + c) cos(phi_s) >= R");
    if (kind == rack_kind::mer)
      require(std::isfinite(tandem_spacing) && tandem_spacing >= store_length, path + ".tandem_spacing",
              tandem_spacing, "tandem triplets at least a store length (" + detail::to_text(store_length) +
                                  " m) apart");
  }
};

}  // namespace storesep::geometry
