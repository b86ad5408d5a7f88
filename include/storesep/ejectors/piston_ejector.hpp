#pragma once
/// @file
/// N ejector pistons with spatial shut-off (report 003 appendix E.1, subroutine EJSPAC).
///
/// Each piston i pushes with a force fixed in body axes, F_i,B = f_i e_i,B (e_i the unit line of
/// action, f_i constant or from a force curve), at a point r_i,B fixed in the store (relative to
/// the CG), so its moment about the CG is r_i × F_i (report 003 E.1: "the moments are calculated
/// directly in the CFD Body Axis System from the ejector forces and points of application").
/// The piston acts until its point of application has travelled its stroke length:
///
///   d_i,P(t) = [point's pylon coordinates now] − [its pylon coordinates at carriage]
///            = R_P,W(t) (p_WB_W + R_WB r_i,B − o_P,W(t)) − c_i,P
///   s_i      = n_i · d_i,P,   n_i = (0, 0, 1) (report 003 E.1: "only the z-component of the
///              piston stroke is checked in the Pylon Axis System") or e_i at carriage
///
/// with the pylon frame's pose (R_W,P, o_P) from the aircraft motion model (steady flight: fixed
/// in W at R_W,P = R_WB(carriage), o_P = CG at carriage). The cut-off of piston i is an event of
/// the engine with event function g_i = stroke_i − s_i (continuous in the state), located to
/// `run_options::event_tolerance` and never rounded to the next step; `on_event` switches that
/// piston off. `wrench()` depends on the on/off modes only (and, for a curve, continuously on
/// s_i or t), so the load is continuous inside every step.
///
/// Hooks used: `initialise` (carriage pose, pistons on), the event hooks, `serialize_state`
/// (modes and cut-off times) for restart files.

#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/core/error.hpp"
#include "storesep/ejectors/concepts.hpp"
#include "storesep/ejectors/piston.hpp"
#include "storesep/environment/aircraft_motion.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::ejectors {

template <class Scalar, class Motion = environment::steady_flight<Scalar>>
class piston_ejector {
  static_assert(AircraftMotion<Motion, Scalar>,
                "piston_ejector's Motion must model AircraftMotion (environment/aircraft_motion.hpp).");

 public:
  using policy_kind = ejector_tag;
  static constexpr bool reads_airflow = false;  ///< `load_query::airflow` is never read
  using piston_type = piston<Scalar>;

  /// @param[in] pistons  one or more pistons (see `piston.hpp`)
  /// @param[in] motion   the aircraft motion model (where the pylon is at time t)
  /// @param[in] field    key path for error messages
  /// @throws invalid_input naming the offending piston and field, e.g.
  ///         "ejector.pistons[1].stroke".
  explicit piston_ejector(std::vector<piston_type> pistons, Motion motion = {},
                          const std::string& field = "ejector")
      : pistons_(std::move(pistons)), motion_(std::move(motion)) {
    require(!pistons_.empty(), field + ".pistons", pistons_.size(), "at least one piston");
    for (std::size_t i = 0; i < pistons_.size(); ++i) validate(pistons_[i], field + ".pistons[" + std::to_string(i) + "]");
    const std::size_t n = pistons_.size();
    unit_direction_B_.resize(n);
    point_from_cg_B_.resize(n);
    carriage_point_P_.resize(n);
    stroke_axis_P_.resize(n);
    active_.assign(n, true);
    cut_off_time_.assign(n, std::numeric_limits<double>::quiet_NaN());
    event_names_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const piston_type& p = pistons_[i];
      unit_direction_B_[i] = p.direction_B / p.direction_B.norm();
      point_from_cg_B_[i] = p.point_B;  // until initialise() knows the CG
      event_names_[i] = p.name + " cut-off";
    }
    resolve(rigid_body_state<Scalar>{}, vec3<Scalar>::Zero());
  }

  // --- hooks -------------------------------------------------------------------------------

  /// Start of a run: every piston on; the pylon frame and the carriage points from the carriage
  /// state; points of application relative to the CG from the store's mass properties.
  void initialise(const run_context<Scalar>& ctx) {
    start_time_ = ctx.start_time;
    active_.assign(pistons_.size(), true);
    cut_off_time_.assign(pistons_.size(), std::numeric_limits<double>::quiet_NaN());
    resolve(ctx.carriage, ctx.store.cg_from_reference_B());
  }

  std::size_t event_count() const { return pistons_.size(); }
  std::string_view event_name(std::size_t i) const { return event_names_[i]; }
  /// g_i = stroke_i − s_i while piston i is on (report 003 E.1: "DZE1P is checked against
  /// ZEJCT"); +1 once it is off.
  Scalar event_function(std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) const {
    if (!active_[i]) return Scalar(1);
    return pistons_[i].stroke - stroke_travelled(i, t, x);
  }
  void on_event(std::size_t i, const Scalar& t, rigid_body_state<Scalar>&) {
    active_[i] = false;
    cut_off_time_[i] = value_of(t);
  }

  /// The mutable state: each piston's mode and cut-off time. (The pylon frame and the carriage
  /// points are configuration: `resume` re-creates them by `initialise` from the restored
  /// carriage state.)
  template <class Archive>
  void serialize_state(Archive& ar) {
    for (std::size_t i = 0; i < pistons_.size(); ++i) {
      bool on = active_[i];
      ar.value("ejector.piston.active", on);
      active_[i] = on;
      ar.value("ejector.piston.cut_off_time", cut_off_time_[i]);
    }
  }

  // --- the ejector concept -----------------------------------------------------------------

  /// Sum of the active pistons' forces and moments about the CG, body axes.
  body_wrench<Scalar> wrench(const load_query<Scalar>& q) const {
    body_wrench<Scalar> w;
    for (std::size_t i = 0; i < pistons_.size(); ++i) {
      if (!active_[i]) continue;
      const vec3<Scalar> F = force_magnitude(i, q.t, q.state) * unit_direction_B_[i];
      w += body_wrench<Scalar>::force_at(F, point_from_cg_B_[i]);
    }
    return w;
  }

  // --- inspection --------------------------------------------------------------------------

  std::size_t piston_count() const { return pistons_.size(); }
  const piston_type& piston_spec(std::size_t i) const { return pistons_[i]; }
  bool active(std::size_t i) const { return active_[i]; }
  bool any_active() const {
    for (bool a : active_)
      if (a) return true;
    return false;
  }
  /// Time [s] at which piston i was cut off; NaN while it is on.
  double cut_off_time(std::size_t i) const { return cut_off_time_[i]; }
  /// Point of application of piston i relative to the CG, body axes [m] (after `initialise`).
  const vec3<Scalar>& point_from_cg_B(std::size_t i) const { return point_from_cg_B_[i]; }
  /// Unit line of action of piston i, body axes.
  const vec3<Scalar>& direction_B(std::size_t i) const { return unit_direction_B_[i]; }
  /// The Pylon Axis System at release (after `initialise`).
  const frame_pose<Scalar>& pylon_at_release() const { return pylon_at_release_; }

  /// Stroke s_i [m] travelled by piston i's point of application at (t, x): its displacement
  /// from carriage in Pylon axes, along the piston's stroke measure (report 003 E.1).
  Scalar stroke_travelled(std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) const {
    return stroke_axis_P_[i].dot(displacement_P(i, t, x));
  }

  /// Displacement [m] of piston i's point of application from its carriage position, Pylon
  /// axes (report 003 E.1: DXE1P, DYE1P, DZE1P).
  vec3<Scalar> displacement_P(std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) const {
    const frame_pose<Scalar> pylon = motion_.frame_at(Scalar(t - start_time_), pylon_at_release_);
    const vec3<Scalar> point_W = x.p_WB_W + x.q_WB * point_from_cg_B_[i];
    return pylon.coordinates_in_F(point_W) - carriage_point_P_[i];
  }

  /// Force magnitude [N] of piston i at (t, x), whether or not it is on.
  Scalar force_magnitude(std::size_t i, const Scalar& t, const rigid_body_state<Scalar>& x) const {
    const piston_type& p = pistons_[i];
    if (p.law == force_law::constant) return p.force;
    if (p.curve.argument() == curve_argument::time) return p.curve(Scalar(t - start_time_));
    return p.curve(stroke_travelled(i, t, x));
  }

 private:
  static void validate(const piston_type& p, const std::string& at) {
    auto finite3 = [](const vec3<Scalar>& v) {
      return std::isfinite(value_of(v.x())) && std::isfinite(value_of(v.y())) &&
             std::isfinite(value_of(v.z()));
    };
    auto text3 = [](const vec3<Scalar>& v) {
      std::string t("[");  // appended piecewise: GCC 12's -Wrestrict misfires on "[" + string
      t.append(detail::to_text(value_of(v.x()))).append(", ");
      t.append(detail::to_text(value_of(v.y()))).append(", ");
      t.append(detail::to_text(value_of(v.z()))).append("]");
      return t;
    };
    require(!p.name.empty(), at + ".name", "''", "a non-empty name (used in event names)");
    require(finite3(p.point_B), at + ".point_B", text3(p.point_B), "a finite point [m]");
    require(finite3(p.direction_B) && value_of(p.direction_B.squaredNorm()) > 0.0,
            at + (p.law == force_law::constant ? ".force_B" : ".direction_B"), text3(p.direction_B),
            "a finite, non-zero vector (the piston's line of action)",
            "a zero force vector has no direction");
    // As `piston::canted`'s |cant| < 90 deg: a piston pushes the store down, away from the pylon.
    require(value_of(p.direction_B.z()) > 0.0, at + (p.law == force_law::constant ? ".force_B" : ".direction_B"),
            text3(p.direction_B), "a line of action with a positive body-z component",
            "a piston must push the store downwards, not pull it into the pylon");
    const double s = value_of(p.stroke);
    require(std::isfinite(s) && s > 0.0, at + ".stroke", s, "a stroke length > 0 m");
    if (p.law == force_law::constant) {
      const double f = value_of(p.force);
      require(std::isfinite(f) && f > 0.0, at + ".force", f, "a force > 0 N");
    } else {
      require(!p.curve.empty(), at + ".curve", "empty", "a force curve with at least 2 points");
      require(p.curve.peak() > 0.0, at + ".curve", "all forces 0", "a curve with some force > 0 N");
    }
  }

  void resolve(const rigid_body_state<Scalar>& carriage, const vec3<Scalar>& cg_from_reference_B) {
    pylon_at_release_ = pylon_at_carriage(carriage);
    for (std::size_t i = 0; i < pistons_.size(); ++i) {
      point_from_cg_B_[i] = pistons_[i].point_B - cg_from_reference_B;
      const vec3<Scalar> point_W = carriage.p_WB_W + carriage.q_WB * point_from_cg_B_[i];
      carriage_point_P_[i] = pylon_at_release_.coordinates_in_F(point_W);
      // At carriage the pylon axes are the body axes, so the line of action in pylon axes is e_B.
      stroke_axis_P_[i] = pistons_[i].measure == stroke_measure::pylon_z
                              ? vec3<Scalar>(Scalar(0), Scalar(0), Scalar(1))
                              : vec3<Scalar>(pylon_at_release_.q_WF.conjugate() *
                                             vec3<Scalar>(carriage.q_WB * unit_direction_B_[i]));
    }
  }

  std::vector<piston_type> pistons_;
  Motion motion_;
  std::vector<vec3<Scalar>> unit_direction_B_, point_from_cg_B_, carriage_point_P_, stroke_axis_P_;
  std::vector<bool> active_;
  std::vector<double> cut_off_time_;
  std::vector<std::string> event_names_;
  frame_pose<Scalar> pylon_at_release_{};
  Scalar start_time_ = Scalar(0);
};

}  // namespace storesep::ejectors
