// SO(3) on unit quaternions (core/so3.hpp): exp/log round trips from tiny to near-π angles (both
// sides of the small-angle branches), unit norm, right-plus/minus, and dexp⁻¹ against a numerical
// derivative of exp (Iserles et al. 2000, sec. 8; Solà et al. 2018, eq. 25).
#include <cmath>
#include <numbers>
#include <vector>

#include "support/helpers.hpp"
#include "storesep/core/so3.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double eps = 2.220446049250313e-16;

std::vector<Eigen::Vector3d> directions() {
  return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
          Eigen::Vector3d(1, -2, 0.5).normalized(), Eigen::Vector3d(-0.3, 0.1, -0.9).normalized()};
}

/// Angles on both sides of exp's branch (θ² < 1e-8, |θ| < 1e-4), log's branch (|sin(θ/2)|² <
/// 1e-8, |θ| < 2e-4) and dexp⁻¹'s branch (θ² < 1e-4, |θ| < 1e-2), up to just below π.
const double angles[] = {0.0,    1e-300, 1e-12, 1e-8,  9.99e-5, 1.0001e-4, 1.99e-4, 2.01e-4,
                         1e-3,   9.9e-3, 1.01e-2, 0.1, 1.0,     2.0,       3.0,     pi - 1e-6,
                         pi - 1e-9};

/// exp in long double from the closed form: the reference for both branches.
Eigen::Quaterniond exp_reference(const Eigen::Vector3d& theta) {
  const long double t = std::sqrt(static_cast<long double>(theta.squaredNorm()));
  if (t == 0.0L) return Eigen::Quaterniond::Identity();
  const long double k = std::sin(t / 2) / t;
  return Eigen::Quaterniond(static_cast<double>(std::cos(t / 2)), static_cast<double>(k * theta.x()),
                            static_cast<double>(k * theta.y()), static_cast<double>(k * theta.z()));
}
}  // namespace

TEST_CASE("so3::exp is the unit quaternion (cos(|θ|/2), sin(|θ|/2) θ/|θ|) on both sides of the "
          "small-angle branch",
          "[core][so3]") {
  for (const Eigen::Vector3d& u : directions())
    for (double a : angles) {
      const Eigen::Vector3d theta = a * u;
      INFO("|theta| = " << a << ", axis " << u.transpose());
      const Eigen::Quaterniond q = so3::exp(theta);
      // The Taylor branch keeps terms to θ⁴: its truncation θ⁶/46080 < 1e-28 is far below eps.
      CHECK_THAT(q, test::equals_up_to_sign(exp_reference(theta), 4 * eps));
      CHECK(std::abs(q.norm() - 1.0) <= 4 * eps);
      // And it is Eigen's angle-axis rotation.
      if (a > 0)
        CHECK_THAT(q, test::equals_up_to_sign(Eigen::Quaterniond(Eigen::AngleAxisd(a, u)), 4 * eps));
    }
}

TEST_CASE("so3::log inverts so3::exp from tiny to near-pi angles", "[core][so3]") {
  for (const Eigen::Vector3d& u : directions())
    for (double a : angles) {
      const Eigen::Vector3d theta = a * u;
      INFO("|theta| = " << a << ", axis " << u.transpose());
      const Eigen::Vector3d back = so3::log(so3::exp(theta));
      // Relative accuracy of a few eps in |θ| (atan2 and the θ/w series are well conditioned
      // for |θ| < π); near π the quaternion's w ≈ (π − |θ|)/2 is computed with an absolute
      // error of about eps, which moves |θ| by 2 eps: absolute 1e-15 covers it.
      CHECK((back - theta).norm() <= 8 * eps * a + 1e-15);
    }
  SECTION("angles beyond π come back as the shorter rotation about the opposite axis") {
    const Eigen::Vector3d u = Eigen::Vector3d(0.2, -0.4, 0.9).normalized();
    const Eigen::Vector3d back = so3::log(so3::exp(Eigen::Vector3d((pi + 0.5) * u)));
    CHECK_THAT(back, test::is_close_to<3>(Eigen::Vector3d(-(pi - 0.5) * u), 1e-14));
    CHECK(back.norm() <= pi);
  }
  SECTION("q and −q have the same logarithm") {
    const Eigen::Quaterniond q = so3::exp(Eigen::Vector3d(0.3, -1.1, 2.0));
    Eigen::Quaterniond minus_q = q;
    minus_q.coeffs() = -q.coeffs();
    CHECK_THAT(so3::log(minus_q), test::is_close_to<3>(so3::log(q), 4 * eps));
  }
}

TEST_CASE("so3::exp of log returns the quaternion up to sign", "[core][so3]") {
  for (const Eigen::Vector3d& u : directions())
    for (double a : {1e-10, 0.5, 2.5, 3.1, 4.0, 6.0}) {
      const Eigen::Quaterniond q(Eigen::AngleAxisd(a, u));  // w < 0 for a > π
      CHECK_THAT(so3::exp(so3::log(q)), test::equals_up_to_sign(q, 8 * eps));
    }
}

TEST_CASE("so3::rplus moves a quaternion by a body-frame rotation and rminus recovers it",
          "[core][so3]") {
  const Eigen::Quaterniond q = so3::exp(Eigen::Vector3d(0.7, -0.2, 1.4));
  for (const Eigen::Vector3d& u : directions())
    for (double a : {1e-9, 0.01, 1.0, 3.0}) {
      const Eigen::Vector3d theta = a * u;
      const Eigen::Quaterniond p = so3::rplus(q, theta);
      // Right composition: p = q ⊗ exp(θ), i.e. R_p = R_q R(θ) (θ in body axes).
      CHECK((p.toRotationMatrix() - q.toRotationMatrix() * Eigen::AngleAxisd(a, u).toRotationMatrix())
                .cwiseAbs()
                .maxCoeff() <= 16 * eps);
      CHECK((so3::rminus(p, q) - theta).norm() <= 16 * eps * a + 2e-15);
    }
}

TEST_CASE("so3::dexp_inv is the inverse of the differential of exp (numerical derivative)",
          "[core][so3]") {
  // Definition: for q(t) = exp(Θ(t)) with body rate ω, q̇ = ½ q ⊗ (0, ω), and Θ̇ = dexp⁻¹_Θ(ω).
  // Numerically: choose Θ̇, differentiate exp(Θ + s Θ̇) at s = 0 by central differences, turn
  // q̇ into ω = 2 vec(q⁻¹ ⊗ q̇), and check dexp⁻¹_Θ(ω) = Θ̇. With step s = 1e-5 the truncation
  // error is about s²|q'''|/6 ≈ 2e-11 and round-off eps/s ≈ 2e-11: tolerance 1e-9 (relative).
  const double s = 1e-5;
  const Eigen::Vector3d theta_dot(0.4, -1.3, 0.8);
  for (const Eigen::Vector3d& u : directions())
    for (double a : {0.0, 1e-6, 5e-3, 9.9e-3, 1.01e-2, 0.3, 1.0, 2.0, 3.0}) {
      const Eigen::Vector3d theta = a * u;
      INFO("|theta| = " << a << ", axis " << u.transpose());
      const Eigen::Quaterniond qp = so3::exp(Eigen::Vector3d(theta + s * theta_dot));
      const Eigen::Quaterniond qm = so3::exp(Eigen::Vector3d(theta - s * theta_dot));
      const Eigen::Quaterniond q = so3::exp(theta);
      Eigen::Quaterniond q_dot;
      q_dot.coeffs() = (qp.coeffs() - qm.coeffs()) / (2 * s);
      const Eigen::Vector3d omega = 2.0 * (q.conjugate() * q_dot).vec();
      CHECK((so3::dexp_inv(theta, omega) - theta_dot).norm() <= 1e-9 * theta_dot.norm());
    }
  SECTION("a rate about the rotation axis passes unchanged (θ × ω = 0)") {
    const Eigen::Vector3d u = Eigen::Vector3d(1, 2, 2) / 3.0;
    for (double a : {1e-3, 1.0, 3.0})
      CHECK_THAT(so3::dexp_inv(Eigen::Vector3d(a * u), Eigen::Vector3d(2.5 * u)),
                 test::is_close_to<3>(Eigen::Vector3d(2.5 * u), 4 * eps * 2.5 * (1 + a)));
  }
  SECTION("the series and the closed form of c(θ) agree at the branch point |θ| = 1e-2") {
    const Eigen::Vector3d u = directions()[3];
    const Eigen::Vector3d w(0.3, 0.2, -0.7);
    const Eigen::Vector3d below = so3::dexp_inv(Eigen::Vector3d(1e-2 * (1 - 1e-13) * u), w);
    const Eigen::Vector3d above = so3::dexp_inv(Eigen::Vector3d(1e-2 * (1 + 1e-13) * u), w);
    // Across the 2e-15 gap the function itself changes by about 1e-15 |w|; the branches must
    // not add more than round-off: the series' truncation is θ⁶/1.2e6 ≈ 1e-18 in c, and the
    // closed form loses eps/(θ²/12) ≈ 3e-11 relative in c, which c θ² |w| turns into 2e-16.
    CHECK((below - above).norm() <= 1e-14);
  }
}

TEST_CASE("so3::hat is the cross-product matrix and axis_rotation is right-handed",
          "[core][so3]") {
  const Eigen::Vector3d v(0.3, -1.2, 2.0), w(-0.5, 0.4, 0.9);
  CHECK_THAT(Eigen::Vector3d(so3::hat(v) * w), test::is_close_to<3>(v.cross(w), 4 * eps));
  CHECK((so3::hat(v) + so3::hat(v).transpose()).cwiseAbs().maxCoeff() == 0.0);
  // A positive rotation about z takes x towards y.
  const Eigen::Vector3d x_rotated = so3::axis_rotation(2, 0.1) * Eigen::Vector3d::UnitX();
  CHECK(x_rotated.y() > 0.0);
  for (int axis = 0; axis < 3; ++axis)
    CHECK_THAT(so3::axis_rotation(axis, 0.7),
               test::equals_up_to_sign(
                   Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::Unit(axis))), 4 * eps));
}

}  // namespace STORESEP_UNITY_ID
