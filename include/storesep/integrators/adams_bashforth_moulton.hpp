#pragma once
/// @file
/// Fourth-order Adams–Bashforth–Moulton predictor–corrector, started by RK4 (report 000:
/// "Runge–Kutta scheme at first time step and an Adams' multistep predictor–corrector technique
/// at succeeding steps").
///
/// PECE on the flat 13-vector with f = dx/dt (Hairer, Nørsett & Wanner, Solving ODE I, III.1):
///   predict  x* = x_n + h/24 (55 f_n − 59 f_{n−1} + 37 f_{n−2} − 9 f_{n−3})   (AB4)
///   evaluate f* = f(t_{n+1}, x*)
///   correct  x_{n+1} = x_n + h/24 (9 f* + 19 f_n − 5 f_{n−1} + f_{n−2})      (AM4)
///   evaluate f_{n+1} = f(t_{n+1}, x_{n+1})  (kept for the next step)
/// and the quaternion is renormalised after the corrector. Two derivative evaluations a step.
///
/// Restarts: the history needs four equally spaced points. Until it has them, and whenever the
/// step differs from the history's step, or after `reset()` (called by the engine at every event
/// and discontinuity), it takes classic RK4 steps. So a change of step or a piston cut-off costs
/// three RK4 steps and never mixes derivatives from both sides of a discontinuity.

#include <array>
#include <cmath>

#include "storesep/integrators/explicit_runge_kutta.hpp"

namespace storesep::integrators {

template <class Scalar>
class adams_bashforth_moulton4 {
 public:
  using policy_kind = integrator_tag;
  static constexpr int order = 4;
  static constexpr bool has_error_estimate = false;

  void reset() { count_ = 0; }

  /// Number of past derivatives held (0..4); 4 means the next step is a predictor–corrector one.
  int history_size() const { return count_; }

  template <class System>
  step_outcome<Scalar> step(System& sys, const rigid_body_state<Scalar>& x, const Scalar& t,
                            const Scalar& h) {
    const bool same_step =
        count_ > 0 && std::abs(value_of(h) - value_of(h_)) <= 1e-12 * std::abs(value_of(h_));
    if (!same_step) count_ = 0;

    const flat_state<Scalar> xn = to_flat(x);
    if (count_ == 0) {
      push(to_flat_rate(x.q_WB, sys.rate(t, x)));
      h_ = h;
    }
    // f_[0] is f_n (the derivative at the current state x).
    if (count_ < 4) {
      step_outcome<Scalar> out = starter_.step(sys, x, t, h);
      push(to_flat_rate(out.state.q_WB, sys.rate(t + h, out.state)));
      return out;
    }

    const Scalar c = h / Scalar(24);
    flat_state<Scalar> xp = xn + c * (Scalar(55) * f_[0] - Scalar(59) * f_[1] +
                                      Scalar(37) * f_[2] - Scalar(9) * f_[3]);
    rigid_body_state<Scalar> sp = normalised(xp);
    const flat_state<Scalar> fp = to_flat_rate(sp.q_WB, sys.rate(t + h, sp));
    flat_state<Scalar> xc =
        xn + c * (Scalar(9) * fp + Scalar(19) * f_[0] - Scalar(5) * f_[1] + f_[2]);
    step_outcome<Scalar> out;
    out.dt_taken = h;
    out.state = normalised(xc);
    push(to_flat_rate(out.state.q_WB, sys.rate(t + h, out.state)));
    return out;
  }

  template <class Archive>
  void serialize_state(Archive& ar) {
    ar.value("abm4.count", count_);
    ar.value("abm4.h", h_);
    for (int i = 0; i < 4; ++i) ar.vector("abm4.f", f_[i]);
  }

 private:
  static rigid_body_state<Scalar> normalised(const flat_state<Scalar>& v) {
    rigid_body_state<Scalar> s = from_flat(v);
    s.q_WB.normalize();
    return s;
  }
  void push(const flat_state<Scalar>& f) {
    for (int i = 3; i > 0; --i) f_[i] = f_[i - 1];
    f_[0] = f;
    if (count_ < 4) ++count_;
  }

  classic_rk4<Scalar> starter_{};
  // Zeroed: Eigen leaves matrices uninitialised, and the unused slots of a short history are
  // still copied and written to restart text.
  std::array<flat_state<Scalar>, 4> f_{flat_state<Scalar>::Zero(), flat_state<Scalar>::Zero(),
                                       flat_state<Scalar>::Zero(), flat_state<Scalar>::Zero()};
  int count_ = 0;
  Scalar h_ = Scalar(0);
};

}  // namespace storesep::integrators
