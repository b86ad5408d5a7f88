// Restart (issue 2, section 6; the role of report 003's SXDFRST restart file): a run stopped at
// an accepted step by run_options::max_steps and continued from its checkpoint text by a new
// simulator of the same setup ends bit-identically (==, not approximately) to a run that never
// stopped: same final time, state, step counts, evaluations and events. Damaged or mismatched
// restart text is invalid_input.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include "support/rigid_body_cases.hpp"
#include "storesep/constraints/dof_hold.hpp"
#include "storesep/stepping/error_controlled.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

// State-dependent loads, so that the trajectory, and the step sequence of an adaptive run, are
// not trivial.
using restoring_user_loads = test::coupled_user_loads;

/// A load source whose configuration comes from the carriage state at `initialise` (as an
/// ejector's pylon axes or an aero model's carriage position do) and is not part of the restart
/// text: a spring pulling the CG back towards where it was carried.
struct spring_to_carriage {
  using policy_kind = load_source_tag;
  vec3<double> carriage_W = vec3<double>::Zero();
  void initialise(const run_context<double>& ctx) { carriage_W = ctx.carriage.p_WB_W; }
  body_wrench<double> wrench(const load_query<double>& q) const {
    const vec3<double> f_W = -2e4 * (q.state.p_WB_W - carriage_W);
    return {vec3<double>(q.state.q_WB.conjugate() * f_W), vec3<double>::Zero()};
  }
};

template <class Integrator, class Controller = stepping::fixed_step<double>,
          class UserLoads = restoring_user_loads,
          class Constraint = constraints::free_flight<double>>
using restart_policies =
    test::case_policies<Integrator, Controller, aero::no_aero<double>, UserLoads, Constraint>;

rigid_body_state<double> release_state() {
  rigid_body_state<double> x;
  x.v_WB_W = vec3<double>(0.0, 0.0, 1.5);
  x.w_WB_B = 0.1 * test::report003_asymmetric_rates_B();
  return x;
}

run_options until(double end_time) {
  run_options o;
  o.end_time = end_time;
  return o;
}

/// Bit-identity of two results.
void require_identical(const run_result<double>& a, const run_result<double>& b) {
  CHECK(a.status == b.status);
  CHECK(a.t == b.t);
  const flat_state<double> xa = to_flat(a.state), xb = to_flat(b.state);
  for (int i = 0; i < state_layout::size; ++i) {
    INFO("state component " << i << ": " << xa(i) << " vs " << xb(i));
    CHECK(xa(i) == xb(i));
  }
  CHECK(a.accepted_steps == b.accepted_steps);
  CHECK(a.rejected_steps == b.rejected_steps);
  CHECK(a.rhs_evaluations == b.rhs_evaluations);
  REQUIRE(a.events.size() == b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    CHECK(a.events[i].name == b.events[i].name);
    CHECK(a.events[i].t == b.events[i].t);
  }
}

/// Runs uninterrupted, then stopped after `stop_after` steps, checkpointed and resumed by a
/// new simulator; both end identically. Returns the uninterrupted result and the checkpoint.
template <class Policies, class MakeSetup>
std::pair<run_result<double>, std::string> check_restart(const MakeSetup& make_setup,
                                                         const rigid_body_state<double>& x0,
                                                         const run_options& options,
                                                         std::size_t stop_after) {
  using sim_t = simulator<Policies>;
  sim_t uninterrupted(make_setup());
  const run_result<double> full = uninterrupted.run(x0, options);
  REQUIRE(full.accepted_steps > stop_after);

  sim_t first_leg(make_setup());
  run_options stop = options;
  stop.max_steps = stop_after;
  const run_result<double> part = first_leg.run(x0, stop);
  CHECK(part.status == run_status::reached_step_limit);
  CHECK(part.accepted_steps == stop_after);
  CHECK(part.t < full.t);
  const std::string text = first_leg.checkpoint();

  sim_t second_leg(make_setup());
  const run_result<double> resumed = second_leg.resume(text, options);
  require_identical(resumed, full);
  return {full, text};
}

}  // namespace

TEST_CASE(
    "A fixed-step RK4 run continued from its checkpoint is bit-identical (report 003 restart file)",
    "[simulator][restart][classic_rk4]") {
  using policies = restart_policies<integrators::classic_rk4<double>>;
  auto setup = [] {
    return simulator<policies>::setup{.store = test::report003_asymmetric_body(),
                                      .flight = test::generic_flight(),
                                      .step_controller = stepping::fixed_step<double>(1e-3),
                                      .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})};
  };
  for (std::size_t stop_after : {1u, 137u, 299u}) {
    INFO("stopped after " << stop_after << " steps");
    const auto [full, text] =
        check_restart<policies>(setup, release_state(), until(0.3), stop_after);
    CHECK(full.accepted_steps == 300);
  }
  SECTION("the same run gives the same checkpoint text") {
    simulator<policies> a(setup()), b(setup());
    run_options stop = until(0.3);
    stop.max_steps = 50;
    (void)a.run(release_state(), stop);
    (void)b.run(release_state(), stop);
    CHECK(a.checkpoint() == b.checkpoint());
  }
}

TEST_CASE("An ABM4 run continued from its checkpoint keeps its multistep history (report 000)",
          "[simulator][restart][adams_bashforth_moulton4]") {
  using policies = restart_policies<integrators::adams_bashforth_moulton4<double>>;
  auto setup = [] {
    return simulator<policies>::setup{.store = test::report003_asymmetric_body(),
                                      .flight = test::generic_flight(),
                                      .step_controller = stepping::fixed_step<double>(1e-3),
                                      .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})};
  };
  // Inside the RK4 start (history of 2 and 3 derivatives) and in the predictor–corrector phase.
  for (std::size_t stop_after : {2u, 3u, 120u}) {
    INFO("stopped after " << stop_after << " steps");
    (void)check_restart<policies>(setup, release_state(), until(0.25), stop_after);
  }
  SECTION("the same run gives the same checkpoint text, also with a short history") {
    simulator<policies> a(setup()), b(setup());
    run_options stop = until(0.25);
    stop.max_steps = 2;
    (void)a.run(release_state(), stop);
    (void)b.run(release_state(), stop);
    CHECK(a.integrator().history_size() == 3);
    CHECK(a.checkpoint() == b.checkpoint());
  }
  SECTION("without its history the continuation differs: the test can fail") {
    simulator<policies> first(setup());
    run_options stop = until(0.25);
    stop.max_steps = 120;
    (void)first.run(release_state(), stop);
    std::string text = first.checkpoint();
    // Reset the history count in the text: the resumed run restarts with RK4 steps.
    const std::size_t at = text.find("abm4.count ");
    REQUIRE(at != std::string::npos);
    text.replace(at, text.find('\n', at) - at, "abm4.count 0");
    simulator<policies> second(setup()), reference(setup());
    const run_result<double> restarted = second.resume(text, until(0.25));
    const run_result<double> full = reference.run(release_state(), until(0.25));
    CHECK(restarted.rhs_evaluations != full.rhs_evaluations);
    CHECK(to_flat(restarted.state) != to_flat(full.state));
  }
}

TEST_CASE("An adaptive Dormand-Prince run continued from its checkpoint is bit-identical",
          "[simulator][restart][dormand_prince54][error_controlled]") {
  using policies =
      restart_policies<integrators::dormand_prince54<double>, stepping::error_controlled<double>>;
  // A first step of 0.05 s is far too large for 1e-9: the run starts with rejections.
  auto setup = [] {
    return simulator<policies>::setup{.store = test::report003_asymmetric_body(),
                                      .flight = test::generic_flight(),
                                      .step_controller = stepping::error_controlled<double>(
                                          stepping::error_tolerances::uniform(1e-9, 1e-9), 0.05),
                                      .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})};
  };
  for (std::size_t stop_after : {1u, 10u, 40u}) {
    INFO("stopped after " << stop_after << " steps");
    const auto [full, text] =
        check_restart<policies>(setup, release_state(), until(0.5), stop_after);
    CHECK(full.rejected_steps > 0);
  }
}

TEST_CASE("A run with a degree-of-freedom hold released after the restart point is bit-identical",
          "[simulator][restart][constraints]") {
  using hold = constraints::dof_hold<double>;
  using policies = restart_policies<integrators::adams_bashforth_moulton4<double>,
                                    stepping::fixed_step<double>, restoring_user_loads, hold>;
  // Report 000's rotation-only release: translation held until t = 0.1234 s (an event between
  // steps: located, and the ABM4 history restarts there).
  auto setup = [] {
    return simulator<policies>::setup{.store = test::report003_asymmetric_body(),
                                      .flight = test::generic_flight(),
                                      .step_controller = stepping::fixed_step<double>(1e-3),
                                      .constraint = hold::rotation_about_cg_only(0.1234),
                                      .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})};
  };
  rigid_body_state<double> at_rest = release_state();  // translation held at zero velocity
  at_rest.v_WB_W.setZero();
  for (std::size_t stop_after : {60u, 200u}) {  // before and after the release
    INFO("stopped after " << stop_after << " steps");
    const auto [full, text] = check_restart<policies>(setup, at_rest, until(0.25), stop_after);
    REQUIRE(full.events.size() == 1);
    CHECK(full.events[0].t == Approx(0.1234).margin(1e-10));
  }
  simulator<policies> sim(setup());
  run_options stop = until(0.25);
  stop.max_steps = 60;
  const run_result<double> part = sim.run(at_rest, stop);
  CHECK(part.events.empty());
  CHECK(part.state.p_WB_W == vec3<double>::Zero());  // still held at the restart point
  CHECK(sim.constraint().active());
  const run_result<double> rest = sim.resume(sim.checkpoint(), until(0.25));
  CHECK_FALSE(sim.constraint().active());
  CHECK(rest.state.p_WB_W.norm() > 1e-3);  // released: it moved
}

TEST_CASE(
    "A policy configured from the carriage state at initialise sees the restored carriage "
    "after a restart",
    "[simulator][restart]") {
  using policies = restart_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                                    spring_to_carriage>;
  auto setup = [] {
    return simulator<policies>::setup{.store = test::generic_store(),
                                      .flight = test::generic_flight(),
                                      .step_controller = stepping::fixed_step<double>(1e-3)};
  };
  rigid_body_state<double> carriage = release_state();
  carriage.p_WB_W = vec3<double>(0.5, -0.3, 0.2);  // not at the origin of W
  carriage.q_WB = so3::exp(vec3<double>(0.0, 0.1, 0.0));
  (void)check_restart<policies>(setup, carriage, until(0.2), 80);
}

TEST_CASE("A checkpoint written to a file and read back continues the run bit-identically",
          "[simulator][restart]") {
  using policies = restart_policies<integrators::lie_rk4<double>>;
  auto setup = [] {
    return simulator<policies>::setup{.store = test::report003_asymmetric_body(),
                                      .flight = test::generic_flight(),
                                      .step_controller = stepping::fixed_step<double>(1e-3),
                                      .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})};
  };
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "storesep_restart_test_checkpoint.txt";
  simulator<policies> first(setup());
  run_options stop = until(0.2);
  stop.max_steps = 77;
  (void)first.run(release_state(), stop);
  {
    std::ofstream out(file);
    out << first.checkpoint();
  }
  std::string text;
  {
    std::ifstream in(file);
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  std::filesystem::remove(file);
  CHECK(text == first.checkpoint());
  simulator<policies> second(setup()), reference(setup());
  require_identical(second.resume(text, until(0.2)), reference.run(release_state(), until(0.2)));
}

TEST_CASE("Damaged or mismatched restart text is invalid_input",
          "[simulator][restart][invalid_input]") {
  using rk4_policies = restart_policies<integrators::classic_rk4<double>>;
  using abm4_policies = restart_policies<integrators::adams_bashforth_moulton4<double>>;
  using held_policies =
      restart_policies<integrators::classic_rk4<double>, stepping::fixed_step<double>,
                       restoring_user_loads, constraints::dof_hold<double>>;
  auto rk4 = [] {
    return simulator<rk4_policies>({.store = test::generic_store(),
                                    .flight = test::generic_flight(),
                                    .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})});
  };
  auto abm4 = [] {
    return simulator<abm4_policies>({.store = test::generic_store(),
                                     .flight = test::generic_flight(),
                                     .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})});
  };
  run_options stop = until(0.1);
  stop.max_steps = 20;
  auto rk4_sim = rk4();
  (void)rk4_sim.run(release_state(), stop);
  const std::string rk4_text = rk4_sim.checkpoint();
  auto abm4_sim = abm4();
  (void)abm4_sim.run(release_state(), stop);
  const std::string abm4_text = abm4_sim.checkpoint();
  simulator<held_policies> held_sim(
      {.store = test::generic_store(),
       .flight = test::generic_flight(),
       .constraint = constraints::dof_hold<double>::rotation_about_cg_only(),
       .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})});
  (void)held_sim.run(release_state(), stop);
  const std::string held_text = held_sim.checkpoint();

  auto fails_with = [](auto&& resume, std::string_view field_fragment) {
    try {
      resume();
      FAIL("no invalid_input");
    } catch (const invalid_input& e) {
      INFO(e.what());
      CHECK(std::string(e.field()).find(field_fragment) != std::string::npos);
    }
  };

  SECTION("the undamaged texts are accepted") {
    CHECK_NOTHROW(rk4().resume(rk4_text, until(0.1)));
    CHECK_NOTHROW(abm4().resume(abm4_text, until(0.1)));
  }
  SECTION("truncated") {
    fails_with([&] { rk4().resume(rk4_text.substr(0, rk4_text.size() / 2), until(0.1)); },
               "restart.");
    // Empty text has no format line (core/restart_archive.hpp): refused before any item.
    fails_with([&] { rk4().resume("", until(0.1)); }, "restart.format_version");
  }
  SECTION("another format version, or none") {
    const std::string first_line = std::string(io::restart_archive::format_tag) + " " +
                                   std::to_string(io::restart_archive::format_version) + "\n";
    REQUIRE(rk4_text.rfind(first_line, 0) == 0);
    std::string other = rk4_text;
    other.replace(0, first_line.size(), std::string(io::restart_archive::format_tag) + " " +
                                            std::to_string(io::restart_archive::format_version + 1) + "\n");
    fails_with([&] { rk4().resume(other, until(0.1)); }, "restart.format_version");
    fails_with([&] { rk4().resume(rk4_text.substr(first_line.size()), until(0.1)); }, "restart.format_version");
  }
  SECTION("an item renamed") {
    std::string text = rk4_text;
    text.replace(text.find("carriage"), 8, "carriags");
    fails_with([&] { rk4().resume(text, until(0.1)); }, "restart.carriage");
  }
  SECTION("a number with a damaged digit") {
    std::string text = rk4_text;
    const std::size_t line = text.find("\nh ");
    REQUIRE(line != std::string::npos);
    const std::size_t p = text.find('p', line);  // the binary exponent of the hexfloat
    REQUIRE(p != std::string::npos);
    text[p - 1] = 'z';
    fails_with([&] { rk4().resume(text, until(0.1)); }, "restart.h");
  }
  SECTION("a damaged count or flag") {
    std::string text = rk4_text;
    const std::size_t at = text.find("accepted ");
    text.insert(text.find('\n', at), "x");
    fails_with([&] { rk4().resume(text, until(0.1)); }, "restart.accepted");
    std::string flag = rk4_text;
    const std::size_t f = flag.find("previous_rejected ");
    flag.replace(f, flag.find('\n', f) - f, "previous_rejected 2");
    fails_with([&] { rk4().resume(flag, until(0.1)); }, "restart.previous_rejected");
  }
  SECTION("written by another policy set") {
    // RK4 text into an ABM4 simulator: the integrator's history is missing.
    fails_with([&] { abm4().resume(rk4_text, until(0.1)); }, "restart.abm4.count");
    // ABM4 text into an RK4 simulator: items are left over.
    fails_with([&] { rk4().resume(abm4_text, until(0.1)); }, "restart");
    // A constrained run's text into a free-flight simulator, and the reverse.
    fails_with([&] { rk4().resume(held_text, until(0.1)); }, "restart");
    fails_with(
        [&] {
          simulator<held_policies>(
              {.store = test::generic_store(),
               .flight = test::generic_flight(),
               .constraint = constraints::dof_hold<double>::rotation_about_cg_only(),
               .user_loads = restoring_user_loads(test::body_force_and_restoring_moment{})})
              .resume(rk4_text, until(0.1));
        },
        "restart.constraint.active");
  }
  SECTION("an end time before the restart time") {
    // The text is at t = 20 × 1e-4 s.
    fails_with([&] { rk4().resume(rk4_text, until(0.001)); }, "run.end_time");
  }
}

}  // namespace STORESEP_UNITY_ID
