// Report 000's claim for its fuzzy-logic time-step control ("Fuzzy-Logic Control of optimum
// time step size"): "The effectiveness of control achieved on Δt is checked by comparing the
// resultant truncation errors of integration at each time step — significant variations with
// time are damped out."
//
// The check here: a decoupled release whose coefficients change fast near carriage (an
// interference increment decaying like exp(−t/τ)) and slowly later (a restoring moment and
// the incidence the fall induces). The fuzzy controller flies it with classic RK4; fixed steps
// fly it with the same number of steps (equal cost); the K/Q law with the gain that also gives
// the same number of steps. For every accepted step the local truncation error is estimated by
// step doubling from the same start state, and the spread of log10(LTE) over the run is
// compared.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "support/helpers.hpp"
#include "support/validation_figure.hpp"
#include "storesep/aero/callable_coefficients.hpp"
#include "storesep/simulator.hpp"
#include "storesep/stepping/fuzzy_logic_controller.hpp"
#include "storesep/stepping/inverse_rate_law.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::stepping;

namespace {

constexpr double run_time = 0.5;  // [s]

/// Freestream coefficients linear in the store's incidence and sideslip (a stable store,
/// Cnβ = −Cmα for an axisymmetric one), plus an interference increment that decays like
/// exp(−t/τ) (the store leaving the aircraft's flowfield).
struct release_coefficients {
  double tau = 0.04;          // [s]
  double cn_alpha = 6.0;      // [1/rad]
  double cm_alpha = -8.0;     // [1/rad]
  double ca = 0.3;
  double d_cn = 0.8, d_cy = 0.1, d_cl = 0.02, d_cm = 0.4, d_cn_yaw = 0.2;  // at carriage
  aero_coefficients<double> operator()(const load_query<double>& q) const {
    const double decay = std::exp(-q.t / tau);
    const double a = q.airflow.alpha, b = q.airflow.beta;
    aero_coefficients<double> c;
    c.CA = ca;
    c.CN = cn_alpha * a + d_cn * decay;
    c.CY = -cn_alpha * b + d_cy * decay;
    c.Cl = d_cl * decay;
    c.Cm = cm_alpha * a + d_cm * decay;
    c.Cn = -cm_alpha * b + d_cn_yaw * decay;
    return c;
  }
};
using release_aero = aero::callable_coefficients<double, release_coefficients>;

template <class Controller>
struct release_policies : default_policies<double> {
  using aero_model = release_aero;
  using step_controller = Controller;
};

struct accepted_point {
  double t;
  rigid_body_state<double> x;
};

/// Generic store (report 003 Table 1), report 003 D.5 flight condition, reference area and
/// length of report 003 (2.18166 ft², 1.6667 ft).
template <class Controller>
simulator<release_policies<Controller>> make_release(Controller c) {
  const reference_geometry<double> ref{units::feet(1.0) * units::feet(2.18166), units::feet(1.6667)};
  return simulator<release_policies<Controller>>(
      {.store = test::generic_store(), .flight = test::generic_flight(),
       .aero = release_aero(release_coefficients{}, ref), .step_controller = std::move(c)});
}

template <class Controller>
std::vector<accepted_point> fly(Controller c) {
  auto sim = make_release(std::move(c));
  std::vector<accepted_point> history;
  auto keep = [&](const step_sample<double>& s) { history.push_back({s.t, s.state}); };
  run_options o;
  o.end_time = run_time;
  o.max_step = 1.0;
  const run_result<double> r = sim.run(rigid_body_state<double>{}, o, keep);
  REQUIRE(r.status == run_status::reached_end_time);
  return history;
}

/// Local truncation error of each step by step doubling with classic RK4 (order p = 4):
/// LTE ≈ |x_h − x_{h/2,h/2}| 2^p/(2^p − 1), in a norm made dimensionless with the store's
/// reference length L and the run time T: max(|Δp|/L, |Δv| T/L, |Δθ|, |Δω| T).
std::vector<double> truncation_errors(const std::vector<accepted_point>& history) {
  auto sim = make_release(fixed_step<double>(1e-3));
  const auto sys = sim.make_system();
  const double L = units::feet(1.6667), T = run_time;
  integrators::classic_rk4<double> rk4;
  std::vector<double> lte;
  for (std::size_t n = 0; n + 1 < history.size(); ++n) {
    const double t = history[n].t, h = history[n + 1].t - t;
    const rigid_body_state<double>& x = history[n].x;
    const rigid_body_state<double> full = rk4.step(sys, x, t, h).state;
    const rigid_body_state<double> half = rk4.step(sys, x, t, 0.5 * h).state;
    const rigid_body_state<double> two = rk4.step(sys, half, t + 0.5 * h, 0.5 * h).state;
    const double dp = (full.p_WB_W - two.p_WB_W).norm() / L;
    const double dv = (full.v_WB_W - two.v_WB_W).norm() * T / L;
    const double dq = 2.0 * (full.q_WB.conjugate() * two.q_WB).vec().norm();
    const double dw = (full.w_WB_B - two.w_WB_B).norm() * T;
    lte.push_back(std::max({dp, dv, dq, dw}) * 16.0 / 15.0);
  }
  return lte;
}

/// The spread of the local truncation error over a run. The first step (initial_dt, taken
/// before any Q is known) and the last (cut to the end time) are not chosen by the control
/// law and are left out, for every run alike.
struct variation {
  double std_log10 = 0;        ///< standard deviation of log10(LTE) over the steps
  double max_over_median = 0;  ///< max LTE / median LTE
  double min_lte = 0, max_lte = 0;
};

variation variation_of(std::vector<double> lte) {
  REQUIRE(lte.size() > 10);
  lte.erase(lte.begin());
  lte.pop_back();
  variation v;
  double mean = 0;
  for (double e : lte) mean += std::log10(e);
  mean /= static_cast<double>(lte.size());
  double var = 0;
  for (double e : lte) var += (std::log10(e) - mean) * (std::log10(e) - mean);
  v.std_log10 = std::sqrt(var / static_cast<double>(lte.size()));
  std::sort(lte.begin(), lte.end());
  v.max_over_median = lte.back() / lte[lte.size() / 2];
  v.min_lte = lte.front();
  v.max_lte = lte.back();
  return v;
}

/// The three controllers on the same release at (nearly) equal cost.
struct comparison {
  std::size_t fuzzy_steps = 0, fixed_steps = 0, inverse_steps = 0;
  double gain = 0;  ///< the K that gives the K/Q law the fuzzy run's number of steps
  variation fuzzy, fixed, inverse;
};

comparison compare(const fuzzy_controller_settings& s) {
  comparison c;
  const std::vector<accepted_point> fuzzy_run = fly(fuzzy_logic_controller<double>(s));
  c.fuzzy_steps = fuzzy_run.size() - 1;
  const std::vector<accepted_point> fixed_run =
      fly(fixed_step<double>(run_time / static_cast<double>(c.fuzzy_steps)));
  c.fixed_steps = fixed_run.size() - 1;
  // K/Q at equal cost: the number of steps falls as K grows; bisect log K.
  double lo = 1e-6, hi = 10.0;
  std::vector<accepted_point> inverse_run;
  for (int it = 0; it < 24; ++it) {  // 7 decades / 2^24: far finer than one step changes
    inverse_rate_settings k;
    k.gain = std::sqrt(lo * hi);
    k.dt_min = s.dt_min;
    k.dt_max = s.dt_max;
    k.initial_dt = s.initial_dt;
    k.weights = s.weights;
    std::vector<accepted_point> run = fly(inverse_rate_law<double>(k));
    if (run.size() - 1 > c.fuzzy_steps) {
      lo = k.gain;
    } else {
      hi = k.gain;
      inverse_run = std::move(run);
      c.gain = k.gain;
    }
  }
  c.inverse_steps = inverse_run.size() - 1;
  c.fuzzy = variation_of(truncation_errors(fuzzy_run));
  c.fixed = variation_of(truncation_errors(fixed_run));
  c.inverse = variation_of(truncation_errors(inverse_run));
  return c;
}

void print(const char* label, const fuzzy_controller_settings& s, const comparison& c) {
  std::printf(
      "report 000 fuzzy-control claim, %s, dt in [%g, %g] s, RK4, %.1f s:\n"
      "  steps: fuzzy %zu, fixed %zu (dt %.4g s), K/Q %zu (K = %.4g)\n"
      "  std(log10 LTE): fuzzy %.3f, fixed %.3f, K/Q %.3f\n"
      "  max/median LTE: fuzzy %.3g, fixed %.3g, K/Q %.3g\n"
      "  LTE range: fuzzy [%.3g, %.3g], fixed [%.3g, %.3g], K/Q [%.3g, %.3g]\n",
      label, s.dt_min, s.dt_max, run_time, c.fuzzy_steps, c.fixed_steps,
      run_time / static_cast<double>(c.fuzzy_steps), c.inverse_steps, c.gain, c.fuzzy.std_log10,
      c.fixed.std_log10, c.inverse.std_log10, c.fuzzy.max_over_median, c.fixed.max_over_median,
      c.inverse.max_over_median, c.fuzzy.min_lte, c.fuzzy.max_lte, c.fixed.min_lte,
      c.fixed.max_lte, c.inverse.min_lte, c.inverse.max_lte);
}

// The step-doubling estimate differs two RK4 results of a normalised state of size ≲ 5
// (|p|/L ≈ 2.4, |v| T/L ≈ 5 at the end), each rounded to a few ε: its round-off is ~1e-15. An
// LTE is a measurement only well above that; every asserted run must stay above this floor.
constexpr double lte_floor = 1e-14;

fuzzy_controller_settings release_settings() {
  fuzzy_controller_settings s;
  s.cm_alpha = release_coefficients{}.cm_alpha;  // the store's freestream stability, as data
  return s;
}

fuzzy_controller_settings report000_range(fuzzy_controller_settings s) {
  s.dt_min = 1e-3;  // report 000's Δt study: 0.1, 0.05, 0.025, 0.01 s
  s.dt_max = 1e-1;
  s.initial_dt = s.dt_min;
  return s;
}

}  // namespace

TEST_CASE("Fuzzy-logic time-step control damps out the variations of the truncation error with time, compared with as many fixed steps (report 000, fuzzy control)",
          "[stepping][fuzzy][report000]") {
  for (const auto& [label, s] : {std::pair{"default settings", release_settings()},
                                 std::pair{"report 000's step range", report000_range(release_settings())}}) {
    const comparison c = compare(s);
    print(label, s, c);
    INFO(label);
    // Equal cost: the fixed step is T/N; the end-time clipping may add one step.
    CHECK(c.fixed_steps <= c.fuzzy_steps + 1);
    REQUIRE(c.fuzzy.min_lte > lte_floor);
    REQUIRE(c.fixed.min_lte > lte_floor);
    // The claim: the spread of the truncation error over the run is smaller, by both measures.
    // (Report: the ratio fuzzy / fixed, which the claim puts below 1.)
    test::validation_figure("Fuzzy-logic step control (report 000)",
                            std::string(label) + ": std of log10(LTE), fuzzy / fixed steps of equal cost",
                            c.fuzzy.std_log10 / c.fixed.std_log10, 0.0, 1.0, "",
                            "report 000's claim: the fuzzy controller damps the LTE's variations (ratio < 1)");
    test::validation_figure("Fuzzy-logic step control (report 000)",
                            std::string(label) + ": max/median LTE, fuzzy / fixed steps of equal cost",
                            c.fuzzy.max_over_median / c.fixed.max_over_median, 0.0, 1.0, "",
                            "report 000's claim (ratio < 1)");
    CHECK(c.fuzzy.std_log10 < c.fixed.std_log10);
    CHECK(c.fuzzy.max_over_median < c.fixed.max_over_median);
  }
}

TEST_CASE("With its rules inverted the fuzzy controller spreads the truncation error more than fixed steps do, so the claim's check can fail (report 000, fuzzy control)",
          "[stepping][fuzzy][report000]") {
  // Inverted: every consequent k becomes 8 − k (large steps where Q is fast, and so on). In
  // report 000's step range all the LTEs stay above the round-off floor (at the default range
  // the inverted rules take steps so small late in the run that they do not).
  fuzzy_controller_settings s = report000_range(release_settings());
  const auto& names = fuzzy_defaults::time_step_term_names();
  for (fuzzy::fuzzy_rule& r : s.rules) {
    std::size_t k = 0;
    while (names[k] != r.consequent) ++k;
    r.consequent = names[names.size() - 1 - k];
  }
  const comparison c = compare(s);
  print("inverted rules", s, c);
  REQUIRE(c.fuzzy.min_lte > lte_floor);
  REQUIRE(c.fixed.min_lte > lte_floor);
  CHECK(c.fuzzy.std_log10 > c.fixed.std_log10);
  CHECK(c.fuzzy.max_over_median > c.fixed.max_over_median);
}

TEST_CASE("A fuzzy-controlled release continued from a restart file is bit-identical to one that never stopped (report 003 SXDFRST, report 000 fuzzy control)",
          "[stepping][fuzzy][restart]") {
  run_options o;
  o.end_time = 0.2;
  o.max_step = 1.0;
  auto whole = make_release(fuzzy_logic_controller<double>(release_settings()));
  const run_result<double> r = whole.run(rigid_body_state<double>{}, o);
  run_options part = o;
  part.max_steps = 40;  // stops inside the fast interference phase
  auto first = make_release(fuzzy_logic_controller<double>(release_settings()));
  first.run(rigid_body_state<double>{}, part);
  auto second = make_release(fuzzy_logic_controller<double>(release_settings()));
  const run_result<double> r2 = second.resume(first.checkpoint(), o);
  CHECK(r2.accepted_steps == r.accepted_steps);
  CHECK(r2.t == r.t);
  CHECK(r2.state.p_WB_W == r.state.p_WB_W);
  CHECK(r2.state.v_WB_W == r.state.v_WB_W);
  CHECK(r2.state.w_WB_B == r.state.w_WB_B);
  CHECK(second.step_controller().last_step() == whole.step_controller().last_step());
  CHECK(second.step_controller().lift_to_weight() == whole.step_controller().lift_to_weight());
}

}  // namespace STORESEP_UNITY_ID
