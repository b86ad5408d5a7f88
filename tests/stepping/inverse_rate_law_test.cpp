// The classic open-loop law Δt = K/Q of report 000 ("Fuzzy-Logic Control of optimum time step
// size"), and Q(t), the weighted rate of change of the coefficients, shared with the fuzzy
// controller.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "support/helpers.hpp"
#include "storesep/aero/callable_coefficients.hpp"
#include "storesep/simulator.hpp"
#include "storesep/stepping/inverse_rate_law.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::stepping;

namespace {

// Q and K/Q are a few double operations on O(1) numbers: relative round-off ~1e-15.
constexpr double round_off = 1e-13;

aero_coefficients<double> coefficients_at(double t) {
  // Linear in time, so Q over any span is Σ w |rate| / Σ w exactly (up to round-off).
  aero_coefficients<double> c;
  c.CA = 0.3 + 0.5 * t;
  c.CY = -0.1 - 1.0 * t;
  c.CN = 0.8 + 2.0 * t;
  c.Cl = 0.0;
  c.Cm = 0.2 - 3.0 * t;
  c.Cn = 0.05 + 0.5 * t;
  return c;
}
// Σ w |rate| / Σ w with weights (1, 1, 1, 1, 2, 2).
constexpr double linear_history_rate = (0.5 + 1.0 + 2.0 + 0.0 + 2 * 3.0 + 2 * 0.5) / 8.0;

struct judge {
  rigid_body_state<double> x{};
  load_breakdown<double> loads{};
  step_attempt<double> at(double t, double dt, const aero_coefficients<double>& c) {
    loads.coefficients = c;
    return {t, dt, x, x, nullptr, 0, &loads, false};
  }
};

double law_step(const inverse_rate_settings& s, double q) {
  return q > 0.0 ? std::clamp(s.gain / q, s.dt_min, s.dt_max) : s.dt_max;
}

template <class F>
std::string field_of(F&& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST_CASE("Q is the weighted mean rate of change of the coefficients, Cm and Cn weighted double (report 000, fuzzy control)",
          "[stepping][coefficient_rate]") {
  const aero_coefficients<double> a = coefficients_at(0.0), b = coefficients_at(0.01);
  CHECK(weighted_coefficient_rate(a, b, 0.01, {}) == Approx(linear_history_rate).epsilon(round_off));
  // Only Cm changes: Q = 2 |ΔCm/Δt| / 8.
  aero_coefficients<double> c = a;
  c.Cm += 0.04;
  CHECK(weighted_coefficient_rate(a, c, 0.02, {}) == Approx(2.0 * 2.0 / 8.0).epsilon(round_off));
  // Only CN, with every weight 1: Q = |ΔCN/Δt| / 6.
  aero_coefficients<double> d = a;
  d.CN -= 0.06;
  CHECK(weighted_coefficient_rate(a, d, 0.01, {1, 1, 1, 1, 1, 1}) ==
        Approx(6.0 / 6.0).epsilon(round_off));
}

TEST_CASE("Delta t = K/Q exactly on a coefficient history of known Q, clamped to [dt_min, dt_max] (report 000, fuzzy control)",
          "[stepping][inverse_rate]") {
  inverse_rate_settings s;
  s.gain = 0.002;
  s.dt_min = 1e-4;
  s.dt_max = 5e-3;
  inverse_rate_law<double> law(s);
  judge j;
  j.loads.coefficients = coefficients_at(0.0);
  const controller_start<double> start{0.0, j.x, j.loads, test::generic_store(),
                                       test::generic_flight(), 1.0};
  CHECK(law.initial_step(start) == s.initial_dt);

  // Along the linear history Q is constant: every proposal is K/Q = 0.002/1.3125.
  double t = 0.0, dt = s.initial_dt;
  for (int n = 0; n < 5; ++n) {
    const step_decision<double> d = law.decide(j.at(t, dt, coefficients_at(t + dt)));
    CHECK(d.accept);
    CHECK(law.last_rate() == Approx(linear_history_rate).epsilon(round_off));
    CHECK(d.next_dt == Approx(s.gain / linear_history_rate).epsilon(round_off));
    t += dt;
    law.on_step_accepted(t, j.x);
    dt = d.next_dt;
  }

  // An event shortens a step: the attempt to t + dt is not committed; the next Q is the
  // backward difference from the last committed point (t) to the next attempt's end.
  aero_coefficients<double> jump = coefficients_at(t + dt);
  jump.Cm += 0.01;  // beyond the event
  law.decide(j.at(t, dt, jump));
  const double t_event = t + 0.5 * dt;
  law.on_step_accepted(t_event, j.x);
  law.decide(j.at(t_event, dt, coefficients_at(t_event + dt)));
  CHECK(law.last_rate() == Approx(linear_history_rate).epsilon(round_off));

  // Clamping: a fast change → dt_min; a slow one → dt_max; none at all → dt_max.
  CHECK(law.step_for_rate(1e6) == s.dt_min);
  CHECK(law.step_for_rate(1e-6) == s.dt_max);
  CHECK(law.step_for_rate(0.0) == s.dt_max);
  CHECK(law.step_for_rate(s.gain / 1e-3) == Approx(1e-3).epsilon(round_off));
}

namespace {
// Quadratic in time: Q over [t0, t1] is β (t0 + t1) exactly, β = Σ w |b| / Σ w, so every
// proposal depends on where the committed point is.
constexpr std::array<double, 6> quadratic_b{50, 100, 200, 0, 300, 50};  // CA … Cn [1/s²]
constexpr double quadratic_beta = (50 + 100 + 200 + 0 + 2 * 300 + 2 * 50) / 8.0;
aero_coefficients<double> quadratic_at(double t) {
  aero_coefficients<double> c = coefficients_at(0.0);
  c.CA += quadratic_b[0] * t * t;
  c.CY += quadratic_b[1] * t * t;
  c.CN += quadratic_b[2] * t * t;
  c.Cl += quadratic_b[3] * t * t;
  c.Cm += quadratic_b[4] * t * t;
  c.Cn += quadratic_b[5] * t * t;
  return c;
}

/// A zero user load with one event at a fixed time: the engine shortens the step that
/// crosses it, after the controller has judged the full attempt.
struct time_mark {
  using policy_kind = load_source_tag;
  double t_mark = 0.0237;  // [s]
  body_wrench<double> wrench(const load_query<double>&) const { return {}; }
  std::size_t event_count() const { return 1; }
  std::string_view event_name(std::size_t) const { return "time mark"; }
  double event_function(std::size_t, double t, const rigid_body_state<double>&) const {
    return t_mark - t;
  }
};
}  // namespace

TEST_CASE("In a run the K/Q law steps at K/Q with Q from accepted states, also across a step an event shortened (report 000, fuzzy control)",
          "[stepping][inverse_rate]") {
  auto quadratic = [](const load_query<double>& q) { return quadratic_at(q.t); };
  using aero_t = aero::callable_coefficients<double, decltype(quadratic)>;
  struct policies : default_policies<double> {
    using aero_model = aero_t;
    using step_controller = inverse_rate_law<double>;
    using user_loads = time_mark;
  };
  inverse_rate_settings s;
  s.gain = 0.005;
  s.dt_max = 5e-3;
  s.initial_dt = 2e-4;
  auto make = [&] {
    return simulator<policies>({.store = test::generic_store(), .flight = test::generic_flight(),
                                .aero = aero_t(quadratic, {0.2027, 0.508}),
                                .step_controller = inverse_rate_law<double>(s)});
  };
  struct step {
    double t0, t1;
    bool at_event;
  };
  std::vector<step> steps;
  double t_prev = 0.0;
  auto observe = [&](const step_sample<double>& x) {
    if (x.step > 0) steps.push_back({t_prev, x.t, x.at_event});
    t_prev = x.t;
  };
  run_options o;
  o.end_time = 0.05;
  o.max_step = 1.0;
  auto sim = make();
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o, observe);
  CHECK(r.status == run_status::reached_end_time);
  REQUIRE(r.events.size() == 1);
  REQUIRE(steps.size() > 10);

  // Replay the law by hand: committed point t_c, proposal h. An attempt from t0 ends at t0 + h;
  // Q = β (t_c + t0 + h); the next proposal is clamp(K/Q). The committed point moves to the
  // step's end unless an event shortened it. Tolerance: Q is a sum of differences of O(1)
  // numbers over steps ≥ 1e-4 s, relative round-off ≲ 1e-16/1e-4·|C| ~ 1e-11.
  double t_c = 0.0, h = s.initial_dt;
  std::size_t shortened = 0;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const step& k = steps[n];
    const bool last = n + 1 == steps.size();
    if (!last && !k.at_event) CHECK(k.t1 - k.t0 == Approx(h).epsilon(1e-11));
    const double t_end = last ? k.t1 : k.t0 + h;
    h = law_step(s, quadratic_beta * (t_c + t_end));
    if (k.at_event) {
      ++shortened;
      CHECK(k.t1 < t_end);  // the event cut the attempt short: nothing committed
    } else {
      t_c = k.t1;
    }
  }
  CHECK(shortened == 1);

  // Restart continues bit-identically.
  run_options part = o;
  part.max_steps = 7;
  auto a = make();
  a.run(rigid_body_state<double>{}, part);
  const std::string text = a.checkpoint();
  auto b = make();
  const run_result<double> rb = b.resume(text, o);
  CHECK(rb.accepted_steps == r.accepted_steps);
  CHECK(rb.state.p_WB_W == r.state.p_WB_W);
  CHECK(rb.state.w_WB_B == r.state.w_WB_B);
}

TEST_CASE("Every bad K/Q setting raises invalid_input naming the field (report 000, fuzzy control)",
          "[stepping][inverse_rate][errors]") {
  auto bad = [](auto edit) {
    inverse_rate_settings s;
    edit(s);
    return field_of([&] { inverse_rate_law<double> c(s); });
  };
  using S = inverse_rate_settings;
  CHECK(bad([](S&) {}) == "");
  CHECK(bad([](S& s) { s.gain = 0.0; }) == "step_controller.gain");
  CHECK(bad([](S& s) { s.gain = INFINITY; }) == "step_controller.gain");
  CHECK(bad([](S& s) { s.dt_min = -1e-4; }) == "step_controller.dt_min");
  CHECK(bad([](S& s) { s.dt_max = 1e-5; }) == "step_controller.dt_max");
  CHECK(bad([](S& s) { s.initial_dt = 0.0; }) == "step_controller.initial_dt");
  CHECK(bad([](S& s) { s.weights.yawing = NAN; }) == "step_controller.weights.yawing");
  CHECK(bad([](S& s) { s.weights = {0, 0, 0, 0, 0, 0}; }) == "step_controller.weights");
}

}  // namespace STORESEP_UNITY_ID
