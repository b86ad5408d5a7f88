#pragma once
/// @file
/// An ejector modelled by its result: the store starts its free flight displaced from carriage
/// and moving, with no ejector force afterwards.
///
/// Report 002 ("Trajectory Studies"): the store "is released at time t = 0 one store radius
/// beneath its attached position on the pylon with an initial downward velocity of 10 fps".
/// Report 004: "8 ft/sec downward ejection velocity". The offset and the velocity are given in
/// Pylon axes (report 003 appendix G: x along the store axis at carriage, y right, z down), the
/// velocity relative to the aircraft; an optional initial body rate models an ejector that also
/// imparts a pitch rate.
///
///   p_WB_W(0) = p_carriage + R_W,P Δp_P
///   v_WB_W(0) = v_carriage + v_W(pylon point) + R_W,P v_P
///   ω_B(0)    = ω_carriage + ω_0
///
/// (`adjust_initial_state` hook). The wrench is zero at all times.

#include <cmath>
#include <string>

#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "storesep/ejectors/concepts.hpp"
#include "storesep/environment/aircraft_motion.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::ejectors {

template <class Scalar, class Motion = environment::steady_flight<Scalar>>
class initial_separation {
  static_assert(AircraftMotion<Motion, Scalar>,
                "initial_separation's Motion must model AircraftMotion (environment/aircraft_motion.hpp).");

 public:
  using policy_kind = ejector_tag;
  static constexpr bool reads_airflow = false;  ///< `load_query::airflow` is never read

  /// @param[in] offset_P            CG displacement from carriage at release, Pylon axes [m]
  /// @param[in] velocity_P          CG velocity relative to the pylon at release, Pylon axes [m/s]
  /// @param[in] angular_velocity_B  body rate added at release [rad/s]
  /// @throws invalid_input for a NaN or infinite component, naming it.
  initial_separation(const vec3<Scalar>& offset_P, const vec3<Scalar>& velocity_P,
                     const vec3<Scalar>& angular_velocity_B = vec3<Scalar>::Zero(),
                     Motion motion = {}, const std::string& field = "ejector")
      : offset_P_(offset_P), velocity_P_(velocity_P), angular_velocity_B_(angular_velocity_B),
        motion_(std::move(motion)) {
    check(offset_P_, field + ".offset_P", "m");
    check(velocity_P_, field + ".velocity_P", "m/s");
    check(angular_velocity_B_, field + ".angular_velocity_B", "rad/s");
  }

  /// Report 002: released one store radius below carriage [m] at 10 ft/s downward.
  static initial_separation report_002(const Scalar& store_radius) {
    return initial_separation(vec3<Scalar>(Scalar(0), Scalar(0), store_radius),
                              vec3<Scalar>(Scalar(0), Scalar(0), Scalar(units::feet(10.0))));
  }
  /// Report 004: 8 ft/s downward ejection velocity from carriage.
  static initial_separation report_004() {
    return initial_separation(vec3<Scalar>::Zero(),
                              vec3<Scalar>(Scalar(0), Scalar(0), Scalar(units::feet(8.0))));
  }

  void initialise(const run_context<Scalar>& ctx) {
    pylon_ = motion_.frame_at(ctx.start_time, pylon_at_carriage(ctx.carriage));
  }

  void adjust_initial_state(rigid_body_state<Scalar>& x) const {
    x.p_WB_W += pylon_.q_WF * offset_P_;
    x.v_WB_W += pylon_.velocity_of_fixed_point_W(x.p_WB_W) + pylon_.q_WF * velocity_P_;
    x.w_WB_B += angular_velocity_B_;
  }

  body_wrench<Scalar> wrench(const load_query<Scalar>&) const { return {}; }

  const vec3<Scalar>& offset_P() const { return offset_P_; }
  const vec3<Scalar>& velocity_P() const { return velocity_P_; }
  const vec3<Scalar>& angular_velocity_B() const { return angular_velocity_B_; }

 private:
  static void check(const vec3<Scalar>& v, const std::string& field, const char* unit) {
    for (int i = 0; i < 3; ++i)
      require(std::isfinite(value_of(v(i))), field + "[" + std::to_string(i) + "]", value_of(v(i)),
              std::string("a finite value [") + unit + "]");
  }

  vec3<Scalar> offset_P_, velocity_P_, angular_velocity_B_;
  Motion motion_;
  frame_pose<Scalar> pylon_{};
};

}  // namespace storesep::ejectors
