// Step bounds and numerical failure (simulator.hpp, core/error.hpp): step-size underflow, NaN
// loads, divergence and endless rejections are `integration_error`s carrying the reason, the time
// and the last good state; bad options and a bad initial state are `invalid_input` thrown before
// any work starts.
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "simulator/loop_support.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

/// Runs `f` and returns the integration_error it throws (fails the test when it does not).
template <class F>
integration_error failure_of(F f) {
  try {
    f();
  } catch (const integration_error& e) {
    return e;
  }
  FAIL("expected storesep::integration_error");
  return integration_error(integration_failure::event_location, 0, 0, "", "");
}

/// A controller that accepts every attempt and halves the next step: it must underflow.
struct halving_controller {
  using policy_kind = time_step_controller_tag;
  double first = 1e-3;
  double initial_step(const controller_start<double>&) const { return first; }
  step_decision<double> decide(const step_attempt<double>& a) const { return {true, 0.5 * a.dt}; }
};

/// A controller that rejects every attempt without changing the step; counts its attempts.
struct rejecting_controller {
  using policy_kind = time_step_controller_tag;
  std::size_t* attempts = nullptr;
  double initial_step(const controller_start<double>&) const { return 1e-3; }
  step_decision<double> decide(const step_attempt<double>& a) const {
    ++*attempts;
    return {false, a.dt};
  }
};

/// A load given by a callable of (t, x) through std::function (slow, but fine in tests).
using function_loads =
    loads::user_loads<double, std::function<body_wrench<double>(double, const rigid_body_state<double>&)>>;
}  // namespace

TEST_CASE("A step proposal below run.min_step is a step-size underflow with the time and the last "
          "state",
          "[simulator][failures]") {
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, halving_controller>>;
  sim_t sim({.store = generic_store(), .flight = still_air(), .step_controller = halving_controller{}});
  run_options o;
  o.min_step = 1e-6;
  std::size_t samples = 0;
  const integration_error e = failure_of([&] {
    (void)sim.run(rigid_body_state<double>{}, o, [&](const step_sample<double>&) { ++samples; });
  });
  CHECK(e.reason() == integration_failure::step_size_underflow);
  // Steps 1e-3 · 2^-k for k = 0..9 are accepted; the tenth proposal, 1e-3/1024 < 1e-6, is not.
  const double t_fail = 1e-3 * (2.0 - std::ldexp(1.0, -9));
  CHECK(e.time() == Approx(t_fail).epsilon(1e-12));
  CHECK(e.step() == Approx(1e-3 / 1024).epsilon(1e-12));
  CHECK(samples == 11);
  // The message names the reason, the time, the bound and the last good state (free fall:
  // z = ½ g t²).
  const std::string what = e.what();
  CHECK_THAT(what, Catch::Contains("step-size underflow") && Catch::Contains("at t = ") &&
                       Catch::Contains("run.min_step") && Catch::Contains("last good state [p_W"));
  CHECK_THAT(e.last_state(), Catch::StartsWith("[p_W 0 0 ") && Catch::Contains("q_WB 1 0 0 0"));
  CHECK_THAT(e.last_state(), Catch::Contains(detail::to_text(0.5 * g0 * t_fail * t_fail).substr(0, 6)));
}

TEST_CASE("An error-controlled run that cannot meet its tolerance underflows instead of looping",
          "[simulator][failures]") {
  // An absurd tolerance on a load that varies in time: every attempt is rejected and the step
  // shrinks by the controller's shrink limit (0.2) until it is below min_step.
  const double m = generic_store().mass();
  function_loads shaker([m](double t, const rigid_body_state<double>&) {
    return body_wrench<double>{Eigen::Vector3d(0, 0, m * 100.0 * std::sin(200.0 * t + 0.3)),
                               Eigen::Vector3d::Zero()};
  });
  using sim_t = simulator<loop_policies<integrators::dormand_prince54<double>,
                                        stepping::error_controlled<double>, function_loads>>;
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::error_controlled<double>(
                 stepping::error_tolerances::uniform(1e-300, 0.0), 1e-4),
             .user_loads = shaker});
  run_options o;
  const integration_error e = failure_of([&] { (void)sim.run(rigid_body_state<double>{}, o); });
  CHECK(e.reason() == integration_failure::step_size_underflow);
  CHECK(e.time() == 0.0);
  CHECK(e.step() < o.min_step);
}

TEST_CASE("A NaN load is a non-finite state at the step that produced it", "[simulator][failures]") {
  function_loads bad([](double t, const rigid_body_state<double>&) {
    return body_wrench<double>{Eigen::Vector3d(0, 0, t > 0.0105 ? not_a_number : 0.0), Eigen::Vector3d::Zero()};
  });
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                                        function_loads>>;
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::fixed_step<double>(0.001), .user_loads = bad});
  run_options o;
  const integration_error e = failure_of([&] { (void)sim.run(rigid_body_state<double>{}, o); });
  CHECK(e.reason() == integration_failure::non_finite_state);
  // The first stage that sees t > 0.0105 belongs to the step starting at 0.010.
  CHECK(e.time() == Approx(0.010).epsilon(1e-12));
  CHECK(e.step() == 0.001);
  CHECK_THAT(e.what(), Catch::Contains("non-finite state") && Catch::Contains("NaN"));
  // The last good state is finite.
  CHECK_THAT(e.last_state(), !Catch::Contains("nan"));
}

TEST_CASE("A huge load is a diverging state once the velocity limit is passed",
          "[simulator][failures]") {
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                                        counting_loads>>;
  const double m = generic_store().mass();
  // 1e4 g: the velocity passes the default limit of 1e4 m/s after about 0.1 s.
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::fixed_step<double>(0.001),
             .user_loads = counting_loads{nullptr, {Eigen::Vector3d(0, 0, m * 1e5), Eigen::Vector3d::Zero()}}});
  run_options o;
  const integration_error e = failure_of([&] { (void)sim.run(rigid_body_state<double>{}, o); });
  CHECK(e.reason() == integration_failure::diverging_state);
  const double a = 1e5 + g0;
  // The failing step is the first whose end velocity exceeds 1e4 m/s: it starts at
  // floor(1e4/a / dt) dt.
  CHECK(e.time() == Approx(std::floor(1e4 / a / 0.001) * 0.001).epsilon(1e-9));
  CHECK_THAT(e.what(), Catch::Contains("diverging state") && Catch::Contains("run.divergence"));
  SECTION("with tighter limits it fails earlier") {
    run_options tight;
    tight.divergence.position = 1.0;
    const integration_error e2 = failure_of([&] { (void)sim.run(rigid_body_state<double>{}, tight); });
    CHECK(e2.reason() == integration_failure::diverging_state);
    CHECK(e2.time() < e.time());
    // |p| = ½ a t² passes 1 m after sqrt(2/a) ≈ 4.5 ms.
    CHECK(e2.time() == Approx(std::floor(std::sqrt(2.0 / a) / 0.001) * 0.001).epsilon(1e-9));
  }
}

TEST_CASE("Too many consecutive rejections end the run with an integration_error",
          "[simulator][failures]") {
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, rejecting_controller>>;
  std::size_t attempts = 0;
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = rejecting_controller{&attempts}});
  run_options o;
  o.max_consecutive_rejections = 5;
  const integration_error e = failure_of([&] { (void)sim.run(rigid_body_state<double>{}, o); });
  CHECK(e.reason() == integration_failure::too_many_rejections);
  CHECK(attempts == 6);  // five rejections are allowed, the sixth fails
  CHECK(e.time() == 0.0);
  CHECK_THAT(e.what(), Catch::Contains("too many rejected steps") &&
                           Catch::Contains("6 consecutive rejected attempts"));
}

TEST_CASE("Bad run options and a bad initial state are invalid_input before any work starts",
          "[simulator][failures][invalid_input]") {
  using sim_t = simulator<loop_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                                        counting_loads>>;
  std::size_t evaluations = 0, samples = 0;
  sim_t sim({.store = generic_store(), .flight = still_air(),
             .step_controller = stepping::fixed_step<double>(0.001),
             .user_loads = counting_loads{&evaluations, {}}});
  auto observer = [&](const step_sample<double>&) { ++samples; };
  auto field_of_failure = [&](const run_options& o, const rigid_body_state<double>& x0) -> std::string {
    try {
      (void)sim.run(x0, o, observer);
    } catch (const invalid_input& e) {
      return e.field();
    }
    return "(no exception)";
  };
  const rigid_body_state<double> good{};
  struct bad_option {
    const char* field;
    std::function<void(run_options&)> spoil;
  };
  const bad_option cases[] = {
      {"run.end_time", [](run_options& o) { o.end_time = 0.0; }},
      {"run.end_time", [](run_options& o) { o.end_time = -1.0; }},
      {"run.end_time", [](run_options& o) { o.end_time = not_a_number; }},
      {"run.end_time", [](run_options& o) { o.end_time = std::numeric_limits<double>::infinity(); }},
      {"run.max_distance_from_carriage", [](run_options& o) { o.max_distance_from_carriage = 0.0; }},
      {"run.max_distance_from_carriage", [](run_options& o) { o.max_distance_from_carriage = not_a_number; }},
      {"run.min_step", [](run_options& o) { o.min_step = 0.0; }},
      {"run.min_step", [](run_options& o) { o.min_step = not_a_number; }},
      {"run.max_step", [](run_options& o) { o.max_step = 1e-12; }},
      {"run.max_step", [](run_options& o) { o.max_step = not_a_number; }},
      {"run.event_tolerance", [](run_options& o) { o.event_tolerance = 0.0; }},
      {"run.max_consecutive_rejections", [](run_options& o) { o.max_consecutive_rejections = 0; }},
      {"run.max_steps", [](run_options& o) { o.max_steps = 0; }},
      {"run.divergence", [](run_options& o) { o.divergence.velocity = -1.0; }},
      {"run.divergence", [](run_options& o) { o.divergence.angular_velocity = not_a_number; }},
  };
  for (const bad_option& c : cases) {
    run_options o;
    c.spoil(o);
    INFO("expected a complaint about " << c.field);
    CHECK(field_of_failure(o, good) == c.field);
  }
  SECTION("a non-unit initial quaternion") {
    rigid_body_state<double> x0;
    x0.q_WB = Eigen::Quaterniond(1.0, 0.1, 0.0, 0.0);
    CHECK(field_of_failure(run_options{}, x0) == "initial_state.q_WB");
    try {
      (void)sim.run(x0, run_options{});
    } catch (const invalid_input& e) {
      CHECK_THAT(e.what(), Catch::Contains("1.00498") && Catch::Contains("unit quaternion"));
    }
  }
  SECTION("NaN in the initial state") {
    rigid_body_state<double> x0;
    x0.v_WB_W.y() = not_a_number;
    CHECK(field_of_failure(run_options{}, x0) == "initial_state");
  }
  // Nothing ran: no load was evaluated and no observer was called.
  CHECK(evaluations == 0);
  CHECK(samples == 0);
}

TEST_CASE("Bad policy parameters are invalid_input at construction", "[simulator][failures][invalid_input]") {
  auto field_of = [](auto make) -> std::string {
    try {
      make();
    } catch (const invalid_input& e) {
      return e.field();
    }
    return "(no exception)";
  };
  CHECK(field_of([] { (void)stepping::fixed_step<double>(0.0); }) == "step_controller.dt");
  CHECK(field_of([] { (void)stepping::fixed_step<double>(not_a_number); }) == "step_controller.dt");
  CHECK(field_of([] { (void)stepping::error_controlled<double>(stepping::error_tolerances::uniform(0.0, 1e-6)); }) ==
        "step_controller.tolerance.position");
  flight_condition<double> f = still_air();
  f.density = -1.0;
  using sim_t = simulator<loop_policies<>>;
  CHECK(field_of([&] { sim_t sim({.store = generic_store(), .flight = f}); }) == "flight.density");
}

}  // namespace STORESEP_UNITY_ID
