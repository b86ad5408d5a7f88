// Observers (analysis/observers.hpp) as the loop calls them (simulator.hpp step 6): the initial
// state as step 0 and every accepted step after it; decimation through `wants`, with events and
// the last step always delivered; the load breakdown computed only for observers that ask for it,
// and nothing at all computed when there is no observer.
#include <cmath>
#include <vector>

#include "simulator/loop_support.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {
using counting_sim = simulator<loop_policies<integrators::classic_rk4<double>,
                                             stepping::fixed_step<double>, counting_loads>>;

/// A store pushed down by 1000 N; `count` receives every evaluation of the loads.
counting_sim counting_simulator(std::size_t* count, double dt) {
  return counting_sim({.store = generic_store(), .flight = still_air(),
                       .step_controller = stepping::fixed_step<double>(dt),
                       .user_loads = counting_loads{count, {Eigen::Vector3d(0, 0, 1000.0), Eigen::Vector3d::Zero()}}});
}
}  // namespace

TEST_CASE("Observers see the initial state as step 0 and then every accepted step",
          "[simulator][observers]") {
  std::size_t count = 0;
  counting_sim sim = counting_simulator(&count, 0.01);
  run_options o;
  o.end_time = 0.105;
  std::vector<seen_sample> seen;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen});
  REQUIRE(seen.size() == r.accepted_steps + 1);
  CHECK(r.accepted_steps == 11);
  CHECK(seen[0].step == 0);
  CHECK(seen[0].t == 0.0);
  CHECK(seen[0].dt == 0.0);
  CHECK(seen[0].state.p_WB_W.isZero());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    CHECK(seen[i].step == i);
    CHECK(seen[i].is_last == (i + 1 == seen.size()));
    CHECK_FALSE(seen[i].at_event);
    if (i > 0) CHECK(seen[i].t == Approx(seen[i - 1].t + seen[i].dt).epsilon(1e-14));
  }
  CHECK(seen.back().t == 0.105);
  // The samples are the states the run produced: the last one is the result.
  CHECK(seen.back().state.p_WB_W == r.state.p_WB_W);
}

TEST_CASE("Decimation through `wants` is honoured, and events and the last step are always "
          "delivered",
          "[simulator][observers]") {
  // A rotation-only hold released at 0.0333 s (between steps of 0.002 s): that step is an event.
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                                        loads::no_user_loads<double>, constraints::dof_hold<double>>>;
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::fixed_step<double>(0.002),
             .constraint = constraints::dof_hold<double>::rotation_about_cg_only(0.0333)});
  run_options o;
  o.end_time = 0.0509;
  std::vector<seen_sample> every10, all;
  const run_result<double> r =
      sim.run(rigid_body_state<double>{}, o, sample_log<>{&every10, 10}, sample_log<>{&all});
  REQUIRE(r.events.size() == 1);
  std::vector<std::size_t> expected_steps;
  std::size_t event_step = 0;
  for (const seen_sample& s : all) {
    if (s.at_event) event_step = s.step;
    if (s.step % 10 == 0 || s.at_event || s.is_last) expected_steps.push_back(s.step);
  }
  std::vector<std::size_t> got;
  for (const seen_sample& s : every10) got.push_back(s.step);
  CHECK(got == expected_steps);
  CHECK(event_step % 10 != 0);           // the event step was not wanted...
  CHECK(all.back().step % 10 != 0);      // ...nor was the last one
  CHECK(all.size() == r.accepted_steps + 1);
  CHECK(every10.size() < all.size() / 3);
}

TEST_CASE("The load breakdown is computed only for observers that need it, and only when they "
          "want a sample",
          "[simulator][observers][loads]") {
  const double dt = 1.0 / 256;
  run_options o;
  o.end_time = 40.0 / 256;  // 40 equal steps
  // Every evaluation of the loads is counted by the load source itself: the integrator's
  // (run_result::rhs_evaluations), one breakdown at the start for the controller
  // (controller_start::loads), and one per sample delivered with loads.

  SECTION("no observer: only the integrator's evaluations, stages × steps") {
    std::size_t count = 0;
    counting_sim sim = counting_simulator(&count, dt);
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
    CHECK(r.accepted_steps == 40);
    CHECK(r.rhs_evaluations == 4 * 40);
    CHECK(count == r.rhs_evaluations + 1);
  }
  SECTION("an observer without needs_loads costs no evaluation") {
    std::size_t count = 0;
    counting_sim sim = counting_simulator(&count, dt);
    std::vector<seen_sample> seen;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<false>{&seen});
    CHECK(count == r.rhs_evaluations + 1);
    CHECK(r.rhs_evaluations == 4 * 40);
    for (const seen_sample& s : seen) CHECK_FALSE(s.had_loads);
  }
  SECTION("an observer with needs_loads, decimated: one breakdown per delivered sample") {
    std::size_t count = 0;
    counting_sim sim = counting_simulator(&count, dt);
    std::vector<seen_sample> seen;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<true>{&seen, 7});
    // Steps 0, 7, ..., 35 and the last (40).
    CHECK(seen.size() == 7);
    CHECK(count == r.rhs_evaluations + 1 + seen.size());
    for (const seen_sample& s : seen) {
      CHECK(s.had_loads);
      // The breakdown is of the sample's state: gravity and the 1000 N push, no rotation.
      CHECK(s.total.force_B.z() ==
            Approx(1000.0 + generic_store().mass() * g0).epsilon(1e-14));
    }
  }
  SECTION("mixed observers: loads are computed for the one that needs them; the other gets none") {
    std::size_t count = 0;
    counting_sim sim = counting_simulator(&count, dt);
    std::vector<seen_sample> plain, with_loads;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<false>{&plain},
                                         sample_log<true>{&with_loads, 20});
    CHECK(plain.size() == 41);
    CHECK(with_loads.size() == 3);  // steps 0, 20, 40
    CHECK(count == r.rhs_evaluations + 1 + with_loads.size());
    for (const seen_sample& s : plain) CHECK_FALSE(s.had_loads);
    for (const seen_sample& s : with_loads) CHECK(s.had_loads);
  }
}

TEST_CASE("An observer may be any callable of the sample, including a plain lambda",
          "[simulator][observers]") {
  std::size_t count = 0;
  counting_sim sim = counting_simulator(&count, 0.01);
  run_options o;
  o.end_time = 0.05;
  double last_t = -1.0;
  std::size_t calls = 0;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o, [&](const step_sample<double>& s) {
    ++calls;
    last_t = s.t;
    CHECK(s.loads == nullptr);
  });
  CHECK(calls == r.accepted_steps + 1);
  CHECK(last_t == 0.05);
}

}  // namespace STORESEP_UNITY_ID
