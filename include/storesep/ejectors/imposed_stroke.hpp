#pragma once
/// @file
/// Imposed-velocity stroke (report 001 section 4): "during the stroke phase ... a vertical
/// velocity of 5 m/s was imposed on the store, with other degrees of freedom set to zero. This
/// phase ended when the stroke length was reached"; then the store moves freely.
///
/// During the stroke the store's CG moves along the pylon z axis (down) at the imposed speed V
/// relative to the pylon; its pylon x and y and its attitude stay at their carriage values, and
/// it does not rotate relative to the pylon. It is a kinematic constraint: the reaction that
/// imposes it is not modelled, and the loads acting meanwhile (gravity, aero) do not move the
/// store. Hooks:
///  - `adjust_initial_state`: v_WB_W(0) = v_W(pylon point) + R_W,P (0, 0, V); ω_B(0) = ω of the
///    pylon in body axes (zero in steady flight);
///  - `constrain_rate` (after the constraint, every derivative call): ṗ_W = that imposed
///    velocity, v̇_W = 0, the attitude moves with the pylon (ω_B = R_BW ω_W,pylon), ω̇_B = 0;
///  - event "stroke end": g = stroke − z_P(CG) (the CG's pylon-z displacement from carriage),
///    located by the engine; `on_event` releases the store (free motion from the located state,
///    its velocity included).
/// With steady flight every rate is constant, so any Runge–Kutta method moves the store at
/// exactly V and the stroke ends at t = stroke / V. For a manoeuvring aircraft the velocity
/// state is not advanced with the pylon's acceleration (the motion concept gives velocities
/// only): extend `frame_pose` with accelerations first.

#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "storesep/core/error.hpp"
#include "storesep/ejectors/concepts.hpp"
#include "storesep/environment/aircraft_motion.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::ejectors {

template <class Scalar, class Motion = environment::steady_flight<Scalar>>
class imposed_stroke {
  static_assert(AircraftMotion<Motion, Scalar>,
                "imposed_stroke's Motion must model AircraftMotion (environment/aircraft_motion.hpp).");

 public:
  using policy_kind = ejector_tag;
  static constexpr bool reads_airflow = false;  ///< `load_query::airflow` is never read

  /// @param[in] stroke    stroke length along pylon z [m], > 0 (report 001: 0.257 m full,
  ///                      0.129 m half stroke)
  /// @param[in] velocity  imposed speed along pylon z [m/s], > 0 (report 001: 5 m/s)
  /// @throws invalid_input naming `<field>.stroke` or `<field>.velocity`.
  explicit imposed_stroke(const Scalar& stroke, const Scalar& velocity = Scalar(5.0),
                          Motion motion = {}, const std::string& field = "ejector")
      : stroke_(stroke), velocity_(velocity), motion_(std::move(motion)) {
    const double s = value_of(stroke), v = value_of(velocity);
    require(std::isfinite(s) && s > 0.0, field + ".stroke", s, "a stroke length > 0 m");
    require(std::isfinite(v) && v > 0.0, field + ".velocity", v,
            "an imposed velocity > 0 m/s (downward, along pylon z)");
  }

  void initialise(const run_context<Scalar>& ctx) {
    start_time_ = ctx.start_time;
    pylon_at_release_ = pylon_at_carriage(ctx.carriage);
    carriage_P_ = pylon_at_release_.coordinates_in_F(ctx.carriage.p_WB_W);
    active_ = true;
    release_time_ = std::numeric_limits<double>::quiet_NaN();
  }

  void adjust_initial_state(rigid_body_state<Scalar>& x) const {
    const frame_pose<Scalar> pylon = pylon_now(start_time_);
    x.v_WB_W = imposed_velocity_W(pylon, x);
    x.w_WB_B = x.q_WB.conjugate() * pylon.w_WF_W;
  }

  void constrain_rate(const Scalar& t, const rigid_body_state<Scalar>& x, state_rate<Scalar>& r) const {
    if (!active_) return;
    const frame_pose<Scalar> pylon = pylon_now(t);
    r.p_dot_W = imposed_velocity_W(pylon, x);
    r.v_dot_W.setZero();
    r.w_WB_B = x.q_WB.conjugate() * pylon.w_WF_W;
    r.w_dot_B.setZero();
  }

  std::size_t event_count() const { return 1; }
  std::string_view event_name(std::size_t) const { return "stroke end"; }
  Scalar event_function(std::size_t, const Scalar& t, const rigid_body_state<Scalar>& x) const {
    if (!active_) return Scalar(1);
    return stroke_ - stroke_travelled(t, x);
  }
  void on_event(std::size_t, const Scalar& t, rigid_body_state<Scalar>&) {
    active_ = false;
    release_time_ = value_of(t);
  }

  /// The mutable state: the phase and the release time (the pylon frame is re-created by
  /// `initialise` from the restored carriage state).
  template <class Archive>
  void serialize_state(Archive& ar) {
    ar.value("ejector.stroke.active", active_);
    ar.value("ejector.stroke.release_time", release_time_);
  }

  /// No force: the stroke is imposed kinematically.
  body_wrench<Scalar> wrench(const load_query<Scalar>&) const { return {}; }

  bool active() const { return active_; }
  /// Time [s] at which the stroke ended; NaN while it goes on.
  double release_time() const { return release_time_; }
  const Scalar& stroke() const { return stroke_; }
  const Scalar& velocity() const { return velocity_; }
  /// Pylon-z displacement [m] of the CG from carriage.
  Scalar stroke_travelled(const Scalar& t, const rigid_body_state<Scalar>& x) const {
    return (pylon_now(t).coordinates_in_F(x.p_WB_W) - carriage_P_).z();
  }

 private:
  frame_pose<Scalar> pylon_now(const Scalar& t) const {
    return motion_.frame_at(Scalar(t - start_time_), pylon_at_release_);
  }
  vec3<Scalar> imposed_velocity_W(const frame_pose<Scalar>& pylon, const rigid_body_state<Scalar>& x) const {
    return pylon.velocity_of_fixed_point_W(x.p_WB_W) +
           pylon.q_WF * vec3<Scalar>(Scalar(0), Scalar(0), velocity_);
  }

  Scalar stroke_, velocity_;
  Motion motion_;
  frame_pose<Scalar> pylon_at_release_{};
  vec3<Scalar> carriage_P_ = vec3<Scalar>::Zero();
  Scalar start_time_ = Scalar(0);
  bool active_ = true;
  double release_time_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace storesep::ejectors
