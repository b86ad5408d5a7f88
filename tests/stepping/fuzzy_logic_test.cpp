// Unit tests of the fuzzy time-step controller's parts (report 000, "Fuzzy-Logic Control of
// optimum time step size": triangular membership functions, linguistic rules, centre-of-area
// defuzzifier) and of the controller's settings validation.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "support/helpers.hpp"
#include "storesep/core/restart_archive.hpp"
#include "storesep/stepping/fuzzy_logic_controller.hpp"
#include "storesep/stepping/inverse_rate_law.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::stepping;
using namespace storesep::stepping::fuzzy;

namespace {

// Round-off of a handful of double operations on O(1) numbers.
constexpr double round_off = 1e-14;

linguistic_variable one_term(triangle t, double lower = 0.0, double upper = 1.0) {
  return {"out", lower, upper, {{"only", t}}};
}

/// Runs `f` and returns the field named by the invalid_input it throws ("" when none).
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

TEST_CASE("Triangular membership functions rise and fall linearly and hold 1 on their shoulders (report 000, fuzzy control)",
          "[stepping][fuzzy]") {
  const triangle t{0.2, 0.4, 0.8};
  CHECK(t(0.1) == 0.0);
  CHECK(t(0.2) == 0.0);
  CHECK(t(0.3) == Approx(0.5).margin(round_off));
  CHECK(t(0.4) == 1.0);
  CHECK(t(0.6) == Approx(0.5).margin(round_off));
  CHECK(t(0.7) == Approx(0.25).margin(round_off));
  CHECK(t(0.8) == 0.0);
  CHECK(t(0.9) == 0.0);

  const triangle left_shoulder{0.0, 0.0, 0.5};
  CHECK(left_shoulder(0.0) == 1.0);
  CHECK(left_shoulder(0.25) == Approx(0.5).margin(round_off));
  const triangle right_shoulder{0.5, 1.0, 1.0};
  CHECK(right_shoulder(1.0) == 1.0);
  CHECK(right_shoulder(0.75) == Approx(0.5).margin(round_off));

  // Clamping to the universe makes a shoulder hold 1 beyond the end.
  const linguistic_variable v = evenly_spaced_terms("x", 0.0, 1.0, {"low", "medium", "high"});
  CHECK(v.fuzzify(-3.0) == std::vector<double>{1.0, 0.0, 0.0});
  CHECK(v.fuzzify(7.0) == std::vector<double>{0.0, 0.0, 1.0});
  // Evenly spaced terms are a partition of unity.
  for (double x = 0.0; x <= 1.0; x += 0.037) {
    const std::vector<double> mu = v.fuzzify(x);
    CHECK(mu[0] + mu[1] + mu[2] == Approx(1.0).margin(round_off));
  }
}

TEST_CASE("The centre of area of one triangle is its centroid (a + b + c)/3, of a clipped symmetric shape its axis (report 000, centre-of-area defuzzifier)",
          "[stepping][fuzzy]") {
  const std::vector<double> full{1.0};
  const std::vector<triangle> shapes{{0.1, 0.3, 0.9}, {0.0, 0.0, 0.6}, {0.2, 1.0, 1.0},
                                     {0.4, 0.5, 0.6}, {0.3, 0.3, 0.7}};
  for (const triangle& t : shapes) {
    const auto u = centre_of_area(one_term(t), full);
    REQUIRE(u);
    CHECK(*u == Approx((t.a + t.b + t.c) / 3.0).margin(round_off));
    // The midpoint rule with 20000 cells converges to the same value: its error is
    // O(cells^-1) at a vertical edge (the a = b shapes), 1/20000 of the universe at most.
    const auto s = centre_of_area_by_sampling(one_term(t), full, 20000);
    REQUIRE(s);
    CHECK(*s == Approx(*u).margin(1e-4));
  }
  // Clipping a symmetric triangle at any level keeps it symmetric: centre on the axis.
  for (double w : {0.1, 0.5, 0.9}) {
    const std::vector<double> level{w};
    CHECK(*centre_of_area(one_term({0.2, 0.5, 0.8}), level) == Approx(0.5).margin(round_off));
  }
  // Two equal, mirror-image terms at equal levels: the centre is the mirror axis.
  const linguistic_variable two{"out", 0.0, 1.0, {{"left", {0.0, 0.2, 0.5}}, {"right", {0.5, 0.8, 1.0}}}};
  const std::vector<double> equal{0.6, 0.6};
  CHECK(*centre_of_area(two, equal) == Approx(0.5).margin(round_off));
  // Nothing fired: no output.
  const std::vector<double> none{0.0, 0.0};
  CHECK_FALSE(centre_of_area(two, none));
}

TEST_CASE("Mamdani min/max inference with two firing rules gives the hand-computed crisp output (report 000, fuzzy control)",
          "[stepping][fuzzy]") {
  // Inputs x (terms lo, hi) and y (terms lo, hi) on [0, 1]; output on [0, 1] with
  // small = (0, 0, 0.5) and big = (0.5, 1, 1).
  const linguistic_variable x = evenly_spaced_terms("x", 0.0, 1.0, {"lo", "hi"});
  const linguistic_variable y = evenly_spaced_terms("y", 0.0, 1.0, {"lo", "hi"});
  const linguistic_variable out{"out", 0.0, 1.0, {{"small", {0.0, 0.0, 0.5}}, {"big", {0.5, 1.0, 1.0}}}};
  const std::vector<fuzzy_rule> rules{{{"hi", "any"}, "small"}, {{"lo", "lo"}, "big"}};
  const mamdani_inference fis({x, y}, out, rules);

  // At (x, y) = (0.25, 0.4): μ_hi(x) = 0.25, μ_lo(x) = 0.75, μ_lo(y) = 0.6.
  // Rule 1 fires at 0.25 (small), rule 2 at min(0.75, 0.6) = 0.6 (big).
  const std::vector<double> in{0.25, 0.4};
  const std::vector<double> levels = fis.output_levels(in);
  CHECK(levels[0] == Approx(0.25).margin(round_off));
  CHECK(levels[1] == Approx(0.6).margin(round_off));
  // The two clipped shapes do not overlap (they meet at 0.5 with μ = 0), so by hand:
  //  small clipped at w = 0.25 on [0, 0.5]: a rectangle [0, 0.375] of height w plus the
  //    triangle [0.375, 0.5]: area = 0.25·0.375 + 0.25·0.125/2 = 0.109375,
  //    moment = 0.25·0.375²/2 + (0.25·0.125/2)·(0.375 + 0.125/3) = 0.0240885416…
  //  big clipped at w = 0.6 on [0.5, 1]: triangle [0.5, 0.8] plus rectangle [0.8, 1]:
  //    area = 0.6·0.3/2 + 0.6·0.2 = 0.21,
  //    moment = 0.09·(0.5 + 2·0.3/3) + 0.12·0.9 = 0.171.
  const double area = 0.25 * 0.375 + 0.25 * 0.125 / 2 + 0.6 * 0.3 / 2 + 0.6 * 0.2;
  const double moment = 0.25 * 0.375 * 0.375 / 2 + (0.25 * 0.125 / 2) * (0.375 + 0.125 / 3) +
                        0.09 * (0.5 + 0.2) + 0.12 * 0.9;
  const auto u = fis.evaluate(in);
  REQUIRE(u);
  CHECK(*u == Approx(moment / area).margin(round_off));
  // = 0.19508854…/0.319375 = 0.61084474… (by hand, to the 8 digits written).
  CHECK(*u == Approx(0.61084474).margin(1e-8));

  // Overlapping clipped shapes (the max matters): the exact centre agrees with the sampled one.
  const linguistic_variable three = evenly_spaced_terms("out", 0.0, 1.0, {"a", "b", "c"});
  const std::vector<double> mixed{0.3, 0.8, 0.5};
  // Midpoint-rule error O(cells^-2) = 1e-8 for piecewise-linear μ without vertical edges.
  CHECK(*centre_of_area(three, mixed) ==
        Approx(*centre_of_area_by_sampling(three, mixed, 10000)).margin(1e-7));

  // A hole in the rule base is found: these two rules say nothing where x is lo and y is hi.
  const auto hole = fis.uncovered_point();
  REQUIRE(hole);
  CHECK((*hole)[0] < 0.5);
  CHECK((*hole)[1] > 0.5);
  std::vector<fuzzy_rule> complete = rules;
  complete.push_back({{"lo", "hi"}, "small"});
  CHECK_FALSE(mamdani_inference({x, y}, out, complete).uncovered_point().has_value());
}

TEST_CASE("The default rule base is monotone: the step falls with Q and with L/W and rises with stability (report 000, fuzzy control)",
          "[stepping][fuzzy]") {
  const fuzzy_logic_controller<double> c;
  const fuzzy_controller_settings& s = c.settings();
  auto dt = [&](double lw, double cm_alpha, double q) { return *c.step_for({lw, cm_alpha, q}); };

  // Over the whole universes, on a grid, every one-input change moves Δt the expected way.
  // Strictly inside the universes the change must be strict: every input term is active there.
  const std::vector<double> lws{0.0, 0.3, 0.7, 1.0, 1.5, 2.0};
  const std::vector<double> cms{8.0, 4.0, 1.0, 0.0, -2.0, -6.0, -10.0};  // unstable → stable
  std::vector<double> qs;
  for (double e = -2.0; e <= 2.0 + 1e-12; e += 0.25) qs.push_back(std::pow(10.0, e));
  for (double lw : lws)
    for (double cm : cms)
      for (std::size_t k = 1; k < qs.size(); ++k) CHECK(dt(lw, cm, qs[k]) < dt(lw, cm, qs[k - 1]));
  for (double cm : cms)
    for (double q : qs)
      for (std::size_t i = 1; i < lws.size(); ++i) CHECK(dt(lws[i], cm, q) < dt(lws[i - 1], cm, q));
  for (double lw : lws)
    for (double q : qs)
      for (std::size_t j = 1; j < cms.size(); ++j) CHECK(dt(lw, cms[j], q) > dt(lw, cms[j - 1], q));

  // Saturation beyond the universes, and the bounds hold.
  CHECK(dt(1.0, 0.0, 1e-9) == dt(1.0, 0.0, s.rate_low));
  CHECK(dt(1.0, 0.0, 0.0) == dt(1.0, 0.0, s.rate_low));
  CHECK(dt(1.0, 0.0, 1e9) == dt(1.0, 0.0, s.rate_high));
  CHECK(dt(0.0, -10.0, 0.0) <= s.dt_max);
  CHECK(dt(2.0, 10.0, 1e3) >= s.dt_min);
  // With all inputs at their most favourable ends only "largest" fires, at 1: the centroid of
  // the shoulder (7/8, 1, 1) is 23/24, Δt = dt_min r^(23/24).
  const double r = s.dt_max / s.dt_min;
  CHECK(dt(0.0, -10.0, 0.0) == Approx(s.dt_min * std::pow(r, 23.0 / 24.0)).epsilon(1e-12));
  CHECK(dt(2.0, 10.0, 1e3) == Approx(s.dt_min * std::pow(r, 1.0 / 24.0)).epsilon(1e-12));
  // All neutral (L/W medium = 1, Cmα 0, Q moderate = 1 /s): medium alone, Δt = √(dt_min dt_max).
  CHECK(dt(1.0, 0.0, 1.0) == Approx(std::sqrt(s.dt_min * s.dt_max)).epsilon(1e-12));
}

TEST_CASE("The fuzzy controller computes L/W at carriage from the aerodynamic normal force and keeps its state through a restart file (report 000, fuzzy control)",
          "[stepping][fuzzy]") {
  fuzzy_controller_settings s;
  s.cm_alpha = -5.0;
  fuzzy_logic_controller<double> c(s);
  const mass_properties<double> store = test::generic_store();
  const flight_condition<double> flight = test::generic_flight();
  rigid_body_state<double> x;
  load_breakdown<double> b0;
  b0.coefficients.CN = 0.8;
  b0.aero.force_B.z() = -0.8 * flight.dynamic_pressure() * 0.2;
  const controller_start<double> start{0.0, x, b0, store, flight, 0.2};
  CHECK(c.initial_step(start) == s.initial_dt);
  const double lw = 0.8 * flight.dynamic_pressure() * 0.2 / (store.mass() * flight.gravity);
  CHECK(c.lift_to_weight() == Approx(lw).epsilon(1e-14));

  // One step of 1 ms in which CN rises by 0.01 and Cm by 0.02: Q = (1·0.01 + 2·0.02)/8 / 1e-3.
  load_breakdown<double> b1 = b0;
  b1.coefficients.CN = 0.81;
  b1.coefficients.Cm = 0.02;
  const step_attempt<double> a{0.0, 1e-3, x, x, nullptr, 0, &b1, false};
  const step_decision<double> d = c.decide(a);
  CHECK(d.accept);
  const double q = (0.01 + 2.0 * 0.02) / 8.0 / 1e-3;
  CHECK(c.last_rate() == Approx(q).epsilon(1e-10));
  CHECK(d.next_dt == Approx(*c.step_for({lw, -5.0, q})).epsilon(1e-14));
  c.on_step_accepted(1e-3, x);

  // Restart: a fresh controller restored from the archive decides the next step identically.
  io::restart_archive out;
  c.serialize_state(out);
  fuzzy_logic_controller<double> restored(s);
  io::restart_archive in(out.text());
  restored.serialize_state(in);
  load_breakdown<double> b2 = b1;
  b2.coefficients.Cn = 0.05;
  const step_attempt<double> a2{1e-3, d.next_dt, x, x, nullptr, 0, &b2, false};
  CHECK(restored.decide(a2).next_dt == c.decide(a2).next_dt);
  CHECK(restored.lift_to_weight() == c.lift_to_weight());
}

TEST_CASE("On dual numbers the fuzzy and K/Q controllers propose the double run's steps, with no derivatives (STYLE section 4)",
          "[stepping][fuzzy][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  static_assert(TimeStepController<fuzzy_logic_controller<AD>, AD>);
  static_assert(TimeStepController<inverse_rate_law<AD>, AD>);
  fuzzy_controller_settings s;
  s.cm_alpha = -3.0;
  const mass_properties<double> store = test::generic_store();
  const flight_condition<double> flight = test::generic_flight();
  const mass_properties<AD> store_ad = store.cast<AD>();
  flight_condition<AD> flight_ad;
  flight_ad.density = AD(flight.density, Eigen::Vector2d(1, 0));
  flight_ad.airspeed = AD(flight.airspeed, Eigen::Vector2d(0, 1));
  flight_ad.speed_of_sound = AD(flight.speed_of_sound);

  auto propose = [&](auto controller, auto zero, const auto& mp, const auto& fc) {
    using S = decltype(zero);
    rigid_body_state<S> x;
    load_breakdown<S> b0, b1;
    b0.aero.force_B.z() = S(-3000.0);
    b0.coefficients.CN = S(0.5);
    b1.coefficients.CN = S(0.52);
    b1.coefficients.Cm = S(-0.01);
    const controller_start<S> start{S(0), x, b0, mp, fc, S(0.2)};
    const double first = value_of(controller.initial_step(start));
    const step_attempt<S> a{S(0), S(first), x, x, nullptr, 0, &b1, false};
    return std::pair{first, value_of(controller.decide(a).next_dt)};
  };
  const auto fd = propose(fuzzy_logic_controller<double>(s), 0.0, store, flight);
  const auto fa = propose(fuzzy_logic_controller<AD>(s), AD(0), store_ad, flight_ad);
  CHECK(fa == fd);
  const auto kd = propose(inverse_rate_law<double>(), 0.0, store, flight);
  const auto ka = propose(inverse_rate_law<AD>(), AD(0), store_ad, flight_ad);
  CHECK(ka == kd);
  CHECK(fd.second != fd.first);  // the attempt did change the step
}

TEST_CASE("Every bad fuzzy-controller setting raises invalid_input naming the field (report 000, fuzzy control)",
          "[stepping][fuzzy][errors]") {
  auto bad = [](auto edit) {
    fuzzy_controller_settings s;
    edit(s);
    return field_of([&] { fuzzy_logic_controller<double> c(s); });
  };
  using S = fuzzy_controller_settings;
  CHECK(bad([](S&) {}) == "");
  CHECK(bad([](S& s) { s.dt_min = 0.0; }) == "step_controller.dt_min");
  CHECK(bad([](S& s) { s.dt_max = s.dt_min; }) == "step_controller.dt_max");
  CHECK(bad([](S& s) { s.initial_dt = 1.0; }) == "step_controller.initial_dt");
  CHECK(bad([](S& s) { s.cm_alpha = NAN; }) == "step_controller.cm_alpha");
  CHECK(bad([](S& s) { s.stability_scale = -1.0; }) == "step_controller.stability_scale");
  CHECK(bad([](S& s) { s.lift_to_weight_scale = 0.0; }) == "step_controller.lift_to_weight_scale");
  CHECK(bad([](S& s) { s.rate_low = 0.0; }) == "step_controller.rate_low");
  CHECK(bad([](S& s) { s.rate_high = s.rate_low; }) == "step_controller.rate_high");
  CHECK(bad([](S& s) { s.weights.pitching = -2.0; }) == "step_controller.weights.pitching");
  CHECK(bad([](S& s) { s.weights = {0, 0, 0, 0, 0, 0}; }) == "step_controller.weights");
  CHECK(bad([](S& s) { s.coefficient_rate.terms[1].shape = {0.6, 0.5, 1.0}; }) ==
        "step_controller.coefficient_rate.terms[1].shape.a");
  CHECK(bad([](S& s) { s.stability.terms[0].shape = {-1.0, 0.5, 0.2}; }) ==
        "step_controller.stability.terms[0].shape.c");
  CHECK(bad([](S& s) { s.lift_to_weight.terms[2].shape = {0.5, 1.0, 1.5}; }) ==
        "step_controller.lift_to_weight.terms[2].shape");
  CHECK(bad([](S& s) { s.time_step.terms[3].name = "small"; }) ==
        "step_controller.time_step.terms[3].name");
  CHECK(bad([](S& s) { s.time_step.terms.clear(); }) == "step_controller.time_step.terms");
  CHECK(bad([](S& s) { s.time_step.upper = s.time_step.lower; }) == "step_controller.time_step.upper");
  CHECK(bad([](S& s) { s.rules.clear(); }) == "step_controller.rules");
  CHECK(bad([](S& s) { s.rules[4].antecedents[2] = "sluggish"; }) ==
        "step_controller.rules[4].antecedents[2]");
  CHECK(bad([](S& s) { s.rules[5].consequent = "tiny"; }) == "step_controller.rules[5].consequent");
  CHECK(bad([](S& s) { s.rules[6].antecedents.pop_back(); }) == "step_controller.rules[6].antecedents");
  CHECK(bad([](S& s) { s.rules.resize(20); }) == "step_controller.rules");  // a hole: no rule fires
  // "any" is accepted as an antecedent and rejected as a term name.
  CHECK(bad([](S& s) { s.rules.push_back({{"any", "any", "fast"}, "very_small"}); }) == "");
  CHECK(bad([](S& s) { s.coefficient_rate.terms[0].name = "any"; }) ==
        "step_controller.coefficient_rate.terms[0].name");
}

}  // namespace STORESEP_UNITY_ID
