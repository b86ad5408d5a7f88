// Two (or N) constant-force pistons with spatial shut-off (report 003 appendix E.1), on the
// WL/AD generic store (report 003 Table 1 and D.5), with gravity and no aerodynamic load.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "support/helpers.hpp"
#include "support/validation_figure.hpp"
#include "storesep/core/euler_angles.hpp"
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

piston_simulator make_generic(double stroke_ft, double dt) {
  return piston_simulator({.store = test::generic_store(),
                           .flight = test::generic_flight(),
                           .ejector = ejectors::generic_store_ejector<double>(stroke_ft),
                           .step_controller = stepping::fixed_step<double>(dt)});
}

struct cut_offs {
  double aft = -1, forward = -1;
  std::vector<std::string> order;
};

cut_offs cut_off_times(const run_result<double>& r) {
  cut_offs c;
  for (const event_record& e : r.events) {
    c.order.push_back(e.name);
    if (e.name == "aft piston cut-off") c.aft = e.t;
    if (e.name == "forward piston cut-off") c.forward = e.t;
  }
  return c;
}

run_result<double> release(double stroke_ft, double dt, double end_time = 0.1) {
  piston_simulator sim = make_generic(stroke_ft, dt);
  run_options o;
  o.end_time = end_time;
  return sim.run(rigid_body_state<double>{}, o);
}

/// An independent solution of the same problem. With both pistons along body z, at y = 0, and a
/// diagonal inertia tensor, every moment is about body y: the store pitches about a principal
/// axis, ω × Iω = 0, and θ(t) is piecewise quadratic exactly (θ̈ = M/Iyy in each phase). The
/// piston force F_B = (0, 0, F) is (F sin θ, 0, F cos θ) in W, so the CG's vertical motion is
///   z(t) = ∫0^t (t − τ) [g + F(τ) cos θ(τ) / m] dτ,
/// evaluated by composite Simpson quadrature (error ~1e-14 m with 4000 panels per phase), and a
/// piston point (x_i, 0, z_i) from the CG has moved down by
///   Δz_i = z − x_i sin θ + z_i (cos θ − 1).
/// Cut-offs are the roots Δz_i = stroke, found by bisection to 1e-14 s.
struct pitch_plane_reference {
  double m, Iyy, g;
  double x[2], z[2], F[2];  // forward, aft (body axes from the CG)
  double stroke;
  double t_first = 0;
  int first = -1;

  // Moment about y of the active pistons: M_y = z_i F_x − x_i F_z = −x_i F_i.
  double moment(bool on0, bool on1) const { return -(on0 ? x[0] * F[0] : 0) - (on1 ? x[1] * F[1] : 0); }
  double force(bool on0, bool on1) const { return (on0 ? F[0] : 0) + (on1 ? F[1] : 0); }
  /// Piston i is on in phase 1 (both on) and, in phase 2, unless it is the one cut off first.
  bool on(int i, int phase) const { return phase == 1 || i != first; }
  double theta(double t) const {
    const double a1 = moment(true, true) / Iyy;
    if (first < 0 || t <= t_first) return 0.5 * a1 * t * t;
    const double a2 = moment(first != 0, first != 1) / Iyy, s = t - t_first;
    return 0.5 * a1 * t_first * t_first + a1 * t_first * s + 0.5 * a2 * s * s;
  }
  double accel_z(double t, int phase) const {
    return g + force(on(0, phase), on(1, phase)) * std::cos(theta(t)) / m;
  }
  double simpson(const std::function<double(double)>& f, double a, double b) const {
    const int n = 4000;
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
    return s * h / 3.0;
  }
  double z_cg(double t) const {
    auto f1 = [&](double tau) { return (t - tau) * accel_z(tau, 1); };
    auto f2 = [&](double tau) { return (t - tau) * accel_z(tau, 2); };
    if (first < 0 || t <= t_first) return simpson(f1, 0, t);
    return simpson(f1, 0, t_first) + simpson(f2, t_first, t);  // the load jumps at t_first
  }
  double drop(int i, double t) const {
    const double th = theta(t);
    return z_cg(t) - x[i] * std::sin(th) + z[i] * (std::cos(th) - 1.0);
  }
  double root(int i, double lo, double hi) const {
    while (hi - lo > 1e-14) {
      const double mid = 0.5 * (lo + hi);
      (drop(i, mid) < stroke ? lo : hi) = mid;
    }
    return hi;
  }
  /// Cut-off times (forward, aft).
  std::pair<double, double> solve() {
    const double t0 = root(0, 0.0, 0.2), t1 = root(1, 0.0, 0.2);
    first = t1 < t0 ? 1 : 0;
    t_first = std::min(t0, t1);
    const double t_second = root(1 - first, t_first, 0.2);
    return first == 1 ? std::make_pair(t_second, t_first) : std::make_pair(t_first, t_second);
  }
};

pitch_plane_reference generic_reference(double stroke_ft) {
  using namespace units;
  const auto mp = test::generic_store();
  pitch_plane_reference ref{};
  ref.m = mp.mass();
  ref.Iyy = mp.inertia_B()(1, 1);
  ref.g = standard_gravity;
  ref.x[0] = feet(4.65 - 4.06);
  ref.x[1] = feet(4.65 - 5.73);
  ref.z[0] = ref.z[1] = -feet(0.8333333);
  ref.F[0] = lbf(2400);
  ref.F[1] = lbf(9600);
  ref.stroke = feet(stroke_ft);
  return ref;
}

}  // namespace

TEST_CASE("The generic store's aft piston cuts off before the forward one and the store pitches nose-up (report 003 E.1, C.1, D.5)",
          "[ejectors][piston]") {
  const run_result<double> r = release(0.33, 1e-4);
  const cut_offs c = cut_off_times(r);
  // Report 003 appendix C.1 (0.33 ft stroke): aft 0.053 s, forward 0.056 s, computed with the
  // measured CTS loads (and Cm lowered by 0.2). Here there is no aerodynamic load, so the times
  // differ: we get aft 0.0511 s, forward 0.0561 s. The difference is what an upward normal
  // force of order q∞ S ≈ 1040 lbf per unit CN (q∞ = 475.5 lbf/ft², S = 2.18 ft²) does against
  // the 14,000 lbf of pistons and weight: t ∝ a^-1/2, so the report's 4 % later aft cut-off
  // corresponds to a 7 % smaller downward acceleration, CN ≈ 1 (an inference, not a report
  // value); a nose-down aero moment slows the pitch-up, which delays the aft point further and
  // brings the forward point down sooner, consistent with the forward time being nearly the
  // same. The order (aft first: the aft piston is 4x stronger, pitches the store nose-up and
  // drives the aft end down) does not depend on the aero and is the report's.
  std::printf("generic store, 0.33 ft stroke, no aero, dt 1e-4: aft cut-off %.6f s, forward %.6f s "
              "(report 003 C.1 with measured loads: 0.053, 0.056)\n", c.aft, c.forward);
  REQUIRE(c.order.size() == 2);
  CHECK(c.order[0] == "aft piston cut-off");
  CHECK(c.order[1] == "forward piston cut-off");
  CHECK(c.aft < c.forward);
  // Same magnitude as the report's (a few ms): the pistons dominate aero (report 003 4.3).
  test::validation_figure("Piston ejectors (report 003 appendices C, E)", "0.33 ft stroke, no aero: aft cut-off time", c.aft, 0.053, 0.005, "s",
                          "report 003 C.1 (with the measured CTS loads: same magnitude only)");
  test::validation_figure("Piston ejectors (report 003 appendices C, E)", "0.33 ft stroke, no aero: forward cut-off time", c.forward, 0.056, 0.005, "s",
                          "report 003 C.1 (with the measured CTS loads: same magnitude only)");
  CHECK(c.aft == Approx(0.053).epsilon(0).margin(0.005));
  CHECK(c.forward == Approx(0.056).epsilon(0).margin(0.005));
  // Nose-up pitch: the store's attitude at the end is a positive rotation about y.
  const euler_321<double> e = euler_angles(r.state.q_WB);
  CHECK(e.theta > 0.0);
  CHECK(r.state.w_WB_B.y() > 0.0);
}

TEST_CASE("Piston cut-off times agree with an independent pitch-plane solution of the same problem (report 003 E.1, D.5)",
          "[ejectors][piston][validation]") {
  for (double stroke_ft : {0.33, 0.40}) {
    pitch_plane_reference ref = generic_reference(stroke_ft);
    const auto [t_fwd, t_aft] = ref.solve();
    const cut_offs c = cut_off_times(release(stroke_ft, 1e-4));
    INFO("stroke " << stroke_ft << " ft: reference forward " << t_fwd << " s, aft " << t_aft
                   << " s; simulated forward " << c.forward << ", aft " << c.aft);
    // Tolerance: the engine returns the right end of a bracket narrower than the event
    // tolerance (1e-10 s), so a located time lies in [t*, t* + 1e-10]; RK4's error in the
    // cut-off time at 1e-4 s is below 1e-14 s (it scales as h^4: 7e-13 s at 2e-3 s); the
    // reference's quadrature and bisection, about 1e-14 s. So 2e-10 s (measured: below 1e-10 s).
    const std::string stroke = test::number_text(stroke_ft) + " ft stroke";
    test::validation_figure("Piston ejectors (report 003 appendices C, E)", stroke + ": aft cut-off time", c.aft, t_aft, 2e-10, "s",
                            "independent pitch-plane solution (quadrature + bisection)");
    test::validation_figure("Piston ejectors (report 003 appendices C, E)", stroke + ": forward cut-off time", c.forward, t_fwd, 2e-10, "s",
                            "independent pitch-plane solution (quadrature + bisection)");
    CHECK(std::abs(c.aft - t_aft) <= 2e-10);
    CHECK(std::abs(c.forward - t_fwd) <= 2e-10);
  }
}

TEST_CASE("A longer stroke (0.40 ft) delays both cut-offs (report 003 appendix C.1: 0.058 and 0.062 s)",
          "[ejectors][piston]") {
  const cut_offs c33 = cut_off_times(release(0.33, 1e-4));
  const cut_offs c40 = cut_off_times(release(0.40, 1e-4));
  std::printf("generic store, 0.40 ft stroke, no aero, dt 1e-4: aft cut-off %.6f s, forward %.6f s "
              "(report 003 C.1 with measured loads: 0.058, 0.062)\n", c40.aft, c40.forward);
  CHECK(c40.aft > c33.aft);
  CHECK(c40.forward > c33.forward);
  CHECK(c40.aft < c40.forward);
  // With a nearly constant acceleration, t ~ sqrt(stroke): the delay ratio is close to
  // sqrt(0.40 / 0.33) = 1.101 (within 2 %, the pitch and the cut-off of the other piston).
  test::validation_figure("Piston ejectors (report 003 appendices C, E)", "aft cut-off delay ratio, 0.40 / 0.33 ft stroke", c40.aft / c33.aft,
                          std::sqrt(0.40 / 0.33), 0.02 * std::sqrt(0.40 / 0.33), "",
                          "t ~ sqrt(stroke) at nearly constant acceleration (2 %)");
  CHECK(c40.aft / c33.aft == Approx(std::sqrt(0.40 / 0.33)).epsilon(0.02));
}

TEST_CASE("Cut-off times are located, not rounded to the step: the same for dt = 1e-4, 5e-4 and 2e-3 s (report 003 E.1)",
          "[ejectors][piston][events]") {
  const cut_offs fine = cut_off_times(release(0.33, 1e-4));
  for (double dt : {5e-4, 2e-3}) {
    const cut_offs c = cut_off_times(release(0.33, dt));
    INFO("dt = " << dt << ": aft " << c.aft << " (fine " << fine.aft << "), forward " << c.forward
                 << " (fine " << fine.forward << ")");
    // A cut-off rounded to the next step would be off by up to dt (here 5e-4 or 2e-3 s). A
    // located one lies within the event tolerance (1e-10 s) after the root, so two runs differ
    // by at most 1e-10 s plus the difference of their RK4 errors in time, which scale as h^4:
    // located with a 1e-14 s tolerance, the cut-offs at h = 2e-3 s differ from those at 1e-4 s
    // by 7e-13 s (and by 3e-11 s at h = 5e-3 s). Tolerance 2e-10 s (measured here: below
    // 8e-11 s), 7 orders below dt.
    CHECK(std::abs(c.aft - fine.aft) <= 2e-10);
    CHECK(std::abs(c.forward - fine.forward) <= 2e-10);
  }
}

TEST_CASE("At its cut-off each piston's point has travelled exactly the stroke in pylon z (report 003 E.1)",
          "[ejectors][piston][events]") {
  piston_simulator sim = make_generic(0.33, 5e-4);
  const double stroke = units::feet(0.33);
  std::vector<std::pair<double, std::array<double, 2>>> at_events;
  auto watch = [&](const step_sample<double>& s) {
    if (!s.at_event) return;
    const auto& e = sim.ejector();
    at_events.push_back({s.t, {e.stroke_travelled(0, s.t, s.state), e.stroke_travelled(1, s.t, s.state)}});
  };
  run_options o;
  o.end_time = 0.1;
  const auto r = sim.run(rigid_body_state<double>{}, o, watch);
  REQUIRE(at_events.size() == 2);
  REQUIRE(r.events.size() == 2);
  // The engine returns the right end of the final bracket: the stroke is reached or just passed,
  // by at most the point's speed (< 20 m/s) times the event tolerance 1e-10 s.
  const double aft = at_events[0].second[1], forward = at_events[1].second[0];
  INFO("pylon-z travel at the cut-offs: aft " << aft << " m, forward " << forward << " m, stroke " << stroke);
  CHECK(aft >= stroke - 1e-12);
  CHECK(aft <= stroke + 20.0 * 1e-10);
  CHECK(forward >= stroke - 1e-12);
  CHECK(forward <= stroke + 20.0 * 1e-10);
  // When the aft piston stopped, the forward point had not yet reached the stroke.
  CHECK(at_events[0].second[0] < stroke);
  CHECK(sim.ejector().cut_off_time(1) == r.events[0].t);
  CHECK(sim.ejector().cut_off_time(0) == r.events[1].t);
  CHECK_FALSE(sim.ejector().any_active());
}

TEST_CASE("The generic-store ejector reproduces report 003 D.5's CFD-body-axis ejector inputs (report 003 D.5)",
          "[ejectors][piston]") {
  auto e = ejectors::generic_store_ejector<double>();
  const auto mp = test::generic_store();
  const auto fc = test::generic_flight();
  const rigid_body_state<double> carriage;
  e.initialise(run_context<double>{fc, mp, carriage, 0.0});
  // D.5 (ft, lbf, CFD Body axes: x rearward, z up, from the CG): XE1B = -0.59, ZE1B = 0.8333333,
  // EFZ1B = -2400; XE2B = 1.08, ZE2B = 0.8333333, EFZ2B = -9600.
  const auto R_CB_B = frames::cfd_body_from_body<double>();
  const double ft = units::foot, lb = units::pound_force;
  const Eigen::Vector3d p1 = R_CB_B.matrix() * e.point_from_cg_B(0) / ft;
  const Eigen::Vector3d p2 = R_CB_B.matrix() * e.point_from_cg_B(1) / ft;
  // The points are differences of feet values (4.65 - 4.06): round-off ~1e-15 ft.
  CHECK_THAT(p1, test::is_close_to<3>(Eigen::Vector3d(-0.59, 0, 0.8333333), 1e-12));
  CHECK_THAT(p2, test::is_close_to<3>(Eigen::Vector3d(1.08, 0, 0.8333333), 1e-12));
  const rigid_body_state<double> x;
  const store_airflow<double> air = compute_airflow(x, fc);
  const load_query<double> q{0.0, x, air, fc, mp, 0, std::span<const rigid_body_state<double>>(&x, 1)};
  const body_wrench<double> w = e.wrench(q);
  // Total force 12000 lbf down; moment about y: 9600 * 1.08 - 2400 * 0.59 = 8952 ft lbf nose-up.
  CHECK_THAT(Eigen::Vector3d(w.force_B / lb), test::is_close_to<3>(Eigen::Vector3d(0, 0, 12000), 1e-9));
  CHECK_THAT(Eigen::Vector3d(w.moment_B / (ft * lb)), test::is_close_to<3>(Eigen::Vector3d(0, 8952, 0), 1e-9));
  CHECK(e.event_name(0) == "forward piston cut-off");
  CHECK(e.event_name(1) == "aft piston cut-off");
}

TEST_CASE("45-degree shoulder pistons give report 003 section 3.3's force components and moments (report 003 3.3, Table 2)",
          "[ejectors][piston][angled]") {
  using namespace units;
  // Table 2 (multiple-body launch): CG 4.65 ft aft of the nose; forward piston 4.06 ft aft,
  // 1800 lbf; aft piston 5.73 ft aft, 7200 lbf; both on the store's surface (radius 0.8333 ft).
  const auto mp = mass_properties<double>::from_products(lbf(1000) / standard_gravity, slug_ft2(10),
                                                         slug_ft2(180), slug_ft2(180), 0, 0, 0,
                                                         Eigen::Vector3d(-feet(4.65), 0, 0));
  const auto fc = test::generic_flight();
  const rigid_body_state<double> x;
  const store_airflow<double> air = compute_airflow(x, fc);
  const load_query<double> q{0.0, x, air, fc, mp, 0, std::span<const rigid_body_state<double>>(&x, 1)};
  auto wrench_at = [&](double cant_deg) {
    using P = ejectors::piston<double>;
    ejectors::piston_ejector<double> e({P::canted("forward piston", -feet(4.06), feet(0.8333333),
                                                  degrees(cant_deg), lbf(1800), feet(0.33)),
                                        P::canted("aft piston", -feet(5.73), feet(0.8333333),
                                                  degrees(cant_deg), lbf(7200), feet(0.33))});
    e.initialise(run_context<double>{fc, mp, x, 0.0});
    const body_wrench<double> w = e.wrench(q);
    return std::make_pair(Eigen::Vector3d(w.force_B / lbf(1)), Eigen::Vector3d(w.moment_B / (foot * lbf(1))));
  };
  // Bottom store (0 deg): "the ejectors push downward with 9,000 lbf and impart a 6,714 ft-lbf
  // nose-up pitching moment" (hand: 7200 * 1.08 - 1800 * 0.59 = 6714). Exact up to round-off.
  const auto [F0, M0] = wrench_at(0.0);
  CHECK_THAT(F0, test::is_close_to<3>(Eigen::Vector3d(0, 0, 9000), 1e-9));
  CHECK_THAT(M0, test::is_close_to<3>(Eigen::Vector3d(0, 6714, 0), 1e-9));
  // Outboard store (45 deg outward, +y): "the downward and outward forces exerted by the pistons
  // are 6,364 lbf, while the nose-up pitching moment and nose-in yawing moments are 4,748 ft-lbf"
  // (hand: 9000 cos 45 = 6363.96; 6714 cos 45 = 4747.5). Tolerance: the report's rounding to
  // whole lbf and ft lbf (0.5). The line of action passes through the axis: no rolling moment.
  const auto [F1, M1] = wrench_at(45.0);
  CHECK(F1.x() == Approx(0).epsilon(0).margin(1e-9));
  CHECK(F1.y() == Approx(6364).epsilon(0).margin(0.5));
  CHECK(F1.z() == Approx(6364).epsilon(0).margin(0.5));
  CHECK(M1.x() == Approx(0).epsilon(0).margin(1e-9));
  CHECK(M1.y() == Approx(4748).epsilon(0).margin(0.5));
  CHECK(M1.z() == Approx(-4748).epsilon(0).margin(0.5));  // nose-in: towards -y, the pylon side
  // Inboard store (45 deg, -y): same magnitudes, "the direction of the yawing moment is changed to
  // a nose-out direction".
  const auto [F2, M2] = wrench_at(-45.0);
  CHECK(F2.y() == Approx(-6364).epsilon(0).margin(0.5));
  CHECK(F2.z() == Approx(6364).epsilon(0).margin(0.5));
  CHECK(M2.y() == Approx(4748).epsilon(0).margin(0.5));
  CHECK(M2.z() == Approx(4748).epsilon(0).margin(0.5));
  CHECK(M2.x() == Approx(0).epsilon(0).margin(1e-9));
}

TEST_CASE("A canted piston cuts off by pylon z (report 003 E.1) or along its own axis, as chosen (report 003 3.3)",
          "[ejectors][piston][angled]") {
  using namespace units;
  // One 45-degree piston through the CG (no moment), no gravity: the store moves in a straight
  // line along the piston axis, so the stroke along that axis is sqrt(2) times its pylon-z part.
  auto mp = test::generic_store();
  auto fc = test::generic_flight();
  fc.gravity = 0.0;
  const double stroke = 0.1;
  for (auto measure : {ejectors::stroke_measure::pylon_z, ejectors::stroke_measure::piston_axis}) {
    auto p = ejectors::piston<double>::canted("shoulder piston", -feet(4.65), 0.0, degrees(45.0), 20000.0, stroke);
    p.measure = measure;
    piston_simulator sim({.store = mp, .flight = fc, .ejector = ejectors::piston_ejector<double>({p}),
                          .step_controller = stepping::fixed_step<double>(1e-3)});
    run_options o;
    o.end_time = 0.3;
    const auto r = sim.run(rigid_body_state<double>{}, o);
    REQUIRE(r.events.size() == 1);
    // Constant force F along the axis: distance along it d(t) = F t² / (2 m) (RK4: exact).
    const double along = measure == ejectors::stroke_measure::pylon_z ? stroke * std::sqrt(2.0) : stroke;
    const double t_exact = std::sqrt(2.0 * mp.mass() * along / 20000.0);
    INFO("measure " << (measure == ejectors::stroke_measure::pylon_z ? "pylon z" : "piston axis"));
    CHECK(std::abs(r.events[0].t - t_exact) <= 2e-10);  // located to the event tolerance, 1e-10 s
  }
}

TEST_CASE("A run stopped between the two cut-offs and resumed from its checkpoint is bit-identical (report 003 D.1 SXDFRST)",
          "[ejectors][piston][restart]") {
  run_options o;
  o.end_time = 0.1;
  piston_simulator whole = make_generic(0.33, 1e-4);
  const run_result<double> uninterrupted = whole.run(rigid_body_state<double>{}, o);
  const cut_offs c = cut_off_times(uninterrupted);
  REQUIRE(c.aft < c.forward);

  piston_simulator first = make_generic(0.33, 1e-4);
  run_options stop = o;
  stop.max_steps = static_cast<std::size_t>(0.5 * (c.aft + c.forward) / 1e-4);
  const run_result<double> part = first.run(rigid_body_state<double>{}, stop);
  REQUIRE(part.status == run_status::reached_step_limit);
  REQUIRE(part.t > c.aft);
  REQUIRE(part.t < c.forward);
  CHECK(first.ejector().active(0));       // forward still on
  CHECK_FALSE(first.ejector().active(1)); // aft off
  const std::string restart = first.checkpoint();

  piston_simulator second = make_generic(0.33, 1e-4);
  const run_result<double> resumed = second.resume(restart, o);
  CHECK(resumed.t == uninterrupted.t);
  CHECK(to_flat(resumed.state) == to_flat(uninterrupted.state));  // bit for bit
  CHECK(resumed.accepted_steps == uninterrupted.accepted_steps);
  REQUIRE(resumed.events.size() == uninterrupted.events.size());
  for (std::size_t i = 0; i < resumed.events.size(); ++i) {
    CHECK(resumed.events[i].name == uninterrupted.events[i].name);
    CHECK(resumed.events[i].t == uninterrupted.events[i].t);
  }
  CHECK(second.ejector().cut_off_time(1) == whole.ejector().cut_off_time(1));
  CHECK(second.ejector().cut_off_time(0) == whole.ejector().cut_off_time(0));
}

}  // namespace STORESEP_UNITY_ID
