#pragma once
// Every header whose definitions live in an implementation file (`<folder>/impl/*.ipp`,
// core/config.hpp), included by storesep_header_only_check (main.cpp) in the
// header-only form: a definition that is not `inline` there is a strong symbol, which the
// check refuses (two such units would not link). Add a header here when its definitions move to an .ipp.

#if defined(STORESEP_SEPARATE_COMPILATION)
#  error "the header-only check is built without STORESEP_SEPARATE_COMPILATION"
#endif

// aero/aircraft, geometry (compiled-aircraft)
#include "storesep/aero/aircraft/aircraft_configuration.hpp"
#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/body_sources.hpp"
#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/critical_mach.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/aircraft/lattice_mesh.hpp"
#include "storesep/aero/aircraft/thickness_sources.hpp"
#include "storesep/aero/aircraft/vortex_lattice.hpp"
#include "storesep/aero/aircraft/wlad_configuration.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
#include "storesep/geometry/airfoil_section.hpp"
#include "storesep/geometry/body_of_revolution.hpp"
#include "storesep/geometry/carriage_clearance.hpp"
#include "storesep/geometry/ejector_rack.hpp"
#include "storesep/geometry/fin_set.hpp"
#include "storesep/geometry/lifting_surface.hpp"
#include "storesep/geometry/placed_body.hpp"
#include "storesep/geometry/store_geometry.hpp"
#include "storesep/aero/store_path_samples.hpp"
#include "storesep/aero/panel/influence.hpp"
#include "storesep/aero/panel/detail/assembly.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"

// aero/panel
#include "storesep/aero/panel/junctions.hpp"
#include "storesep/aero/panel/mesh_checks.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/io/output/vtk_surface.hpp"
// aero/panel: the products (moving store, flowfield, store loads) and their case files
#include "storesep/aero/panel/moving_store.hpp"
#include "storesep/aero/panel/panel_aero.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/io/case_file/build_panel.hpp"
// aero/full_potential
#include "storesep/aero/full_potential/cut_cells.hpp"
#include "storesep/aero/full_potential/field_solver.hpp"
#include "storesep/aero/full_potential/volume_integral.hpp"
#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/full_potential/continuation.hpp"
#include "storesep/aero/full_potential/shock_diagnostics.hpp"
#include "storesep/aero/full_potential/field_panel_flowfield.hpp"
#include "storesep/aero/full_potential/band_field.hpp"
#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/full_potential/full_potential_aero.hpp"
// io (compiled-io); not io/case_file/registry.hpp: in the header-only form it instantiates all
// 47 integrator x controller simulators in each translation unit.
#include "storesep/io/case_file/build.hpp"
#include "storesep/io/case_file/build_full_potential.hpp"
#include "storesep/io/case_file/build_slender_body.hpp"
#include "storesep/io/case_file/case_spec.hpp"
#include "storesep/io/case_file/csv.hpp"
#include "storesep/io/case_file/parse.hpp"
#include "storesep/io/case_file/policy_catalogue.hpp"
#include "storesep/io/case_file/policy_registry.hpp"
#include "storesep/io/case_file/units_spec.hpp"
#include "storesep/io/case_file/write.hpp"
#include "storesep/io/case_file/aero/synthesis.hpp"
#include "storesep/io/output/csv_comments.hpp"
#include "storesep/io/output/interrupt.hpp"
#include "storesep/io/output/loads_csv.hpp"
#include "storesep/io/output/output_directory.hpp"
#include "storesep/io/output/output_units.hpp"
#include "storesep/io/output/progress_line.hpp"
#include "storesep/io/output/run_case.hpp"
#include "storesep/io/output/summary_json.hpp"
#include "storesep/io/output/trajectory_csv.hpp"
