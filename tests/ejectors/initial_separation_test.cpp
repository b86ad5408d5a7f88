// An ejector given by its result: release offset and velocity in pylon axes (report 002:
// one store radius below carriage at 10 ft/s; report 004: 8 ft/s).
#include <cmath>

#include "support/helpers.hpp"
#include "storesep/core/so3.hpp"
#include "storesep/ejectors/initial_separation.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
struct separation_policies : default_policies<double> {
  using ejector = ejectors::initial_separation<double>;
};
using separation_simulator = simulator<separation_policies>;
}  // namespace

TEST_CASE("Released one store radius below carriage at 10 ft/s, the store starts there and falls freely (report 002, Trajectory Studies)",
          "[ejectors][initial_separation]") {
  using namespace units;
  const double radius = feet(1.6667) / 2;  // report 003 Table 1: diameter 1.6667 ft
  separation_simulator sim({.store = test::generic_store(), .flight = test::generic_flight(),
                            .ejector = ejectors::initial_separation<double>::report_002(radius),
                            .step_controller = stepping::fixed_step<double>(1e-3)});
  rigid_body_state<double> at_start;
  auto first = [&](const step_sample<double>& s) {
    if (s.step == 0) at_start = s.state;
  };
  run_options o;
  o.end_time = 0.5;
  const auto r = sim.run(rigid_body_state<double>{}, o, first);
  // The state at t = 0 is carriage + offset, with the given velocity: exactly.
  CHECK(at_start.p_WB_W == Eigen::Vector3d(0, 0, radius));
  CHECK(at_start.v_WB_W == Eigen::Vector3d(0, 0, feet(10.0)));
  CHECK(at_start.w_WB_B.norm() == 0.0);
  // Then gravity alone (RK4 exact for the parabola; round-off ~1e-14 over 500 steps).
  const double T = 0.5, g = standard_gravity;
  CHECK_THAT(Eigen::Vector3d(r.state.p_WB_W),
             test::is_close_to<3>(Eigen::Vector3d(0, 0, radius + feet(10.0) * T + 0.5 * g * T * T), 1e-12));
  CHECK(sim.ejector().wrench(load_query<double>{0.0, r.state, store_airflow<double>{}, sim.flight(),
                                                sim.store(), 0, {}}).force_B.norm() == 0.0);
}

TEST_CASE("Offsets and velocities are in pylon axes: a store carried nose-down is ejected along its own z (report 004: 8 ft/s)",
          "[ejectors][initial_separation]") {
  using namespace units;
  rigid_body_state<double> carriage;
  carriage.q_WB = so3::axis_rotation(1, degrees(-5.0));  // 5 deg nose-down at carriage
  carriage.p_WB_W = Eigen::Vector3d(0.0, 0.0, 0.0);
  const auto e8 = ejectors::initial_separation<double>::report_004();
  CHECK(e8.velocity_P() == Eigen::Vector3d(0, 0, feet(8.0)));
  const Eigen::Vector3d w0(0.0, 0.7, 0.0);  // an ejector that also imparts a pitch rate
  ejectors::initial_separation<double> e(Eigen::Vector3d(0.0, 0.0, 0.1), e8.velocity_P(), w0);
  e.initialise(run_context<double>{test::generic_flight(), test::generic_store(), carriage, 0.0});
  rigid_body_state<double> x = carriage;
  e.adjust_initial_state(x);
  const Eigen::Vector3d down_P = carriage.q_WB * Eigen::Vector3d(0, 0, 1);
  // One rotation of exact inputs: a few eps.
  CHECK_THAT(Eigen::Vector3d(x.p_WB_W), test::is_close_to<3>(Eigen::Vector3d(0.1 * down_P), 1e-16));
  CHECK_THAT(Eigen::Vector3d(x.v_WB_W), test::is_close_to<3>(Eigen::Vector3d(feet(8.0) * down_P), 1e-15));
  CHECK(x.w_WB_B == w0);
  CHECK(down_P.x() < 0.0);  // nose-down: its z axis leans back
}

}  // namespace STORESEP_UNITY_ID
