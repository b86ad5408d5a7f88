#pragma once
/// @file
/// How a run ended. Expected stops are statuses; numerical failures are `integration_error`.

#include <cstddef>
#include <string>
#include <vector>

#include "storesep/core/state.hpp"

namespace storesep {

enum class run_status {
  reached_end_time,    ///< t reached run_options::end_time
  reached_distance,    ///< the CG reached run_options::max_distance_from_carriage
  stopped_by_monitor,  ///< a monitor (user predicate) said stop
  collision,           ///< a monitor reported that the store hit the aircraft
  reached_step_limit,  ///< run_options::max_steps accepted steps (e.g. to write a checkpoint)
};

inline const char* to_string(run_status s) {
  switch (s) {
    case run_status::reached_end_time: return "reached_end_time";
    case run_status::reached_distance: return "reached_distance";
    case run_status::stopped_by_monitor: return "stopped_by_monitor";
    case run_status::collision: return "collision";
    case run_status::reached_step_limit: return "reached_step_limit";
  }
  return "unknown";
}

/// A located event: which, and when.
struct event_record {
  std::string name;
  double t = 0;
};

template <class Scalar>
struct run_result {
  run_status status = run_status::reached_end_time;
  Scalar t = Scalar(0);                     ///< final time [s]
  rigid_body_state<Scalar> state{};         ///< final state
  std::size_t accepted_steps = 0;
  std::size_t rejected_steps = 0;
  std::size_t rhs_evaluations = 0;          ///< load evaluations by the integrator
  std::vector<event_record> events;         ///< in the order they happened
  /// Validity warnings of the policies for this run (the `validity_warnings` hook, e.g. a
  /// flight above the aircraft flowfield's critical Mach, or a run that does not start at the
  /// carriage pose): the results are outside a model's validity, or answer another problem.
  std::vector<std::string> warnings;
};

}  // namespace storesep
