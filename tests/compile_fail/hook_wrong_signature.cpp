// expected-error: a policy has a member .on_step_accepted. that the engine cannot call
// An ejector whose on_step_accepted takes the state by non-const reference: the engine passes
// `const rigid_body_state<S>&`, so the hook would silently never run (core/policy_hooks.hpp).
// With -DSTORESEP_COMPILE_FAIL_CONTROL the hook has the engine's signature and the program compiles.
#include "storesep/simulator.hpp"

using namespace storesep;

struct counting_ejector {
  using policy_kind = ejector_tag;
  body_wrench<double> wrench(const load_query<double>&) const { return {}; }
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  void on_step_accepted(const double&, const rigid_body_state<double>&) { ++steps; }
#else
  void on_step_accepted(double, rigid_body_state<double>&) { ++steps; }
#endif
  int steps = 0;
};

struct my_policies : default_policies<double> {
  using ejector = counting_ejector;
};

int main() {
  simulator<my_policies> sim({.store = mass_properties<double>(1.0, Eigen::Matrix3d::Identity())});
  run_options o;
  o.end_time = 0.01;
  return sim.run(rigid_body_state<double>{}, o).accepted_steps > 0 ? 0 : 1;
}
