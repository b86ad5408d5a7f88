#pragma once
/// @file
/// Explicit Runge–Kutta methods for the rigid body, generic in the tableau and in the attitude
/// chart, and the named methods built from them:
///
/// | name                     | tableau                    | chart       | order | notes |
/// |--------------------------|----------------------------|-------------|-------|-------|
/// | `classic_rk4<S>`         | classic RK4                | flat        | 4     | reports 001, 003 |
/// | `three_quarter_rk2<S>`   | c₂ = 3/4, b = (1/3, 2/3)   | flat        | 2     | report 004 eq. 5 |
/// | `lie_rk4<S>`             | classic RK4                | exponential | 4     | RKMK4: no renormalisation |
/// | `dormand_prince54<S>`    | DP5(4)                     | flat        | 5     | embedded error estimate |
/// | `lie_dormand_prince54<S>`| DP5(4)                     | exponential | 5     | embedded error, on SO(3) |
///
/// One step: for each stage i, with increments accumulated from earlier stages,
///   p_i = p_n + h Σ a_ij ṗ_j,  v_i = v_n + h Σ a_ij v̇_j,  ω_i = ω_n + h Σ a_ij ω̇_j,
///   q_i = chart.stage(q_n, h Σ a_ij K_j),  rate_i = sys.rate(t_n + c_i h, x_i),
///   K_i = chart.rate(q_i, Δ_i, ω_i);
/// then x_{n+1} from the weights b and, for embedded pairs, the error from e = b − b̂.
/// Loads are evaluated at a unit-normalised copy of each stage attitude.

#include "storesep/integrators/attitude_chart.hpp"
#include "storesep/integrators/butcher_tableau.hpp"
#include "storesep/integrators/concepts.hpp"

namespace storesep::integrators {

template <class Scalar, class Tableau, class Chart>
class explicit_runge_kutta {
 public:
  using policy_kind = integrator_tag;
  using tableau = Tableau;
  using chart = Chart;
  static constexpr int order = Tableau::order;
  static constexpr bool has_error_estimate = Tableau::embedded;
  static constexpr int stages = Tableau::stages;

  void reset() {}

  template <class System>
  step_outcome<Scalar> step(System& sys, const rigid_body_state<Scalar>& x, const Scalar& t,
                            const Scalar& h) {
    using inc = typename Chart::template increment<Scalar>;
    std::array<state_rate<Scalar>, stages> k;
    std::array<inc, stages> K;
    for (int i = 0; i < stages; ++i) {
      rigid_body_state<Scalar> xi = x;
      inc d = inc::Zero();
      for (int j = 0; j < i; ++j) {
        const double aij = Tableau::a[i][j];
        if (aij == 0.0) continue;
        const Scalar ha = h * Scalar(aij);
        xi.p_WB_W += ha * k[j].p_dot_W;
        xi.v_WB_W += ha * k[j].v_dot_W;
        xi.w_WB_B += ha * k[j].w_dot_B;
        d += ha * K[j];
      }
      const quaternion<Scalar> q_stage = Chart::stage(x.q_WB, d);
      xi.q_WB = q_stage;
      if constexpr (!Chart::stays_on_unit_sphere) xi.q_WB.normalize();
      k[i] = sys.rate(t + Scalar(Tableau::c[i]) * h, xi);
      K[i] = Chart::rate(q_stage, d, k[i].w_WB_B);
    }

    step_outcome<Scalar> out;
    out.dt_taken = h;
    out.state = x;
    inc d = inc::Zero();
    for (int i = 0; i < stages; ++i) {
      const Scalar hb = h * Scalar(Tableau::b[i]);
      out.state.p_WB_W += hb * k[i].p_dot_W;
      out.state.v_WB_W += hb * k[i].v_dot_W;
      out.state.w_WB_B += hb * k[i].w_dot_B;
      d += hb * K[i];
    }
    out.state.q_WB = Chart::finish(x.q_WB, d);

    if constexpr (Tableau::embedded) {
      inc de = inc::Zero();
      for (int i = 0; i < stages; ++i) {
        const Scalar he = h * Scalar(Tableau::e[i]);
        out.error.position += he * k[i].p_dot_W;
        out.error.velocity += he * k[i].v_dot_W;
        out.error.angular_velocity += he * k[i].w_dot_B;
        de += he * K[i];
      }
      out.error.attitude = Chart::error_angle(x.q_WB, de);
    }
    return out;
  }
};

template <class Scalar>
using classic_rk4 = explicit_runge_kutta<Scalar, classic_rk4_tableau, flat_quaternion_chart>;
template <class Scalar>
using three_quarter_rk2 =
    explicit_runge_kutta<Scalar, three_quarter_rk2_tableau, flat_quaternion_chart>;
template <class Scalar>
using lie_rk4 = explicit_runge_kutta<Scalar, classic_rk4_tableau, exponential_chart>;
template <class Scalar>
using dormand_prince54 =
    explicit_runge_kutta<Scalar, dormand_prince54_tableau, flat_quaternion_chart>;
template <class Scalar>
using lie_dormand_prince54 =
    explicit_runge_kutta<Scalar, dormand_prince54_tableau, exponential_chart>;

}  // namespace storesep::integrators
