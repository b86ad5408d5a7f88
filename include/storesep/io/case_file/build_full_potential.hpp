#pragma once
/// @file
/// The slender-body flowfield "full_potential" (and the grid with "source": "full_potential"):
/// report 000's coupled method for the aircraft alone (aero/full_potential/field_panel_solver.hpp)
/// built from a case (aero/slender_body.hpp `full_potential_spec`), as the `AircraftFlowfield`
/// field_panel_flowfield.hpp. The steps:
///  1. the box, BEFORE any work: the aircraft's panels (paneled, not factorised) and the store
///     path's box (or the explicit corners) in the solver frame S = `solver_placement::
///     for_flight(α, β, carriage CG)`, their bounding box padded by `margin`, stretched with the
///     flight's β = √(1 − M²) (box_grid.hpp, stretch_mach = M; no symmetry plane: the volume
///     integral has no mirror), its cell count against `max_cells` (refused naming the cells);
///  2. the aircraft's panel method factorised at the flight Mach (`aircraft_panel_method`), the
///     coupled loop from G = 0 (`field_panel_solver::solve`);
///  3. the status: `diverged` is refused; `iteration_budget` is refused unless `"unconverged":
///     "warn"`, which runs on the last iterate with the warning (field_panel_flowfield.hpp's
///     `flowfield_validity_warnings`) in the summary: a quietly wrong field is the worst outcome,
///     so refusing is the default;
///  4. the flowfield: the last panel solution (its sources include the volume field's velocity)
///     plus the volume sources' velocity (volume_source_field.hpp).
/// The convergence test's loads are the aircraft's, on S_ref (the aircraft's reference area) and
/// l_ref = √S_ref about the carriage CG (a scale for the test only).
/// Every error names the key path ("aero.flowfield.full_potential.…", "flight.mach").

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "storesep/aero/full_potential/box_grid.hpp"
#include "storesep/aero/full_potential/field_panel_flowfield.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
#include "storesep/core/config.hpp"
#include "storesep/environment/flight_condition.hpp"
#include "storesep/io/case_file/case_spec.hpp"

namespace storesep::io::case_file {

/// The coupled field's grid for a case (step 1): settings and cell count.
struct full_potential_box {
  aero::full_potential::box_grid_settings grid;
  aero::full_potential::solver_placement placement;
  double cells = 0;  ///< n_x n_y n_z
};

/// Step 1 alone (cheap: paneling, no solve).
/// @throws invalid_input naming "aero.flowfield.full_potential.spacing" (or ".max_cells") when
///         the box needs more than `max_cells` cells, "flight.mach" for M ≥ 1.
STORESEP_DECL full_potential_box make_full_potential_box(const case_spec& c, const flight_condition<double>& fc);

/// What building the coupled field gave.
struct full_potential_build {
  std::optional<aero::full_potential::field_panel_flowfield> field;
  std::vector<std::string> warnings;
  std::string description;  ///< the coupling's figures, for the runner's line and the summary
  int outer_iterations = 0, supersonic_cells = 0, panels = 0;
  double max_local_mach = 0, cells = 0, solve_seconds = 0, last_load_change = 0;
  bool converged = false;
};

/// Steps 1–4 (the file comment).
STORESEP_DECL full_potential_build make_full_potential_flowfield(const case_spec& c, const flight_condition<double>& fc);

/// The field box of step 1 from its pieces: the full-potential settings `fs`, the panel settings
/// the aircraft is paneled with, and the store path's extent (`store_path_box`) with its margin;
/// `key` the path of the settings' block ("aero.flowfield.full_potential", "aero.full_potential").
STORESEP_DECL full_potential_box make_full_potential_box(const case_spec& c, const flight_condition<double>& fc,
                                                         const full_potential_spec& fs, const panel_solver_spec& ps,
                                                         double drop_distance, double lateral_half_width,
                                                         double aft_drift, double path_margin, const std::string& key);

/// Aero model "full_potential" (aero/full_potential.hpp): the store-load model of a case, its
/// box as step 1 (the aircraft's panels and the store path of the model's keys, refused before
/// any work), the carriage solve's status as step 3 (full_potential_aero.hpp "Statuses").
STORESEP_DECL std::shared_ptr<const aero::full_potential::full_potential_aero> make_full_potential_aero(
    const case_spec& c, const flight_condition<double>& fc);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/build_full_potential.ipp"
#endif
