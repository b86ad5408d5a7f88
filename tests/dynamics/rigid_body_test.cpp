// Rigid-body equations of motion (dynamics/rigid_body.hpp, report 003 eqs. with a
// quaternion attitude): the sign of the gyroscopic term, the rotation of body forces into the
// inertial frame, the quaternion kinematics, and the invariants they imply.
#include <cmath>

#include "support/helpers.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/core/so3.hpp"
#include "storesep/dynamics/rigid_body.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
constexpr double eps = 2.220446049250313e-16;

mass_properties<double> principal_body(double I1, double I2, double I3, double m = 2.0) {
  return mass_properties<double>(m, Eigen::Matrix3d(Eigen::Vector3d(I1, I2, I3).asDiagonal()));
}

mass_properties<double> asymmetric_body() {
  Eigen::Matrix3d I;
  I << 30, 2, -1, 2, 40, 3, -1, 3, 50;
  return mass_properties<double>(5.0, I);
}
}  // namespace

TEST_CASE("The gyroscopic term is −ω × Iω: Euler's equations in principal axes "
          "(report 003 eqs. A-8, A-12)",
          "[dynamics][rigid_body]") {
  const double I1 = 1.0, I2 = 2.0, I3 = 3.0;
  const auto mp = principal_body(I1, I2, I3);
  const Eigen::Vector3d w(0.7, -1.3, 2.1);
  const Eigen::Vector3d M(0.4, 0.25, -0.6);
  // Euler: I1 ω̇1 = M1 + (I2 − I3) ω2 ω3, and cyclically.
  const Eigen::Vector3d expected((M.x() + (I2 - I3) * w.y() * w.z()) / I1,
                                 (M.y() + (I3 - I1) * w.z() * w.x()) / I2,
                                 (M.z() + (I1 - I2) * w.x() * w.y()) / I3);
  CHECK_THAT(angular_acceleration(w, mp, M), test::is_close_to<3>(expected, 16 * eps));

  SECTION("a concrete case: spin about x and y of a body with I1 < I2 accelerates −z") {
    // ω = (1, 1, 0): I3 ω̇3 = (I1 − I2) ω1 ω2 = −1, so ω̇3 = −1/3.
    const Eigen::Vector3d a = angular_acceleration(Eigen::Vector3d(1, 1, 0), mp, Eigen::Vector3d(Eigen::Vector3d::Zero()));
    CHECK_THAT(a, test::is_close_to<3>(Eigen::Vector3d(0, 0, -1.0 / 3.0), 4 * eps));
  }
  SECTION("spin about a principal axis needs no moment") {
    for (int i = 0; i < 3; ++i)
      CHECK(angular_acceleration(Eigen::Vector3d(5.0 * Eigen::Vector3d::Unit(i)), mp,
                                 Eigen::Vector3d(Eigen::Vector3d::Zero()))
                .norm() == 0.0);
  }
}

TEST_CASE("Torque-free rates conserve energy and |L|, and moments do work ω·M "
          "(report 003 B.3 invariants)",
          "[dynamics][rigid_body]") {
  const auto mp = asymmetric_body();
  const Eigen::Matrix3d& I = mp.inertia_B();
  const Eigen::Vector3d w(3.0, -2.0, 1.5);
  const Eigen::Vector3d M(10.0, -4.0, 7.0);
  const Eigen::Vector3d wd_free = angular_acceleration(w, mp, Eigen::Vector3d(Eigen::Vector3d::Zero()));
  const Eigen::Vector3d wd = angular_acceleration(w, mp, M);
  const double scale = (I * w).norm() * (I * wd_free).norm();
  // d/dt ½ωᵀIω = ωᵀ I ω̇ = ω·M, and d/dt ½|Iω|² = (Iω)ᵀ I ω̇ = (Iω)·M (the gyroscopic term
  // does no work and does not change |L|).
  CHECK(std::abs(w.dot(I * wd_free)) <= 64 * eps * scale);
  CHECK(std::abs((I * w).dot(I * wd_free)) <= 64 * eps * scale);
  CHECK(w.dot(I * wd) == Approx(w.dot(M)).epsilon(1e-13));
  // L_B evolves as L̇_B = M − ω × L_B.
  CHECK_THAT(Eigen::Vector3d(I * wd), test::is_close_to<3>(Eigen::Vector3d(M - w.cross(I * w)), 1e-12));
}

TEST_CASE("Body forces are rotated into W for the translational acceleration (report 003 A-6)",
          "[dynamics][rigid_body]") {
  const auto mp = principal_body(1, 2, 3, 4.0);
  const double theta = 30.0 * std::acos(-1.0) / 180.0;
  rigid_body_state<double> x;
  x.q_WB = quaternion_from_euler(0.0, theta, 0.0);  // nose up 30°
  // A thrust of 100 N along the store axis: forward and upward (−z_W) in W.
  const Eigen::Vector3d a = translational_acceleration(x, mp, Eigen::Vector3d(100, 0, 0));
  CHECK_THAT(a, test::is_close_to<3>(Eigen::Vector3d(25 * std::cos(theta), 0, -25 * std::sin(theta)),
                                     16 * eps * 25));
  // A normal force (−z_B, CN > 0) on the pitched store points up and back.
  const Eigen::Vector3d an = translational_acceleration(x, mp, Eigen::Vector3d(0, 0, -100));
  CHECK(an.z() < 0.0);
  CHECK(an.x() < 0.0);
  // Yawed right by 90°: the body x axis is W's y axis.
  x.q_WB = quaternion_from_euler(std::acos(-1.0) / 2, 0.0, 0.0);
  CHECK_THAT(translational_acceleration(x, mp, Eigen::Vector3d(8, 0, 0)),
             test::is_close_to<3>(Eigen::Vector3d(0, 2, 0), 16 * eps));
}

TEST_CASE("The state rate carries ṗ = v, the body rate, and q̇ = ½ q ⊗ ω matches exp",
          "[dynamics][rigid_body]") {
  const auto mp = asymmetric_body();
  rigid_body_state<double> x;
  x.p_WB_W = Eigen::Vector3d(1, 2, 3);
  x.v_WB_W = Eigen::Vector3d(-4, 5, 0.5);
  x.q_WB = quaternion_from_euler(0.2, -0.4, 1.0);
  x.w_WB_B = Eigen::Vector3d(0.3, -0.8, 1.7);
  const body_wrench<double> w{Eigen::Vector3d(10, -20, 30), Eigen::Vector3d(1, 2, -3)};
  const state_rate<double> r = rigid_body_rate(x, mp, w);
  CHECK(r.p_dot_W == x.v_WB_W);
  CHECK(r.w_WB_B == x.w_WB_B);
  CHECK(r.v_dot_W == translational_acceleration(x, mp, w.force_B));
  CHECK(r.w_dot_B == angular_acceleration(x.w_WB_B, mp, w.moment_B));

  // q̇ = ½ q ⊗ (0, ω) is the derivative of q ⊗ exp(ω t) at t = 0 (central difference with
  // step 1e-6: truncation |ω|³ s²/48 ≈ 1e-13, round-off eps/s ≈ 2e-10).
  const double s = 1e-6;
  const Eigen::Quaterniond qp = so3::rplus(x.q_WB, Eigen::Vector3d(s * x.w_WB_B));
  const Eigen::Quaterniond qm = so3::rplus(x.q_WB, Eigen::Vector3d(-s * x.w_WB_B));
  const Eigen::Vector4d numeric((qp.w() - qm.w()) / (2 * s), (qp.x() - qm.x()) / (2 * s),
                                (qp.y() - qm.y()) / (2 * s), (qp.z() - qm.z()) / (2 * s));
  CHECK_THAT(Eigen::Vector4d(quaternion_rate(x.q_WB, x.w_WB_B)), test::is_close_to<4>(numeric, 1e-9));
  // And the flat 13-vector rate has it at the attitude offset.
  const flat_state<double> fr = to_flat_rate(x.q_WB, r);
  CHECK(fr.segment<4>(state_layout::attitude) == quaternion_rate(x.q_WB, x.w_WB_B));
  CHECK(fr.segment<3>(state_layout::velocity) == r.v_dot_W);
}

TEST_CASE("Angular momentum in W and rotational energy", "[dynamics][rigid_body]") {
  const auto mp = asymmetric_body();
  rigid_body_state<double> x;
  x.q_WB = quaternion_from_euler(1.0, 0.3, -0.6);
  x.w_WB_B = Eigen::Vector3d(0.5, -1.0, 2.0);
  const Eigen::Vector3d L_B = mp.inertia_B() * x.w_WB_B;
  CHECK_THAT(angular_momentum_W(x, mp), test::is_close_to<3>(Eigen::Vector3d(x.q_WB * L_B), 1e-13));
  CHECK(angular_momentum_W(x, mp).norm() == Approx(L_B.norm()).epsilon(1e-14));
  CHECK(rotational_energy(x, mp) == Approx(0.5 * x.w_WB_B.dot(L_B)).epsilon(1e-15));
}

}  // namespace STORESEP_UNITY_ID
