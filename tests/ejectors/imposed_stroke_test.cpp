// Imposed-velocity stroke (report 001 section 4): 5 m/s downward with the other degrees of
// freedom held until the stroke length, then free motion.
#include <cmath>
#include <vector>

#include "support/helpers.hpp"
#include "storesep/core/so3.hpp"
#include "storesep/ejectors/imposed_stroke.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {
/// Loads that would move and turn the store if the stroke did not hold it (N, N m, body axes).
struct disturbance {
  body_wrench<double> operator()(double, const rigid_body_state<double>&) const {
    return {Eigen::Vector3d(500.0, -300.0, -2000.0), Eigen::Vector3d(1000.0, 2000.0, -1500.0)};
  }
};
template <class Integrator, class UserLoads = loads::no_user_loads<double>>
struct stroke_policies : default_policies<double> {
  using integrator = Integrator;
  using ejector = ejectors::imposed_stroke<double>;
  using user_loads = UserLoads;
};
}  // namespace

TEMPLATE_TEST_CASE("The imposed stroke holds the other DOFs, moves the store at exactly 5 m/s and releases it at stroke/5 s (report 001 section 4)",
                   "[ejectors][imposed_stroke]", integrators::classic_rk4<double>,
                   integrators::lie_rk4<double>) {
  using sim_t = simulator<stroke_policies<TestType>>;
  using disturbed_t = simulator<stroke_policies<TestType, loads::user_loads<double, disturbance>>>;
  const double stroke = 0.257, V = 5.0, g = units::standard_gravity;  // report 001: full stroke
  // Carried 4 deg nose-down and 1 deg yawed: the stroke runs along the store's z axis at carriage
  // (pylon z), not along W's z.
  rigid_body_state<double> carriage;
  carriage.q_WB = so3::axis_rotation(2, units::degrees(1.0)) * so3::axis_rotation(1, units::degrees(-4.0));
  const Eigen::Vector3d down_P = carriage.q_WB * Eigen::Vector3d(0, 0, 1);
  sim_t sim({.store = test::generic_store(), .flight = test::generic_flight(),
             .ejector = ejectors::imposed_stroke<double>(stroke, V),
             .step_controller = stepping::fixed_step<double>(1e-4)});
  const double t_release = stroke / V;  // 0.0514 s
  std::size_t during = 0;
  auto check_sample = [&](const step_sample<double>& s) {
    if (s.t > t_release - 1e-12) return;
    ++during;
    // During the stroke every rate is constant, so RK4 is exact up to round-off: a few eps of
    // the 0.26 m and 5 m/s involved per step, over at most 514 steps: 1e-12.
    const Eigen::Vector3d expected_p = V * s.t * down_P;
    CHECK_THAT(Eigen::Vector3d(s.state.p_WB_W), test::is_close_to<3>(expected_p, 1e-12));
    CHECK_THAT(Eigen::Vector3d(s.state.v_WB_W), test::is_close_to<3>(Eigen::Vector3d(V * down_P), 1e-12));
    CHECK_THAT(s.state.q_WB, test::equals_up_to_sign(carriage.q_WB, 1e-15));
    CHECK(s.state.w_WB_B.norm() == 0.0);
  };
  run_options o;
  o.end_time = 0.3;
  // First with a force and a moment that the stroke must override (gravity alone acts through
  // the CG and would not test the rotational hold).
  disturbed_t held({.store = test::generic_store(), .flight = test::generic_flight(),
                    .ejector = ejectors::imposed_stroke<double>(stroke, V),
                    .step_controller = stepping::fixed_step<double>(1e-4),
                    .user_loads = loads::user_loads<double, disturbance>(disturbance{})});
  const auto rd = held.run(carriage, o, check_sample);
  CHECK(during > 500);
  REQUIRE(rd.events.size() == 1);
  CHECK(std::abs(rd.events[0].t - t_release) <= 2e-10);
  // Then without it, to follow the free motion after the release exactly.
  during = 0;
  const auto r = sim.run(carriage, o, check_sample);
  CHECK(during > 500);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "stroke end");
  CHECK(std::abs(r.events[0].t - t_release) <= 2e-10);  // event tolerance 1e-10 s
  CHECK(sim.ejector().release_time() == r.events[0].t);
  CHECK_FALSE(sim.ejector().active());
  // Then free motion under gravity (no aero): the velocity at release continues and g adds to
  // it, exactly (RK4 integrates a parabola exactly): round-off ~1e-13; the located time's
  // 1e-10 s error shifts the result by V x 1e-10 = 5e-10 m at most.
  const double T = o.end_time - r.events[0].t;
  const Eigen::Vector3d p_exact = (stroke + V * T) * down_P + Eigen::Vector3d(0, 0, 0.5 * g * T * T);
  const Eigen::Vector3d v_exact = V * down_P + Eigen::Vector3d(0, 0, g * T);
  CHECK_THAT(Eigen::Vector3d(r.state.p_WB_W), test::is_close_to<3>(p_exact, 1e-9));
  CHECK_THAT(Eigen::Vector3d(r.state.v_WB_W), test::is_close_to<3>(v_exact, 1e-9));
  CHECK_THAT(r.state.q_WB, test::equals_up_to_sign(carriage.q_WB, 1e-15));  // no moment
}

TEST_CASE("An imposed stroke survives a checkpoint taken during the stroke (report 001 section 4, report 003 SXDFRST)",
          "[ejectors][imposed_stroke][restart]") {
  using sim_t = simulator<stroke_policies<integrators::classic_rk4<double>>>;
  auto make = [] {
    return sim_t({.store = test::generic_store(), .flight = test::generic_flight(),
                  .ejector = ejectors::imposed_stroke<double>(0.129, 5.0),  // report 001 half stroke
                  .step_controller = stepping::fixed_step<double>(1e-4)});
  };
  run_options o;
  o.end_time = 0.1;
  // A carriage pose other than the default, so that a fresh simulator's ejector must re-create
  // the pylon frame from the carriage state in the restart text.
  rigid_body_state<double> carriage;
  carriage.q_WB = so3::axis_rotation(1, units::degrees(-4.0));
  carriage.p_WB_W = Eigen::Vector3d(0.2, -0.1, 0.05);
  sim_t whole = make();
  const auto r0 = whole.run(carriage, o);
  sim_t first = make();
  run_options stop = o;
  stop.max_steps = 100;  // t = 0.01 s, inside the 0.0258 s stroke
  first.run(carriage, stop);
  REQUIRE(first.ejector().active());
  sim_t second = make();
  const auto r1 = second.resume(first.checkpoint(), o);
  CHECK(to_flat(r1.state) == to_flat(r0.state));
  REQUIRE(r1.events.size() == 1);
  CHECK(r1.events[0].t == r0.events[0].t);
}

}  // namespace STORESEP_UNITY_ID
