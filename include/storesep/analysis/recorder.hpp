#pragma once
/// @file
/// Records the history of a run, like SIXDOF's LOCHST, COEFHST and VELHST files (report 003
/// appendix D): position, Euler angles, velocities, rates, loads and coefficients, ejector
/// forces, accelerations. Values are stored as `double` (the value part of dual numbers).
///
/// Decimation: a sample is recorded every `every_n_steps` accepted steps, and no closer than
/// `min_interval` seconds to the previous one; the initial state, every step that ends on an
/// event, and the last step are always recorded. Memory is reserved up front (`capacity`).
///
/// Streaming: with a sink (`stream_to`) each sample is handed to it and not kept, so a long
/// run's memory does not grow with its length; `last()` and `count()` still tell the last
/// sample and how many there were (the case runner writes its CSV rows this way).

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "storesep/core/euler_angles.hpp"
#include "storesep/analysis/observers.hpp"

namespace storesep {

/// One recorded sample (SI, radians).
struct trajectory_record {
  double t = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();   ///< CG position, W [m]
  Eigen::Vector3d euler = Eigen::Vector3d::Zero(); ///< (ψ, θ, φ) [rad], 3-2-1
  Eigen::Vector4d q_WB = Eigen::Vector4d(1, 0, 0, 0);  ///< (w, x, y, z)
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();   ///< CG velocity, W [m/s]
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();   ///< body rates (p, q, r) [rad/s]
  bool has_loads = false;
  Eigen::Matrix<double, 6, 1> coefficients = Eigen::Matrix<double, 6, 1>::Zero();  ///< CA CY CN Cl Cm Cn
  Eigen::Vector3d aero_force_B = Eigen::Vector3d::Zero(), aero_moment_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d ejector_force_B = Eigen::Vector3d::Zero(), ejector_moment_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d user_force_B = Eigen::Vector3d::Zero(), user_moment_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d total_force_B = Eigen::Vector3d::Zero(), total_moment_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();   ///< CG acceleration, W [m/s²]
  Eigen::Vector3d w_dot_B = Eigen::Vector3d::Zero();  ///< angular acceleration, B [rad/s²]
  double alpha = 0, beta = 0, mach = 0;            ///< store incidence, sideslip, Mach
  bool at_event = false;
};

template <class Scalar>
class recorder {
 public:
  static constexpr bool needs_loads = true;

  explicit recorder(std::size_t every_n_steps = 1, double min_interval = 0.0,
                    std::size_t capacity = 4096)
      : every_(every_n_steps == 0 ? 1 : every_n_steps), min_interval_(min_interval) {
    records_.reserve(capacity);
  }

  using sink_type = std::function<void(const trajectory_record&)>;

  /// From now on, samples go to `sink` instead of `records()`.
  void stream_to(sink_type sink) { sink_ = std::move(sink); }

  bool wants(std::size_t step, double t) const {
    if (step == 0 || !last_) return true;
    return step % every_ == 0 && t - last_->t >= min_interval_;
  }

  void operator()(const step_sample<Scalar>& s) {
    // The engine calls even unwanted samples when they are events or the last step.
    trajectory_record r;
    r.t = value_of(s.t);
    r.p_W = to_double(s.state.p_WB_W);
    const euler_321<Scalar> e = euler_angles(s.state.q_WB);
    r.euler = Eigen::Vector3d(value_of(e.psi), value_of(e.theta), value_of(e.phi));
    r.q_WB = Eigen::Vector4d(value_of(s.state.q_WB.w()), value_of(s.state.q_WB.x()),
                             value_of(s.state.q_WB.y()), value_of(s.state.q_WB.z()));
    r.v_W = to_double(s.state.v_WB_W);
    r.w_B = to_double(s.state.w_WB_B);
    r.at_event = s.at_event;
    if (s.loads) {
      const load_breakdown<Scalar>& b = *s.loads;
      r.has_loads = true;
      for (int i = 0; i < 6; ++i) r.coefficients(i) = value_of(b.coefficients.as_vector()(i));
      r.aero_force_B = to_double(b.aero.force_B);
      r.aero_moment_B = to_double(b.aero.moment_B);
      r.ejector_force_B = to_double(b.ejector.force_B);
      r.ejector_moment_B = to_double(b.ejector.moment_B);
      r.gravity_force_B = to_double(b.gravity.force_B);
      r.user_force_B = to_double(b.user.force_B);
      r.user_moment_B = to_double(b.user.moment_B);
      r.total_force_B = to_double(b.total.force_B);
      r.total_moment_B = to_double(b.total.moment_B);
      r.a_W = to_double(b.rate.v_dot_W);
      r.w_dot_B = to_double(b.rate.w_dot_B);
      r.alpha = value_of(b.airflow.alpha);
      r.beta = value_of(b.airflow.beta);
      r.mach = value_of(b.airflow.mach);
    }
    if (sink_) sink_(r);  // may throw (a failed write): the sample then does not count
    else records_.push_back(r);
    ++count_;
    last_ = std::move(r);
  }

  /// The samples kept (none when streaming).
  const std::vector<trajectory_record>& records() const { return records_; }
  /// The last sample recorded (kept or streamed), if any.
  const std::optional<trajectory_record>& last() const { return last_; }
  /// How many samples were recorded (kept or streamed).
  std::size_t count() const { return count_; }
  void clear() {
    records_.clear();
    last_.reset();
    count_ = 0;
  }

 private:
  static Eigen::Vector3d to_double(const vec3<Scalar>& v) {
    return Eigen::Vector3d(value_of(v.x()), value_of(v.y()), value_of(v.z()));
  }
  std::size_t every_;
  double min_interval_;
  std::vector<trajectory_record> records_;
  std::optional<trajectory_record> last_;
  std::size_t count_ = 0;
  sink_type sink_;
};

}  // namespace storesep
