#pragma once
/// @file
/// The SIXDOF split scheme of report 003 (appendix A.3).
///
/// The loads are evaluated once per step, at (t_n, x_n), and held over the step ("the values of
/// F, v and CG from the previous time step are used"):
///
///   v_{n+1} = v_n + Δt F_n / m                           (A-17, first-order update)
///   p_{n+1} = p_n + Δt (v_n + v_{n+1}) / 2               (A-18, trapezoidal)
///   (q, ω): classic RK4 on ω̇ = I⁻¹(N_n − ω × Iω), q̇ = ½ q ⊗ ω with the moment N_n frozen.
///
/// Design order 1 (the velocity update is explicit Euler in the loads); exact when the loads are
/// constant, as report 003 B.1 and B.2 state. Deviation from the report: the rotation is
/// integrated in exponential coordinates about q_n (`Chart` = `exponential_chart`) instead of
/// the Euler angles of eq. A-16, which are singular at 90° pitch; for rotation about a fixed
/// axis both charts make the RK4 stages exact, so B.2's exactness is kept.

#include "storesep/integrators/attitude_chart.hpp"
#include "storesep/integrators/butcher_tableau.hpp"
#include "storesep/integrators/concepts.hpp"

namespace storesep::integrators {

template <class Scalar, class Chart = exponential_chart>
class sixdof_split {
 public:
  using policy_kind = integrator_tag;
  static constexpr int order = 1;
  static constexpr bool has_error_estimate = false;

  void reset() {}

  template <class System>
  step_outcome<Scalar> step(System& sys, const rigid_body_state<Scalar>& x, const Scalar& t,
                            const Scalar& h) {
    using T = classic_rk4_tableau;
    using inc = typename Chart::template increment<Scalar>;
    const body_wrench<Scalar> loads_n = sys.loads(t, x);
    const state_rate<Scalar> r_n = sys.rate_with_loads(t, x, loads_n);

    step_outcome<Scalar> out;
    out.dt_taken = h;
    out.state = x;
    out.state.v_WB_W = x.v_WB_W + h * r_n.v_dot_W;
    out.state.p_WB_W = x.p_WB_W + h * Scalar(0.5) * (x.v_WB_W + out.state.v_WB_W);

    // Rotation: RK4 with the moment frozen at t_n (only ω × Iω varies over the stages).
    std::array<vec3<Scalar>, T::stages> wdot;
    std::array<inc, T::stages> K;
    for (int i = 0; i < T::stages; ++i) {
      rigid_body_state<Scalar> xi = x;
      inc d = inc::Zero();
      for (int j = 0; j < i; ++j) {
        if (T::a[i][j] == 0.0) continue;
        const Scalar ha = h * Scalar(T::a[i][j]);
        xi.w_WB_B += ha * wdot[j];
        d += ha * K[j];
      }
      const quaternion<Scalar> q_stage = Chart::stage(x.q_WB, d);
      xi.q_WB = q_stage;
      if constexpr (!Chart::stays_on_unit_sphere) xi.q_WB.normalize();
      const state_rate<Scalar> ri = (i == 0) ? r_n : sys.rate_with_loads(t + Scalar(T::c[i]) * h, xi, loads_n);
      wdot[i] = ri.w_dot_B;
      K[i] = Chart::rate(q_stage, d, ri.w_WB_B);
    }
    inc d = inc::Zero();
    for (int i = 0; i < T::stages; ++i) {
      out.state.w_WB_B += h * Scalar(T::b[i]) * wdot[i];
      d += h * Scalar(T::b[i]) * K[i];
    }
    out.state.q_WB = Chart::finish(x.q_WB, d);
    return out;
  }
};

}  // namespace storesep::integrators
