// expected-error: an observer has .need_loads., .needs_load., .requires_loads. or a similar name, which the engine never reads
// An observer that reads the loads of each sample but spells its trait `need_loads` (the trait
// is `needs_loads`): without the check, `sample.loads` stays null and the observer dereferences
// it (issue 9, item 10, for observers as for controllers). With -DSTORESEP_COMPILE_FAIL_CONTROL
// the trait is spelt right and the program compiles.
#include "storesep/simulator.hpp"

using namespace storesep;

struct axial_force_log {
#ifdef STORESEP_COMPILE_FAIL_CONTROL
  static constexpr bool needs_loads = true;
#else
  static constexpr bool need_loads = true;
#endif
  double last = 0.0;
  void operator()(const step_sample<double>& s) { last = s.loads->total.force_B.x(); }
};

int main() {
  simulator<default_policies<double>> sim({.store = mass_properties<double>(1.0, Eigen::Matrix3d::Identity())});
  run_options o;
  o.end_time = 0.01;
  axial_force_log log;
  return sim.run(rigid_body_state<double>{}, o, log).accepted_steps > 0 ? 0 : 1;
}
