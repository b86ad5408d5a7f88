// Events (simulator.hpp step 5, core/policy_hooks.hpp): an event function of a policy is located
// to event_tolerance, its on_event fires once there, the integrator is reset (ABM4 restarts its
// history), the event is recorded with its name and time, and no step jumps over it.
#include <cmath>
#include <vector>

#include "simulator/loop_support.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {
// Drop with an extra downward push F until the CG is `cut` below carriage, then gravity alone.
// With a = g + F/m the cut-off is at t* = sqrt(2 cut / a); every integrator here integrates
// the piecewise parabola exactly, so the located time differs from t* only by the location's
// tolerance.
constexpr double push = 20000.0;  // [N]
constexpr double cut = 0.1;       // [m]

template <class Integrator>
using event_sim =
    simulator<loop_policies<Integrator, stepping::fixed_step<double>, force_until_drop>>;

template <class Integrator>
event_sim<Integrator> event_simulator(double dt, std::size_t* on_event_calls) {
  force_until_drop f;
  f.force_B = Eigen::Vector3d(0, 0, push);
  f.cut_off_z = cut;
  f.on_event_calls = on_event_calls;
  return event_sim<Integrator>({.store = generic_store(), .flight = still_air(),
                                .step_controller = stepping::fixed_step<double>(dt),
                                .user_loads = f});
}

double acceleration_with_push() { return g0 + push / generic_store().mass(); }
}  // namespace

TEMPLATE_TEST_CASE("A load source's event is located to event_tolerance, fires once and is "
                   "recorded, and no step jumps over it",
                   "[simulator][events]", integrators::classic_rk4<double>,
                   integrators::three_quarter_rk2<double>, integrators::dormand_prince54<double>,
                   integrators::adams_bashforth_moulton4<double>) {
  const double dt = 0.004;
  const double a = acceleration_with_push();
  const double t_star = std::sqrt(2.0 * cut / a);
  REQUIRE(std::fmod(t_star, dt) > 0.1 * dt);  // the event is well inside a step
  for (double tol : {1e-10, 1e-13}) {
    std::size_t on_event_calls = 0;
    auto sim = event_simulator<TestType>(dt, &on_event_calls);
    run_options o;
    o.end_time = 0.2;
    o.event_tolerance = tol;
    std::vector<seen_sample> seen;
    const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen});
    INFO("event tolerance " << tol << " s");

    REQUIRE(r.events.size() == 1);
    CHECK(r.events[0].name == "force cut-off");
    const double t_event = r.events[0].t;
    CHECK(std::abs(t_event - t_star) <= tol + 1e-15);
    CHECK(on_event_calls == 1);

    // The step sequence: full steps up to the event, a short one ending on it, then full steps
    // from the event time, and the last one shortened to the end time.
    std::size_t at_event = 0;
    for (std::size_t i = 1; i < seen.size(); ++i) {
      const double t0 = seen[i - 1].t, t1 = seen[i].t;
      CHECK_FALSE((t0 < t_event && t_event < t1));  // never strictly inside a step
      if (seen[i].at_event) {
        ++at_event;
        CHECK(t1 == t_event);
        CHECK(seen[i].dt < dt);
      }
    }
    CHECK(at_event == 1);
    CHECK(r.t == 0.2);

    // After the cut-off only gravity acts: the exact continuation from the located state.
    const double z_e = 0.5 * a * t_event * t_event, v_e = a * t_event, T = 0.2 - t_event;
    CHECK(r.state.p_WB_W.z() == Approx(z_e + v_e * T + 0.5 * g0 * T * T).epsilon(1e-12));
    CHECK(r.state.v_WB_W.z() == Approx(v_e + g0 * T).epsilon(1e-12));
  }
}

TEST_CASE("After an event the multistep integrator restarts its history (ABM4 reset, report 000)",
          "[simulator][events][abm4]") {
  std::size_t on_event_calls = 0;
  using abm = integrators::adams_bashforth_moulton4<double>;
  auto sim = event_simulator<abm>(0.004, &on_event_calls);
  run_options o;
  o.end_time = 0.2;
  struct sample {
    std::size_t step;
    bool at_event;
    int history;
  };
  std::vector<sample> seen;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o, [&](const step_sample<double>& s) {
    seen.push_back({s.step, s.at_event, sim.integrator().history_size()});
  });
  REQUIRE(r.events.size() == 1);
  std::size_t k = 0;
  while (k < seen.size() && !seen[k].at_event) ++k;
  REQUIRE(k < seen.size());
  REQUIRE(k >= 5);
  // Before the event: the history filled up (2, 3, 4 after the first three steps, then 4).
  CHECK(seen[1].history == 2);
  CHECK(seen[2].history == 3);
  CHECK(seen[k - 1].history == 4);
  // At the event the engine reset the integrator; the following steps rebuild the history
  // with RK4 starting steps, so no derivative from before the cut-off is reused.
  CHECK(seen[k].history == 0);
  REQUIRE(k + 3 < seen.size());
  CHECK(seen[k + 1].history == 2);
  CHECK(seen[k + 2].history == 3);
  CHECK(seen[k + 3].history == 4);
  CHECK(on_event_calls == 1);
}

TEST_CASE("A constraint's release time is an event: located, recorded and fired once",
          "[simulator][events][constraints]") {
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                                        loads::no_user_loads<double>, constraints::dof_hold<double>>>;
  const double release = 0.0217;
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::fixed_step<double>(0.005),
             .constraint = constraints::dof_hold<double>::rotation_about_cg_only(release)});
  run_options o;
  o.end_time = 0.05;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "constraint released (time)");
  CHECK(std::abs(r.events[0].t - release) <= o.event_tolerance);
  CHECK_FALSE(sim.constraint().active());
  // Held until the release (no translation), free fall after it: z = ½ g (t − t_r)².
  const double T = 0.05 - r.events[0].t;
  CHECK(r.state.p_WB_W.z() == Approx(0.5 * g0 * T * T).epsilon(1e-12));
}

namespace {
/// Two time events g_i = t_i − t of a load source (no load), counting their firings.
struct two_timers {
  using policy_kind = load_source_tag;
  double t1 = 0, t2 = 0;
  std::vector<std::size_t>* fired = nullptr;
  body_wrench<double> wrench(const load_query<double>&) const { return {}; }
  std::size_t event_count() const { return 2; }
  std::string_view event_name(std::size_t i) const { return i == 0 ? "first" : "second"; }
  double event_function(std::size_t i, double t, const rigid_body_state<double>&) const {
    return (i == 0 ? t1 : t2) - t;
  }
  void on_event(std::size_t i, double, rigid_body_state<double>&) { fired->push_back(i); }
};
}  // namespace

TEST_CASE("Two events inside one step: the earlier ends the step, the later fires at its own "
          "time in the next",
          "[simulator][events]") {
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>,
                                        stepping::fixed_step<double>, two_timers>>;
  std::vector<std::size_t> fired;
  // Both inside the step (0.010, 0.015]; listed second-first to show the order is by time.
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::fixed_step<double>(0.005),
             .user_loads = two_timers{0.0137, 0.0112, &fired}});
  run_options o;
  o.end_time = 0.03;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
  REQUIRE(r.events.size() == 2);
  CHECK(r.events[0].name == "second");
  CHECK(std::abs(r.events[0].t - 0.0112) <= o.event_tolerance);
  CHECK(r.events[1].name == "first");
  CHECK(std::abs(r.events[1].t - 0.0137) <= o.event_tolerance);
  CHECK(fired == std::vector<std::size_t>{1, 0});
  CHECK(r.t == 0.03);
}

TEST_CASE("An event that another event makes possible is found in the step after it",
          "[simulator][events][constraints]") {
  // Held at carriage until 0.0101 s, then free fall reaches 1e-6 m from carriage 0.45 ms later,
  // inside the same 5 ms step of the fixed grid; during the attempt that crosses the release the
  // hold is still on (policies change only at located events), so the distance is found in the
  // step that starts at the release.
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                                        loads::no_user_loads<double>, constraints::dof_hold<double>>>;
  const double release = 0.0101, d = 1e-6;
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::fixed_step<double>(0.005),
             .constraint = constraints::dof_hold<double>::rotation_about_cg_only(release)});
  run_options o;
  o.end_time = 0.05;
  o.max_distance_from_carriage = d;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o);
  REQUIRE(r.events.size() == 2);
  CHECK(r.events[0].name == "constraint released (time)");
  CHECK(std::abs(r.events[0].t - release) <= o.event_tolerance);
  CHECK(r.events[1].name == "distance from carriage reached");
  // Two located times, each within the tolerance.
  CHECK(std::abs(r.events[1].t - (release + std::sqrt(2 * d / g0))) <= 2 * o.event_tolerance);
  CHECK(r.status == run_status::reached_distance);
}

}  // namespace STORESEP_UNITY_ID
