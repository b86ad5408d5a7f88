// The typed axis systems of core/frames.hpp: every fixed conversion round-trips, and the sign
// conventions the reports state come out of the conversions (report 003 appendices A.1, D.5, E.1
// and G; report 001 section 2.2; the reporting axes of reports 000 and 004).
#include <cmath>
#include <numbers>
#include <type_traits>

#include "support/helpers.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/core/so3.hpp"
#include "storesep/core/units.hpp"
#include "storesep/dynamics/wrench.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::frames;

namespace {

// Every rotation below is a handful of products of exact ±1 and sin/cos values, so round trips
// agree to a few ulps of |v| ≤ 10: 1e-14 is about 45 eps·|v|.
constexpr double round_off = 1e-14;

const Eigen::Vector3d sample(1.5, -2.25, 3.75);

template <class To, class From>
void check_proper_rotation(const rotation<To, From, double>& R) {
  const Eigen::Matrix3d M = R.matrix();
  CHECK((M * M.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= round_off);
  CHECK(M.determinant() == Approx(1.0).epsilon(0).margin(round_off));
  // Round trip From -> To -> From.
  const vector_in<From, double> v(sample);
  const vector_in<From, double> back = R.inverse() * (R * v);
  CHECK_THAT(back.coords(), test::is_close_to<3>(sample, round_off));
  // The inverse is the transpose and has the swapped frames.
  static_assert(std::is_same_v<decltype(R.inverse()), rotation<From, To, double>>);
  CHECK((R.inverse().matrix() - M.transpose()).cwiseAbs().maxCoeff() == 0.0);
}

/// The 3x3 matrix of a linear map given by its action on the unit vectors.
template <class F>
Eigen::Matrix3d matrix_of(F f) {
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i) M.col(i) = f(Eigen::Vector3d::Unit(i));
  return M;
}

}  // namespace

TEST_CASE("CFD Body axes are Body axes turned 180 deg about y (report 003 A.1, G)",
          "[core][frames]") {
  const auto R = cfd_body_from_body<double>();
  check_proper_rotation(R);
  // x forward -> x rearward, y right stays right, z down -> z up.
  const vector_in<cfd_body, double> v = R * vector_in<body, double>(1.0, 2.0, 3.0);
  CHECK_THAT(v.coords(), test::is_close_to<3>(Eigen::Vector3d(-1.0, 2.0, -3.0), 0.0));
}

TEST_CASE("Global Grid axes are Inertial axes turned 180 deg about y (report 003 G)",
          "[core][frames]") {
  const auto R = global_grid_from_inertial<double>();
  check_proper_rotation(R);
  // Inertial x forward along the flight path -> grid x rearward (parallel to V_inf); z down -> up.
  const vector_in<global_grid, double> v = R * vector_in<inertial, double>(1.0, 2.0, 3.0);
  CHECK_THAT(v.coords(), test::is_close_to<3>(Eigen::Vector3d(-1.0, 2.0, -3.0), 0.0));
}

TEST_CASE("Spatial axes are parallel to the Global Grid axes (report 003 A.1)", "[core][frames]") {
  const auto R = spatial_from_global_grid<double>();
  check_proper_rotation(R);
  CHECK(R.matrix() == Eigen::Matrix3d::Identity());
}

TEST_CASE("Flight axes coincide with Inertial axes for a non-manoeuvring aircraft (report 003 G)",
          "[core][frames]") {
  const auto R = flight_from_inertial_steady<double>();
  check_proper_rotation(R);
  CHECK(R.matrix() == Eigen::Matrix3d::Identity());
}

TEST_CASE("Inertial axes from NED put x along the flight path at release (report 001 sec. 2.2)",
          "[core][frames]") {
  using std::cos;
  using std::sin;
  SECTION("heading north, level: the axes coincide (report 001: coincident at carriage)") {
    const auto R = inertial_from_ned(0.0, 0.0);
    check_proper_rotation(R);
    CHECK((R.matrix() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= round_off);
  }
  for (double heading : {-2.5, -1.0, 0.0, 0.3, std::numbers::pi / 2, 3.0})
    for (double gamma : {-0.7, -0.1, 0.0, 0.2, 1.2}) {
      INFO("heading " << heading << " rad, flight-path angle " << gamma << " rad");
      const auto R = inertial_from_ned(heading, gamma);
      check_proper_rotation(R);
      // The flight path (north-east components from the heading, climbing = up = −z_NED)...
      const vector_in<ned, double> path(cos(gamma) * cos(heading), cos(gamma) * sin(heading),
                                        -sin(gamma));
      CHECK_THAT((R * path).coords(), test::is_close_to<3>(Eigen::Vector3d::UnitX(), round_off));
      // ...y stays horizontal and to the right of the path (east when heading north)...
      const vector_in<ned, double> right(-sin(heading), cos(heading), 0.0);
      CHECK_THAT((R * right).coords(), test::is_close_to<3>(Eigen::Vector3d::UnitY(), round_off));
      // ...and gravity (NED down) has a forward component −sin γ when climbing, as
      // flight_condition::gravity_W states.
      const vector_in<inertial, double> down = R * vector_in<ned, double>(0.0, 0.0, 1.0);
      CHECK_THAT(down.coords(),
                 test::is_close_to<3>(Eigen::Vector3d(-sin(gamma), 0.0, cos(gamma)), round_off));
    }
  SECTION("heading east: north is to the left (−y) of the flight path") {
    const auto R = inertial_from_ned(std::numbers::pi / 2, 0.0);
    const vector_in<inertial, double> north = R * vector_in<ned, double>(1.0, 0.0, 0.0);
    CHECK_THAT(north.coords(), test::is_close_to<3>(Eigen::Vector3d(0.0, -1.0, 0.0), round_off));
  }
}

TEST_CASE("Reporting axes (x aft, y starboard, z down) are a left-handed reflection of the flight "
          "axes used for displacements only (reports 000 and 004)",
          "[core][frames]") {
  // A store that has dropped 3 m, moved 0.2 m to starboard and fallen 1 m behind its carriage
  // position reports X = +1 (aft), Y = +0.2, Z = +3 (report 000: "X, Y and Z are positive to
  // rear, starboard and down").
  const vector_in<flight, double> d_F(-1.0, 0.2, 3.0);
  const vector_in<reporting, double> d_R = to_reporting(d_F);
  CHECK_THAT(d_R.coords(), test::is_close_to<3>(Eigen::Vector3d(1.0, 0.2, 3.0), 0.0));
  CHECK_THAT(from_reporting(d_R).coords(), test::is_close_to<3>(d_F.coords(), 0.0));

  const Eigen::Matrix3d M = matrix_of([](const Eigen::Vector3d& e) {
    return Eigen::Vector3d(to_reporting(vector_in<flight, double>(e)).coords());
  });
  CHECK(M.determinant() == Approx(-1.0).epsilon(0).margin(0.0));  // left-handed: not a rotation
  CHECK((M * M - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0);  // an involution

  // Why only displacements: a reflection reverses cross products, so a moment or an angular
  // rate (axial vectors) would come out with the wrong sign.
  const Eigen::Vector3d a(1.0, 2.0, 0.5), b(-0.3, 0.7, 2.0);
  const Eigen::Vector3d reflected_cross = M * a.cross(b);
  const Eigen::Vector3d cross_of_reflected = (M * a).cross(M * b);
  CHECK_THAT(reflected_cross, test::is_close_to<3>(Eigen::Vector3d(-cross_of_reflected), round_off));
}

TEST_CASE("Rotations compose by matching frames and invert by swapping them", "[core][frames]") {
  const rotation<inertial, body, double> R_WB(
      quaternion_from_euler(0.4, -0.3, 1.1));  // an arbitrary attitude
  const rotation<body, cfd_body, double> R_B_CB = cfd_body_from_body<double>().inverse();
  const rotation<global_grid, inertial, double> R_G_W = global_grid_from_inertial<double>();

  const auto R_G_CB = R_G_W * R_WB * R_B_CB;
  static_assert(std::is_same_v<decltype(R_G_CB), const rotation<global_grid, cfd_body, double>>);
  check_proper_rotation(R_G_CB);

  // Applying the composition equals applying the pieces in turn.
  const vector_in<cfd_body, double> v(sample);
  const vector_in<global_grid, double> once = R_G_CB * v;
  const vector_in<global_grid, double> in_turn = R_G_W * (R_WB * (R_B_CB * v));
  CHECK_THAT(once.coords(), test::is_close_to<3>(in_turn.coords(), round_off));

  // Composition with the inverse is the identity, in both orders.
  const rotation<cfd_body, cfd_body, double> I1 = R_G_CB.inverse() * R_G_CB;
  const rotation<global_grid, global_grid, double> I2 = R_G_CB * R_G_CB.inverse();
  CHECK((I1.matrix() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= round_off);
  CHECK((I2.matrix() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= round_off);

  // A rotation built from a quaternion is that quaternion's matrix (body to world: R_WB).
  const Eigen::Quaterniond q = quaternion_from_euler(0.4, -0.3, 1.1);
  CHECK((R_WB.matrix() - q.toRotationMatrix()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("Rigid transforms move points, and points differ by vectors of the same frame",
          "[core][frames]") {
  // The store at CG position p_WB_W with attitude q_WB: a point r_B on the store (relative to
  // the CG, body axes) is at p_WB_W + R_WB r_B in W (report 003 eq. A-5).
  const Eigen::Quaterniond q = quaternion_from_euler(-0.8, 0.25, 0.6);
  const point_in<inertial, double> cg(0.3, -0.1, 2.0);
  const transform<inertial, body, double> X_WB(rotation<inertial, body, double>(q), cg);
  const point_in<body, double> r_B(1.2, 0.0, -0.25);

  const point_in<inertial, double> r_W = X_WB * r_B;
  CHECK_THAT(r_W.coords(),
             test::is_close_to<3>(Eigen::Vector3d(cg.coords() + q * r_B.coords()), round_off));
  // The CG itself maps to the origin of B expressed in W.
  CHECK_THAT((X_WB * point_in<body, double>()).coords(), test::is_close_to<3>(cg.coords(), 0.0));

  // Inverse transform round trip.
  const transform<body, inertial, double> X_BW = X_WB.inverse();
  CHECK_THAT((X_BW * r_W).coords(), test::is_close_to<3>(r_B.coords(), round_off));
  CHECK_THAT((X_WB * (X_BW * point_in<inertial, double>(sample))).coords(),
             test::is_close_to<3>(sample, round_off));

  // Point − point = vector (displacement), point + vector = point; displacements rotate
  // without the translation.
  const point_in<body, double> s_B(-0.9, 0.1, -0.25);
  const vector_in<body, double> d_B = r_B - s_B;
  const vector_in<inertial, double> d_W = (X_WB * r_B) - (X_WB * s_B);
  CHECK_THAT(d_W.coords(),
             test::is_close_to<3>((X_WB.rotation_part() * d_B).coords(), round_off));
  CHECK_THAT((s_B + d_B).coords(), test::is_close_to<3>(r_B.coords(), round_off));
}

TEST_CASE("Ejector inputs in CFD Body axes push the store down and pitch it nose up "
          "(report 003 D.5 and E.1)",
          "[core][frames][ejector]") {
  using namespace units;
  // Report 003 D.5 (CFD Body axes: x rearward, z up; ft and lbf): the forward piston at
  // XE1B = −0.59 ft (forward of the CG), ZE1B = +0.8333 ft (top of the store) pushes with
  // EFZ1B = −2400 lbf (downward); the aft piston at XE2B = +1.08 ft with EFZ2B = −9600 lbf.
  const auto R_B_CB = cfd_body_from_body<double>().inverse();
  struct piston {
    double x_ft, z_ft, fz_lbf;
  };
  body_wrench<double> total;
  Eigen::Vector3d moment_CB = Eigen::Vector3d::Zero();
  for (const piston p : {piston{-0.59, 0.8333333, -2400.0}, piston{1.08, 0.8333333, -9600.0}}) {
    const point_in<cfd_body, double> at_CB(feet(p.x_ft), 0.0, feet(p.z_ft));
    const vector_in<cfd_body, double> f_CB(0.0, 0.0, lbf(p.fz_lbf));
    // Rotate both to body axes, then take the moment there (M = r × F about the CG).
    const vector_in<body, double> f_B = R_B_CB * f_CB;
    const vector_in<body, double> r_B = R_B_CB * (at_CB - point_in<cfd_body, double>());
    total += body_wrench<double>::force_at(f_B.coords(), r_B.coords());
    moment_CB += at_CB.coords().cross(f_CB.coords());
    CHECK(f_B.z() > 0.0);  // each piston pushes along +z_B: down
  }
  // Net force: 12000 lbf down, nothing else.
  CHECK_THAT(total.force_B, test::is_close_to<3>(Eigen::Vector3d(0, 0, lbf(12000.0)), 1e-9));
  // Net pitching moment about +y_B: 9600·1.08 − 2400·0.59 = 8952 ft·lbf, nose up (positive).
  const double expected_My = foot_pound_force * (9600.0 * 1.08 - 2400.0 * 0.59);
  CHECK(total.moment_B.y() > 0.0);
  CHECK(total.moment_B.y() == Approx(expected_My).epsilon(1e-12));
  CHECK(std::abs(total.moment_B.x()) <= 1e-9);
  CHECK(std::abs(total.moment_B.z()) <= 1e-9);
  // The moment taken in CFD Body axes and rotated is the same: a proper rotation preserves
  // cross products (report 003 E.1 computes the ejector moments in CFD Body axes).
  CHECK_THAT(Eigen::Vector3d((R_B_CB * vector_in<cfd_body, double>(moment_CB)).coords()),
             test::is_close_to<3>(total.moment_B, 1e-9));
}

TEST_CASE("The report's G2P matrix is pylon-from-inertial after inertial-from-global-grid for a "
          "store carried at zero attitude (report 003 D.5 and E.1)",
          "[core][frames][ejector]") {
  // Pylon axes: the store axes at carriage, fixed to the (non-manoeuvring) aircraft. For a store
  // carried at zero attitude they are the inertial axes: R_P_W = R_WB(carriage)ᵀ = I.
  const Eigen::Quaterniond q_carriage = Eigen::Quaterniond::Identity();
  const rotation<pylon, inertial, double> R_P_W(q_carriage.conjugate());
  const rotation<pylon, global_grid, double> G2P =
      R_P_W * global_grid_from_inertial<double>().inverse();
  // D.5: G2PXX = −1, G2PYY = 1, G2PZZ = −1, all others 0.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected.diagonal() << -1.0, 1.0, -1.0;
  CHECK((G2P.matrix() - expected).cwiseAbs().maxCoeff() == 0.0);

  // The cut-off test of E.1 reads dz_P = [G2P] dr_G: a piston foot that has moved 0.1 m down
  // (−z in the up-pointing grid axes) has a positive pylon stroke (z_P down).
  const vector_in<pylon, double> d_P = G2P * vector_in<global_grid, double>(0.0, 0.0, -0.1);
  CHECK(d_P.z() == Approx(0.1).epsilon(0).margin(0.0));
}

TEST_CASE("Global Grid Euler angles are (−psi, theta, −phi) of the Flight Axis angles, and pitch is "
          "nose-up positive in both (report 003 G)",
          "[core][frames][euler]") {
  const auto R_G_W = global_grid_from_inertial<double>();
  const auto R_B_CB = cfd_body_from_body<double>().inverse();
  const double deg = units::degree;
  int cases = 0;
  // Away from ±90° pitch and from ±180° yaw/roll (where −ψ wraps), the angles are unique.
  for (double psi : {-150.0, -60.0, -5.0, 0.0, 20.0, 90.0, 170.0})
    for (double theta : {-80.0, -30.0, 0.0, 10.0, 45.0, 85.0})
      for (double phi : {-170.0, -45.0, 0.0, 3.0, 60.0, 135.0}) {
        INFO("psi " << psi << ", theta " << theta << ", phi " << phi << " deg");
        const Eigen::Quaterniond q_WB = quaternion_from_euler(psi * deg, theta * deg, phi * deg);
        // CFD Body axes expressed in Global Grid axes: R_G_CB = R_G_W R_WB R_B_CB.
        const rotation<global_grid, cfd_body, double> R_G_CB =
            R_G_W * rotation<inertial, body, double>(q_WB) * R_B_CB;
        // Report 003 G: yaw η about z (up), pitch ν about the new y, roll ω about the new x
        // (rearward), all right-handed: the same 3-2-1 sequence, so the same extraction.
        const euler_321<double> grid = euler_angles(Eigen::Quaterniond(R_G_CB.matrix()));
        // atan2/asin of exactly transformed entries: a few eps.
        CHECK(grid.psi == Approx(-psi * deg).epsilon(0).margin(1e-12));
        CHECK(grid.theta == Approx(theta * deg).epsilon(0).margin(1e-12));
        CHECK(grid.phi == Approx(-phi * deg).epsilon(0).margin(1e-12));
        ++cases;
      }
  CHECK(cases == 7 * 6 * 6);

  SECTION("a nose-up store has θ > 0 and ν > 0: its nose is above the horizon in both systems") {
    const Eigen::Quaterniond q_WB = quaternion_from_euler(0.0, 10.0 * deg, 0.0);
    const Eigen::Vector3d nose_W = q_WB * Eigen::Vector3d::UnitX();  // +x_B is the nose
    CHECK(nose_W.z() < 0.0);  // z_W down: negative is up
    // In CFD Body axes the nose is −x_CB; in the grid (z up) it points up.
    const auto R_G_CB = R_G_W * rotation<inertial, body, double>(q_WB) * R_B_CB;
    const vector_in<global_grid, double> nose_G = R_G_CB * vector_in<cfd_body, double>(-1, 0, 0);
    CHECK(nose_G.z() > 0.0);
    CHECK(euler_angles(Eigen::Quaterniond(R_G_CB.matrix())).theta > 0.0);
  }
  SECTION("ψ > 0 is nose right and φ > 0 right wing down (reports 000 and 004)") {
    const Eigen::Quaterniond yawed = quaternion_from_euler(10.0 * deg, 0.0, 0.0);
    CHECK((yawed * Eigen::Vector3d::UnitX()).y() > 0.0);  // nose towards +y (right)
    const Eigen::Quaterniond rolled = quaternion_from_euler(0.0, 0.0, 10.0 * deg);
    CHECK((rolled * Eigen::Vector3d::UnitY()).z() > 0.0);  // right wing towards +z (down)
  }
}

}  // namespace STORESEP_UNITY_ID
