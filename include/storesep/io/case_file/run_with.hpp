#pragma once
/// @file
/// Running a built case with compiled policies: `run_case_with<I, C>` (C = void for a
/// self-controlled integrator), and `add_legal_pairs`, which fills a `policy_registry`
/// (`policy_registry.hpp`) from the lists of `integrator_list.hpp` and `controller_list.hpp`.
///
/// A case chooses its aero model and ejector at run time (held as `any_aero_model` /
/// `any_ejector`) and its constraint is always a `dof_hold` (nothing held when the case has no
/// constraint), so a simulator needs compiling only per integrator × controller pair.
/// `add_legal_pairs` compiles exactly the pairs the mandates allow, judged from the types' own
/// traits. The library's registry of every legal pair, `case_registry()` (`registry.hpp`),
/// spreads the instantiations over three translation units (src/registry_*.cpp) by slices of
/// the integrator list.

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "storesep/analysis/recorder.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/controller_list.hpp"
#include "storesep/io/case_file/policy_list.hpp"
#include "storesep/io/case_file/policy_registry.hpp"
#include "storesep/io/output/progress_line.hpp"
#include "storesep/simulator.hpp"

namespace storesep::io::case_file {

namespace detail {

/// Forwards samples to the recorder (loads included) when there is one, and ends the run when
/// the termination callback asks (recording that last step).
struct recording_observer {
  recorder<double>* r;
  const std::function<bool()>* stop;
  static constexpr bool needs_loads = true;
  bool stop_now() const { return stop != nullptr && *stop && (*stop)(); }
  bool wants(std::size_t step, double t) const { return (r != nullptr && r->wants(step, t)) || stop_now(); }
  monitor_verdict operator()(const step_sample<double>& s) {
    if (r) (*r)(s);
    return stop_now() ? monitor_verdict::stop : monitor_verdict::proceed;
  }
};

/// Updates the progress line when an update is due.
struct progress_observer {
  output::progress_line* p;
  bool wants(std::size_t, double) const { return p != nullptr && p->due(); }
  void operator()(const step_sample<double>& s) {
    if (p && p->due()) p->update(s.t, s.step);
  }
};

}  // namespace detail

/// The policy set of a case run with integrator I and controller C.
template <class Integrator, class Controller>
struct case_policies : default_policies<double> {
  using integrator = Integrator;
  using step_controller = Controller;
  using aero_model = any_aero_model<double>;
  using ejector = any_ejector<double>;
  using constraint = constraints::dof_hold<double>;
};

/// Runs the case with integrator I and controller C (void: I controls its own step).
/// @throws integration_error (numerical failure), aero::table_range_error (a table left its
///         range under out_of_range "error"), invalid_input (options the run rejects).
template <class Integrator, class Controller>
run_result<double> run_case_with(const case_setup& s, case_observers& obs) {
  using sim_type = simulator<case_policies<Integrator, Controller>>;
  sim_type sim(typename sim_type::setup{.store = s.store,
                                        .flight = s.flight,
                                        .aero = s.aero,
                                        .ejector = s.ejector,
                                        .step_controller = make_controller<Controller>(s.step_controller),
                                        .integrator = make_integrator<Integrator>(s.integrator),
                                        .constraint = s.constraint,
                                        .user_loads = {}});
  detail::recording_observer rec{obs.record, &obs.stop_requested};
  detail::progress_observer prog{obs.progress};
  return sim.run(s.carriage, s.options, rec, prog);
}

namespace detail {
/// Whether integrator I and controller C (void: none) go together: the simulator's mandates
/// (simulator/policies.hpp), from the types' own traits.
template <class I, class C>
constexpr bool legal_pair() {
  if constexpr (std::is_void_v<C>)
    return SelfControlled<I>;
  else
    return !SelfControlled<I> && (!storesep::detail::controller_requires_error_estimate<C>() ||
                                  storesep::detail::integrator_has_error_estimate<I>());
}

template <class IntegratorEntry, class... ControllerEntries>
void add_row(policy_registry& reg, IntegratorEntry, policy_list<ControllerEntries...>) {
  using I = typename IntegratorEntry::type;
  if constexpr (legal_pair<I, void>()) reg.add({IntegratorEntry::name, {}, &run_case_with<I, void>});
  (
      [&] {
        using C = typename ControllerEntries::type;
        if constexpr (legal_pair<I, C>()) reg.add({IntegratorEntry::name, ControllerEntries::name, &run_case_with<I, C>});
      }(),
      ...);
}
}  // namespace detail

/// Adds every legal pair of the listed integrators and controllers.
template <class... IntegratorEntries, class Controllers = controller_list>
void add_legal_pairs(policy_registry& reg, policy_list<IntegratorEntries...>, Controllers controllers = {}) {
  (detail::add_row(reg, IntegratorEntries{}, controllers), ...);
}

}  // namespace storesep::io::case_file
