// expected-error: a time-step controller has .need_loads., .needs_load., .requires_loads. or a similar name, which the engine never reads
// A Q(t) controller that reads the loads at the end of each attempt but spells its trait
// `need_loads` (the trait is `needs_loads`): without the check, `loads_after` stays null and
// the run dereferences it (issue 9, item 10). With -DSTORESEP_COMPILE_FAIL_CONTROL the trait
// is spelt right and the program compiles.
#include "storesep/simulator.hpp"

using namespace storesep;

struct pressure_controller {
  using policy_kind = time_step_controller_tag;
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  static constexpr bool needs_loads = true;
#else
  static constexpr bool need_loads = true;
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
