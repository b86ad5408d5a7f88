// Yaw-pitch-roll (3-2-1) Euler angles of core/euler_angles.hpp: angles -> quaternion ->
// angles over a grid that includes the ±90° pitch singularity, and quaternion -> angles ->
// quaternion for arbitrary attitudes (report 003 appendix G, Flight Axis angles; reports 000, 004).
//
// What is compared where: away from the singularity (cos θ ≥ 1e-3) the angles themselves, since
// they are unique there. Near and at θ = ±90° yaw and roll are not separable (only ψ − φ or
// ψ + φ is defined), so there the ROTATION is compared (quaternions up to sign) together with θ,
// which stays well defined; at exactly ±90° the documented choice ψ = 0 is checked too.
#include <cmath>
#include <numbers>

#include "support/helpers.hpp"
#include "support/validation_figure.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/core/so3.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double eps = 2.220446049250313e-16;

/// a − b wrapped to (−π, π]: yaw and roll are compared modulo 2π (±180° are the same angle).
double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * pi); }

/// Largest rotation-matrix entry difference: the rotation, independent of the quaternion sign.
double rotation_difference(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return (a.toRotationMatrix() - b.toRotationMatrix()).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("Euler angles round trip through the quaternion over a grid including ±90 deg pitch "
          "(report 003 G, 3-2-1 sequence)",
          "[core][euler]") {
  const double deg = pi / 180.0;
  const double psis[] = {-180.0, -179.0, -120.0, -45.0, 0.0, 1e-7, 30.0, 90.0, 150.0, 180.0};
  const double phis[] = {-180.0, -100.0, -10.0, 0.0, 5.0, 60.0, 135.0, 179.5, 180.0};
  // θ from −90° to 90°, with points approaching the singularity from both sides down to
  // 1e-10 deg (cos θ ≈ 2e-12).
  const double thetas[] = {-90.0,       -90.0 + 1e-10, -90.0 + 1e-6, -89.9, -60.0, -1.0, 0.0,
                           1e-9,        25.0,          89.0,         89.99, 90.0 - 1e-6,
                           90.0 - 1e-10, 90.0};
  int unique = 0, singular = 0;
  double worst_theta = 0.0, worst_rotation = 0.0;  // in eps
  for (double psi_d : psis)
    for (double theta_d : thetas)
      for (double phi_d : phis) {
        const double psi = psi_d * deg, theta = theta_d * deg, phi = phi_d * deg;
        INFO("psi " << psi_d << ", theta " << theta_d << ", phi " << phi_d << " deg");
        const Eigen::Quaterniond q = quaternion_from_euler(psi, theta, phi);
        const euler_321<double> e = euler_angles(q);

        // Ranges stated in the header: θ in [−π/2, π/2], ψ and φ within [−π, π].
        CHECK(std::abs(e.theta) <= pi / 2);
        CHECK(std::abs(e.psi) <= pi);
        CHECK(std::abs(e.phi) <= pi);

        // θ comes from atan2 of well-conditioned entries: accurate to a few eps everywhere.
        CHECK(std::abs(e.theta - theta) <= 8 * eps);
        // The rotation is reproduced to round-off for every attitude, singular or not: φ is
        // taken from what remains after removing ψ and θ, so it absorbs any error of ψ.
        CHECK(rotation_difference(quaternion_from_euler(e), q) <= 8 * eps);
        worst_theta = std::max(worst_theta, std::abs(e.theta - theta) / eps);
        worst_rotation = std::max(worst_rotation, rotation_difference(quaternion_from_euler(e), q) / eps);

        const double cos_theta = std::cos(theta);
        if (cos_theta >= 1e-3) {
          // Unique angles. ψ = atan2(cθ sψ, cθ cψ) from entries of size cθ with eps errors:
          // its error is about eps / cθ ≤ 2.2e-13.
          const double tol = 8 * eps / cos_theta;
          CHECK(std::abs(angle_difference(e.psi, psi)) <= tol);
          CHECK(std::abs(angle_difference(e.phi, phi)) <= tol);
          ++unique;
        } else {
          ++singular;
          if (cos_theta < 1e-15) {
            // At ±90° exactly (in double, cos θ ≈ 6e-17) the header's choice: ψ = 0, φ carries
            // the whole rotation about the vertical (ψ − φ at +90°, ψ + φ at −90°).
            CHECK(e.psi == 0.0);
            const double combined = theta > 0 ? psi - phi : psi + phi;
            const double got = theta > 0 ? e.psi - e.phi : e.psi + e.phi;
            CHECK(std::abs(angle_difference(got, combined)) <= 1e-12);
          }
        }
      }
  test::validation_figure("Attitude kinematics (report 003 G)",
                          "Euler 3-2-1 round trip over a grid through +-90 deg pitch: largest theta error / eps",
                          worst_theta, 0.0, 8.0, "", "exact round trip; 8 eps");
  test::validation_figure("Attitude kinematics (report 003 G)",
                          "Euler 3-2-1 round trip: largest rotation difference / eps", worst_rotation, 0.0, 8.0, "",
                          "exact round trip; 8 eps");
  CHECK(unique > 0);
  CHECK(singular > 0);
}

TEST_CASE("Any unit quaternion round trips through its Euler angles", "[core][euler]") {
  // Deterministic attitudes covering the sphere: rotation vectors on a grid of directions and
  // angles up to π (q and −q both appear, since exp of |θ| near π has w near 0).
  int n = 0;
  for (double ax = -1.0; ax <= 1.0; ax += 0.5)
    for (double ay = -1.0; ay <= 1.0; ay += 0.5)
      for (double az = -1.0; az <= 1.0; az += 0.5) {
        const Eigen::Vector3d axis(ax, ay, az);
        if (axis.norm() == 0.0) continue;
        for (double angle : {0.0, 1e-9, 0.3, 1.5, 2.9, pi - 1e-9, pi}) {
          const Eigen::Quaterniond q = so3::exp<double>(Eigen::Vector3d(angle * axis.normalized()));
          const euler_321<double> e = euler_angles(q);
          INFO("axis " << axis.transpose() << ", angle " << angle);
          CHECK(rotation_difference(quaternion_from_euler(e), q) <= 8 * eps);
          CHECK_THAT(quaternion_from_euler(e), test::equals_up_to_sign(q, 8 * eps));
          ++n;
        }
      }
  CHECK(n == 124 * 7);
  SECTION("a non-normalised quaternion gives the angles of its direction") {
    const Eigen::Quaterniond q = quaternion_from_euler(0.3, -0.2, 0.1);
    Eigen::Quaterniond scaled = q;
    scaled.coeffs() *= 3.0;
    const euler_321<double> e = euler_angles(scaled);
    CHECK(e.psi == Approx(0.3).epsilon(0).margin(8 * eps));
    CHECK(e.theta == Approx(-0.2).epsilon(0).margin(8 * eps));
    CHECK(e.phi == Approx(0.1).epsilon(0).margin(8 * eps));
  }
}

TEST_CASE("Euler angle rotations are right-handed about z, then the new y, then the new x",
          "[core][euler]") {
  const double a = 0.4;
  const Eigen::Quaterniond yaw = quaternion_from_euler(a, 0.0, 0.0);
  const Eigen::Quaterniond pitch = quaternion_from_euler(0.0, a, 0.0);
  const Eigen::Quaterniond roll = quaternion_from_euler(0.0, 0.0, a);
  CHECK_THAT(yaw, test::equals_up_to_sign(so3::axis_rotation(2, a), 4 * eps));
  CHECK_THAT(pitch, test::equals_up_to_sign(so3::axis_rotation(1, a), 4 * eps));
  CHECK_THAT(roll, test::equals_up_to_sign(so3::axis_rotation(0, a), 4 * eps));
  // Order: R = Rz(ψ) Ry(θ) Rx(φ), so the body x axis (nose) depends on ψ and θ only.
  const Eigen::Quaterniond q = quaternion_from_euler(0.5, 0.2, 1.3);
  const Eigen::Vector3d nose = q * Eigen::Vector3d::UnitX();
  CHECK_THAT(nose, test::is_close_to<3>(Eigen::Vector3d(std::cos(0.2) * std::cos(0.5),
                                                        std::cos(0.2) * std::sin(0.5),
                                                        -std::sin(0.2)),
                                        4 * eps));
  const euler_321<double> deg = to_degrees(euler_321<double>{pi / 2, -pi / 4, pi});
  CHECK(deg.psi == Approx(90.0));
  CHECK(deg.theta == Approx(-45.0));
  CHECK(deg.phi == Approx(180.0));
}

}  // namespace STORESEP_UNITY_ID
