// The orders in which the simulator calls the policies' hooks (simulator/policy_order.hpp): each
// is part of the results, so each is pinned here by policies that write every hook call to one
// log. Reordering any one of them (e.g. aero before ejector in the event catalogue) fails a test.
#include <string>
#include <string_view>
#include <vector>

#include "simulator/loop_support.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test;

namespace {

using hook_log = std::vector<std::string>;

/// The hooks every policy below has; each call is logged as "<name>.<hook>". One event: the
/// CG reaching z_W = `mark_z`, the same function for every policy, so all fire in one step.
struct logging_hooks {
  const char* name;
  hook_log* log;
  bool fired = false;
  static constexpr double mark_z = 0.05;  // [m]

  void note(const char* hook) const { log->push_back(std::string(name) + "." + hook); }
  void initialise(const run_context<double>&) { note("initialise"); }
  void on_step_accepted(double, const rigid_body_state<double>&) { note("commit"); }
  std::size_t event_count() const { return 1; }
  std::string_view event_name(std::size_t) const { return name; }
  double event_function(std::size_t, double, const rigid_body_state<double>& x) const {
    return fired ? 1.0 : mark_z - x.p_WB_W.z();
  }
  void on_event(std::size_t, double, rigid_body_state<double>&) {
    fired = true;
    note("on_event");
  }
  template <class Archive>
  void serialize_state(Archive& ar) {
    note("serialize");
    ar.value((std::string(name) + ".fired").c_str(), fired);
  }
};

// Initial adjustments that do not commute: ejector, then aero, then user loads gives
// v_z = (1 · 3) + 0.5 = 3.5 m/s; any other order gives 1.5, 4.5 or 1.0 m/s.
struct logging_ejector : logging_hooks {
  using policy_kind = ejector_tag;
  body_wrench<double> wrench(const load_query<double>&) const { return {}; }
  void adjust_initial_state(rigid_body_state<double>& x) const {
    note("adjust");
    x.v_WB_W.z() = 1.0;
  }
};
struct logging_aero : logging_hooks {
  using policy_kind = aero_model_tag;
  aero_coefficients<double> coefficients(const load_query<double>&) const { return {}; }
  reference_geometry<double> reference() const { return {}; }
  void adjust_initial_state(rigid_body_state<double>& x) const {
    note("adjust");
    x.v_WB_W.z() *= 3.0;
  }
};
struct logging_user_loads : logging_hooks {
  using policy_kind = load_source_tag;
  body_wrench<double> wrench(const load_query<double>&) const { return {}; }
  void adjust_initial_state(rigid_body_state<double>& x) const {
    note("adjust");
    x.v_WB_W.z() += 0.5;
  }
};
/// A fixed step of 1 ms with the controller's hooks logged.
struct logging_controller {
  using policy_kind = time_step_controller_tag;
  hook_log* log;
  double dt = 1e-3;
  double initial_step(const controller_start<double>&) const { return dt; }
  step_decision<double> decide(const step_attempt<double>&) const { return {true, dt}; }
  void initialise(const run_context<double>&) { log->push_back("controller.initialise"); }
  void on_step_accepted(double, const rigid_body_state<double>&) { log->push_back("controller.commit"); }
  template <class Archive>
  void serialize_state(Archive& ar) {
    log->push_back("controller.serialize");
    ar.value("controller.dt", dt);
  }
};

struct logged_policies : default_policies<double> {
  using step_controller = logging_controller;
  using aero_model = logging_aero;
  using ejector = logging_ejector;
  using user_loads = logging_user_loads;
};
using logged_simulator = simulator<logged_policies>;

logged_simulator make_simulator(hook_log& log) {
  return logged_simulator({.store = generic_store(), .flight = still_air(),
                           .aero = {{"aero", &log, false}}, .ejector = {{"ejector", &log, false}},
                           .step_controller = {&log, 1e-3}, .user_loads = {{"user", &log, false}}});
}

/// The entries of `log` from `from` on, `n` of them.
hook_log slice(const hook_log& log, std::size_t from, std::size_t n) {
  REQUIRE(from + n <= log.size());
  return hook_log(log.begin() + std::ptrdiff_t(from), log.begin() + std::ptrdiff_t(from + n));
}

}  // namespace

TEST_CASE("The simulator calls the policies' hooks in its fixed orders (simulator/policy_order.hpp)",
          "[simulator][policy_order]") {
  hook_log log;
  logged_simulator sim = make_simulator(log);
  std::vector<seen_sample> seen;
  run_options o;
  o.end_time = 0.03;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o, sample_log<>{&seen});

  SECTION("initialise in the commit order, then adjust_initial_state in the state-changes order") {
    CHECK(slice(log, 0, 7) == hook_log{"aero.initialise", "ejector.initialise", "user.initialise",
                                       "controller.initialise", "ejector.adjust", "aero.adjust",
                                       "user.adjust"});
    // each adjustment saw the state the one before it left: (1 · 3) + 0.5, exact in binary
    REQUIRE_FALSE(seen.empty());
    CHECK(seen.front().state.v_WB_W.z() == 3.5);
  }
  SECTION("on_step_accepted after every step in the commit order") {
    CHECK(slice(log, 7, 4) == hook_log{"aero.commit", "ejector.commit", "user.commit", "controller.commit"});
  }
  SECTION("the events of one step are recorded and fired in the state-changes order") {
    REQUIRE(r.events.size() == 3);
    CHECK(r.events[0].name == "ejector");
    CHECK(r.events[1].name == "aero");
    CHECK(r.events[2].name == "user");
    CHECK(r.events[0].t == r.events[2].t);
    std::size_t first = 0;
    while (first < log.size() && log[first].find("on_event") == std::string::npos) ++first;
    CHECK(slice(log, first, 7) == hook_log{"ejector.on_event", "aero.on_event", "user.on_event",
                                           "aero.commit", "ejector.commit", "user.commit",
                                           "controller.commit"});
  }
}

TEST_CASE("The restart text holds the policies' states in the restart order: integrator, "
          "controller, aero model, ejector, constraint, user loads",
          "[simulator][policy_order][restart]") {
  hook_log log;
  logged_simulator sim = make_simulator(log);
  run_options o;
  o.end_time = 0.03;
  o.max_steps = 5;
  (void)sim.run(rigid_body_state<double>{}, o);
  log.clear();
  const std::string text = sim.checkpoint();
  CHECK(log == hook_log{"controller.serialize", "aero.serialize", "ejector.serialize", "user.serialize"});
  const std::size_t c = text.find("controller.dt"), a = text.find("aero.fired"),
                    e = text.find("ejector.fired"), u = text.find("user.fired");
  REQUIRE(u != std::string::npos);
  CHECK(text.find("events") < c);  // the loop's own state comes first
  CHECK(c < a);
  CHECK(a < e);
  CHECK(e < u);

  // and it is read back in the same order
  hook_log log2;
  logged_simulator again = make_simulator(log2);
  o.max_steps = std::numeric_limits<std::size_t>::max();
  (void)again.resume(text, o);
  CHECK(slice(log2, 0, 8) == hook_log{"aero.initialise", "ejector.initialise", "user.initialise",
                                      "controller.initialise", "controller.serialize",
                                      "aero.serialize", "ejector.serialize", "user.serialize"});
}

}  // namespace STORESEP_UNITY_ID
