#pragma once
/// @file
/// Definitions of `store_path_samples.hpp` (the compiled-once form: src/aircraft_flowfield.cpp; see core/config.hpp).

#include "storesep/aero/store_path_samples.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace storesep::aero::detail {

STORESEP_DECL double radical_inverse(unsigned i, unsigned base) {
  double f = 1.0, r = 0.0;
  for (; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

}  // namespace storesep::aero::detail

namespace storesep::aero {

STORESEP_DECL std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> store_path_poses(
    const carriage_placement& carriage, const store_path_extent& e, int poses) {
  require(poses >= 1, "grid.path_poses", poses, "at least 1 pose");
  require(std::isfinite(e.max_angle) && e.max_angle >= 0.0 && e.max_angle < 1.5, "grid.max_angle", e.max_angle,
          "an attitude half-range in [0, 86 deg)");
  std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> out;
  const Eigen::Matrix3d R0 = carriage.attitude_AB.toRotationMatrix();
  for (int n = 0; n < poses; ++n) {
    const auto i = static_cast<unsigned>(n);
    auto h = [&](unsigned base) { return n == 0 ? 0.5 : detail::radical_inverse(i, base); };
    const double drop = n == 0 ? 0.0 : e.drop_distance * h(5) * h(5);
    const Eigen::Vector3d cg = carriage.cg_A + Eigen::Vector3d(n == 0 ? 0.0 : -e.aft_drift * h(2),
                                                               e.lateral_half_width * (2 * h(3) - 1), drop);
    const double psi = e.max_angle * (2 * h(7) - 1), theta = e.max_angle * (2 * h(11) - 1),
                 phi = e.max_angle * (2 * h(13) - 1);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    out.emplace_back(cg, R0 * R);
  }
  return out;
}

}  // namespace storesep::aero
