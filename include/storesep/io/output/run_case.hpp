#pragma once
/// @file
/// The case runner's pipeline (the program is `examples/run_case.cpp`, `storesep_run`):
///
///  1. load the case (parse + build, `case_file/build.hpp`): any bad or missing field ends the
///     program with the key path in the message, exit code 2, and nothing is run or written;
///  2. pick the compiled runner of its integrator × controller from the registry;
///  3. say what it runs, with a plain statement when the aero model is "none";
///  4. run, recording the trajectory and loads in memory, with a throttled progress line on
///     stderr for long runs;
///  5. only then create the output directory and write `trajectory.csv`, `loads.csv`,
///     `summary.json` and `case_resolved.json` (the case as read, in SI, data inline);
///  6. print the events, the final state and where the files are.
/// A run that fails numerically (`integration_error`) or leaves a table (`table_range_error`)
/// still writes its files, marked: summary status "failed" with the failure, and CSV files up
/// to the last accepted step headed by a `# PARTIAL:` line (useful for diagnosis); exit code 1.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>

#include "storesep/aero/tables/out_of_range.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/run_with.hpp"
#include "storesep/io/case_file/write.hpp"
#include "storesep/io/output/loads_csv.hpp"
#include "storesep/io/output/progress_line.hpp"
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

enum exit_code : int { ok = 0, run_failed = 1, bad_input = 2, internal_error = 3 };

/// The statement printed, and written to the summary, when a case has no aerodynamic loads.
inline std::string no_aero_notice() {
  return "aero model \"none\": NO aerodynamic loads are applied. This run has ejector and gravity "
         "loads only (as report 003's validation cases); it is not a prediction of the real release. "
         "Aero model \"slender_body\" gives report 002's engineering loads (slender body in the aircraft flowfield).";
}

namespace detail {

inline std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

inline std::string controller_text(const case_file::controller_spec& c) {
  using case_file::controller_kind;
  std::ostringstream os;
  os << case_file::name_of(c.model);
  switch (c.model) {
    case controller_kind::fixed: os << " dt = " << c.dt << " s"; break;
    case controller_kind::error_controlled:
      os << " rtol = " << c.relative << ", atol = " << c.position << " m, " << c.velocity << " m/s, "
         << c.attitude << " rad, " << c.angular_velocity << " rad/s";
      break;
    case controller_kind::angular_rate_limit: os << " |w| dt <= " << c.ratio << " rad, dt <= " << c.dt_max << " s"; break;
    case controller_kind::fuzzy_logic:
    case controller_kind::inverse_rate_law: os << " dt in [" << c.dt_min << ", " << c.dt_max << "] s"; break;
    case controller_kind::odeint_step_control: os << " (odeint's own)"; break;
  }
  return os.str();
}

inline void describe_case(const case_file::loaded_case& lc, const output_units& u, std::ostream& out) {
  const case_file::case_spec& c = lc.spec;
  const case_file::case_setup& s = lc.setup;
  out << "storesep_run: case \"" << c.name << "\" (" << lc.file.string() << ")\n";
  if (!c.description.empty()) out << "  " << c.description << "\n";
  const mat3<double>& I = s.store.inertia_B();
  out << "  store:      mass " << fixed(s.store.mass(), 2) << " kg, CG " << fixed(c.store.cg_from_nose / u.length, 4)
      << " " << u.length_name << " aft of the nose, Ixx Iyy Izz " << fixed(I(0, 0), 2) << " " << fixed(I(1, 1), 2)
      << " " << fixed(I(2, 2), 2) << " kg m^2\n";
  out << "  flight:     M " << fixed(s.flight.mach(), 3) << ", V " << fixed(s.flight.airspeed / u.velocity, 1) << " "
      << u.velocity_name << ", rho " << s.flight.density << " kg/m^3, q " << fixed(s.flight.dynamic_pressure(), 0)
      << " Pa, aircraft alpha " << fixed(units::to_degrees(s.flight.angle_of_attack), 2) << " deg\n";
  out << "  ejector:    " << case_file::ejector_model_name(c.ejector.model);
  if (c.ejector.model == case_file::ejector_kind::pistons) {
    out << " (" << c.ejector.pistons.size() << "):";
    for (const case_file::piston_spec& p : c.ejector.pistons) {
      out << " " << p.name << " at " << fixed(p.station / u.length, 3) << " " << u.length_name;
      if (p.constant_force) out << " " << fixed(p.force / u.force, 1) << " " << u.force_name;
      else out << " (force curve)";
      out << ", stroke " << fixed(p.stroke / u.length, 3) << " " << u.length_name << ";";
    }
  }
  out << "\n  aero:       " << case_file::aero_model_name(c.aero.model) << (c.aero.damping ? " + rate damping" : "")
      << (c.aero.captive_trajectory ? " (captive-trajectory mode)" : "");
  if (c.aero.model == case_file::aero_kind::slender_body)
    out << ", CA " << c.aero.slender_body.axial_force_coefficient << " (the one aerodynamic input, report 002)";
  out << "\n";
  if (!s.aero_description.empty()) out << "              " << s.aero_description << "\n";
  if (s.critical_mach)
    out << "              estimated critical Mach of the configuration " << fixed(*s.critical_mach, 3) << "\n";
  if (c.aero.model == case_file::aero_kind::none) out << "  *** NOTE: " << no_aero_notice() << "\n";
  out << "  integrator: " << c.integrator.name << "; step controller: " << controller_text(c.step_controller)
      << "; end time " << c.termination.end_time << " s";
  if (std::isfinite(c.termination.max_distance_from_carriage))
    out << " or " << fixed(c.termination.max_distance_from_carriage / u.length, 3) << " " << u.length_name
        << " from carriage";
  out << "\n" << std::flush;
}

inline void print_state(const trajectory_row& r, const output_units& u, std::ostream& out) {
  out << "  x y z       = " << fixed(r[1], 5) << " " << fixed(r[2], 5) << " " << fixed(r[3], 5) << " " << u.length_name
      << "  (reporting axes: x aft, y starboard, z down)\n"
      << "  phi theta psi = " << fixed(r[4], 4) << " " << fixed(r[5], 4) << " " << fixed(r[6], 4) << " deg\n"
      << "  u v w       = " << fixed(r[7], 4) << " " << fixed(r[8], 4) << " " << fixed(r[9], 4) << " "
      << u.velocity_name << " (body axes)\n"
      << "  p q r       = " << fixed(r[10], 4) << " " << fixed(r[11], 4) << " " << fixed(r[12], 4) << " deg/s\n";
}

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace detail

/// Runs a case file end to end (see the file comment). Returns an `exit_code`.
inline int run_case(const run_request& req, const case_file::policy_registry& registry, std::ostream& out,
                    std::ostream& err) {
  namespace fs = std::filesystem;
  // 1. load: every check before anything is run or written
  std::optional<case_file::loaded_case> loaded;
  try {
    loaded = case_file::load_case_file(req.case_file);
  } catch (const invalid_input& e) {
    err << "storesep_run: error in " << req.case_file.string() << ": " << e.what() << "\n"
        << "  nothing was run and nothing was written.\n";
    return bad_input;
  }
  const case_file::case_spec& spec = loaded->spec;
  const output_units u(spec.output.units);
  const fs::path dir = req.out_dir ? *req.out_dir : fs::path(spec.output.directory);

  // 2. the compiled policies
  const case_file::case_runner runner = registry.find(spec.integrator.name, spec.step_controller.model);
  if (!runner) {
    err << "storesep_run: internal error: no compiled runner for integrator \"" << spec.integrator.name
        << "\" with step_controller \"" << case_file::name_of(spec.step_controller.model) << "\"\n";
    return internal_error;
  }

  // 3. what it runs, and whether the model is valid there
  detail::describe_case(*loaded, u, out);
  for (const std::string& w : loaded->setup.warnings) err << "storesep_run: WARNING: " << w << "\n";

  // 4. run, recording in memory
  const double dt_guess = spec.step_controller.model == case_file::controller_kind::fixed ? spec.step_controller.dt : 1e-4;
  const double estimate = spec.termination.end_time / dt_guess / static_cast<double>(spec.output.every_n_steps);
  recorder<double> rec(spec.output.every_n_steps, spec.output.min_interval,
                       static_cast<std::size_t>(std::min(1e6, estimate + 16.0)));
  progress_line progress(spec.termination.end_time, err);
  case_file::case_observers obs{&rec, req.quiet ? nullptr : &progress};
  std::optional<run_result<double>> result;
  std::optional<run_failure> failure;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    result = runner(loaded->setup, obs);
  } catch (const integration_error& e) {
    failure = run_failure{to_string(e.reason()), e.time(), e.step(), e.what(), e.last_state()};
  } catch (const aero::table_range_error& e) {
    failure = run_failure{"table out of range", e.time().value_or(rec.records().empty() ? 0.0 : rec.records().back().t),
                          0.0, e.what(), "see the last row of trajectory.csv"};
  } catch (const invalid_input& e) {
    progress.finish();
    err << "storesep_run: error in " << req.case_file.string() << " (at the start of the run): " << e.what() << "\n"
        << "  nothing was written.\n";
    return bad_input;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish();

  // 5. write
  run_summary sum;
  sum.case_name = spec.name;
  sum.case_file = req.case_file.string();
  sum.description = spec.description;
  sum.aero_model = case_file::aero_model_name(spec.aero.model);
  if (spec.aero.model == case_file::aero_kind::none) sum.notice = no_aero_notice();
  sum.warnings = loaded->setup.warnings;
  sum.critical_mach = loaded->setup.critical_mach;
  sum.aero_description = loaded->setup.aero_description;
  sum.integrator = spec.integrator.name;
  sum.step_controller = case_file::controller_json(spec.step_controller);
  sum.units = u;
  sum.wall_time = wall;
  if (!rec.records().empty()) sum.final_state = make_trajectory_row(rec.records().back(), u);
  std::string partial;
  if (result) {
    sum.status = to_string(result->status);
    sum.t_final = result->t;
    sum.events = result->events;
    sum.accepted_steps = result->accepted_steps;
    sum.rejected_steps = result->rejected_steps;
    sum.rhs_evaluations = result->rhs_evaluations;
  } else {
    sum.status = "failed";
    sum.failure = failure;
    sum.t_final = rec.records().empty() ? 0.0 : rec.records().back().t;
    for (const trajectory_record& r : rec.records())
      if (r.at_event) sum.events.push_back({"event (its name is not reported by a failed run)", r.t});
    partial = "the run FAILED at t = " + std::to_string(failure->t) + " s (" + failure->reason +
              "); rows end at the last recorded step. See summary.json.";
  }
  sum.files = {{"trajectory", "trajectory.csv"}, {"loads", "loads.csv"}, {"summary", "summary.json"},
               {"case", "case_resolved.json"}};
  try {
    fs::create_directories(dir);
    write_trajectory_csv(dir / "trajectory.csv", rec.records(), u, spec.name, partial);
    write_loads_csv(dir / "loads.csv", rec.records(), u, spec.name, partial);
    case_file::write_case_file(spec, dir / "case_resolved.json");
    write_summary_json(dir / "summary.json", sum);
  } catch (const std::exception& e) {
    err << "storesep_run: cannot write the output to " << dir.string() << ": " << e.what() << "\n";
    return internal_error;
  }

  // 6. report
  if (failure) {
    err << "storesep_run: the run FAILED: " << failure->message << "\n";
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
  if (spec.aero.model == case_file::aero_kind::none) out << "  (no aerodynamic loads: see the note above)\n";
  for (const std::string& w : sum.warnings) out << "  WARNING: " << w << "\n";
  out << "wrote " << (dir / "trajectory.csv").string() << ", loads.csv, summary.json, case_resolved.json"
      << (failure ? " (PARTIAL: the run failed)" : "") << "\n";

  if (spec.output.plots || req.plots) {
    if (req.plot_command.empty()) {
      out << "plots: run scripts/plot.sh " << dir.string() << "\n";
    } else {
      const std::string cmd = req.plot_command + " " + detail::quoted(dir.string());
      if (std::system(cmd.c_str()) != 0) err << "storesep_run: plotting failed: " << cmd << "\n";
    }
  }
  return failure ? run_failed : ok;
}

}  // namespace storesep::io::output
