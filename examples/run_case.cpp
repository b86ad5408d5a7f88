// storesep_run: runs a case file and writes its trajectory, loads and summary.
//
// Usage: storesep_run <case.json> [--out DIR] [--quiet] [--plots] [--vtk DIR]
//
// Reads and checks the whole case first (a bad or missing field: the key path and what was
// expected, exit code 2, nothing run or written), checks that the output location can be
// written (exit code 2 with the path, before the run), says what it runs (plainly when the aero
// model is "none"), runs it with the compiled integrator x controller pair the case names, with
// a progress line on stderr for long runs, and writes to DIR (default: the case's
// output.directory, relative to the working directory and below it; a case's name never makes
// path components; --out DIR may be anywhere):
//   trajectory.csv      t,x,y,z,phi,theta,psi,u,v,w,p,q,r (io/output/trajectory_csv.hpp)
//   loads.csv           coefficients, aero / ejector / gravity / total forces and moments
//   summary.json        status, events (name, t), final state, counts, failure if any
//   case_resolved.json  the case as read, in SI
// The files are written into DIR.tmp-<pid> beside DIR as the run goes, then moved into DIR
// (the earlier run's files of these names, and plot.sh's PNGs, removed; summary.json last; see
// io/output/output_directory.hpp), so DIR never mixes two runs.
// Budgets: termination.max_steps accepted steps, output.max_bytes bytes of CSV.
// SIGINT / SIGTERM: the run stops at the next step and its files are written, marked
// "interrupted" (a second signal ends the program at once, DIR untouched).
// Exit codes: 0 done; 1 the run did not finish (numerical failure, out of memory, the step or
// output budget: files written, marked partial; or the output could not be written: nothing
// published); 2 bad input or an output location that cannot be written; 3 internal error;
// 130 interrupted by SIGINT or SIGTERM (files written, marked partial).
// --plots runs scripts/plot.sh on DIR afterwards (as output.plots does).
// --vtk DIR writes, before the run, the paneled configuration at carriage of a case with the 3-D
// panel method (aero model "panel", or the slender-body flowfield "panel") with Cp, mu, sigma, the
// surface velocity and the wakes to DIR/panel_carriage.vtk for ParaView (runner/panel_vtk.hpp);
// another case is bad input (exit code 2). E.g.
//   build/examples/storesep_run examples/cases/generic_store_release_m06.json --vtk out/vtk
// with "aero": {"model": "slender_body", "CA": ..., "flowfield": {"model": "panel"}}.

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "runner/panel_vtk.hpp"
#include "storesep/io/case_file/parse.hpp"

#include "storesep/io/case_file/registry.hpp"
#include "storesep/io/output/run_case.hpp"

#ifndef STORESEP_PLOT_SCRIPT
#define STORESEP_PLOT_SCRIPT ""
#endif

namespace {
int usage() {
  std::cerr << "usage: storesep_run <case.json> [--out DIR] [--quiet] [--plots] [--vtk DIR]\n";
  return storesep::io::output::bad_input;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace storesep;
  io::output::run_request req;
  std::optional<std::filesystem::path> vtk_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) req.out_dir = argv[++i];
    else if (a == "--quiet") req.quiet = true;
    else if (a == "--plots") req.plots = true;
    else if (a == "--vtk" && i + 1 < argc) vtk_dir = argv[++i];
    else if (a == "--help" || a == "-h") return usage(), 0;
    else if (!a.empty() && a[0] == '-') return usage();
    else if (req.case_file.empty()) req.case_file = a;
    else return usage();
  }
  if (req.case_file.empty()) return usage();
  req.plot_command = STORESEP_PLOT_SCRIPT;
  if (vtk_dir) {
    try {
      const std::filesystem::path f =
          examples::write_panel_vtk(io::case_file::parse_case_file(req.case_file), *vtk_dir);
      std::cout << "storesep_run: wrote the paneled configuration at carriage to " << f.string() << "\n";
    } catch (const invalid_input& e) {
      std::cerr << "storesep_run: error in " << req.case_file.string() << ": " << e.what() << "\n";
      return io::output::bad_input;
    }
  }
  try {
    return io::output::run_case(req, io::case_file::case_registry(), std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "storesep_run: internal error: " << e.what() << "\n";
    return io::output::internal_error;
  }
}
