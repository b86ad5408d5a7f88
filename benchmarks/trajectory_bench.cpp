// A whole 0.5 s trajectory of the benchmark problem (bench_problem.hpp) through the simulator,
// per integrator and per time-step controller, and Boost.Odeint's own integrate_const with
// runge_kutta4 on the same right-hand side as the baseline.
//
//   BM_Trajectory_<integrator>_<controller>   simulator::run from release to 0.5 s
//   BM_Trajectory_OdeintRK4_Baseline          odeint::integrate_const, Δt = 1e-4 s
//
// Fixed steps are Δt = 1e-4 s (report 003). angular_rate_limit caps the step at 1e-4 s too, so
// it differs from fixed_step only by its own cost; the error-controlled runs start at 1e-4 s
// with tolerances of 1e-8 and take the steps they need. Counters: rhs_evaluations and steps
// (accepted; rejected separately) of one run.
#include <benchmark/benchmark.h>

#include <functional>
#include <string>

#include "bench_problem.hpp"
#include "registration.hpp"
#include "storesep/integrators/odeint.hpp"

namespace {
using namespace storesep;
using namespace storesep::integrators;

template <class Integrator, class Controller>
void run_trajectory(benchmark::State& st, Integrator integrator, Controller controller) {
  auto sim = bench::make_simulator(std::move(integrator), std::move(controller));
  run_options options;
  options.end_time = bench::trajectory_time;
  run_result<double> r;
  for (auto _ : st) {
    r = sim.run(bench::release_state(), options);
    benchmark::DoNotOptimize(r.state);
  }
  if (r.status != run_status::reached_end_time) st.SkipWithError("the run did not reach 0.5 s");
  st.counters["rhs_evaluations"] = static_cast<double>(r.rhs_evaluations);
  st.counters["steps"] = static_cast<double>(r.accepted_steps);
  st.counters["rejected"] = static_cast<double>(r.rejected_steps);
}

template <class Integrator, class Controller>
void add(const std::string& integrator_name, const std::string& controller_name,
         Integrator integrator, Controller controller) {
  benchmark::RegisterBenchmark(
      ("BM_Trajectory_" + integrator_name + "_" + controller_name).c_str(),
      [=](benchmark::State& st) { run_trajectory(st, integrator, controller); })
      ->Unit(benchmark::kMicrosecond);
}

void BM_Trajectory_OdeintRK4_Baseline(benchmark::State& st) {
  auto sim = bench::make_simulator(classic_rk4<double>{}, stepping::fixed_step<double>(bench::step));
  auto sys = sim.make_system();
  const auto rhs = make_odeint_rhs<double>(sys);
  odeint_rk4_stepper<double> rk4;  // passed by reference: odeint would copy it otherwise
  std::size_t steps = 0;
  for (auto _ : st) {
    flat_state<double> x = to_flat(bench::release_state());
    steps = odeint::integrate_const(std::ref(rk4), rhs, x, 0.0, bench::trajectory_time,
                                    bench::step);
    benchmark::DoNotOptimize(x);
  }
  st.counters["rhs_evaluations"] =
      static_cast<double>(sys.evaluations()) / static_cast<double>(st.iterations());
  st.counters["steps"] = static_cast<double>(steps);
  st.counters["rejected"] = 0;
}
}  // namespace

void storesep::bench::register_trajectory_benchmarks() {
  using stepping::angular_rate_limit;
  using stepping::error_controlled;
  using stepping::error_tolerances;
  using stepping::fixed_step;
  const fixed_step<double> fixed(step);
  const error_controlled<double> embedded(error_tolerances::uniform(1e-8, 1e-8), step);
  const storesep::detail::no_step_controller by_odeint;  // self-controlled: odeint's own

  // every integrator at the fixed step
  add("classic_rk4", "fixed_step", classic_rk4<double>{}, fixed);
  add("three_quarter_rk2", "fixed_step", three_quarter_rk2<double>{}, fixed);
  add("lie_rk4", "fixed_step", lie_rk4<double>{}, fixed);
  add("dormand_prince54", "fixed_step", dormand_prince54<double>{}, fixed);
  add("lie_dormand_prince54", "fixed_step", lie_dormand_prince54<double>{}, fixed);
  add("sixdof_split", "fixed_step", sixdof_split<double>{}, fixed);
  add("adams_bashforth_moulton4", "fixed_step", adams_bashforth_moulton4<double>{}, fixed);
  add("odeint_rk4", "fixed_step", odeint_rk4<double>{}, fixed);
  add("odeint_cash_karp54", "fixed_step", odeint_cash_karp54<double>{}, fixed);
  add("odeint_dopri5", "fixed_step", odeint_dopri5<double>{}, fixed);
  // every controller
  add("classic_rk4", "angular_rate_limit", classic_rk4<double>{},
      angular_rate_limit<double>(0.05, step));
  add("dormand_prince54", "error_controlled", dormand_prince54<double>{}, embedded);
  add("lie_dormand_prince54", "error_controlled", lie_dormand_prince54<double>{}, embedded);
  add("odeint_dopri5", "error_controlled", odeint_dopri5<double>{}, embedded);
  add("odeint_cash_karp54", "error_controlled", odeint_cash_karp54<double>{}, embedded);
  add("odeint_controlled_dopri5", "self_controlled", odeint_controlled_dopri5<double>(1e-8, 1e-8, step),
      by_odeint);
  add("odeint_dense_dopri5", "self_controlled", odeint_dense_dopri5<double>(1e-8, 1e-8, step),
      by_odeint);
  // the baseline
  benchmark::RegisterBenchmark("BM_Trajectory_OdeintRK4_Baseline", BM_Trajectory_OdeintRK4_Baseline)
      ->Unit(benchmark::kMicrosecond);
}
