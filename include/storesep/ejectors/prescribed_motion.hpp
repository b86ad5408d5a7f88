#pragma once
/// @file
/// Prescribed motion (report 003 appendix E.2, subroutine EJPRSC): a table of the store's CG
/// position and attitude against time replaces the equations of motion; when the table ends the
/// store flies freely from the last prescribed state, velocities included.
///
/// Table rows (report 003 D.1, file PRSLOC): t [s] since release; x_F, y_F, z_F [m], the CG
/// position in the Flight Axis System (origin at the CG at carriage, x along the flight path,
/// y right, z down); ψ_F, θ_F, φ_F [rad], the 3-2-1 (yaw, pitch, roll) Euler angles of the body
/// axes in Flight axes (report 003 appendix G). For a non-manoeuvring aircraft the Flight axes
/// are the Inertial axes W (`frames::flight_from_inertial_steady`), so
///   p_WB_W = p_carriage + (x_F, y_F, z_F),   q_WB = Rz(ψ) Ry(θ) Rx(φ).
///
/// Between rows, positions and angles are interpolated linearly. Report E.2 required the table
/// step to equal the integration step (it read one row per step); here the rows may have any
/// increasing times and the integration step is free.
///
/// Velocities (the report: "derivatives of E are calculated with a one-sided difference using
/// the current and previous values", body rates from ω = T Ė, eq. 13/A-13, and translational
/// velocities by a one-sided difference of the positions). Two estimates, chosen at construction:
///  - `velocity_estimate::second_order` (default): the derivative at each row by the three-point
///    finite difference for unequal spacing (central at interior rows, one-sided three-point at
///    the first and last rows), interpolated linearly between rows. Exact for motions quadratic
///    in time (a free fall, a constant-rate pitch-up), continuous in time, and second-order
///    accurate at the last row, where the free flight takes over.
///  - `velocity_estimate::report_003_one_sided`: the report's backward difference, i.e. on
///    (t_k, t_{k+1}] the segment slope (f_{k+1} − f_k)/(t_{k+1} − t_k) (at t = 0, the first
///    segment's slope). First-order; consistent with the linear interpolation of positions.
/// Body rates from the Euler-angle rates by the kinematic relation (3-2-1 angles, body axes;
/// Stevens & Lewis, "Aircraft Control and Simulation", eq. 1.4-4, the body-axis form of report
/// 003 eq. A-13):
///   p = φ̇ − ψ̇ sin θ,   q = θ̇ cos φ + ψ̇ sin φ cos θ,   r = −θ̇ sin φ + ψ̇ cos φ cos θ.
///
/// Hooks: `adjust_initial_state` (the state at t = 0 is the first row), `prescribed_state`
/// (replaces integration while the table runs), the event "prescribed motion ends"
/// (g = t_last − t, located by the engine; beyond t_last, within the step that crosses it, the
/// last row is extrapolated linearly with its rates, so the state is continuous there), and
/// `serialize_state` for restart files. The wrench is zero.

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/core/euler_angles.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/ejectors/concepts.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::ejectors {

/// One row of a prescribed-motion table (report 003 D.1, PRSLOC), SI.
struct prescribed_pose {
  double t = 0;                                        ///< time since release [s]
  Eigen::Vector3d position_F = Eigen::Vector3d::Zero();  ///< CG in Flight axes from carriage [m]
  double psi = 0;    ///< yaw ψ_F [rad]
  double theta = 0;  ///< pitch θ_F [rad], |θ| < 90°
  double phi = 0;    ///< roll φ_F [rad]
};

enum class velocity_estimate {
  second_order,          ///< three-point differences at the rows, interpolated (default)
  report_003_one_sided,  ///< backward difference of the current and previous rows (report 003 E.2)
};

template <class Scalar>
class prescribed_motion {
 public:
  using policy_kind = ejector_tag;
  static constexpr bool reads_airflow = false;  ///< `load_query::airflow` is never read

  /// @param[in] table     at least two rows, the first at t = 0, strictly increasing times,
  ///                      finite values, |θ| < 90°, |ψ|, |φ| <= 360° and every angle changing by
  ///                      less than 90° from one row to the next (tables are unwrapped)
  /// @param[in] estimate  how velocities are obtained (see the file comment)
  /// @throws invalid_input naming the row and column, e.g. "ejector.table[3].t".
  explicit prescribed_motion(std::vector<prescribed_pose> table,
                             velocity_estimate estimate = velocity_estimate::second_order,
                             const std::string& field = "ejector")
      : table_(std::move(table)), estimate_(estimate) {
    validate(field);
    if (estimate_ == velocity_estimate::second_order) row_rates_ = three_point_rates();
  }

  // --- hooks -------------------------------------------------------------------------------

  void initialise(const run_context<Scalar>& ctx) {
    start_time_ = ctx.start_time;
    origin_W_ = ctx.carriage.p_WB_W;  // the Flight axes' origin: the CG at carriage
    active_ = true;
  }

  /// The run starts from the table's first row (report 003 E.2: the table includes t = 0).
  void adjust_initial_state(rigid_body_state<Scalar>& x) const { x = state_at(start_time_); }

  /// The table's state at time t while the table runs; nothing once it has ended.
  std::optional<rigid_body_state<Scalar>> prescribed_state(const Scalar& t,
                                                           const rigid_body_state<Scalar>&) const {
    if (!active_) return std::nullopt;
    return state_at(t);
  }

  std::size_t event_count() const { return 1; }
  std::string_view event_name(std::size_t) const { return "prescribed motion ends"; }
  Scalar event_function(std::size_t, const Scalar& t, const rigid_body_state<Scalar>&) const {
    if (!active_) return Scalar(1);
    return Scalar(start_time_ + Scalar(table_.back().t)) - t;
  }
  void on_event(std::size_t, const Scalar&, rigid_body_state<Scalar>&) { active_ = false; }

  /// The mutable state: whether the table still runs.
  template <class Archive>
  void serialize_state(Archive& ar) {
    ar.value("ejector.prescribed.active", active_);
  }

  body_wrench<Scalar> wrench(const load_query<Scalar>&) const { return {}; }

  // --- inspection --------------------------------------------------------------------------

  bool active() const { return active_; }
  const std::vector<prescribed_pose>& table() const { return table_; }
  velocity_estimate estimate() const { return estimate_; }
  /// Time [s] of the last row, relative to release.
  double end_time() const { return table_.back().t; }

  /// The prescribed state at time t (t ≥ the run's start; beyond the last row, the linear
  /// extrapolation with the last row's rates).
  rigid_body_state<Scalar> state_at(const Scalar& t_abs) const {
    using std::cos;
    using std::sin;
    const Scalar t = t_abs - start_time_;
    const double tv = value_of(t);
    const std::size_t n = table_.size();
    channels f, fdot;
    if (tv > table_.back().t) {
      const channels last = values(n - 1);
      fdot = estimate_ == velocity_estimate::second_order ? row_rates_[n - 1] : slope(n - 2);
      const Scalar dt = t - Scalar(table_.back().t);
      for (int c = 0; c < 6; ++c) f[c] = last[c] + dt * fdot[c];
    } else {
      // Segment k with t_k < t <= t_{k+1} (the first segment at t <= t_0).
      std::size_t k = 0;
      while (k + 2 < n && tv > table_[k + 1].t) ++k;
      const Scalar w = (t - Scalar(table_[k].t)) / Scalar(table_[k + 1].t - table_[k].t);
      const channels a = values(k), b = values(k + 1);
      for (int c = 0; c < 6; ++c) f[c] = a[c] + w * (b[c] - a[c]);
      if (estimate_ == velocity_estimate::second_order) {
        for (int c = 0; c < 6; ++c)
          fdot[c] = row_rates_[k][c] + w * (row_rates_[k + 1][c] - row_rates_[k][c]);
      } else {
        fdot = slope(k);
      }
    }
    rigid_body_state<Scalar> s;
    const mat3<Scalar> R_WF = frames::flight_from_inertial_steady<Scalar>().inverse().matrix();
    s.p_WB_W = origin_W_ + R_WF * vec3<Scalar>(f[0], f[1], f[2]);
    s.v_WB_W = R_WF * vec3<Scalar>(fdot[0], fdot[1], fdot[2]);
    const Scalar &psi = f[3], &theta = f[4], &phi = f[5];
    const Scalar &psi_dot = fdot[3], &theta_dot = fdot[4], &phi_dot = fdot[5];
    s.q_WB = quaternion<Scalar>(R_WF) * quaternion_from_euler(psi, theta, phi);
    s.q_WB.normalize();
    s.w_WB_B = vec3<Scalar>(phi_dot - psi_dot * sin(theta),
                            theta_dot * cos(phi) + psi_dot * sin(phi) * cos(theta),
                            -theta_dot * sin(phi) + psi_dot * cos(phi) * cos(theta));
    return s;
  }

 private:
  /// x, y, z, ψ, θ, φ of one row, or their rates.
  using channels = std::array<Scalar, 6>;
  using rates = std::array<double, 6>;

  channels values(std::size_t k) const {
    const prescribed_pose& r = table_[k];
    return {Scalar(r.position_F.x()), Scalar(r.position_F.y()), Scalar(r.position_F.z()),
            Scalar(r.psi), Scalar(r.theta), Scalar(r.phi)};
  }
  static rates raw(const prescribed_pose& r) {
    return {r.position_F.x(), r.position_F.y(), r.position_F.z(), r.psi, r.theta, r.phi};
  }
  /// Slope of segment k (rows k and k+1): the report's one-sided difference.
  channels slope(std::size_t k) const {
    const rates a = raw(table_[k]), b = raw(table_[k + 1]);
    const double h = table_[k + 1].t - table_[k].t;
    channels d;
    for (int c = 0; c < 6; ++c) d[c] = Scalar((b[c] - a[c]) / h);
    return d;
  }

  /// Three-point derivatives at every row (exact for quadratics; unequal spacing allowed).
  std::vector<channels> three_point_rates() const {
    const std::size_t n = table_.size();
    std::vector<channels> d(n);
    if (n == 2) {
      d[0] = d[1] = slope(0);
      return d;
    }
    for (std::size_t k = 0; k < n; ++k) {
      // Stencil rows i0 < i1 < i2 and the weights of f(i0), f(i1), f(i2) for f'(t_k).
      const std::size_t i0 = k == 0 ? 0 : (k == n - 1 ? n - 3 : k - 1);
      const double t0 = table_[i0].t, t1 = table_[i0 + 1].t, t2 = table_[i0 + 2].t;
      const double x = table_[k].t;
      // Derivative of the Lagrange basis polynomials through t0, t1, t2, at x.
      const double w0 = ((x - t1) + (x - t2)) / ((t0 - t1) * (t0 - t2));
      const double w1 = ((x - t0) + (x - t2)) / ((t1 - t0) * (t1 - t2));
      const double w2 = ((x - t0) + (x - t1)) / ((t2 - t0) * (t2 - t1));
      const rates a = raw(table_[i0]), b = raw(table_[i0 + 1]), c = raw(table_[i0 + 2]);
      for (int j = 0; j < 6; ++j) d[k][j] = Scalar(w0 * a[j] + w1 * b[j] + w2 * c[j]);
    }
    return d;
  }

  void validate(const std::string& field) const {
    constexpr double pi = std::numbers::pi;
    require(table_.size() >= 2, field + ".table", table_.size(), "at least 2 rows");
    require(table_.front().t == 0.0, field + ".table[0].t", table_.front().t,
            "0 s: the table starts at release (report 003 E.2)");
    for (std::size_t k = 0; k < table_.size(); ++k) {
      const prescribed_pose& r = table_[k];
      const std::string at = field + ".table[" + std::to_string(k) + "]";
      require(std::isfinite(r.t), at + ".t", r.t, "a finite time [s]");
      if (k > 0)
        require(r.t > table_[k - 1].t, at + ".t", r.t,
                "a time after the previous row's " + detail::to_text(table_[k - 1].t) + " s",
                "times must increase strictly");
      const char* axis[3] = {".x", ".y", ".z"};
      for (int i = 0; i < 3; ++i)
        require(std::isfinite(r.position_F(i)), at + axis[i], r.position_F(i), "a finite position [m]");
      require(std::isfinite(r.theta) && std::abs(r.theta) < 0.5 * pi, at + ".theta", r.theta,
              "|theta| < 90 deg (radians)", "3-2-1 angles are singular at +-90 deg pitch");
      require(std::isfinite(r.psi) && std::abs(r.psi) <= 2.0 * pi, at + ".psi", r.psi,
              "|psi| <= 360 deg (radians)");
      require(std::isfinite(r.phi) && std::abs(r.phi) <= 2.0 * pi, at + ".phi", r.phi,
              "|phi| <= 360 deg (radians)");
      if (k > 0) {
        const prescribed_pose& p = table_[k - 1];
        const double change[3] = {r.psi - p.psi, r.theta - p.theta, r.phi - p.phi};
        const char* name[3] = {".psi", ".theta", ".phi"};
        for (int i = 0; i < 3; ++i)
          require(std::abs(change[i]) < 0.5 * pi, at + name[i], change[i],
                  "a change from the previous row of less than 90 deg (radians)",
                  "unwrap the angles (no jumps of 360 deg) or refine the table");
      }
    }
  }

  std::vector<prescribed_pose> table_;
  velocity_estimate estimate_;
  std::vector<channels> row_rates_;
  vec3<Scalar> origin_W_ = vec3<Scalar>::Zero();
  Scalar start_time_ = Scalar(0);
  bool active_ = true;
};

}  // namespace storesep::ejectors
