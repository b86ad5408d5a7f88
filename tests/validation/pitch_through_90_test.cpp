// A store tumbling in pitch, through θ = ±90° again and again, keeps the invariants of
// torque-free motion, and its attitude moves smoothly there.
//
// Report 003 integrates the Euler angles themselves (eqs. ): E = T⁻¹ω with
//   ψ̇ = (q sin φ + r cos φ) / cos θ,   φ̇ = p + (q sin φ + r cos φ) tan θ   (eq. A-15),
// infinite at θ = ±90°; near it the rates of ψ and φ grow without bound, and no step size keeps
// the truncation error in check: SIXDOF cannot follow this motion. storesep integrates the
// quaternion (q̇ = ½ q ⊗ ω, regular everywhere) and computes Euler angles for output only, so
// the motion is as accurate at 90° as anywhere; only the output angles ψ and φ swing through
// about 180° within a few steps where the nose passes near the vertical (yaw and roll are not
// separable at it).
//
// Case: the generic store (report 003 Table 1; Ixx 20, Iyy = Izz 360 slug ft²), no gravity and no
// aero, ω(0) = (0.2, 10, 0.1) rad/s: it pitches at 10 rad/s, 3.2 turns in 2 s, six passes through
// ±90°. L lies within 0.6° of the body y axis, so the nose passes within about 0.6° of the
// vertical. Tolerances as in the Jacobi-elliptic test (`test::torque_free_tolerance`):
// C Ω T (Ωh)^p with the method's principal error constant C and Ω = max|ω|, plus round-off
// (1.7e-9 for RK4 at h = 1 ms).
#include "support/rigid_body_cases.hpp"
#include "support/validation_figure.hpp"
#include "storesep/core/euler_angles.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;

namespace {

constexpr double end_time = 2.0;  // [s]
constexpr double dt = 1e-3;       // [s]
constexpr double pi = 3.14159265358979323846;

/// Observer: Euler-angle extremes and jumps, passes of the nose through the vertical, and the
/// largest attitude increment of a step.
struct pitch_history {
  test::invariant_drift drift;
  double max_theta = -pi, min_theta = pi;  // [rad]
  double max_psi_jump = 0;                 // largest |Δψ| of one step, wrapped to [0, π] [rad]
  double max_increment = 0;                // largest |rminus(q_{n+1}, q_n)| [rad]
  int vertical_passes = 0;                 // sign changes of the nose's forward component
  bool has_previous = false;
  rigid_body_state<double> previous{};
  euler_321<double> previous_angles{};

  void operator()(const step_sample<double>& s) {
    drift(s);
    const euler_321<double> e = euler_angles(s.state.q_WB);
    max_theta = std::max(max_theta, e.theta);
    min_theta = std::min(min_theta, e.theta);
    if (has_previous) {
      double d = std::abs(e.psi - previous_angles.psi);
      if (d > pi) d = 2 * pi - d;
      max_psi_jump = std::max(max_psi_jump, d);
      max_increment = std::max(max_increment, test::attitude_error(s.state.q_WB, previous.q_WB));
      const double nose_x = s.state.R_WB()(0, 0), previous_nose_x = previous.R_WB()(0, 0);
      if ((nose_x > 0) != (previous_nose_x > 0)) ++vertical_passes;
    }
    previous = s.state;
    previous_angles = e;
    has_previous = true;
  }
};

}  // namespace

TEMPLATE_TEST_CASE(
    "A store pitching through 90 degrees keeps |L|, L_W and its energy, with a smooth attitude "
    "(report 003 eq. A-15 is singular there)",
    "[validation][pitch_through_90][integrators]", integrators::classic_rk4<double>,
    integrators::lie_rk4<double>, integrators::three_quarter_rk2<double>,
    integrators::dormand_prince54<double>, integrators::lie_dormand_prince54<double>,
    integrators::adams_bashforth_moulton4<double>, integrators::sixdof_split<double>) {
  const mass_properties<double> store = test::generic_store();
  simulator<test::case_policies<TestType>> sim(
      {.store = store,
       .flight = test::weightless_flight(),
       .step_controller = stepping::fixed_step<double>(dt)});
  rigid_body_state<double> x0;
  x0.w_WB_B = vec3<double>(0.2, 10.0, 0.1);
  run_options o;
  o.end_time = end_time;
  pitch_history h{test::invariant_drift(store)};
  const run_result<double> r = sim.run(x0, o, h);
  REQUIRE(r.status == run_status::reached_end_time);

  const double Omega = h.drift.max_rate;
  const double tolerance = test::torque_free_tolerance<TestType>(Omega, dt, r.accepted_steps);
  // One step's local attitude error [rad] (the N = 1 tolerance without its round-off term).
  const double local = test::torque_free_tolerance<TestType>(Omega, dt, 1) - 4.0 * test::eps;
  const double deg = units::degree;
  WARN(test::integrator_name<TestType>()
       << ": " << h.vertical_passes << " passes through the vertical, theta in ["
       << h.min_theta / deg << ", " << h.max_theta / deg << "] deg, largest yaw jump "
       << h.max_psi_jump / deg << " deg, largest attitude step " << h.max_increment
       << " rad (max |w| dt = " << Omega * dt << "); drift of |L| " << h.drift.L_magnitude
       << ", L_W " << h.drift.L_W << ", energy " << h.drift.energy << " (tolerance " << tolerance
       << ")");

  // It does pitch through ±90°, several times.
  CHECK(h.vertical_passes >= 6);
  CHECK(h.max_theta > 89.0 * deg);
  CHECK(h.min_theta < -89.0 * deg);
  CHECK(h.max_theta <= 90.0 * deg);
  CHECK(h.min_theta >= -90.0 * deg);
  // The output yaw turns through about 180° within a few steps at each pass: eq. A-15's
  // ψ̇ = (q sin φ + r cos φ)/cos θ is about 1/cos(89.4°) = 95 times the body rate there ...
  CHECK(h.max_psi_jump > 10.0 * Omega * dt);
  // ... while the attitude moves by no more than max|ω| dt per step (to the step's local
  // truncation error and round-off): no jump.
  CHECK(h.max_increment <= Omega * dt + local + 8.0 * test::eps);
  // The invariants hold as well as anywhere else.
  {
    const std::string name = test::integrator_name<TestType>();
    const char* group = "Pitch through 90 deg (quaternion attitude, no gimbal lock)";
    test::validation_figure(group, name + ": largest theta [deg]", h.max_theta / deg, 89.5, 0.5, "deg",
                            "passes the vertical: 89..90 deg");
    test::validation_figure(group, name + ": relative drift of |L|", h.drift.L_magnitude, 0.0, tolerance, "",
                            "conserved (exact)");
    test::validation_figure(group, name + ": relative drift of the energy", h.drift.energy, 0.0, 2.0 * tolerance,
                            "", "conserved (exact)");
  }
  CHECK(h.drift.L_magnitude <= tolerance);
  CHECK(h.drift.L_W <= tolerance);
  CHECK(h.drift.energy <= 2.0 * tolerance);
}

}  // namespace STORESEP_UNITY_ID
