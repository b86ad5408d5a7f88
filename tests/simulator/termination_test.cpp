// How a run ends (simulator.hpp, run_options.hpp): at the end time exactly, at a distance from
// carriage located as an event, by a user predicate, by a monitor's collision verdict, or at the
// step limit; and the counters of run_result.
#include <cmath>
#include <vector>

#include "simulator/loop_support.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {
using rk4_sim = simulator<loop_policies<>>;

rk4_sim drop_simulator(double dt) {
  return rk4_sim({.store = generic_store(), .flight = still_air(),
                  .step_controller = stepping::fixed_step<double>(dt)});
}
}  // namespace

TEST_CASE("A run lands exactly on the end time, shortening the last step",
          "[simulator][termination]") {
  SECTION("a step that does not divide the end time") {
    rk4_sim sim = drop_simulator(0.003);
    std::vector<seen_sample> seen;
    run_options o;
    o.end_time = 0.01;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen});
    CHECK(r.status == run_status::reached_end_time);
    CHECK(r.t == 0.01);  // bit for bit
    CHECK(r.accepted_steps == 4);
    REQUIRE(seen.size() == 5);
    CHECK(seen.back().dt == Approx(0.001).epsilon(1e-12));
    CHECK(seen.back().is_last);
    // Free fall is exact for RK4 (a quadratic): the state belongs to t = 0.01 exactly.
    CHECK(r.state.p_WB_W.z() == Approx(0.5 * g0 * 0.01 * 0.01).epsilon(1e-13));
  }
  SECTION("a step whose sum overshoots the end time by round-off takes no sliver step") {
    // 0.1 + 0.1 + 0.1 = 0.30000000000000004 > 0.3: three steps, not three and a 5e-17 one.
    rk4_sim sim = drop_simulator(0.1);
    run_options o;
    o.end_time = 0.3;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
    CHECK(r.accepted_steps == 3);
    CHECK(r.t == 0.3);
  }
  SECTION("with error control and a proposal larger than the remaining time") {
    using sim_t = simulator<loop_policies<integrators::dormand_prince54<double>,
                                          stepping::error_controlled<double>>>;
    sim_t sim({.store = generic_store(), .flight = still_air(),
               .step_controller = stepping::error_controlled<double>({}, 0.07)});
    run_options o;
    o.end_time = 0.123;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
    CHECK(r.status == run_status::reached_end_time);
    CHECK(r.t == 0.123);
  }
}

TEST_CASE("A run stops at a distance from carriage, located as an event to event_tolerance",
          "[simulator][termination][events]") {
  // Free fall from rest: |p| = ½ g t² reaches d at t* = sqrt(2 d / g). RK4 integrates the
  // parabola exactly, so the only error is the event location's (≤ event_tolerance).
  const double d = 0.5;
  const double t_star = std::sqrt(2.0 * d / g0);
  for (double tol : {1e-10, 1e-13}) {
    rk4_sim sim = drop_simulator(0.01);
    run_options o;
    o.max_distance_from_carriage = d;
    o.event_tolerance = tol;
    std::vector<seen_sample> seen;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen});
    INFO("event tolerance " << tol << " s: stopped at " << r.t << " s, exact " << t_star << " s");
    CHECK(r.status == run_status::reached_distance);
    CHECK(std::abs(r.t - t_star) <= tol + 1e-15);
    CHECK(r.t >= t_star - 1e-15);  // the right end of the bracket: on or just past the root
    CHECK(std::abs(r.state.p_WB_W.norm() - d) <= g0 * t_star * tol + 1e-15);
    REQUIRE(r.events.size() == 1);
    CHECK(r.events[0].name == "distance from carriage reached");
    CHECK(r.events[0].t == r.t);
    CHECK(seen.back().at_event);
    CHECK(seen.back().is_last);
    // The stop is the earliest step that reaches d: every earlier sample is nearer.
    for (std::size_t i = 0; i + 1 < seen.size(); ++i) CHECK(seen[i].state.p_WB_W.norm() < d);
  }
  SECTION("a distance from a carriage position away from the origin") {
    rk4_sim sim = drop_simulator(0.01);
    rigid_body_state<double> x0;
    x0.p_WB_W = Eigen::Vector3d(1.0, -2.0, 0.5);
    run_options o;
    o.max_distance_from_carriage = d;
    const run_result<double> r = sim.run(x0, o);
    CHECK(r.status == run_status::reached_distance);
    CHECK(std::abs(r.t - t_star) <= o.event_tolerance + 1e-15);
  }
}

TEST_CASE("A user predicate stops the run at the first accepted step where it holds "
          "(stop_when)",
          "[simulator][termination][monitor]") {
  const double dt = 0.01;
  rk4_sim sim = drop_simulator(dt);
  run_options o;
  o.end_time = 1.0;
  std::vector<seen_sample> seen;
  const run_result<double> r =
      sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen},
              stop_when{[](double, const rigid_body_state<double>& x) { return x.p_WB_W.z() > 0.1; }});
  CHECK(r.status == run_status::stopped_by_monitor);
  // z = ½ g t² > 0.1 first at t = ceil(sqrt(0.2/g)/dt) dt (not located: a monitor is checked at
  // accepted steps).
  const std::size_t n = static_cast<std::size_t>(std::ceil(std::sqrt(0.2 / g0) / dt));
  CHECK(r.accepted_steps == n);
  CHECK(r.t == Approx(n * dt).epsilon(1e-12));
  CHECK(r.state.p_WB_W.z() > 0.1);
  REQUIRE(seen.size() >= 2);
  CHECK(seen[seen.size() - 2].state.p_WB_W.z() <= 0.1);
  CHECK(r.events.empty());
}

TEST_CASE("A monitor's collision verdict ends the run as a collision and outranks a stop",
          "[simulator][termination][monitor]") {
  const double dt = 0.01;
  auto collide_below = [](double z) {
    return [z](const step_sample<double>& s) {
      return s.state.p_WB_W.z() > z ? monitor_verdict::collision : monitor_verdict::proceed;
    };
  };
  SECTION("collision alone") {
    rk4_sim sim = drop_simulator(dt);
    run_options o;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o, collide_below(0.05));
    CHECK(r.status == run_status::collision);
    CHECK(r.state.p_WB_W.z() > 0.05);
    // The first accepted step past z = 0.05: t = ceil(sqrt(0.1/g)/dt) dt.
    const double n = std::ceil(std::sqrt(0.1 / g0) / dt);
    CHECK(r.t == Approx(n * dt).epsilon(1e-12));
  }
  SECTION("a stop and a collision at the same step: collision") {
    rk4_sim sim = drop_simulator(dt);
    run_options o;
    const run_result<double> r = sim.run(
        rigid_body_state<double>{}, o,
        stop_when{[](double, const rigid_body_state<double>& x) { return x.p_WB_W.z() > 0.05; }},
        collide_below(0.05));
    CHECK(r.status == run_status::collision);
  }
  SECTION("a collision on the last step is still a collision") {
    rk4_sim sim = drop_simulator(dt);
    run_options o;
    o.end_time = 0.05;
    const run_result<double> r = sim.run(
        rigid_body_state<double>{}, o, [](const step_sample<double>& s) {
          return s.is_last ? monitor_verdict::collision : monitor_verdict::proceed;
        });
    CHECK(r.status == run_status::collision);
    CHECK(r.t == 0.05);
  }
  SECTION("a store that starts in collision ends the run at carriage") {
    rk4_sim sim = drop_simulator(dt);
    run_options o;
    std::vector<seen_sample> seen;
    const run_result<double> r =
        sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen},
                [](const step_sample<double>&) { return monitor_verdict::collision; });
    CHECK(r.status == run_status::collision);
    CHECK(r.t == 0.0);
    CHECK(r.accepted_steps == 0);
    CHECK(r.rhs_evaluations == 0);
    CHECK(seen.size() == 1);
  }
}

TEST_CASE("A run stops after run_options::max_steps accepted steps", "[simulator][termination]") {
  rk4_sim sim = drop_simulator(0.01);
  run_options o;
  o.max_steps = 7;
  std::vector<seen_sample> seen;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen});
  CHECK(r.status == run_status::reached_step_limit);
  CHECK(r.accepted_steps == 7);
  CHECK(r.t == Approx(0.07).epsilon(1e-12));
  CHECK(seen.back().is_last);
  CHECK(seen.size() == 8);
}

TEST_CASE("run_result counts accepted and rejected steps and right-hand-side evaluations",
          "[simulator][counters]") {
  // Binary-exact step and end time, so every step has the same size.
  const double dt = 1.0 / 128, T = 20.0 / 128;
  run_options o;
  o.end_time = T;
  auto run_with = [&](auto integrator) {
    using sim_t = simulator<loop_policies<decltype(integrator)>>;
    sim_t sim({.store = generic_store(), .flight = still_air(),
               .step_controller = stepping::fixed_step<double>(dt)});
    return sim.run(rigid_body_state<double>{}, o);
  };
  SECTION("explicit Runge-Kutta: one evaluation per stage") {
    const run_result<double> rk4 = run_with(integrators::classic_rk4<double>{});
    CHECK(rk4.accepted_steps == 20);
    CHECK(rk4.rejected_steps == 0);
    CHECK(rk4.rhs_evaluations == 4 * 20);
    CHECK(run_with(integrators::three_quarter_rk2<double>{}).rhs_evaluations == 2 * 20);
    CHECK(run_with(integrators::lie_rk4<double>{}).rhs_evaluations == 4 * 20);
    CHECK(run_with(integrators::dormand_prince54<double>{}).rhs_evaluations == 7 * 20);
  }
  SECTION("SIXDOF split: one load evaluation per step (report 003 A.3)") {
    CHECK(run_with(integrators::sixdof_split<double>{}).rhs_evaluations == 20);
  }
  SECTION("ABM4: f(x0) and three RK4 starting steps with their end derivatives, then PECE") {
    // 1 + 3 × (4 + 1) for the start, 2 per predictor-corrector step after it.
    CHECK(run_with(integrators::adams_bashforth_moulton4<double>{}).rhs_evaluations ==
          1 + 3 * 5 + 2 * 17);
  }
  SECTION("rejected attempts are counted and cost their evaluations too") {
    // An oscillating force and a first step far too large for the tolerance.
    const double m = generic_store().mass();
    auto shaker = loads::make_user_loads<double>([m](double t, const rigid_body_state<double>&) {
      return body_wrench<double>{Eigen::Vector3d(0, 0, m * 50.0 * std::sin(80.0 * t)),
                                 Eigen::Vector3d::Zero()};
    });
    using sim_t = simulator<loop_policies<integrators::dormand_prince54<double>,
                                          stepping::error_controlled<double>, decltype(shaker)>>;
    sim_t sim({.store = generic_store(), .flight = still_air(),
               .step_controller = stepping::error_controlled<double>(
                   stepping::error_tolerances::uniform(1e-9, 1e-9), 0.05),
               .user_loads = shaker});
    run_options o2;
    o2.end_time = 0.2;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o2);
    CHECK(r.rejected_steps >= 1);
    CHECK(r.rhs_evaluations == 7 * (r.accepted_steps + r.rejected_steps));
  }
}

}  // namespace STORESEP_UNITY_ID
