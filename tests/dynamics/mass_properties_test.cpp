// Mass properties (dynamics/mass_properties.hpp): report 003's sign convention of the products of
// inertia (eq. A-10) and its CFD Body form (A.2.2), the generic store of report 001 Table 1 in SI,
// and every bad-input path, each naming the field and the value.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/helpers.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/core/units.hpp"
#include "storesep/dynamics/mass_properties.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

struct point_mass {
  double m;
  Eigen::Vector3d r;  // relative to the CG
};

/// Tensor of a set of point masses from its definition, I = Σ m (|r|² E − r rᵀ).
Eigen::Matrix3d tensor_of(const std::vector<point_mass>& pts) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto& p : pts)
    I += p.m * (p.r.squaredNorm() * Eigen::Matrix3d::Identity() - p.r * p.r.transpose());
  return I;
}

/// An asymmetric set of point masses whose CG is at the origin.
std::vector<point_mass> asymmetric_body() {
  std::vector<point_mass> pts{{2.0, {1.0, 0.5, -0.3}}, {1.0, {-1.2, 0.8, 0.4}},
                              {3.0, {0.2, -0.6, 0.7}}, {1.5, {-0.5, 0.1, -1.1}}};
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();
  double m = 0;
  for (const auto& p : pts) {
    cg += p.m * p.r;
    m += p.m;
  }
  cg /= m;
  for (auto& p : pts) p.r -= cg;
  return pts;
}

/// Runs `make` and returns the invalid_input it throws (fails the test when it does not throw).
template <class F>
invalid_input thrown_by(F make) {
  try {
    make();
  } catch (const invalid_input& e) {
    return e;
  }
  FAIL("expected storesep::invalid_input");
  return invalid_input("", "", "");
}

const Eigen::Matrix3d unit_tensor = Eigen::Matrix3d::Identity();
}  // namespace

TEST_CASE("Products of inertia enter the tensor with a minus sign (report 003 eq. A-10)",
          "[dynamics][mass_properties]") {
  // A-10 with P_xy = ∫ x y dm etc.: I = [[Ixx, −Pxy, −Pxz], [−Pxy, Iyy, −Pyz], [−Pxz, −Pyz, Izz]].
  const auto pts = asymmetric_body();
  double Ixx = 0, Iyy = 0, Izz = 0, Pxy = 0, Pxz = 0, Pyz = 0, m = 0;
  for (const auto& p : pts) {
    const double x = p.r.x(), y = p.r.y(), z = p.r.z();
    Ixx += p.m * (y * y + z * z);
    Iyy += p.m * (x * x + z * z);
    Izz += p.m * (x * x + y * y);
    Pxy += p.m * x * y;
    Pxz += p.m * x * z;
    Pyz += p.m * y * z;
    m += p.m;
  }
  const auto mp = mass_properties<double>::from_products(m, Ixx, Iyy, Izz, Pxy, Pxz, Pyz);
  // The same tensor as the definition Σ m (|r|² E − r rᵀ): the convention is physical.
  CHECK((mp.inertia_B() - tensor_of(pts)).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK(mp.inertia_B()(0, 1) == -Pxy);
  CHECK(mp.inertia_B()(0, 2) == -Pxz);
  CHECK(mp.inertia_B()(1, 2) == -Pyz);
  CHECK(mp.inertia_B()(1, 0) == -Pxy);
  CHECK(mp.mass() == m);
  // The inverse is stored with it.
  CHECK((mp.inertia_B() * mp.inertia_inverse_B() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
        1e-13);
}

TEST_CASE("A tensor given in CFD Body axes flips Pxy and Pyz but not Pxz (report 003 A.2.2)",
          "[dynamics][mass_properties]") {
  // Report 003 B.3's tensor as printed in CFD Body axes [slug ft²]. Its principal moments violate
  // the triangle inequality, so it is admitted as a mathematical test body.
  Eigen::Matrix3d I_CB;
  I_CB << 20, -36, -2, -36, 360, -36, -2, -36, 360;
  const auto mp = mass_properties<double>::from_cfd_body_tensor(
      1.0, I_CB, Eigen::Vector3d::Zero(), "store", inertia_check::positive_definite_only);
  Eigen::Matrix3d expected_B;
  expected_B << 20, 36, -2, 36, 360, 36, -2, 36, 360;
  CHECK((mp.inertia_B() - expected_B).cwiseAbs().maxCoeff() == 0.0);

  SECTION("it is the tensor of the same mass distribution with coordinates in body axes") {
    const auto pts_CB = asymmetric_body();  // coordinates in CFD Body axes
    std::vector<point_mass> pts_B;
    const auto R_B_CB = frames::cfd_body_from_body<double>().inverse();
    for (const auto& p : pts_CB)
      pts_B.push_back({p.m, (R_B_CB * frames::vector_in<frames::cfd_body, double>(p.r)).coords()});
    const auto from_CB = mass_properties<double>::from_cfd_body_tensor(1.0, tensor_of(pts_CB));
    CHECK((from_CB.inertia_B() - tensor_of(pts_B)).cwiseAbs().maxCoeff() <= 1e-14);
  }
}

TEST_CASE("The generic store in SI equals report 001 Table 1 within the table's rounding",
          "[dynamics][mass_properties][generic_store]") {
  using namespace units;
  const mass_properties<double> mp = test::generic_store();
  // Table 1: weight 8896.4 N (907.2 kg), CG 1.41 m aft of the nose (1.417 m from 4.65 ft),
  // Ixx 27.12 kg m², Iyy = Izz 488.1 kg m². Each value is compared within half a unit of its
  // last printed digit.
  CHECK(std::abs(mp.mass() - 907.2) <= 0.05);
  CHECK(std::abs(mp.mass() * standard_gravity - 8896.4) <= 0.05);
  CHECK(std::abs(mp.inertia_B()(0, 0) - 27.12) <= 0.005);
  CHECK(std::abs(mp.inertia_B()(1, 1) - 488.1) <= 0.05);
  CHECK(std::abs(mp.inertia_B()(2, 2) - 488.1) <= 0.05);
  CHECK(std::abs(-mp.cg_from_reference_B().x() - 1.417) <= 0.0005);
  CHECK(std::abs(-mp.cg_from_reference_B().x() - 1.41) <= 0.01);
  CHECK(mp.inertia_B()(0, 1) == 0.0);
  // The ejector data of the same table from report 003 D.5 in imperial units.
  CHECK(std::abs(feet(4.06) - 1.24) <= 0.005);     // forward ejector [m aft of the nose]
  CHECK(std::abs(feet(5.73) - 1.75) <= 0.005);     // aft ejector
  CHECK(std::abs(lbf(2400.0) - 10675.7) <= 0.05);  // forward ejector force [N]
  CHECK(std::abs(lbf(9600.0) - 42702.9) <= 0.05);  // aft ejector force
  CHECK(std::abs(feet(0.33) - 0.1) <= 0.005);      // stroke [m] (Table 1 prints 0.1)

  SECTION("points given from the nose are placed relative to the CG") {
    // The aft ejector, 5.73 ft aft of the nose, is 1.08 ft aft of the CG (report 003 D.5 XE2B).
    const Eigen::Vector3d aft_ejector = mp.from_cg(Eigen::Vector3d(-feet(5.73), 0, 0));
    CHECK(aft_ejector.x() == Approx(-feet(1.08)).epsilon(1e-12));
  }
}

TEST_CASE("Bad mass properties are rejected before any work, naming the field and the value",
          "[dynamics][mass_properties][invalid_input]") {
  SECTION("mass <= 0, NaN or infinite") {
    for (double m : {0.0, -1.0, not_a_number, infinity}) {
      const invalid_input e = thrown_by([&] { (void)mass_properties<double>(m, unit_tensor); });
      CHECK(e.field() == "store.mass");
      CHECK(e.value() == detail::to_text(m));
      CHECK_THAT(e.what(), Catch::Contains("store.mass") && Catch::Contains("got " + detail::to_text(m)) &&
                               Catch::Contains("a finite mass > 0 kg"));
    }
  }
  SECTION("the key path given by the caller is used") {
    const invalid_input e = thrown_by([] {
      (void)mass_properties<double>(-3.0, unit_tensor, Eigen::Vector3d::Zero(), "stores[2]");
    });
    CHECK(e.field() == "stores[2].mass");
    CHECK_THAT(e.what(), Catch::StartsWith("stores[2].mass: got -3, expected"));
  }
  SECTION("an inertia entry that is NaN") {
    Eigen::Matrix3d I = unit_tensor;
    I(1, 1) = not_a_number;
    const invalid_input e = thrown_by([&] { (void)mass_properties<double>(1.0, I); });
    CHECK(e.field() == "store.inertia");
    CHECK_THAT(e.what(), Catch::Contains("nan") && Catch::Contains("finite entries"));
  }
  SECTION("an all-zero tensor") {
    const invalid_input e =
        thrown_by([] { (void)mass_properties<double>(1.0, Eigen::Matrix3d::Zero()); });
    CHECK(e.field() == "store.inertia");
    CHECK_THAT(e.what(), Catch::Contains("non-zero"));
  }
  SECTION("an asymmetric tensor") {
    Eigen::Matrix3d I;
    I << 2, 0.5, 0, 0.4, 3, 0, 0, 0, 4;
    const invalid_input e = thrown_by([&] { (void)mass_properties<double>(1.0, I); });
    CHECK(e.field() == "store.inertia");
    // The value is the tensor itself, row by row.
    CHECK(e.value() == "[[2, 0.5, 0], [0.4, 3, 0], [0, 0, 4]]");
    CHECK_THAT(e.what(), Catch::Contains("symmetric"));
  }
  SECTION("a tensor that is not positive definite") {
    Eigen::Matrix3d I;
    I << 1, 2, 0, 2, 1, 0, 0, 0, 1;  // eigenvalues −1, 1, 3 (the message lists them)
    const invalid_input e = thrown_by([&] { (void)mass_properties<double>(1.0, I); });
    CHECK(e.field() == "store.inertia");
    CHECK(e.value() == "[[1, 2, 0], [2, 1, 0], [0, 0, 1]]");
    CHECK_THAT(e.what(), Catch::Contains("positive definite") && Catch::Contains("principal moments -"));
  }
  SECTION("principal moments violating the triangle inequality, diag(1, 1, 3)") {
    Eigen::Matrix3d I = Eigen::Vector3d(1, 1, 3).asDiagonal();
    const invalid_input e = thrown_by([&] { (void)mass_properties<double>(1.0, I); });
    CHECK(e.field() == "store.inertia");
    CHECK(e.value() == "[[1, 0, 0], [0, 1, 0], [0, 0, 3]]");
    CHECK_THAT(e.what(), Catch::Contains("I1 + I2 >= I3") && Catch::Contains("1 1 3") &&
                             Catch::Contains("no real mass distribution"));
    // Also through the report-003 factories.
    CHECK_THROWS_AS(mass_properties<double>::from_products(1.0, 1.0, 1.0, 3.0, 0, 0, 0),
                    invalid_input);
    CHECK_THROWS_AS(mass_properties<double>::from_cfd_body_tensor(1.0, I), invalid_input);
    // Admitted when asked for explicitly (mathematical test bodies, report 003 B.3).
    CHECK_NOTHROW(mass_properties<double>(1.0, I, Eigen::Vector3d::Zero(), "store",
                                          inertia_check::positive_definite_only));
    // ...but positive definiteness is still required.
    CHECK_THROWS_AS(mass_properties<double>(1.0, Eigen::Matrix3d(Eigen::Vector3d(1, 1, -3).asDiagonal()),
                                            Eigen::Vector3d::Zero(), "store",
                                            inertia_check::positive_definite_only),
                    invalid_input);
  }
  SECTION("report 003 B.3's asymmetric body is rejected as a physical store") {
    Eigen::Matrix3d I_CB;
    I_CB << 20, -36, -2, -36, 360, -36, -2, -36, 360;
    const invalid_input e = thrown_by([&] { (void)mass_properties<double>::from_cfd_body_tensor(1.0, I_CB); });
    CHECK(e.field() == "store.inertia");
    CHECK_THAT(e.what(), Catch::Contains("I1 + I2 >= I3"));
  }
}

TEST_CASE("Limit cases of real mass distributions are accepted", "[dynamics][mass_properties]") {
  // A thin flat plate has Izz = Ixx + Iyy exactly (the triangle inequality's equality case).
  CHECK_NOTHROW(mass_properties<double>(1.0, Eigen::Matrix3d(Eigen::Vector3d(1, 2, 3).asDiagonal())));
  // A slender rod: one tiny moment, two equal large ones.
  CHECK_NOTHROW(mass_properties<double>(1.0, Eigen::Matrix3d(Eigen::Vector3d(1e-6, 50, 50).asDiagonal())));
  // Symmetry is checked relative to the tensor's scale: round-off asymmetry passes.
  Eigen::Matrix3d I;
  I << 360, 1e-13, 0, 0, 360, 0, 0, 0, 20;
  CHECK_NOTHROW(mass_properties<double>(1.0, I));
}

TEST_CASE("Mass properties cast to another scalar type keep their values",
          "[dynamics][mass_properties]") {
  const mass_properties<double> mp = test::generic_store();
  const mass_properties<long double> ml = mp.cast<long double>();
  CHECK(static_cast<double>(ml.mass()) == mp.mass());
  CHECK(static_cast<double>(ml.inertia_B()(1, 1)) == mp.inertia_B()(1, 1));
  CHECK(static_cast<double>(ml.cg_from_reference_B().x()) == mp.cg_from_reference_B().x());
}

}  // namespace STORESEP_UNITY_ID
