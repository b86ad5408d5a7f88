#pragma once
/// @file
/// The case runner's pipeline (the program is `examples/run_case.cpp`, `storesep_run`):
///
///  1. load the case (parse + build, `case_file/build.hpp`) and check where its output goes
///     (`output_directory.hpp`: `name` and `output.directory` may not leave the working
///     directory; `--out` may): any bad or missing field ends the program with the key path in
///     the message, exit code 2, and nothing is run or written;
///  2. pick the compiled runner of its integrator × controller from the registry;
///  3. create the staging directory `DIR.tmp-<pid>` beside the output directory DIR and open
///     the output files there: a location that cannot be written is reported with its path,
///     exit code 2, before any work;
///  4. say what it runs, with a plain statement when the aero model is "none";
///  5. run, streaming the recorded rows into `trajectory.csv` and `loads.csv` as it goes (the
///     history is not held in memory), with a throttled progress line on stderr for long runs,
///     within two budgets: `termination.max_steps` accepted steps and `output.max_bytes` bytes
///     of CSV; SIGINT or SIGTERM (`interrupt.hpp`) ends the run cleanly at the next step;
///  6. write `summary.json` and `case_resolved.json` (the case as read, in SI, data inline) and
///     publish the staging directory into DIR (`output_directory.hpp`: the previous run's files
///     are replaced, never mixed with the new ones; summary.json last);
///  7. print the events, the final state and where the files are.
///
/// A run that stops early still writes its files, complete up to its last step, marked: the CSV
/// files start with a `# PARTIAL:` line, the summary has `partial_output: true`, and
///  - a numerical failure (`integration_error`) or a table left (`table_range_error`): status
///    "failed" with the failure; exit code 1; so is a query of aero model "full_potential" whose
///    coupled loop diverged or did not converge with "unconverged": "error"
///    (`full_potential_aero_error`): reason "full-potential coupling diverged" / "... not converged";
///  - allocation failure (`std::bad_alloc`): status "failed: out of memory" with the time and
///    the last recorded state; exit code 1;
///  - the step budget: status "reached_step_limit"; the output budget: status
///    "output_budget_exhausted"; with `stop_reason`, the time and the last state in the
///    summary and on stderr; exit code 1;
///  - SIGINT or SIGTERM: status "interrupted"; exit code 130 (the shell's code for an
///    interrupt, for either signal).
/// A write that fails (disk full, file size limit) publishes nothing: the staging directory is
/// removed, DIR keeps the previous run's files, exit code 1.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "storesep/core/config.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/policy_registry.hpp"
#include "storesep/io/output/output_directory.hpp"
#include "storesep/io/output/summary_json.hpp"
#include "storesep/io/output/trajectory_csv.hpp"

namespace storesep::io::output {

struct run_request {
  std::filesystem::path case_file;
  std::optional<std::filesystem::path> out_dir;  ///< overrides the case's output.directory
  bool quiet = false;                            ///< no progress line
  bool plots = false;                            ///< plot even when the case does not ask for it
  std::string plot_command;  ///< run as `<command> <dir>` when the case asks for plots; empty: none
};

enum exit_code : int { ok = 0, run_failed = 1, bad_input = 2, internal_error = 3, interrupted = 130 };

/// The statement printed, and written to the summary, when a case has no aerodynamic loads.
STORESEP_DECL std::string no_aero_notice();

namespace detail {

/// Bytes kept free below output.max_bytes when deciding to go on: one more row of each CSV
/// file (13 and 31 numbers of at most 17 characters and a comma: < 800 B together) and the
/// `# PARTIAL:` line of each (< 300 B each), so the CSV files end within the budget.
inline constexpr std::uintmax_t output_allowance = 2048;

}  // namespace detail

/// Runs a case file end to end (see the file comment). Returns an `exit_code`.
STORESEP_DECL int run_case(const run_request& req, const case_file::policy_registry& registry, std::ostream& out,
                    std::ostream& err);

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/run_case.ipp"
#endif
