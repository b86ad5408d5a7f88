#pragma once
/// @file
/// Yaw–pitch–roll (3-2-1) Euler angles, for output and input only: the dynamics never uses them.
///
/// R_WB = Rz(ψ) Ry(θ) Rx(φ), all right-handed: ψ yaw (nose right positive, about z down), θ pitch
/// (nose up positive), φ roll (right wing down positive), the convention of reports 000, 003
/// (Flight Axis System angles) and 004. Ranges: ψ, φ ∈ (−π, π], θ ∈ [−π/2, π/2] (radians; the
/// `_deg` helpers convert). At θ = ±90° yaw and roll are not separable; the extraction then
/// (cos θ < 1e-15) sets ψ = 0 and puts the whole rotation about the vertical into φ, which is
/// still a valid decomposition: for every attitude the angles reproduce the rotation to
/// round-off (θ from atan2, and φ from what is left after removing ψ and θ, so φ absorbs any
/// error of ψ). The motion itself is unaffected: it is integrated in quaternions.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "storesep/core/scalar.hpp"
#include "storesep/core/units.hpp"

namespace storesep {

template <class Scalar>
struct euler_321 {
  Scalar psi = Scalar(0);    ///< yaw [rad]
  Scalar theta = Scalar(0);  ///< pitch [rad]
  Scalar phi = Scalar(0);    ///< roll [rad]
};

/// Euler angles of the attitude q_WB.
template <class Scalar>
euler_321<Scalar> euler_angles(const quaternion<Scalar>& q_in) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const mat3<Scalar> R = q_in.normalized().toRotationMatrix();
  // R = Rz(ψ) Ry(θ) Rx(φ): first column (cθ cψ, cθ sψ, −sθ), last row (−sθ, cθ sφ, cθ cφ).
  const Scalar cos2_theta = R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0);
  euler_321<Scalar> e;
  e.theta = atan2(-R(2, 0), sqrt(cos2_theta));
  if (value_of(cos2_theta) >= 1e-30) e.psi = atan2(R(1, 0), R(0, 0));  // else ψ = 0
  // Rx(φ) = Ry(θ)ᵀ Rz(ψ)ᵀ R; its row 1 is (0, cφ, −sφ).
  const Scalar c = cos(e.psi), s = sin(e.psi);
  e.phi = atan2(s * R(0, 2) - c * R(1, 2), c * R(1, 1) - s * R(0, 1));
  return e;
}

/// q_WB = Rz(ψ) Ry(θ) Rx(φ).
template <class Scalar>
quaternion<Scalar> quaternion_from_euler(const Scalar& psi, const Scalar& theta, const Scalar& phi) {
  using AA = Eigen::AngleAxis<Scalar>;
  return quaternion<Scalar>(AA(psi, vec3<Scalar>::UnitZ()) * AA(theta, vec3<Scalar>::UnitY()) *
                            AA(phi, vec3<Scalar>::UnitX()));
}

template <class Scalar>
quaternion<Scalar> quaternion_from_euler(const euler_321<Scalar>& e) {
  return quaternion_from_euler(e.psi, e.theta, e.phi);
}

/// The same angles in degrees.
template <class Scalar>
euler_321<Scalar> to_degrees(const euler_321<Scalar>& e) {
  const Scalar k = Scalar(1.0 / units::degree);
  return {k * e.psi, k * e.theta, k * e.phi};
}

}  // namespace storesep
