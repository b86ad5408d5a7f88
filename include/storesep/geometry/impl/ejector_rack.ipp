#pragma once
/// @file
/// Definitions of `ejector_rack.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/ejector_rack.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::geometry {

STORESEP_DECL std::vector<rack_station> ejector_rack::stations(const std::string& path) const {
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

STORESEP_DECL placed_body ejector_rack::beam_body() const {
  placed_body b;
  b.name = name;
  b.kind = body_kind::rack;
  b.shape = beam;
  b.nose_A = nose_A;
  return b;
}

STORESEP_DECL std::vector<placed_body> ejector_rack::stores(const body_of_revolution& store_shape, const std::vector<std::size_t>& which,
                                                            const std::string& path) const {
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

STORESEP_DECL void ejector_rack::validate(const std::string& path) const {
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

}  // namespace storesep::geometry
