// The optional hooks and traits (core/policy_hooks.hpp) cannot fail silently, and one
// forwarding mixin (loads/forward_hooks.hpp) carries them through decorators and the erased
// holders (issue 9, item 4). The negative cases, which must not compile, are in
// tests/compile_fail/ (hook_wrong_signature, hook_misspelt_name, controller_trait_misspelt,
// controller_trait_wrong_type).
#include <Eigen/Core>

#include <catch2/catch.hpp>
#include <cstring>
#include <string>
#include <vector>

#include "storesep/aero/captive_trajectory_mode.hpp"
#include "storesep/aero/constant_coefficients.hpp"
#include "storesep/aero/no_aero.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/core/policy_hooks.hpp"
#include "storesep/ejectors/generic_store_ejector.hpp"
#include "storesep/ejectors/no_ejector.hpp"
#include "storesep/io/erased_policy.hpp"
#include "storesep/simulator.hpp"
#include "support/helpers.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using S = double;
namespace hd = hooks::detail;

namespace {
struct template_hook {
  template <class Context>
  void initialise(const Context&) {}
};
struct overloaded_hook {
  void on_event(std::size_t, const S&, rigid_body_state<S>&) {}
  void on_event(int) {}
};
struct data_member {
  int event_count = 0;
};
struct nothing {};
struct final_hook final {
  void on_step_accepted(const S&, const rigid_body_state<S>&) {}
};
}  // namespace

TEST_CASE("A member of a hook's name is found whatever its kind: template, overload set, data member, final class",
          "[static][hooks]") {
  STATIC_REQUIRE(hooks::names<template_hook, hd::names_initialise>());
  STATIC_REQUIRE(hooks::names<overloaded_hook, hd::names_on_event>());
  STATIC_REQUIRE(hooks::names<data_member, hd::names_event_count>());
  STATIC_REQUIRE(hooks::names<final_hook, hd::names_on_step_accepted>());
  STATIC_REQUIRE(hooks::names<const template_hook, hd::names_initialise>());
  STATIC_REQUIRE_FALSE(hooks::names<nothing, hd::names_initialise>());
  STATIC_REQUIRE_FALSE(hooks::names<template_hook, hd::names_on_event>());
  STATIC_REQUIRE_FALSE(hooks::names<double, hd::names_initialise>());
  // the shipped policies are what they were: no near misses, traits as before
  STATIC_REQUIRE_FALSE(hooks::reads_airflow<aero::no_aero<S>>());
  STATIC_REQUIRE(hooks::reads_airflow<aero::constant_coefficients<S>>());
  STATIC_REQUIRE_FALSE(hooks::reads_airflow<ejectors::piston_ejector<S>>());
}

TEST_CASE("Decorators and erased holders forward reads_airflow from the model they hold",
          "[static][hooks][airflow]") {
  const aero_coefficients<S> c{0.3, 0.1, 0, 0, 0, 0};
  const reference_geometry<S> ref{0.1, 1.0};
  const aero::damping_derivatives<S> d{-1.0, -10.0, -10.0};
  const aero::with_rate_damping<S, aero::no_aero<S>> damped_none(aero::no_aero<S>{}, d);
  const aero::with_rate_damping<S, aero::constant_coefficients<S>> damped_constant(
      aero::constant_coefficients<S>(c, ref), d);
  CHECK_FALSE(hooks::reads_airflow(damped_none));
  CHECK(hooks::reads_airflow(damped_constant));
  // the induced-incidence correction reads the airflow itself
  const aero::induced_incidence_correction<S, aero::no_aero<S>> corrected{aero::no_aero<S>{}};
  CHECK(hooks::reads_airflow(corrected));
  STATIC_REQUIRE(aero::with_rate_damping<S, aero::no_aero<S>>::includes_rate_damping);

  CHECK_FALSE(hooks::reads_airflow(io::any_aero_model<S>(aero::no_aero<S>{})));
  CHECK_FALSE(hooks::reads_airflow(io::any_aero_model<S>(damped_none)));
  CHECK(hooks::reads_airflow(io::any_aero_model<S>(damped_constant)));
  CHECK_FALSE(hooks::reads_airflow(io::any_ejector<S>(ejectors::no_ejector<S>{})));
  CHECK_FALSE(hooks::reads_airflow(io::any_ejector<S>(ejectors::generic_store_ejector<S>())));
}

namespace {
/// An aero model that records the airspeed of the airflow it is given (zero when the system
/// skipped computing it), and says at compile time whether it reads it.
template <bool Reads>
struct airflow_probe {
  using policy_kind = aero_model_tag;
  static constexpr bool reads_airflow = Reads;
  std::vector<double>* seen = nullptr;
  aero_coefficients<S> coefficients(const load_query<S>& q) const {
    seen->push_back(q.airflow.airspeed);
    return {};
  }
  reference_geometry<S> reference() const { return {1.0, 1.0}; }
};
struct erased_policies : default_policies<S> {
  using aero_model = io::any_aero_model<S>;
  using ejector = io::any_ejector<S>;
};
}  // namespace

TEST_CASE("The system skips the airflow in derivative calls when the erased aero model and ejector hold policies that never read it",
          "[static][hooks][airflow]") {
  auto f = test::generic_flight();
  std::vector<double> seen;
  for (bool reads : {false, true}) {
    seen.clear();
    io::any_aero_model<S> model = reads ? io::any_aero_model<S>(airflow_probe<true>{&seen})
                                        : io::any_aero_model<S>(airflow_probe<false>{&seen});
    simulator<erased_policies> sim({.store = test::generic_store(), .flight = f, .aero = model,
                                    .ejector = ejectors::no_ejector<S>{}});
    const auto sys = sim.make_system();
    rigid_body_state<S> x;
    x.v_WB_W = Eigen::Vector3d(0, 0, 3.0);
    (void)sys.loads(0.0, x);       // a derivative call
    (void)sys.breakdown(0.0, x);   // a breakdown always has the airflow
    REQUIRE(seen.size() == 2);
    CHECK(seen[0] == (reads ? Approx(std::hypot(f.airspeed, 3.0)) : Approx(0.0)));
    CHECK(seen[1] == Approx(std::hypot(f.airspeed, 3.0)));
  }
}

namespace {
struct concrete_policies : default_policies<S> {
  using ejector = ejectors::piston_ejector<S>;
};
}  // namespace

TEST_CASE("A case-file-style run (erased no_aero and erased ejector) is bit-identical to the compiled policies",
          "[static][hooks][airflow]") {
  const auto f = test::generic_flight();
  run_options o;
  o.end_time = 0.3;
  simulator<erased_policies> erased({.store = test::generic_store(), .flight = f, .aero = aero::no_aero<S>{},
                                     .ejector = ejectors::generic_store_ejector<S>(),
                                     .step_controller = stepping::fixed_step<S>(1e-3)});
  simulator<concrete_policies> concrete({.store = test::generic_store(), .flight = f,
                                         .ejector = ejectors::generic_store_ejector<S>(),
                                         .step_controller = stepping::fixed_step<S>(1e-3)});
  const auto a = erased.run(rigid_body_state<S>{}, o);
  const auto b = concrete.run(rigid_body_state<S>{}, o);
  REQUIRE(!a.events.empty());  // the pistons cut off
  CHECK(a.events.size() == b.events.size());
  const flat_state<S> xa = to_flat(a.state), xb = to_flat(b.state);
  CHECK(std::memcmp(xa.data(), xb.data(), sizeof(S) * 13) == 0);
  CHECK(a.rhs_evaluations == b.rhs_evaluations);
}

namespace {
/// An aero model with every kind of hook, to see them through with_rate_damping and any_aero_model.
struct hooked_model {
  using policy_kind = aero_model_tag;
  static constexpr bool reads_airflow = false;
  bool open = false;
  aero_coefficients<S> coefficients(const load_query<S>&) const { return {}; }
  reference_geometry<S> reference() const { return {1.0, 1.0}; }
  void adjust_initial_state(rigid_body_state<S>& x) const { x.w_WB_B.x() = 0.25; }
  std::vector<std::string> validity_warnings(const run_context<S>&) const { return {"hooked model warning"}; }
  std::size_t event_count() const { return 1; }
  std::string_view event_name(std::size_t) const { return "fins open"; }
  S event_function(std::size_t, const S& t, const rigid_body_state<S>&) const { return open ? 1.0 : 0.01 - t; }
  void on_event(std::size_t, const S&, rigid_body_state<S>&) { open = true; }
};
struct hooked_policies : default_policies<S> {
  using aero_model = io::any_aero_model<S>;
};
}  // namespace

TEST_CASE("Every hook reaches the model through with_rate_damping inside any_aero_model: initial state, event, validity warning",
          "[static][hooks]") {
  simulator<hooked_policies> sim(
      {.store = test::generic_store(), .flight = test::generic_flight(),
       .aero = aero::with_rate_damping<S, hooked_model>(hooked_model{}, {0.0, 0.0, 0.0}),
       .step_controller = stepping::fixed_step<S>(1e-3)});
  run_options o;
  o.end_time = 0.02;
  std::vector<double> roll_rate;
  const auto r = sim.run(rigid_body_state<S>{}, o, [&](const step_sample<S>& s) { roll_rate.push_back(s.state.w_WB_B.x()); });
  REQUIRE(!roll_rate.empty());
  CHECK(roll_rate.front() == 0.25);  // adjust_initial_state (with_rate_damping did not forward it before)
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "fins open");
  CHECK(r.events[0].t == Approx(0.01).margin(1e-6));
  CHECK(r.warnings == std::vector<std::string>{"hooked model warning"});
}

}  // namespace STORESEP_UNITY_ID
