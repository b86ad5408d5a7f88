#pragma once
/// @file
/// From the case-file sections of report 002's engineering method (`store.geometry`,
/// `aircraft`, `carriage.cg_A`, aero model `slender_body`) to the library objects:
///  - the store geometry (`geometry/store_geometry.hpp`), reference area and length from
///    `store.reference`;
///  - the aircraft configuration (`aero/aircraft/aircraft_configuration.hpp`), its clearance from
///    the store at carriage (`geometry/carriage_clearance.hpp`);
///  - once per case: the aircraft model at the flight Mach number (lattice factorised once),
///    its flowfield at the flight condition (V∞, aircraft α and β), the precomputed grid around
///    the store's path when asked (`flowfield_grid.hpp`), refined until its measured error at
///    the store's load points over the path poses (`store_path_samples.hpp`) is within
///    `aero.flowfield.path_tolerance` × V∞ (a warning when `max_nodes` stops it first; the
///    error is also measured at as many other poses, not used for the refinement, and printed),
///    and the `slender_body_aero` on it,
///    held as `any_aero_model`;
///  - the critical-Mach check (`critical_mach.hpp`, Korn + simple sweep with the lattice's section
///    lift): above it a warning, carried to the runner's stderr, summary.json and plot titles.
/// Every error names the case file's key path.

#include <chrono>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/critical_mach.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store_path_samples.hpp"
#include "storesep/core/euler_angles.hpp"
#include "storesep/environment/flight_condition.hpp"
#include "storesep/geometry/carriage_clearance.hpp"
#include "storesep/geometry/store_geometry.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/erased_policy.hpp"

namespace storesep::io::case_file {

/// What building the slender-body model produced besides the model.
struct slender_body_build {
  any_aero_model<double> aero;
  std::vector<std::string> warnings;     ///< e.g. the critical-Mach warning
  std::optional<double> critical_mach;   ///< the configuration's estimate (aircraft flowfields)
  std::string description;               ///< one line for the runner ("grid 64 x 23 x 33 ...")
  double setup_seconds = 0;              ///< aircraft model, flowfield and grid [s]
};

/// A body of revolution from its profile spec (checked by the parser).
STORESEP_DECL geometry::body_of_revolution make_profile(const std::vector<profile_segment_spec>& p);

/// The store geometry of a case (body, fins, the store's reference area and length).
/// @throws invalid_input naming "store.geometry.…" (fins off the body, ...) or "store.radius".
STORESEP_DECL geometry::store_geometry make_store_geometry(const store_spec& s);

STORESEP_DECL geometry::airfoil_section make_airfoil(const airfoil_spec& a);

STORESEP_DECL geometry::panel_spacing make_spacing(spacing_kind k);

/// The aircraft configuration of a case.
/// @throws invalid_input naming "aircraft.…" (sections that fold back, a pylon root off a wing
///         panel edge, ...).
STORESEP_DECL aero::aircraft::aircraft_configuration make_aircraft(const aircraft_spec& a);

STORESEP_DECL aero::aircraft::model_options make_aircraft_options(const aircraft_options_spec& o);

/// Where the store sits at carriage: CG in A (zero when not given) and the attitude relative to A.
STORESEP_DECL aero::carriage_placement make_carriage_placement(const carriage_spec& c);

/// The store clear of the aircraft's surfaces at carriage (when the case places it on one).
/// @throws invalid_input naming "carriage.cg_A".
STORESEP_DECL void check_carriage_clearance(const case_spec& c);

/// The critical-Mach warning (empty when the flight Mach number is below the estimate).
STORESEP_DECL std::optional<std::string> critical_mach_warning(double mach, const aero::aircraft::critical_mach_estimate& e);

/// Store poses per round of `refine_along_path` (a pose is ~24 load points; 400 poses sample the
/// 6-D pose space at about 2.7 points per dimension).
inline constexpr int path_poses = 400;

/// Builds report 002's model for the case (see the file comment).
/// @throws invalid_input naming the key path ("store.geometry.…", "aircraft.…", "carriage.cg_A",
///         "aero.flowfield.…").
STORESEP_DECL slender_body_build build_slender_body(const case_spec& c, const flight_condition<double>& fc);

}  // namespace storesep::io::case_file

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/case_file/impl/build_slender_body.ipp"
#endif
