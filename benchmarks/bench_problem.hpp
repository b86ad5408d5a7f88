#pragma once
// The problem every storesep benchmark integrates: the generic store (report 003 Table 1)
// released with simple analytic loads, so that the cost measured is the library's (state
// handling, equations of motion, integrator, loop) and not an aero model's:
//
//   gravity                 m g_W, rotated into body axes (the composed system adds it)
//   constant body force     F_B = (−2000, 500, −15000) N (an ejector-like push, body axes)
//   restoring moment        M = −k e_B with the attitude error e_B = 2 q.vec (≈ θ n), k = 5000 N m
//   rate damping            M = −c ω_B, c = 500 N m s
//
// released tumbling at ω_B = (1, 0.5, −0.3) rad/s, 2 m/s downwards, 0.1 rad off level.
#include "storesep/storesep.hpp"

namespace storesep::bench {

constexpr double force_x_B = -2000.0, force_y_B = 500.0, force_z_B = -15000.0;  // [N]
constexpr double restoring_gain = 5000.0;  // k [N m / rad]
constexpr double damping_gain = 500.0;     // c [N m s / rad]
constexpr double step = 1e-4;              // Δt [s] (report 003)
constexpr double trajectory_time = 0.5;    // [s]

/// The analytic loads, as a storesep user load f(t, x).
struct analytic_loads_fn {
  body_wrench<double> operator()(double, const rigid_body_state<double>& x) const {
    body_wrench<double> w;
    w.force_B = Eigen::Vector3d(force_x_B, force_y_B, force_z_B);
    w.moment_B = -restoring_gain * (2.0 * x.q_WB.vec()) - damping_gain * x.w_WB_B;
    return w;
  }
};
using analytic_loads = loads::user_loads<double, analytic_loads_fn>;

/// The WL/AD generic store (report 003 Table 1): 2000 lbf; Ixx 20, Iyy = Izz 360 slug ft².
inline mass_properties<double> generic_store() {
  using namespace units;
  return mass_properties<double>::from_products(lbf(2000.0) / standard_gravity, slug_ft2(20),
                                                slug_ft2(360), slug_ft2(360), 0, 0, 0);
}

inline rigid_body_state<double> release_state() {
  rigid_body_state<double> x;
  x.v_WB_W = Eigen::Vector3d(0.0, 0.0, 2.0);
  x.q_WB = so3::exp(Eigen::Vector3d(0.05, -0.08, 0.03));
  x.w_WB_B = Eigen::Vector3d(1.0, 0.5, -0.3);
  return x;
}

/// Every load policy of a simulator except the analytic user loads is "none". A controller
/// `detail::no_step_controller` stands for none (a self-controlled integrator).
template <class Integrator, class Controller>
struct bench_policies : default_policies<double> {
  using integrator = Integrator;
  using step_controller =
      std::conditional_t<std::is_same_v<Controller, storesep::detail::no_step_controller>, void, Controller>;
  using user_loads = analytic_loads;
};

template <class Integrator, class Controller>
simulator<bench_policies<Integrator, Controller>> make_simulator(Integrator integ, Controller ctrl) {
  return simulator<bench_policies<Integrator, Controller>>(
      {.store = generic_store(),
       .flight = flight_condition<double>{},
       .step_controller = std::move(ctrl),
       .integrator = std::move(integ),
       .user_loads = analytic_loads(analytic_loads_fn{})});
}

}  // namespace storesep::bench
