// storesep_compare_aero: one release with several aero models (issue 4 §5's policy comparison).
//
// Usage: storesep_compare_aero [case.json] [--out DIR] [--no-direct] [--CA value] [--no-panel]
//                              [--panel-dt DT] [--panel-paneling coarse|default]
//
// Reads a case (default: examples/cases/generic_store_release.json) that has the store's
// geometry, and runs it with the case's integrator, step controller, ejector and flight
// condition, changing only the aero model:
//   none                   no aerodynamic loads (ejectors and gravity);
//   freestream             slender body (report 002) in the freestream alone (flowfield "uniform");
//   lattice_grid           slender body in the vortex-lattice flowfield through the precomputed grid
//                          (the case's grid settings, or the defaults);
//   lattice_direct         the same flowfield evaluated directly at every station (left out with
//                          --no-direct);
//   panel                  the 3-D panel method (aero model "panel", aero/panel/panel_aero.hpp):
//                          store and aircraft solved together at every pose, loads from the store's
//                          surface pressure, the same CA (left out with --no-panel). Each RHS
//                          evaluation is a combined solve, so this variant runs with a fixed step
//                          of --panel-dt (default 1e-3 s: the flagship's RK4 converges to 1e-5 deg
//                          in the final angles between 5e-4 and 1.25e-4 s, report 003's 1e-4 s
//                          costs ten times more) and the coarse paneling (body 24 x 12, surfaces 6
//                          chordwise, thin fins 3 x 2) unless --panel-paneling default.
//   panel_flow_grid        with --fp: slender body in the aircraft's 3-D panel flowfield through
//                          the grid (flowfield "grid", "source": "panel");
//   fp_grid                with --fp: slender body in the aircraft's coupled full-potential
//                          flowfield (report 000; "source": "full_potential", the case's
//                          "full_potential" settings when it has them, else the defaults) through
//                          the grid. A coupling that does not converge is reported as failed.
// --carriage-only: the carriage loads alone (no trajectories).
// Before the runs, every model's coefficients at the carriage state are printed side by side
// (carriage_loads.csv).
// The two lattice runs need the case's aircraft and carriage.cg_A. CA is the case's (aero model
// slender_body) or --CA. Writes to DIR (default out/compare_aero_<case name>):
//   aero_models.csv               one row per model: final x, y, z (reporting axes, output units),
//                                 phi, theta, psi [deg], steps, RHS evaluations, set-up and run
//                                 wall times [s], warnings
//   trajectory_<model>.csv        each model's trajectory (as storesep_run's trajectory.csv)
//   aero_models_trajectories.csv  all of them in one file (first column: the model)
//   aero_models.png               x, y, z, phi, theta, psi against t, one line per model
//   carriage_loads.csv            CA ... Cn of every model at the carriage state
// The set-up time is building the model (aircraft lattice, flowfield, grid); the wall time is
// the run alone.

#include <chrono>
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

#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/output/output_units.hpp"
#include "storesep/io/output/trajectory_csv.hpp"

#ifndef STORESEP_PLOTS_DIR
#define STORESEP_PLOTS_DIR ""
#endif
#ifndef STORESEP_CASES_DIR
#define STORESEP_CASES_DIR "examples/cases"
#endif

namespace {

using namespace storesep;
using namespace storesep::io::case_file;
namespace fs = std::filesystem;

struct variant {
  std::string name;
  case_spec spec;
};

struct outcome {
  std::string status;
  run_result<double> result;
  std::vector<trajectory_record> records;
  double setup_s = 0, wall_s = 0;
  std::vector<std::string> warnings;
  std::string description;
  std::optional<aero_coefficients<double>> carriage;  ///< at the carriage state
};

int usage() {
  std::cerr << "usage: storesep_compare_aero [case.json] [--out DIR] [--no-direct] [--CA value] [--no-panel] "
               "[--panel-dt DT] [--panel-paneling coarse|default] [--fp] [--carriage-only]\n";
  return 2;
}

std::string csv_safe(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '"') c = ';';
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path case_path = fs::path(STORESEP_CASES_DIR) / "generic_store_release.json";
  std::optional<fs::path> out_dir;
  std::optional<double> CA;
  bool direct = true, case_given = false, with_panel = true, panel_default_paneling = false, with_fp = false,
       carriage_only = false;
  double panel_dt = 1e-3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--no-direct") direct = false;
    else if (a == "--no-panel") with_panel = false;
    else if (a == "--fp") with_fp = true;
    else if (a == "--carriage-only") carriage_only = true;
    else if (a == "--panel-dt" && i + 1 < argc) panel_dt = std::atof(argv[++i]);
    else if (a == "--panel-paneling" && i + 1 < argc) {
      const std::string v = argv[++i];
      if (v != "coarse" && v != "default") return usage();
      panel_default_paneling = v == "default";
    }
    else if (a == "--CA" && i + 1 < argc) CA = std::atof(argv[++i]);
    else if (a == "--help" || a == "-h") return usage(), 0;
    else if (!a.empty() && a[0] == '-') return usage();
    else if (!case_given) case_path = a, case_given = true;
    else return usage();
  }
  case_spec base;
  try {
    base = parse_case_file(case_path);
    (void)build_case(base);  // the whole case is checked before anything runs
  } catch (const invalid_input& e) {
    std::cerr << "storesep_compare_aero: error in " << case_path.string() << ": " << e.what() << "\n";
    return 2;
  }
  if (!base.store.geometry) {
    std::cerr << "storesep_compare_aero: the case has no store.geometry: the slender-body model needs the store's "
                 "body and fins\n";
    return 2;
  }
  const slender_body_spec* given = std::get_if<slender_body_spec>(&base.aero);
  slender_body_spec sb = given ? *given : slender_body_spec{};
  sb.damping.reset();  // the variants compare the models alone
  if (CA) sb.axial_force_coefficient = *CA;
  else if (!given) {
    std::cerr << "storesep_compare_aero: the case's aero model is not slender_body: give the axial-force coefficient "
                 "with --CA\n";
    return 2;
  }
  const bool lattice = base.aircraft && base.carriage.cg_A;

  std::vector<variant> variants;
  auto with = [&](const std::string& name, std::optional<flowfield_kind> ff) {
    case_spec s = base;
    s.aero = aero_spec{};
    if (ff) {
      slender_body_spec m = sb;
      m.flowfield.model = *ff;
      // "lattice_grid" is the lattice's grid also for a case whose own grid has another source.
      if (*ff == flowfield_kind::grid) m.flowfield.source = flowfield_source::vortex_lattice;
      s.aero = m;
    }
    variants.push_back({name, std::move(s)});
  };
  with("none", std::nullopt);
  with("freestream", flowfield_kind::uniform);
  if (lattice) {
    with("lattice_grid", flowfield_kind::grid);
    if (direct) with("lattice_direct", flowfield_kind::vortex_lattice);
    if (with_panel) {
      if (!(panel_dt > 0.0) || !std::isfinite(panel_dt)) return usage();
      case_spec s = base;
      panel_aero_spec m;
      m.axial_force_coefficient = sb.axial_force_coefficient;
      if (!panel_default_paneling) {
        m.solver.paneling.body = {24, 12};
        m.solver.paneling.surface = {6, 0};
        m.solver.paneling.fins = {false, 0.06, 3, 2};
      }
      s.aero = m;
      if (s.step_controller && std::holds_alternative<stepping::fixed_step_settings>(*s.step_controller))
        s.step_controller = controller_spec{stepping::fixed_step_settings{panel_dt}};
      variants.push_back({"panel", std::move(s)});
    }
    if (with_fp) {
      for (const flowfield_source src : {flowfield_source::panel, flowfield_source::full_potential}) {
        case_spec s = base;
        slender_body_spec m = sb;
        m.flowfield.model = flowfield_kind::grid;
        m.flowfield.source = src;
        if (src == flowfield_source::panel) m.flowfield.full_potential.reset();
        s.aero = m;
        variants.push_back({src == flowfield_source::panel ? "panel_flow_grid" : "fp_grid", std::move(s)});
      }
    }
  } else {
    std::cout << "  note: the case has no aircraft (or no carriage.cg_A): the lattice models are left out\n";
  }

  const case_runner run = io::case_file::case_registry().find(base);
  if (!run) {
    std::cerr << "storesep_compare_aero: no compiled runner for " << base.integrator.name << "\n";
    return 3;
  }
  const fs::path dir = out_dir ? *out_dir : fs::path("out") / ("compare_aero_" + base.name);
  const io::output::output_units u(base.output.units);
  std::cout << "storesep_compare_aero: case \"" << base.name << "\" (" << case_path.string() << "), M "
            << std::setprecision(3) << build_flight(base.flight).mach() << ", CA " << sb.axial_force_coefficient
            << ", integrator " << base.integrator.name << ", step controller " << controller_name_of(base)
            << ", end time " << base.termination.end_time << " s\n";

  std::vector<outcome> results;
  for (const variant& v : variants) {
    outcome o;
    try {
      const auto t0 = std::chrono::steady_clock::now();
      const case_setup s = build_case(v.spec);
      const auto t1 = std::chrono::steady_clock::now();
      o.setup_s = std::chrono::duration<double>(t1 - t0).count();
      o.warnings = s.warnings;
      {
        const store_airflow<double> air = compute_airflow(s.carriage, s.flight);
        o.carriage = s.aero.coefficients(load_query<double>{0.0, s.carriage, air, s.flight, s.store});
      }
      o.description = s.aero_description.empty() ? std::string("no aerodynamic loads") : s.aero_description;
      recorder<double> rec(base.output.every_n_steps, base.output.min_interval, 1 << 16);
      case_observers obs{&rec, nullptr};
      const auto t2 = std::chrono::steady_clock::now();
      if (carriage_only) {
        o.status = "carriage only";
        std::cout << "  " << std::left << std::setw(16) << v.name << std::right << o.description << "\n";
        for (const std::string& w : o.warnings) std::cout << "  " << std::setw(16) << "" << "WARNING: " << w << "\n";
        results.push_back(std::move(o));
        continue;
      }
      o.result = run(s, obs);
      o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
      o.records = rec.records();
      o.status = to_string(o.result.status);
    } catch (const std::exception& e) {
      o.status = std::string("failed: ") + e.what();
    }
    std::cout << "  " << std::left << std::setw(16) << v.name << std::right << o.description << "\n";
    for (const std::string& w : o.warnings) std::cout << "  " << std::setw(16) << "" << "WARNING: " << w << "\n";
    results.push_back(std::move(o));
  }

  fs::create_directories(dir);
  {
    std::ofstream loads(dir / "carriage_loads.csv");
    loads << "# storesep_compare_aero: case " << base.name << "; coefficients at the carriage state (report 003 "
             "conventions, about the CG, referred to q_inf S and q_inf S L)\nmodel,CA,CY,CN,Cl,Cm,Cn\n";
    std::cout << "\ncarriage loads\n" << std::left << std::setw(16) << "model" << std::right;
    for (const char* c : {"CA", "CY", "CN", "Cl", "Cm", "Cn"}) std::cout << std::setw(11) << c;
    std::cout << "\n";
    for (std::size_t k = 0; k < variants.size(); ++k) {
      if (!results[k].carriage) continue;
      const aero_coefficients<double>& c = *results[k].carriage;
      const double v[6] = {c.CA, c.CY, c.CN, c.Cl, c.Cm, c.Cn};
      loads << variants[k].name;
      std::cout << std::left << std::setw(16) << variants[k].name << std::right << std::fixed << std::setprecision(5);
      for (double x : v) {
        loads << "," << std::setprecision(10) << x;
        std::cout << std::setw(11) << std::setprecision(5) << x;
      }
      loads << "\n";
      std::cout << std::defaultfloat << "\n";
    }
  }
  std::ofstream csv(dir / "aero_models.csv");
  std::ofstream all(dir / "aero_models_trajectories.csv");
  csv << "# storesep_compare_aero: case " << base.name << "; final state at t_final in reporting axes (x aft, y "
         "starboard, z down), Euler angles in flight axes\n"
      << "# units: " << to_string(base.output.units) << "\n"
      << "model,status,t_final_s,x_" << u.length_name << ",y_" << u.length_name << ",z_" << u.length_name
      << ",phi_deg,theta_deg,psi_deg,accepted_steps,rhs_evaluations,setup_s,wall_s,warnings\n";
  all << "# storesep_compare_aero: case " << base.name << ", every model's trajectory\n# units: "
      << to_string(base.output.units) << "\nmodel";
  for (const char* c : io::output::trajectory_columns) all << "," << c;
  all << "\n";
  std::cout << "\n" << std::left << std::setw(16) << "model" << std::right << std::setw(10) << ("x [" + u.length_name + "]")
            << std::setw(10) << ("z [" + u.length_name + "]") << std::setw(11) << "phi [deg]" << std::setw(12)
            << "theta [deg]" << std::setw(10) << "psi [deg]" << std::setw(11) << "RHS evals" << std::setw(11)
            << "setup [s]" << std::setw(10) << "run [s]" << "\n";
  std::string files, labels;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const outcome& o = results[k];
    const std::string& name = variants[k].name;
    std::string w;
    for (const std::string& s : o.warnings) w += (w.empty() ? "" : " | ") + s;
    if (o.records.empty()) {
      csv << name << "," << csv_safe(o.status) << ",,,,,,,,,,,," << csv_safe(w) << "\n";
      std::cout << std::left << std::setw(16) << name << std::right << "  " << o.status << "\n";
      continue;
    }
    const io::output::trajectory_row f = io::output::make_trajectory_row(o.records.back(), u);
    csv << std::setprecision(8) << name << "," << o.status << "," << f[0] << "," << f[1] << "," << f[2] << ","
        << f[3] << "," << f[4] << "," << f[5] << "," << f[6] << "," << o.result.accepted_steps << ","
        << o.result.rhs_evaluations << "," << o.setup_s << "," << o.wall_s << "," << csv_safe(w) << "\n";
    std::cout << std::left << std::setw(16) << name << std::right << std::fixed << std::setprecision(4)
              << std::setw(10) << f[1] << std::setw(10) << f[3] << std::setw(11) << std::setprecision(3) << f[4]
              << std::setw(12) << f[5] << std::setw(10) << f[6] << std::setw(11) << o.result.rhs_evaluations
              << std::setw(11) << o.setup_s << std::setw(10) << o.wall_s << std::defaultfloat << "\n";
    const std::string file = "trajectory_" + name + ".csv";
    io::output::write_trajectory_csv(dir / file, o.records, u, base.name + " (aero model " + name + ")");
    for (const trajectory_record& r : o.records) {
      const io::output::trajectory_row row = io::output::make_trajectory_row(r, u);
      all << name;
      for (std::size_t i = 0; i < row.values.size(); ++i) all << "," << row[i] + 0.0;
      all << "\n";
    }
    files += (files.empty() ? "" : " ") + (dir / file).string();
    labels += (labels.empty() ? "" : " ") + name;
  }
  csv.close();
  all.close();
  std::cout << "wrote " << (dir / "aero_models.csv").string() << ", aero_models_trajectories.csv and "
            << results.size() << " trajectories\n";

  bool outside = false;
  for (const outcome& o : results) outside = outside || !o.warnings.empty();
  std::string title = base.name + ": aero models (CA " + [&] {
    std::ostringstream os;
    os << sb.axial_force_coefficient;
    return os.str();
  }() + ")";
  if (outside) title += " - OUTSIDE THE VALIDITY OF THE METHOD (M above the estimated critical Mach)";
  if (files.empty()) return 0;  // --carriage-only: no trajectories to plot
  const std::string script = std::string(STORESEP_PLOTS_DIR) + "/overlay.gp";
  const std::string cmd = "gnuplot -e \"files='" + files + "'; labels='" + labels + "'; out='" +
                          (dir / "aero_models.png").string() + "'; len='" + u.length_name + "'; title='" + title +
                          "'\" '" + script + "'";
  if (std::string(STORESEP_PLOTS_DIR).empty() || std::system(cmd.c_str()) != 0)
    std::cerr << "storesep_compare_aero: plotting failed or gnuplot is missing (" << cmd << ")\n";
  else
    std::cout << "wrote " << (dir / "aero_models.png").string() << "\n";
  for (const outcome& o : results)
    if (o.records.empty()) return 1;
  return 0;
}
