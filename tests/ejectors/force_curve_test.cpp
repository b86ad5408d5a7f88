// Pistons whose force follows a piecewise-linear curve against stroke or time, as cartridge
// ejectors are specified, still cut off at the stroke end (report 003 E.1 generalised).
#include <cmath>

#include "support/helpers.hpp"
#include "storesep/ejectors/generic_store_ejector.hpp"
#include "storesep/simulator.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

struct piston_policies : default_policies<double> {
  using ejector = ejectors::piston_ejector<double>;
};
using piston_simulator = simulator<piston_policies>;

/// One piston acting through the CG of the generic store (nose reference, CG 4.65 ft aft), along
/// body z: no moment, so the store is a point mass moving straight down.
ejectors::piston<double> through_cg(ejectors::force_curve curve, double stroke) {
  return ejectors::piston<double>::with_curve("piston", Eigen::Vector3d(-units::feet(4.65), 0, 0),
                                              Eigen::Vector3d(0, 0, 1), std::move(curve), stroke);
}

run_result<double> run_point_mass(const ejectors::piston<double>& p, double end_time,
                                  std::vector<std::pair<double, double>>* z_history = nullptr) {
  auto fc = test::generic_flight();
  fc.gravity = 0.0;  // the piston alone
  piston_simulator sim({.store = test::generic_store(), .flight = fc,
                        .ejector = ejectors::piston_ejector<double>({p}),
                        .step_controller = stepping::fixed_step<double>(1e-4)});
  run_options o;
  o.end_time = end_time;
  auto record = [&](const step_sample<double>& s) {
    if (z_history) z_history->push_back({s.t, s.state.p_WB_W.z()});
  };
  return sim.run(rigid_body_state<double>{}, o, record);
}

}  // namespace

TEST_CASE("A constant force curve reproduces the constant-force pistons bit for bit (report 003 E.1)",
          "[ejectors][piston][curve]") {
  using namespace units;
  using P = ejectors::piston<double>;
  const double stroke = feet(0.33);
  auto flat = [](double F) {
    return ejectors::force_curve(ejectors::curve_argument::stroke, {{0.0, F}, {1.0, F}});
  };
  auto flat_in_time = [](double F) {
    return ejectors::force_curve(ejectors::curve_argument::time, {{0.0, F}, {0.5, F}});
  };
  const Eigen::Vector3d fwd(-feet(4.06), 0, -feet(0.8333333)), aft(-feet(5.73), 0, -feet(0.8333333));
  const Eigen::Vector3d down(0, 0, 1);
  run_options o;
  o.end_time = 0.1;
  piston_simulator constant({.store = test::generic_store(), .flight = test::generic_flight(),
                             .ejector = ejectors::generic_store_ejector<double>(0.33)});
  const auto r0 = constant.run(rigid_body_state<double>{}, o);
  for (bool in_time : {false, true}) {
    auto curve = [&](double F) { return in_time ? flat_in_time(F) : flat(F); };
    piston_simulator curved({.store = test::generic_store(), .flight = test::generic_flight(),
                             .ejector = ejectors::piston_ejector<double>(
                                 {P::with_curve("forward piston", fwd, down, curve(lbf(2400)), stroke),
                                  P::with_curve("aft piston", aft, down, curve(lbf(9600)), stroke)})});
    const auto r1 = curved.run(rigid_body_state<double>{}, o);
    INFO((in_time ? "force against time" : "force against stroke"));
    // F + w (F - F) == F exactly, so every load, every step and every event is the same.
    CHECK(to_flat(r1.state) == to_flat(r0.state));
    REQUIRE(r1.events.size() == 2);
    CHECK(r1.events[0].t == r0.events[0].t);
    CHECK(r1.events[1].t == r0.events[1].t);
  }
}

TEST_CASE("A force falling linearly with stroke matches the point-mass hand solution (harmonic motion)",
          "[ejectors][piston][curve][validation]") {
  // F(s) = F0 (1 - s / (2 L)) for 0 <= s <= L: m s'' = F0 - k s with k = F0 / (2 L), so
  // s(t) = (F0 / k)(1 - cos w t), w = sqrt(k / m), and s = L when cos w t = 1/2: t_c = pi / (3 w).
  const double F0 = 20000.0, L = 0.1;
  const ejectors::force_curve curve(ejectors::curve_argument::stroke, {{0.0, F0}, {L, 0.5 * F0}});
  std::vector<std::pair<double, double>> z;
  const auto r = run_point_mass(through_cg(curve, L), 0.2, &z);
  const double m = test::generic_store().mass(), k = F0 / (2 * L), w = std::sqrt(k / m);
  const double t_c = std::numbers::pi / (3 * w);
  REQUIRE(r.events.size() == 1);
  // RK4 on w = 4.7 rad/s with h = 1e-4 s: (w h)^4 / 120 per unit time ~ 5e-16 relative, so the
  // error is the event tolerance (1e-10 s) alone.
  CHECK(std::abs(r.events[0].t - t_c) <= 2e-10);
  for (const auto& [t, zt] : z) {
    const double exact = t <= t_c ? (F0 / k) * (1 - std::cos(w * t))
                                  : L + (F0 / k) * w * std::sin(w * t_c) * (t - t_c);
    // Before the cut-off: RK4 error ~1e-15 m. After it the store coasts at the cut-off speed
    // (0.8 m/s): the located time's 1e-10 s shifts the line by < 1e-10 m.
    INFO("t = " << t);
    CHECK(std::abs(zt - exact) <= 2e-10);
  }
  CHECK(std::abs(r.state.v_WB_W.z() - (F0 / k) * w * std::sin(w * t_c)) <= 1e-9);
}

TEST_CASE("A force falling linearly with time matches the point-mass hand solution (cubic stroke)",
          "[ejectors][piston][curve][validation]") {
  // F(t) = F0 (1 - t / T): s(t) = (F0 / m)(t²/2 - t³/(6T)); RK4 integrates it exactly (a cubic).
  const double F0 = 20000.0, T = 0.2, L = 0.1;
  const ejectors::force_curve curve(ejectors::curve_argument::time, {{0.0, F0}, {T, 0.0}});
  std::vector<std::pair<double, double>> z;
  const auto r = run_point_mass(through_cg(curve, L), 0.15, &z);
  const double m = test::generic_store().mass();
  auto s = [&](double t) { return (F0 / m) * (t * t / 2 - t * t * t / (6 * T)); };
  auto v = [&](double t) { return (F0 / m) * (t - t * t / (2 * T)); };
  double t_c = 0.05;  // Newton on s(t) = L (monotonic here)
  for (int i = 0; i < 50; ++i) t_c -= (s(t_c) - L) / v(t_c);
  REQUIRE(r.events.size() == 1);
  CHECK(std::abs(r.events[0].t - t_c) <= 2e-10);  // event tolerance 1e-10 s
  for (const auto& [t, zt] : z) {
    const double exact = t <= t_c ? s(t) : L + v(t_c) * (t - t_c);
    INFO("t = " << t);
    CHECK(std::abs(zt - exact) <= 1e-9);  // round-off of ~1500 steps, and 1e-10 s x 2 m/s
  }
}

TEST_CASE("Force curves interpolate linearly, hold their end values and reject bad tables naming the point",
          "[ejectors][curve][errors]") {
  using ejectors::curve_argument;
  using ejectors::force_curve;
  const force_curve c(curve_argument::stroke, {{0.0, 100.0}, {0.1, 300.0}, {0.3, 0.0}});
  CHECK(c(0.05) == Approx(200.0).epsilon(1e-15));
  CHECK(c(0.2) == Approx(150.0).epsilon(1e-15));
  CHECK(c(-1.0) == 100.0);
  CHECK(c(0.3) == 0.0);
  CHECK(c(5.0) == 0.0);
  CHECK(c.peak() == 300.0);
  auto field_of = [](std::vector<force_curve::point> pts) {
    try {
      force_curve(curve_argument::time, std::move(pts), "ejector.pistons[0].curve");
    } catch (const invalid_input& e) {
      return e.field();
    }
    return std::string("no exception");
  };
  CHECK(field_of({{0.0, 1.0}}) == "ejector.pistons[0].curve.points");
  CHECK(field_of({{0.0, 1.0}, {0.1, 2.0}, {0.1, 3.0}}) == "ejector.pistons[0].curve.points[2].argument");
  CHECK(field_of({{0.0, 1.0}, {0.2, 2.0}, {0.1, 3.0}}) == "ejector.pistons[0].curve.points[2].argument");
  CHECK(field_of({{0.0, 1.0}, {0.1, -2.0}}) == "ejector.pistons[0].curve.points[1].force");
  CHECK(field_of({{std::nan(""), 1.0}, {0.1, 2.0}}) == "ejector.pistons[0].curve.points[0].argument");
  CHECK(field_of({{0.0, 1.0}, {0.1, std::numeric_limits<double>::infinity()}}) ==
        "ejector.pistons[0].curve.points[1].force");
}

}  // namespace STORESEP_UNITY_ID
