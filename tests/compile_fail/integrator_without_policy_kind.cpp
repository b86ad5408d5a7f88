// expected-error: policies::integrator is not declared as an integrator: add .using policy_kind = storesep::integrator_tag
// A policy set whose integrator has every member but the opt-in tag. The simulator's mandate
// names what to add (simulator/policies.hpp), instead of a failed overload deep in the loop.
// With -DSTORESEP_COMPILE_FAIL_CONTROL the tag is added and the program compiles.
#include "storesep/simulator.hpp"

using namespace storesep;

struct my_integrator {
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  using policy_kind = integrator_tag;
#endif
  static constexpr int order = 4;
  static constexpr bool has_error_estimate = false;
  template <class System>
  step_outcome<double> step(System& sys, const rigid_body_state<double>& x, const double& t,
                            const double& dt) {
    return rk4_.step(sys, x, t, dt);
  }
  void reset() {}
  integrators::classic_rk4<double> rk4_;
};

struct my_policies : default_policies<double> {
  using integrator = my_integrator;
};

int main() {
  simulator<my_policies> sim({.store = mass_properties<double>(1.0, Eigen::Matrix3d::Identity())});
  run_options o;
  o.end_time = 0.01;
  return sim.run(rigid_body_state<double>{}, o).accepted_steps > 0 ? 0 : 1;
}
