// expected-error: policies::step_controller is void, but policies::integrator does not control its own step
// `using step_controller = void;` is for self-controlled integrators only; a plain stepper
// (lie_rk4 here) would run without anyone choosing its step.
// With -DSTORESEP_COMPILE_FAIL_CONTROL the integrator is odeint's controlled Dormand-Prince,
// which controls its own step, and it compiles.
#include "storesep/integrators/odeint.hpp"
#include "storesep/simulator.hpp"

using namespace storesep;

struct my_policies : default_policies<double> {
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  using integrator = integrators::odeint_controlled_dopri5<double>;
#else
  using integrator = integrators::lie_rk4<double>;
#endif
  using step_controller = void;
};

int main() {
  simulator<my_policies> sim({.store = mass_properties<double>(1.0, Eigen::Matrix3d::Identity())});
  run_options o;
  o.end_time = 0.01;
  return sim.run(rigid_body_state<double>{}, o).accepted_steps > 0 ? 0 : 1;
}
