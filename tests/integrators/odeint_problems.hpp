#pragma once
// Problems shared by the odeint adapter tests: a smooth coupled rigid-body problem, a
// torque-free asymmetric body, references from very fine steps, and a state distance.
#include <algorithm>

#include "support/helpers.hpp"
#include "storesep/integrators/odeint.hpp"
#include "storesep/simulator.hpp"
#include "storesep/stepping/error_controlled.hpp"

namespace storesep::test {

/// An asymmetric body (principal moments near 3, 5, 7 kg m² with small products), 100 kg.
inline mass_properties<double> asymmetric_body() {
  return mass_properties<double>::from_products(100.0, 3.0, 5.0, 7.0, 0.2, 0.1, 0.3);
}

/// Smooth coupled loads: a body-fixed force (its W direction follows the attitude, so the
/// translation depends on the rotation) and a restoring moment −k sin(θ) n for the rotation
/// θ n away from the identity (M = −2k w q.vec, polynomial in q: smooth everywhere), on top of
/// the composed system's gravity.
struct coupled_loads {
  using policy_kind = load_source_tag;
  body_wrench<double> wrench(const load_query<double>& q) const {
    body_wrench<double> w;
    w.force_B = Eigen::Vector3d(200.0, -100.0, 300.0);                       // [N]
    w.moment_B = -2.0 * 20.0 * q.state.q_WB.w() * q.state.q_WB.vec();        // k = 20 N m
    return w;
  }
};

/// Torque-free asymmetric rotation (gravity acts on the translation only).
using torque_free_loads = loads::no_user_loads<double>;

/// The policy set of these tests: a given integrator, controller (void with a self-controlled
/// integrator), load and constraint.
template <class Integrator, class Controller, class UserLoads = coupled_loads,
          class Constraint = constraints::free_flight<double>>
struct odeint_test_policies : default_policies<double> {
  using integrator = Integrator;
  using step_controller = Controller;
  using user_loads = UserLoads;
  using constraint = Constraint;
};

/// A tumbling initial state: 3–4 rad/s about all three axes, off the identity attitude.
inline rigid_body_state<double> tumbling_state() {
  rigid_body_state<double> x;
  x.v_WB_W = Eigen::Vector3d(1.0, 0.0, 2.0);
  x.q_WB = so3::exp(Eigen::Vector3d(0.3, -0.2, 0.5));
  x.w_WB_B = Eigen::Vector3d(3.0, -1.0, 2.0);
  return x;
}

template <class Policies>
simulator<Policies> make_sim(typename Policies::integrator integ,
                             typename simulator<Policies>::step_controller_type ctrl = {},
                             typename Policies::user_loads user = {},
                             typename Policies::constraint constraint = {}) {
  return simulator<Policies>({.store = asymmetric_body(),
                              .flight = flight_condition<double>{},
                              .step_controller = std::move(ctrl),
                              .integrator = std::move(integ),
                              .constraint = std::move(constraint),
                              .user_loads = std::move(user)});
}

/// The state at `end_time` with an integrator and a controller (no observers).
template <class Integrator, class Controller, class UserLoads = coupled_loads>
run_result<double> run_to(double end_time, Integrator integ, Controller ctrl,
                          const rigid_body_state<double>& x0 = tumbling_state()) {
  using P = odeint_test_policies<Integrator, Controller, UserLoads>;
  auto sim = make_sim<P>(std::move(integ), std::move(ctrl));
  run_options o;
  o.end_time = end_time;
  return sim.run(x0, o);
}

/// The state at `end_time` with a self-controlled integrator (no step controller).
template <class Integrator, class UserLoads = coupled_loads>
run_result<double> run_self_controlled(double end_time, Integrator integ,
                                       const rigid_body_state<double>& x0 = tumbling_state()) {
  using P = odeint_test_policies<Integrator, void, UserLoads>;
  auto sim = make_sim<P>(std::move(integ));
  run_options o;
  o.end_time = end_time;
  return sim.run(x0, o);
}

/// Reference: our Dormand–Prince 5(4) at a very fine fixed step, h ≤ 1e-4 s. Its truncation
/// error scales as h^5: from the 5th-order errors of the convergence test (1.6e-12 at h =
/// 6.25e-3) it is ~1e-21 at 1e-4, so round-off (≲ 1e-13 over 5000 steps) dominates.
template <class UserLoads = coupled_loads>
rigid_body_state<double> reference_at(double end_time,
                                      const rigid_body_state<double>& x0 = tumbling_state()) {
  const double dt = std::min(1e-4, end_time / 4.0);
  return run_to<integrators::dormand_prince54<double>, stepping::fixed_step<double>, UserLoads>(
             end_time, {}, stepping::fixed_step<double>(dt), x0)
      .state;
}

/// Largest difference between two states: position [m], velocity [m/s], attitude angle [rad],
/// body rate [rad/s] (all of order 1 in these problems).
inline double distance(const rigid_body_state<double>& a, const rigid_body_state<double>& b) {
  double d = (a.p_WB_W - b.p_WB_W).cwiseAbs().maxCoeff();
  d = std::max(d, (a.v_WB_W - b.v_WB_W).cwiseAbs().maxCoeff());
  d = std::max(d, so3::rminus(a.q_WB, b.q_WB).norm());
  d = std::max(d, (a.w_WB_B - b.w_WB_B).cwiseAbs().maxCoeff());
  return d;
}

}  // namespace storesep::test
