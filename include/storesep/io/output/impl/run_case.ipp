#pragma once
// The definitions of output/run_case.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_output.cpp otherwise.

#include <algorithm>
#include "storesep/io/output/run_case.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <new>
#include <sstream>
#include <variant>
#include <vector>

#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/aero/tables/out_of_range.hpp"
#include "storesep/io/case_file/write.hpp"
#include "storesep/io/output/csv_comments.hpp"
#include "storesep/io/output/interrupt.hpp"
#include "storesep/io/output/loads_csv.hpp"
#include "storesep/io/output/progress_line.hpp"

namespace storesep::io::output {
STORESEP_DECL std::string no_aero_notice() {
  return "aero model \"none\": NO aerodynamic loads are applied. This run has ejector and gravity "
         "loads only (as report 003's validation cases); it is not a prediction of the real release. "
         "Aero model \"slender_body\" gives report 002's engineering loads (slender body in the aircraft flowfield).";
}

namespace detail {
STORESEP_DECL std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

STORESEP_DECL void describe_case(const case_file::loaded_case& lc, const output_units& u, std::ostream& out) {
  const case_file::case_spec& c = lc.spec;
  const case_file::case_setup& s = lc.setup;
  out << "storesep_run: case \"" << comment_safe(c.name) << "\" (" << lc.file.string() << ")\n";
  if (!c.description.empty()) out << "  " << comment_safe(c.description) << "\n";
  const mat3<double>& I = s.store.inertia_B();
  out << "  store:      mass " << fixed(s.store.mass(), 2) << " kg, CG " << fixed(c.store.cg_from_nose / u.length, 4)
      << " " << u.length_name << " aft of the nose, Ixx Iyy Izz " << fixed(I(0, 0), 2) << " " << fixed(I(1, 1), 2)
      << " " << fixed(I(2, 2), 2) << " kg m^2\n";
  out << "  flight:     M " << fixed(s.flight.mach(), 3) << ", V " << fixed(s.flight.airspeed / u.velocity, 1) << " "
      << u.velocity_name << ", rho " << s.flight.density << " kg/m^3, q " << fixed(s.flight.dynamic_pressure(), 0)
      << " Pa, aircraft alpha " << fixed(units::to_degrees(s.flight.angle_of_attack), 2) << " deg\n";
  out << "  ejector:    " << case_file::ejector_model_name(c.ejector);
  if (const auto* pistons = std::get_if<case_file::pistons_spec>(&c.ejector)) {  // each piston, output units
    out << " (" << pistons->pistons.size() << "):";
    for (const case_file::piston_spec& p : pistons->pistons) {
      out << " " << p.name << " at " << fixed(p.station / u.length, 3) << " " << u.length_name;
      if (p.constant_force) out << " " << fixed(p.force / u.force, 1) << " " << u.force_name;
      else out << " (force curve)";
      out << ", stroke " << fixed(p.stroke / u.length, 3) << " " << u.length_name << ";";
    }
  }
  out << "\n  aero:       ";
  case_file::describe_aero(out, c.aero);
  out << "\n";
  if (!s.aero_description.empty()) out << "              " << s.aero_description << "\n";
  if (s.critical_mach)
    out << "              estimated critical Mach of the configuration " << fixed(*s.critical_mach, 3) << "\n";
  if (case_file::without_aero(c.aero)) out << "  *** NOTE: " << no_aero_notice() << "\n";
  out << "  integrator: " << case_file::integrator_summary(c.integrator) << "; step controller: "
      << (c.step_controller ? case_file::controller_summary(*c.step_controller) : std::string("none (self-controlled integrator)"))
      << "; end time " << c.termination.end_time << " s";
  if (std::isfinite(c.termination.max_distance_from_carriage))
    out << " or " << fixed(c.termination.max_distance_from_carriage / u.length, 3) << " " << u.length_name
        << " from carriage";
  out << "\n" << std::flush;
}

STORESEP_DECL void print_state(const trajectory_row& r, const output_units& u, std::ostream& out) {
  out << "  x y z       = " << fixed(r[1], 5) << " " << fixed(r[2], 5) << " " << fixed(r[3], 5) << " " << u.length_name
      << "  (reporting axes: x aft, y starboard, z down)\n"
      << "  phi theta psi = " << fixed(r[4], 4) << " " << fixed(r[5], 4) << " " << fixed(r[6], 4) << " deg\n"
      << "  u v w       = " << fixed(r[7], 4) << " " << fixed(r[8], 4) << " " << fixed(r[9], 4) << " "
      << u.velocity_name << " (body axes)\n"
      << "  p q r       = " << fixed(r[10], 4) << " " << fixed(r[11], 4) << " " << fixed(r[12], 4) << " deg/s\n";
}

/// The state of a row on one line (stderr messages).
STORESEP_DECL std::string state_line(const trajectory_row& r, const output_units& u) {
  std::ostringstream os;
  os << "x y z = " << fixed(r[1], 5) << " " << fixed(r[2], 5) << " " << fixed(r[3], 5) << " " << u.length_name
     << ", phi theta psi = " << fixed(r[4], 4) << " " << fixed(r[5], 4) << " " << fixed(r[6], 4)
     << " deg, u v w = " << fixed(r[7], 4) << " " << fixed(r[8], 4) << " " << fixed(r[9], 4) << " "
     << u.velocity_name << ", p q r = " << fixed(r[10], 4) << " " << fixed(r[11], 4) << " " << fixed(r[12], 4)
     << " deg/s";
  return os.str();
}

/// The engine's text of a recorded state (as integration_error's last good state).
STORESEP_DECL std::string record_text(const trajectory_record& r) {
  std::ostringstream os;
  os.precision(10);
  os << "[p_W " << r.p_W(0) << " " << r.p_W(1) << " " << r.p_W(2) << "; v_W " << r.v_W(0) << " " << r.v_W(1) << " "
     << r.v_W(2) << "; q_WB " << r.q_WB(0) << " " << r.q_WB(1) << " " << r.q_WB(2) << " " << r.q_WB(3) << "; w_B "
     << r.w_B(0) << " " << r.w_B(1) << " " << r.w_B(2) << "]";
  return os.str();
}

STORESEP_DECL std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace detail
STORESEP_DECL int run_case(const run_request& req, const case_file::policy_registry& registry, std::ostream& out,
                    std::ostream& err) {
  namespace fs = std::filesystem;
  // 1. load, and check where the output goes: every check before anything is run or written
  std::optional<case_file::loaded_case> loaded;
  fs::path dir;
  try {
    loaded = case_file::load_case_file(req.case_file);
    dir = req.out_dir ? *req.out_dir : case_output_directory(loaded->spec.name, loaded->spec.output.directory);
  } catch (const invalid_input& e) {
    err << "storesep_run: error in " << req.case_file.string() << ": " << e.what() << "\n"
        << "  nothing was run and nothing was written.\n";
    return bad_input;
  }
  const case_file::case_spec& spec = loaded->spec;
  const output_units u(spec.output.units);
  const auto max_bytes = static_cast<std::uintmax_t>(spec.output.max_bytes);  // max_steps: in setup.options

  // 2. the compiled policies
  const case_file::case_runner runner = registry.find(spec);
  if (!runner) {
    err << "storesep_run: internal error: no compiled runner for integrator \"" << spec.integrator.name
        << "\" with step_controller \"" << case_file::controller_name_of(spec) << "\"\n";
    return internal_error;
  }

  // 3. the staging directory and the output files in it, before any work
  std::optional<interrupt_guard> interrupt;
  interrupt.emplace();  // from here on SIGINT/SIGTERM end the run cleanly (interrupt.hpp)
  std::optional<staged_output> stage;
  std::optional<trajectory_csv_writer> traj;
  std::optional<loads_csv_writer> loads;
  try {
    stage.emplace(dir);
    case_file::write_case_file(spec, stage->file("case_resolved.json"));
    traj.emplace(stage->file("trajectory.csv"), u, spec.name);
    loads.emplace(stage->file("loads.csv"), u, spec.name);
  } catch (const std::exception& e) {
    err << "storesep_run: cannot write the output to " << dir.string() << ": " << e.what() << "\n"
        << "  nothing was run and nothing was written.\n";
    return bad_input;
  }
  const std::uintmax_t header_bytes = traj->bytes() + loads->bytes();
  if (max_bytes < header_bytes + detail::output_allowance) {
    err << "storesep_run: error in " << req.case_file.string() << ": output.max_bytes: got " << max_bytes
        << ", expected at least " << header_bytes + detail::output_allowance
        << " bytes (the CSV headers and a row of each file)\n"
        << "  nothing was run and nothing was written.\n";
    return bad_input;
  }

  // 4. what it runs, and whether the model is valid there
  detail::describe_case(*loaded, u, out);
  for (const std::string& w : loaded->setup.warnings) err << "storesep_run: WARNING: " << comment_safe(w) << "\n";

  // 5. run, streaming the rows into the staging directory
  recorder<double> rec(spec.output.every_n_steps, spec.output.min_interval, 0);
  std::vector<double> event_times;  // for a failed run, which reports no events of its own
  rec.stream_to([&](const trajectory_record& r) {
    try {
      traj->row(r);
      loads->row(r);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      throw output_write_error(e.what());
    }
    if (r.at_event) event_times.push_back(r.t);
  });
  bool budget_reached = false;
  progress_line progress(spec.termination.end_time, err);
  case_file::case_observers obs{&rec, req.quiet ? nullptr : &progress, [&] {
                                  if (interrupt_requested() != 0) return true;
                                  if (traj->bytes() + loads->bytes() + detail::output_allowance > max_bytes)
                                    budget_reached = true;
                                  return budget_reached;
                                }};
  const auto last_t = [&] { return rec.last() ? rec.last()->t : 0.0; };
  std::optional<run_result<double>> result;
  std::optional<run_failure> failure;
  bool out_of_memory = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    result = runner(loaded->setup, obs);
  } catch (const integration_error& e) {
    failure = run_failure{to_string(e.reason()), e.time(), e.step(), e.what(), e.last_state()};
  } catch (const aero::table_range_error& e) {
    failure = run_failure{"table out of range", e.time().value_or(last_t()), 0.0, e.what(),
                          "see the last row of trajectory.csv"};
  } catch (const aero::full_potential::full_potential_aero_error& e) {
    // A query's coupled loop that diverged, or ran out of outer iterations with "unconverged":
    // "error" (full_potential_aero.hpp "Statuses"): a failure at that time, the rows so far kept.
    failure = run_failure{std::string("full-potential coupling ") +
                              (e.status() == aero::full_potential::field_panel_status::diverged ? "diverged"
                                                                                               : "not converged"),
                          e.time(), 0.0, e.what(), rec.last() ? detail::record_text(*rec.last()) : std::string("none recorded")};
  } catch (const output_write_error& e) {
    progress.finish();
    err << "storesep_run: cannot write the output to " << dir.string() << ": " << e.what() << "\n"
        << "  the run was stopped at t = " << detail::fixed(last_t(), 6) << " s and nothing was published: "
        << dir.string() << " holds what it held before (an earlier run's files, if any).\n";
    return run_failed;  // the staging directory goes with `stage`
  } catch (const std::bad_alloc&) {
    out_of_memory = true;
    failure = run_failure{"out of memory", last_t(), 0.0,
                          "out of memory (std::bad_alloc) at t = " + detail::fixed(last_t(), 6) + " s",
                          rec.last() ? detail::record_text(*rec.last()) : std::string("none recorded")};
  } catch (const invalid_input& e) {
    progress.finish();
    err << "storesep_run: error in " << req.case_file.string() << " (at the start of the run): " << e.what() << "\n"
        << "  nothing was written.\n";
    return bad_input;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish();

  // 6. the summary, and publish
  run_summary sum;
  sum.case_name = spec.name;
  sum.case_file = req.case_file.string();
  sum.description = spec.description;
  sum.aero_model = std::string(case_file::aero_model_name(spec.aero));
  if (case_file::without_aero(spec.aero)) sum.notice = no_aero_notice();
  sum.warnings = loaded->setup.warnings;
  sum.critical_mach = loaded->setup.critical_mach;
  sum.aero_description = loaded->setup.aero_description;
  sum.integrator = spec.integrator;
  sum.step_controller = spec.step_controller;
  sum.units = u;
  sum.wall_time = wall;
  if (rec.last()) sum.final_state = make_trajectory_row(*rec.last(), u);
  int code = ok;
  if (result) {
    sum.status = to_string(result->status);
    sum.t_final = result->t;
    sum.events = result->events;
    sum.accepted_steps = result->accepted_steps;
    sum.rejected_steps = result->rejected_steps;
    sum.rhs_evaluations = result->rhs_evaluations;
    // The model's own validity warnings (run_result::warnings), those the set-up did not give
    // already (the critical-Mach text is the same in both).
    for (const std::string& w : result->warnings)
      if (std::find(sum.warnings.begin(), sum.warnings.end(), w) == sum.warnings.end()) {
        sum.warnings.push_back(w);
        err << "storesep_run: WARNING: " << comment_safe(w) << "\n";
      }
    const int sig = interrupt_requested();
    if (result->status == run_status::stopped_by_monitor && sig != 0) {
      sum.status = "interrupted";
      sum.stop_reason = std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM");
      code = interrupted;
    } else if (result->status == run_status::stopped_by_monitor && budget_reached) {
      sum.status = "output_budget_exhausted";
      sum.stop_reason = "output.max_bytes = " + std::to_string(max_bytes) + " bytes of CSV output reached";
      code = run_failed;
    } else if (result->status == run_status::reached_step_limit) {
      sum.stop_reason = "termination.max_steps = " + std::to_string(loaded->setup.options.max_steps) +
                        " accepted steps reached";
      code = run_failed;
    }
  } else {
    sum.status = out_of_memory ? "failed: out of memory" : "failed";
    sum.failure = failure;
    sum.t_final = last_t();
    for (const double t : event_times) sum.events.push_back({"event (its name is not reported by a failed run)", t});
    code = run_failed;
  }
  sum.partial = code != ok;
  sum.files = {{"trajectory", "trajectory.csv"}, {"loads", "loads.csv"}, {"summary", "summary.json"},
               {"case", "case_resolved.json"}};
  std::string partial;
  if (failure)
    partial = "the run FAILED at t = " + detail::fixed(failure->t, 6) + " s (" + failure->reason +
              "); rows end at the last recorded step. See summary.json.";
  else if (code != ok)
    partial = "the run stopped early at t = " + detail::fixed(sum.t_final, 6) + " s (" + sum.status + ": " +
              sum.stop_reason + "); rows end there. See summary.json.";
  try {
    traj->close(partial);
    loads->close(partial);
    write_summary_json(stage->file("summary.json"), sum);
    stage->publish({"trajectory.csv", "loads.csv", "case_resolved.json", "summary.json"});
  } catch (const output_write_error& e) {
    err << "storesep_run: cannot publish the output in " << dir.string() << ": " << e.what() << "\n";
    return run_failed;
  } catch (const std::exception& e) {
    err << "storesep_run: cannot write the output to " << dir.string() << ": " << e.what() << "\n"
        << "  nothing was published: " << dir.string() << " holds what it held before (an earlier run's files, if any).\n";
    return run_failed;
  }
  interrupt.reset();  // the previous handlers again (plotting may be interrupted as usual)

  // 7. report
  if (failure) {
    err << "storesep_run: the run FAILED: " << failure->message << "\n";
    if (out_of_memory && sum.final_state)
      err << "  last recorded state: " << detail::state_line(*sum.final_state, u) << "\n";
  } else if (code != ok) {
    err << "storesep_run: the run stopped early (" << sum.status << ": " << sum.stop_reason << ") at t = "
        << detail::fixed(sum.t_final, 6) << " s";
    if (sum.final_state) err << "; last state: " << detail::state_line(*sum.final_state, u);
    err << "\n";
  }
  out << "events:" << (sum.events.empty() ? " none" : "") << "\n";
  for (const event_record& e : sum.events) out << "  t = " << detail::fixed(e.t, 6) << " s  " << e.name << "\n";
  if (sum.final_state) {
    out << (failure ? "last recorded state" : "final state") << " at t = " << detail::fixed(sum.t_final, 6) << " s ("
        << sum.status << ")";
    if (result)
      out << ", " << result->accepted_steps << " steps (" << result->rejected_steps << " rejected), "
          << result->rhs_evaluations << " RHS evaluations, " << detail::fixed(wall, 3) << " s wall";
    out << ":\n";
    detail::print_state(*sum.final_state, u, out);
  }
  if (case_file::without_aero(spec.aero)) out << "  (no aerodynamic loads: see the note above)\n";
  for (const std::string& w : sum.warnings) out << "  WARNING: " << comment_safe(w) << "\n";
  out << "wrote " << (dir / "trajectory.csv").string() << ", loads.csv, summary.json, case_resolved.json"
      << (code != ok ? " (PARTIAL: " + sum.status + ")" : std::string()) << "\n";

  if (spec.output.plots || req.plots) {
    if (req.plot_command.empty()) {
      out << "plots: run scripts/plot.sh " << detail::quoted(dir.string()) << "\n";
    } else {
      const std::string cmd = req.plot_command + " " + detail::quoted(dir.string());
      if (std::system(cmd.c_str()) != 0) err << "storesep_run: plotting failed: " << cmd << "\n";
    }
  }
  return code;
}

}  // namespace storesep::io::output
