// Every ejector validates its inputs before any work starts and names the offending field
// (storesep error rules: invalid_input with a key path); and every one models the Ejector concept.
#include <cmath>
#include <functional>
#include <limits>

#include "support/helpers.hpp"
#include "storesep/ejectors/generic_store_ejector.hpp"
#include "storesep/ejectors/imposed_stroke.hpp"
#include "storesep/ejectors/initial_separation.hpp"
#include "storesep/ejectors/prescribed_motion.hpp"
#include "storesep/simulator.hpp"

#include <unsupported/Eigen/AutoDiff>  // after Eigen/Core

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
std::string field_of(const std::function<void()>& make) {
  try {
    make();
  } catch (const invalid_input& e) {
    return e.field();
  }
  return "no exception";
}
const double not_a_number = std::numeric_limits<double>::quiet_NaN();
using P = ejectors::piston<double>;
P good_piston() { return P::constant_force("p", Eigen::Vector3d(-1, 0, -0.25), Eigen::Vector3d(0, 0, 1e4), 0.1); }
}  // namespace

static_assert(Ejector<ejectors::piston_ejector<double>, double>);
static_assert(Ejector<ejectors::initial_separation<double>, double>);
static_assert(Ejector<ejectors::imposed_stroke<double>, double>);
static_assert(Ejector<ejectors::prescribed_motion<double>, double>);
static_assert(hooks::can_prescribe_motion<ejectors::prescribed_motion<double>, double>());
static_assert(!hooks::can_prescribe_motion<ejectors::piston_ejector<double>, double>());

TEST_CASE("Piston ejectors reject negative strokes, zero force vectors, NaN and empty sets, naming the piston (report 003 E.1 inputs)",
          "[ejectors][piston][errors]") {
  using pe = ejectors::piston_ejector<double>;
  CHECK(field_of([] { pe({good_piston()}); }) == "no exception");
  CHECK(field_of([] { pe(std::vector<P>{}); }) == "ejector.pistons");
  CHECK(field_of([] {
          P p = good_piston();
          p.stroke = -0.1;
          pe({good_piston(), p});
        }) == "ejector.pistons[1].stroke");
  CHECK(field_of([] {
          P p = good_piston();
          p.stroke = 0.0;
          pe({p});
        }) == "ejector.pistons[0].stroke");
  CHECK(field_of([] { pe({P::constant_force("p", Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::Zero(), 0.1)}); }) ==
        "ejector.pistons[0].force_B");
  CHECK(field_of([] { pe({P::constant_force("p", Eigen::Vector3d(not_a_number, 0, 0), Eigen::Vector3d(0, 0, 1), 0.1)}); }) ==
        "ejector.pistons[0].point_B");
  CHECK(field_of([] { pe({P::constant_force("p", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, not_a_number, 1), 0.1)}); }) ==
        "ejector.pistons[0].force_B");
  CHECK(field_of([] { pe({P::constant_force("p", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), not_a_number)}); }) ==
        "ejector.pistons[0].stroke");
  CHECK(field_of([] {
          P p = good_piston();
          p.name.clear();
          pe({p});
        }) == "ejector.pistons[0].name");
  CHECK(field_of([] {
          pe({P::with_curve("p", Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                            ejectors::force_curve(ejectors::curve_argument::stroke, {{0, 1}, {1, 1}}), 0.1)});
        }) == "ejector.pistons[0].direction_B");
  CHECK(field_of([] {
          pe({P::with_curve("p", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1),
                            ejectors::force_curve(ejectors::curve_argument::stroke, {{0, 0}, {1, 0}}), 0.1)});
        }) == "ejector.pistons[0].curve");
  CHECK(field_of([] {
          P p = good_piston();
          p.law = ejectors::force_law::curve;  // a curve law with no curve
          pe({p});
        }) == "ejector.pistons[0].curve");
  // Canted pistons: the cant must push downwards (|angle| < 90 deg).
  CHECK(field_of([] { P::canted("p", 0.0, 0.25, units::degrees(95.0), 1e4, 0.1); }) == "ejector.piston.cant_angle");
  CHECK(field_of([] { P::canted("p", 0.0, 0.25, not_a_number, 1e4, 0.1); }) == "ejector.piston.cant_angle");
  CHECK(field_of([] { P::canted("p", 0.0, -0.25, 0.0, 1e4, 0.1); }) == "ejector.piston.radius");
  CHECK(field_of([] { ejectors::generic_store_ejector<double>(-0.33); }) == "ejector.pistons[0].stroke");
}

TEST_CASE("Imposed strokes and initial separations reject non-physical inputs, naming the field (reports 001, 002, 004)",
          "[ejectors][errors]") {
  CHECK(field_of([] { ejectors::imposed_stroke<double>(-0.257); }) == "ejector.stroke");
  CHECK(field_of([] { ejectors::imposed_stroke<double>(0.257, 0.0); }) == "ejector.velocity");
  CHECK(field_of([] { ejectors::imposed_stroke<double>(0.257, not_a_number); }) == "ejector.velocity");
  CHECK(field_of([] { ejectors::initial_separation<double>(Eigen::Vector3d(0, 0, not_a_number), Eigen::Vector3d::Zero()); }) ==
        "ejector.offset_P[2]");
  CHECK(field_of([] {
          ejectors::initial_separation<double>(Eigen::Vector3d::Zero(),
                                               Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0));
        }) == "ejector.velocity_P[0]");
  CHECK(field_of([] {
          ejectors::initial_separation<double>(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                               Eigen::Vector3d(0, not_a_number, 0));
        }) == "ejector.angular_velocity_B[1]");
}

TEST_CASE("Prescribed-motion tables reject non-increasing times, a late start, NaN and out-of-range angles, naming row and column (report 003 E.2)",
          "[ejectors][prescribed][errors]") {
  using ejectors::prescribed_pose;
  auto table = [] {
    std::vector<prescribed_pose> rows(4);
    for (int k = 0; k < 4; ++k) rows[k].t = 0.01 * k;
    return rows;
  };
  auto make = [](std::vector<prescribed_pose> rows) { ejectors::prescribed_motion<double> e(std::move(rows)); };
  CHECK(field_of([&] { make(table()); }) == "no exception");
  CHECK(field_of([&] { make({prescribed_pose{}}); }) == "ejector.table");
  CHECK(field_of([&] {
          auto r = table();
          r[2].t = r[1].t;
          make(r);
        }) == "ejector.table[2].t");
  CHECK(field_of([&] {
          auto r = table();
          r[3].t = 0.005;
          make(r);
        }) == "ejector.table[3].t");
  CHECK(field_of([&] {
          auto r = table();
          for (auto& row : r) row.t += 0.01;
          make(r);
        }) == "ejector.table[0].t");
  CHECK(field_of([&] {
          auto r = table();
          r[1].position_F.y() = not_a_number;
          make(r);
        }) == "ejector.table[1].y");
  CHECK(field_of([&] {
          auto r = table();
          r[1].theta = 2.0;  // beyond 90 deg (or degrees given as radians)
          make(r);
        }) == "ejector.table[1].theta");
  CHECK(field_of([&] {
          auto r = table();
          r[2].psi = 7.0;
          make(r);
        }) == "ejector.table[2].psi");
  CHECK(field_of([&] {
          auto r = table();
          r[2].phi = 1.0;
          r[3].phi = 1.0 - 6.2;  // a 360 deg wrap between rows 2 and 3
          make(r);
        }) == "ejector.table[3].phi");
}

TEST_CASE("Piston wrenches are differentiable: d(pitching moment)/d(aft force) is the aft piston's arm (report 003 C.1 sensitivity)",
          "[ejectors][piston][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using namespace units;
  AD F_aft(lbf(9600), 1, 0);  // seed: derivative with respect to the aft piston's force
  using PA = ejectors::piston<AD>;
  const Eigen::Matrix<AD, 3, 1> down(AD(0), AD(0), AD(1));
  ejectors::piston_ejector<AD> e({PA::constant_force("forward piston",
                                                     Eigen::Matrix<AD, 3, 1>(AD(-feet(4.06)), AD(0), AD(-feet(0.8333333))),
                                                     Eigen::Matrix<AD, 3, 1>(AD(lbf(2400)) * down), AD(feet(0.33))),
                                  PA::constant_force("aft piston",
                                                     Eigen::Matrix<AD, 3, 1>(AD(-feet(5.73)), AD(0), AD(-feet(0.8333333))),
                                                     Eigen::Matrix<AD, 3, 1>(F_aft * down), AD(feet(0.33)))});
  const auto mp = test::generic_store().cast<AD>();
  flight_condition<AD> fc;
  const rigid_body_state<AD> x;
  e.initialise(run_context<AD>{fc, mp, x, AD(0)});
  const store_airflow<AD> air = compute_airflow(x, fc);
  const load_query<AD> q{AD(0), x, air, fc, mp, 0, std::span<const rigid_body_state<AD>>(&x, 1)};
  const body_wrench<AD> w = e.wrench(q);
  // M_y = 1.08 ft * F_aft - 0.59 ft * F_fwd: dM_y/dF_aft = 1.08 ft (round-off of the feet).
  CHECK(std::abs(w.moment_B.y().derivatives()(0) - feet(5.73 - 4.65)) <= 1e-15);
  CHECK(std::abs(w.force_B.z().derivatives()(0) - 1.0) <= 1e-15);
  // The cut-off event function is differentiable in the state too (sensitivities of the
  // cut-off time): at carriage g = stroke, independent of the force.
  CHECK(std::abs(e.event_function(1, AD(0), x).value() - feet(0.33)) <= 1e-16);
}

}  // namespace STORESEP_UNITY_ID
