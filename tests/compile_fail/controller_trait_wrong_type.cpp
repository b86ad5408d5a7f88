// expected-error: a time-step controller's .needs_loads. must be .static constexpr bool needs_loads
// A controller whose `needs_loads` is a non-static data member: the engine reads the trait at
// compile time, so it must be a `static constexpr bool`. With -DSTORESEP_COMPILE_FAIL_CONTROL
// it is one and the program compiles.
#include "storesep/simulator.hpp"

using namespace storesep;

struct pressure_controller {
  using policy_kind = time_step_controller_tag;
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  static constexpr bool needs_loads = true;
#else
  bool needs_loads = true;
#endif
  double initial_step(const controller_start<double>&) const { return 1e-3; }
  step_decision<double> decide(const step_attempt<double>& a) const {
    return {true, a.loads_after->airflow.q_inf > 0 ? 1e-3 : 2e-3};
  }
};

struct my_policies : default_policies<double> {
  using step_controller = pressure_controller;
};

int main() {
  simulator<my_policies> sim({.store = mass_properties<double>(1.0, Eigen::Matrix3d::Identity())});
  run_options o;
  o.end_time = 0.01;
  return sim.run(rigid_body_state<double>{}, o).accepted_steps > 0 ? 0 : 1;
}
