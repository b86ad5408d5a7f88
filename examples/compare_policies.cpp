// storesep_compare: a work-precision study of every integrator x time-step controller on one case.
//
// Usage: storesep_compare <case.json> [--out DIR] [--repeat N]
//
// Runs the case with every legal pair of the registry (native and Boost.Odeint), each over a
// sweep of its accuracy parameter (the step for fixed steps, the tolerance for error control,
// the rotation per step for the angular-rate limit, dt_max for the coefficient-rate laws), and
// measures for each run:
//  - the right-hand-side evaluations (`run_result::rhs_evaluations`);
//  - the wall time, the median of N repetitions (default 3);
//  - the error of the final state against a reference solution: lie_dormand_prince54 with
//    embedded-error control at relative and absolute tolerance 1e-12 (every quantity, SI); the
//    same at 1e-11 is run too and its difference from the reference printed, as the reference's
//    own accuracy. Events are located to 1e-14 s in every run (the case's event_tolerance is
//    overridden). The error is measured as in runner/final_state_error.hpp: position [m],
//    attitude angle [rad], velocity [m/s], body rates [rad/s], and combined
//    e = max(|dp|/L, angle, |dv| T/L, |dw| T), L the reference length, T the end time.
// Writes DIR/work_precision.csv (one row per run), DIR/work_precision_<group>.dat (gnuplot
// blocks, one per pair) and DIR/work_precision.png (error against evaluations, log-log, four
// panels: fixed step, error control, angular-rate limit, coefficient-rate laws). Default DIR:
// out/compare_<case name>.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "runner/final_state_error.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/registry.hpp"

#ifndef STORESEP_PLOTS_DIR
#define STORESEP_PLOTS_DIR ""
#endif

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
namespace fs = std::filesystem;

struct sweep_point {
  std::string parameter;  // its name
  double value;           // SI
  integrator_spec integrator;
  std::optional<controller_spec> controller;  // none for a self-controlled integrator
};

/// The base case's settings of controller K when it has them, else K's defaults.
template <class K>
K settings_from(const case_setup& base) {
  if (base.step_controller)
    if (const K* k = std::get_if<K>(&*base.step_controller)) return *k;
  return K{};
}

/// The accuracy sweep of one pair (see the file comment).
std::vector<sweep_point> sweep(const registry_entry& e, const case_setup& base) {
  using namespace stepping;
  std::vector<sweep_point> pts;
  auto add = [&](const std::string& name, double v, auto&& set) {
    sweep_point p{name, v, base.integrator, std::nullopt};
    p.integrator.name = std::string(e.integrator);
    p.integrator.self_control.reset();
    set(p);
    pts.push_back(p);
  };
  const std::string_view c = e.controller;
  if (c.empty()) {  // a self-controlled integrator: its own tolerances
    for (double tol : {1e-4, 1e-6, 1e-8, 1e-10})
      add("tolerance", tol, [&](sweep_point& p) { p.integrator.self_control = self_control_settings{{tol, tol}, 1e-4}; });
  } else if (c == "fixed") {
    for (double dt : {4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4, 6.25e-5})
      add("dt", dt, [&](sweep_point& p) { p.controller = fixed_step_settings{dt}; });
  } else if (c == "error_controlled") {
    for (double tol : {1e-4, 1e-6, 1e-8, 1e-10})
      add("tolerance", tol, [&](sweep_point& p) {
        auto k = settings_from<error_controlled_settings>(base);
        k.tolerance = {tol, tol, tol, tol, tol};
        k.initial_dt = 1e-4;
        p.controller = k;
      });
  } else if (c == "angular_rate_limit") {
    for (double ratio : {0.05, 0.02, 0.01, 0.005, 0.002})
      add("ratio", ratio, [&](sweep_point& p) { p.controller = angular_rate_limit_settings{ratio, 4e-3}; });
  } else {
    auto coefficient_rate = [&](auto k, double dt_max) {
      k.dt_max = dt_max;
      k.dt_min = dt_max / 100;
      k.initial_dt = dt_max / 100;
      return controller_spec(k);
    };
    for (double dt_max : {4e-3, 1e-3, 2.5e-4, 6.25e-5})
      add("dt_max", dt_max, [&](sweep_point& p) {
        if (c == "fuzzy_logic") p.controller = coefficient_rate(settings_from<fuzzy_controller_settings>(base), dt_max);
        if (c == "inverse_rate_law") p.controller = coefficient_rate(settings_from<inverse_rate_settings>(base), dt_max);
      });
  }
  return pts;
}

std::string group_of(std::string_view controller) {
  if (controller == "fixed") return "fixed";
  if (controller.empty() || controller == "error_controlled") return "error";
  if (controller == "angular_rate_limit") return "rate";
  return "coefficient";
}

/// The controller's name for tables ("self" for a self-controlled integrator).
std::string shown_name(std::string_view controller) { return controller.empty() ? "self" : std::string(controller); }

struct measured {
  bool ok = false;
  std::string status;
  run_result<double> result;
  double wall = 0;  // median [s]
};

measured measure(case_runner run, const case_setup& setup, int repeat) {
  measured m;
  std::vector<double> walls;
  case_observers none;
  for (int r = 0; r < repeat; ++r) {
    try {
      const auto t0 = std::chrono::steady_clock::now();
      m.result = run(setup, none);
      walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      m.ok = true;
      m.status = to_string(m.result.status);
    } catch (const std::exception& e) {
      m.ok = false;
      m.status = std::string("failed: ") + e.what();
      return m;
    }
  }
  std::sort(walls.begin(), walls.end());
  m.wall = walls[walls.size() / 2];
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::string case_path;
  std::optional<fs::path> out_dir;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (case_path.empty() && !a.empty() && a[0] != '-') case_path = a;
    else {
      std::cerr << "usage: storesep_compare <case.json> [--out DIR] [--repeat N]\n";
      return 2;
    }
  }
  if (case_path.empty()) {
    std::cerr << "usage: storesep_compare <case.json> [--out DIR] [--repeat N]\n";
    return 2;
  }
  std::optional<loaded_case> lc;
  try {
    lc = load_case_file(case_path);
  } catch (const invalid_input& e) {
    std::cerr << "storesep_compare: error in " << case_path << ": " << e.what() << "\n";
    return 2;
  }
  const fs::path dir = out_dir ? *out_dir : fs::path("out") / ("compare_" + lc->spec.name);
  const policy_registry& reg = io::case_file::case_registry();
  const double L = lc->spec.store.reference_length, T = lc->spec.termination.end_time;

  std::cout << "storesep_compare: case \"" << lc->spec.name << "\", end time " << T << " s, "
            << reg.entries().size() << " integrator x controller pairs, wall time = median of " << repeat << "\n";
  if (without_aero(lc->spec.aero))
    std::cout << "  note: aero model \"none\": no aerodynamic loads (ejector and gravity only)\n";

  // Events (piston cut-offs) are located to 1e-14 s in every run, not the default 1e-10 s: an
  // event time off by dt moves the state by about (F/m) dt, which would be the error floor.
  const double event_tolerance = 1e-14;
  // The reference, and a check of its own accuracy.
  auto reference_run = [&](double tol) {
    case_setup s = lc->setup;
    s.options.event_tolerance = event_tolerance;
    s.integrator.name = "lie_dormand_prince54";
    s.integrator.self_control.reset();
    stepping::error_controlled_settings k;
    k.tolerance = {tol, tol, tol, tol, tol};
    k.initial_dt = 1e-5;
    s.step_controller = k;
    case_observers none;
    return reg.find("lie_dormand_prince54", "error_controlled")(s, none);
  };
  run_result<double> ref, ref_check;
  try {
    ref = reference_run(1e-12);
    ref_check = reference_run(1e-11);
  } catch (const std::exception& e) {
    std::cerr << "storesep_compare: the reference run failed: " << e.what() << "\n";
    return 1;
  }
  const examples::final_state_error ref_err = examples::compare_states(ref_check.state, ref.state, L, T);
  std::cout << "  reference: lie_dormand_prince54 + error_controlled at tolerance 1e-12: " << ref.accepted_steps
            << " steps, " << ref.rhs_evaluations << " evaluations; |tol 1e-11 - tol 1e-12| combined error "
            << std::scientific << std::setprecision(2) << ref_err.combined << std::defaultfloat << "\n";
  for (const event_record& ev : ref.events)
    std::cout << "    event " << ev.name << " at t = " << std::setprecision(9) << ev.t << " s\n";

  fs::create_directories(dir);
  std::ofstream csv(dir / "work_precision.csv");
  csv << "# storesep_compare: case " << lc->spec.name << "; reference lie_dormand_prince54 + error_controlled "
         "tol 1e-12 (its tol-1e-11 difference: combined "
      << ref_err.combined << ")\n"
      << "# err_combined = max(|dp|/L, angle, |dv| T/L, |dw| T), L = " << L << " m, T = " << T
      << " s; wall = median of " << repeat << " runs; events located to " << event_tolerance << " s\n"
      << "integrator,controller,parameter,value,status,accepted_steps,rejected_steps,rhs_evaluations,wall_s,"
         "err_position_m,err_attitude_rad,err_velocity_mps,err_rate_radps,err_combined\n";
  csv.precision(6);
  std::map<std::string, std::ofstream> dat;
  for (const char* g : {"fixed", "error", "rate", "coefficient"})
    dat[g].open(dir / (std::string("work_precision_") + g + ".dat"));

  std::cout << "\n" << std::left << std::setw(30) << "integrator" << std::setw(21) << "controller" << std::setw(12)
            << "parameter" << std::right << std::setw(9) << "steps" << std::setw(10) << "RHS evals" << std::setw(11)
            << "wall [ms]" << std::setw(12) << "error" << "\n";
  std::size_t failures = 0;
  for (const registry_entry& e : reg.entries()) {
    const std::string pair = std::string(e.integrator) + " + " + shown_name(e.controller);
    std::ofstream& d = dat[group_of(e.controller)];
    d << "\"" << pair << "\"\n# rhs_evaluations err_combined wall_s\n";
    std::vector<std::array<double, 3>> points;  // sorted by evaluations before writing
    for (const sweep_point& p : sweep(e, lc->setup)) {
      case_setup s = lc->setup;
      s.integrator = p.integrator;
      s.step_controller = p.controller;
      s.options.event_tolerance = event_tolerance;
      measured m;
      try {
        validate_controller(s.step_controller);
        m = measure(e.run, s, repeat);
      } catch (const std::exception& ex) {
        m.status = std::string("failed: ") + ex.what();
      }
      examples::final_state_error err;
      if (m.ok) err = examples::compare_states(m.result.state, ref.state, L, T);
      std::string status = m.status;
      for (char& ch : status)
        if (ch == ',' || ch == '\n') ch = ';';
      csv << e.integrator << "," << shown_name(e.controller) << "," << p.parameter << "," << p.value << "," << status
          << "," << m.result.accepted_steps << "," << m.result.rejected_steps << "," << m.result.rhs_evaluations
          << "," << m.wall << "," << err.position << "," << err.attitude << "," << err.velocity << "," << err.rate
          << "," << err.combined << "\n";
      std::cout << std::left << std::setw(30) << e.integrator << std::setw(21) << shown_name(e.controller)
                << std::setw(12) << (p.parameter + "=" + [&] {
                     std::ostringstream os;
                     os << p.value;
                     return os.str();
                   }())
                << std::right;
      if (m.ok) {
        std::cout << std::setw(9) << m.result.accepted_steps << std::setw(10) << m.result.rhs_evaluations
                  << std::setw(11) << std::fixed << std::setprecision(2) << 1e3 * m.wall << std::setw(12)
                  << std::scientific << std::setprecision(2) << err.combined << std::defaultfloat << "\n";
        // A zero error cannot go on a log axis; it is below the reference's own accuracy anyway.
        points.push_back({static_cast<double>(m.result.rhs_evaluations), std::max(err.combined, 1e-16), m.wall});
      } else {
        ++failures;
        std::cout << "  " << m.status.substr(0, 100) << "\n";
      }
    }
    std::sort(points.begin(), points.end());
    for (const auto& pt : points) d << pt[0] << " " << pt[1] << " " << pt[2] << "\n";
    if (points.empty()) d << "NaN NaN NaN\n";
    d << "\n\n";
  }
  for (auto& [g, f] : dat) f.close();
  csv.close();
  std::cout << "\nwrote " << (dir / "work_precision.csv").string() << " (" << failures << " failed runs)\n";

  const std::string script = std::string(STORESEP_PLOTS_DIR) + "/work_precision.gp";
  const std::string cmd = "gnuplot -e \"dir='" + dir.string() + "'\" '" + script + "'";
  if (std::string(STORESEP_PLOTS_DIR).empty() || std::system(cmd.c_str()) != 0)
    std::cerr << "storesep_compare: plotting failed or gnuplot is missing (" << cmd << ")\n";
  else
    std::cout << "wrote " << (dir / "work_precision.png").string() << "\n";
  return 0;
}
