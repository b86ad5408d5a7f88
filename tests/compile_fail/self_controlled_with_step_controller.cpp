// expected-error: policies::integrator controls its own step \(odeint controlled or dense output\): it takes no step controller
// An odeint controlled stepper decides its own steps; pairing it with fixed_step (the default
// controller) would silently discard odeint's step control, so the mandate refuses it.
// With -DSTORESEP_COMPILE_FAIL_CONTROL the policy set says `using step_controller = void;`
// and it compiles.
#include "storesep/integrators/odeint.hpp"
#include "storesep/simulator.hpp"

using namespace storesep;

struct my_policies : default_policies<double> {
  using integrator = integrators::odeint_controlled_dopri5<double>;
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  using step_controller = void;
#endif
};

int main() {
  simulator<my_policies> sim({.store = mass_properties<double>(1.0, Eigen::Matrix3d::Identity()),
                              .integrator = integrators::odeint_controlled_dopri5<double>(1e-8, 1e-8)});
  run_options o;
  o.end_time = 0.01;
  return sim.run(rigid_body_state<double>{}, o).accepted_steps > 0 ? 0 : 1;
}
