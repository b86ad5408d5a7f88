// storesep_dt_study: the time-step study of report 000 (fixed dt = 0.1, 0.05, 0.025, 0.01 s:
// "the computed state trajectories tend to converge with decreasing dt") together with report
// 003's production step (1e-4 s), on one case with one integrator.
//
// Usage: storesep_dt_study <case.json> [--out DIR] [--integrator NAME]
//
// The integrator is the case's (or NAME); it must take fixed steps (not an odeint controlled or
// dense-output one). Every step is recorded. Writes to DIR (default out/dt_study_<case name>):
//   trajectory_dt_<dt>.csv  one trajectory per step (the runner's trajectory CSV format)
//   dt_study.csv            final-state differences of each run from the dt = 1e-4 s run, and
//                           the observed order between successive steps
//   dt_study.png            z and theta against t for all steps together (gnuplot)
// The piston cut-offs are located events, so even the 0.1 s runs end their ejector phase at the
// right time; the remaining differences come from integrating across the stroke and the motion
// after it with few, long steps.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "runner/final_state_error.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/output/trajectory_csv.hpp"

#ifndef STORESEP_PLOTS_DIR
#define STORESEP_PLOTS_DIR ""
#endif

int main(int argc, char** argv) {
  using namespace storesep;
  using namespace storesep::io::case_file;
  namespace fs = std::filesystem;
  std::string case_path, integrator;
  std::optional<fs::path> out_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--integrator" && i + 1 < argc) integrator = argv[++i];
    else if (case_path.empty() && !a.empty() && a[0] != '-') case_path = a;
    else {
      std::cerr << "usage: storesep_dt_study <case.json> [--out DIR] [--integrator NAME]\n";
      return 2;
    }
  }
  if (case_path.empty()) {
    std::cerr << "usage: storesep_dt_study <case.json> [--out DIR] [--integrator NAME]\n";
    return 2;
  }
  std::optional<loaded_case> lc;
  try {
    lc = load_case_file(case_path);
  } catch (const invalid_input& e) {
    std::cerr << "storesep_dt_study: error in " << case_path << ": " << e.what() << "\n";
    return 2;
  }
  if (integrator.empty()) integrator = lc->spec.integrator.name;
  const integrator_info* in = find_integrator(integrator);
  if (!in || in->self_controlled) {
    std::cerr << "storesep_dt_study: integrator \"" << integrator
              << "\" is unknown or controls its own step; use a fixed-step one (classic_rk4, lie_rk4, ...)\n";
    return 2;
  }
  const case_runner run = io::case_file::case_registry().find(integrator, "fixed");
  const fs::path dir = out_dir ? *out_dir : fs::path("out") / ("dt_study_" + lc->spec.name);
  fs::create_directories(dir);
  const double L = lc->spec.store.reference_length, T = lc->spec.termination.end_time;
  const io::output::output_units u(lc->spec.output.units);

  const std::vector<double> steps{0.1, 0.05, 0.025, 0.01, 1e-4};  // report 000; report 003
  std::vector<run_result<double>> results;
  std::vector<std::string> files;
  std::cout << "storesep_dt_study: case \"" << lc->spec.name << "\", integrator " << integrator << ", end time " << T
            << " s\n";
  if (without_aero(lc->spec.aero))
    std::cout << "  note: aero model \"none\": no aerodynamic loads (ejector and gravity only)\n";
  for (double dt : steps) {
    case_setup s = lc->setup;
    s.integrator = integrator_spec{integrator, std::nullopt};
    s.step_controller = stepping::fixed_step_settings{dt};
    recorder<double> rec(1, 0.0, static_cast<std::size_t>(T / dt) + 64);
    case_observers obs{&rec, nullptr};
    try {
      results.push_back(run(s, obs));
    } catch (const std::exception& e) {
      std::cerr << "storesep_dt_study: dt = " << dt << " s failed: " << e.what() << "\n";
      return 1;
    }
    std::ostringstream name;
    name << "trajectory_dt_" << dt << ".csv";
    files.push_back(name.str());
    io::output::write_trajectory_csv(dir / name.str(), rec.records(), u, lc->spec.name + " (dt study)");
  }

  const run_result<double>& fine = results.back();
  std::ofstream csv(dir / "dt_study.csv");
  csv << "# storesep_dt_study: case " << lc->spec.name << ", integrator " << integrator
      << "; differences of the final state (t = " << T << " s) from the dt = 1e-4 s run\n"
      << "# err_combined = max(|dp|/L, angle, |dv| T/L, |dw| T), L = " << L << " m; observed_order = "
         "log(e_prev/e)/log(dt_prev/dt)\n"
      << "dt_s,steps,rhs_evaluations,dz_" << u.length_name << ",dtheta_deg,err_position_m,err_attitude_rad,"
      << "err_velocity_mps,err_rate_radps,err_combined,observed_order,file\n";
  csv.precision(6);
  std::cout << "\n     dt [s]   steps  RHS evals   dz [" << u.length_name << "]  dtheta [deg]   combined   order\n";
  double prev_err = 0, prev_dt = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const run_result<double>& r = results[k];
    const examples::final_state_error e = examples::compare_states(r.state, fine.state, L, T);
    const double dz = (r.state.p_WB_W.z() - fine.state.p_WB_W.z()) / u.length;
    const double dtheta = units::to_degrees(euler_angles(r.state.q_WB).theta - euler_angles(fine.state.q_WB).theta);
    const bool last = k + 1 == steps.size();
    const double order = (k > 0 && e.combined > 0 && prev_err > 0 && !last)
                             ? std::log(prev_err / e.combined) / std::log(prev_dt / steps[k])
                             : std::nan("");
    csv << steps[k] << "," << r.accepted_steps << "," << r.rhs_evaluations << "," << dz << "," << dtheta << ","
        << e.position << "," << e.attitude << "," << e.velocity << "," << e.rate << "," << e.combined << ","
        << order << "," << files[k] << "\n";
    std::cout << std::setw(11) << steps[k] << std::setw(8) << r.accepted_steps << std::setw(11) << r.rhs_evaluations
              << std::setw(12) << std::scientific << std::setprecision(3) << dz << std::setw(14) << dtheta
              << std::setw(11) << std::setprecision(2) << e.combined << std::defaultfloat << std::setw(8)
              << std::setprecision(3) << order << "\n";
    prev_err = e.combined;
    prev_dt = steps[k];
  }
  csv.close();
  std::cout << "wrote " << (dir / "dt_study.csv").string() << " and " << files.size() << " trajectories\n";
  std::cout << "events of the dt = 1e-4 s run:";
  for (const event_record& ev : fine.events) std::cout << "  " << ev.name << " at " << ev.t << " s;";
  std::cout << "\n";

  const std::string script = std::string(STORESEP_PLOTS_DIR) + "/dt_study.gp";
  const std::string cmd = "gnuplot -e \"dir='" + dir.string() + "'; len='" + u.length_name + "'\" '" + script + "'";
  if (std::string(STORESEP_PLOTS_DIR).empty() || std::system(cmd.c_str()) != 0)
    std::cerr << "storesep_dt_study: plotting failed or gnuplot is missing (" << cmd << ")\n";
  else
    std::cout << "wrote " << (dir / "dt_study.png").string() << "\n";
  return 0;
}
