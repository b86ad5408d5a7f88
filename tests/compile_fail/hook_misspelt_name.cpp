// expected-error: a policy has .on_step_accept., .on_accepted_step. or .step_accepted., which the engine never calls
// A user-loads policy whose commit hook is misspelt `on_step_accept` (the hook is
// `on_step_accepted`): it would silently never run (core/policy_hooks.hpp).
// With -DSTORESEP_COMPILE_FAIL_CONTROL the hook is spelt right and the program compiles.
#include "storesep/simulator.hpp"

using namespace storesep;

struct history_loads {
  using policy_kind = load_source_tag;
  body_wrench<double> wrench(const load_query<double>&) const { return {}; }
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  void on_step_accepted(const double&, const rigid_body_state<double>&) { ++steps; }
#else
  void on_step_accept(const double&, const rigid_body_state<double>&) { ++steps; }
#endif
  int steps = 0;
};

struct my_policies : default_policies<double> {
  using user_loads = history_loads;
};

int main() {
  simulator<my_policies> sim({.store = mass_properties<double>(1.0, Eigen::Matrix3d::Identity())});
  run_options o;
  o.end_time = 0.01;
  return sim.run(rigid_body_state<double>{}, o).accepted_steps > 0 ? 0 : 1;
}
