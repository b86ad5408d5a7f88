#pragma once
/// @file
/// The run summary (`summary.json`, schema `storesep-summary/1`): the case, how the run ended
/// (`status`: a `run_status` name; "interrupted" (SIGINT/SIGTERM), "output_budget_exhausted"
/// (output.max_bytes), "failed" or "failed: out of memory"), the policies, the located events (each with
/// `name` and `t` [s], e.g. "aft piston cut-off"), the final state in output units (the
/// trajectory CSV's columns), step and right-hand-side counts, wall time, the files written,
/// and for a failed run the failure (reason, time, step, message, last good state) with
/// `partial_output: true` (the CSV files then end at the last accepted step). A run that
/// stopped early without failing (interrupted, step or output budget) has `partial_output:
/// true` and `stop_reason` in plain words; `t_final` and `final_state` are where it stopped
/// (its last step is always recorded). `warnings` lists
/// validity warnings (a flight Mach number above the configuration's estimated critical Mach,
/// with `critical_mach_estimate`); empty when there are none.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/output/output_units.hpp"
#include "storesep/io/output/trajectory_csv.hpp"
#include "storesep/simulator/run_result.hpp"

namespace storesep::io::output {

struct run_failure {
  std::string reason;      ///< e.g. "step-size underflow", "table out of range"
  double t = 0;            ///< [s] start of the failing step (or time of the failing query)
  double dt = 0;           ///< [s] failing step (0 when unknown)
  std::string message;     ///< the exception's full message
  std::string last_state;  ///< the last good state, as the engine formats it
};

struct run_summary {
  std::string case_name, case_file, description;
  std::string status;  ///< run_status name, "interrupted", "output_budget_exhausted", "failed[: out of memory]"
  bool partial = false;     ///< the run ended before its termination criteria (also when it failed)
  std::string stop_reason;  ///< why a run that did not fail stopped early, in plain words
  std::string aero_model;
  std::string notice;  ///< a plain warning (aero "none"), empty otherwise
  std::vector<std::string> warnings;     ///< validity warnings (e.g. above the critical Mach)
  std::optional<double> critical_mach;   ///< the configuration's estimate (aircraft flowfields)
  std::string aero_description;          ///< how the aero model was built (slender body)
  case_file::integrator_spec integrator{};                     ///< written as in the case file
  std::optional<case_file::controller_spec> step_controller{};  ///< ditto; none when self-controlled
  output_units units{};
  double t_final = 0;
  std::optional<trajectory_row> final_state;
  std::vector<event_record> events;
  std::size_t accepted_steps = 0, rejected_steps = 0, rhs_evaluations = 0;
  double wall_time = 0;  ///< [s]
  std::optional<run_failure> failure;
  std::map<std::string, std::string> files;  ///< role → file name in the output directory
};

/// @throws std::runtime_error when the file cannot be written.
STORESEP_DECL void write_summary_json(const std::filesystem::path& file, const run_summary& s);

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/summary_json.ipp"
#endif
