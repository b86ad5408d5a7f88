#pragma once
/// @file
/// Every definition of the compiled-once form (core/config.hpp): include this header in exactly
/// one source file of a program that defines `STORESEP_SEPARATE_COMPILATION` everywhere, or link
/// the CMake target `storesep::compiled`, which is built from the same implementation files
/// (src/*.cpp, one per concern, so they compile in parallel).

#include "storesep/core/config.hpp"

#if !defined(STORESEP_SEPARATE_COMPILATION)
#  error "storesep/separate_compilation.hpp is for the compiled-once form: define STORESEP_SEPARATE_COMPILATION in every translation unit (the header-only form needs no such file)"
#endif

// One line per implementation file; src/*.cpp include the same files.

// aero/aircraft, geometry (compiled-aircraft)
#include "storesep/aero/aircraft/impl/aircraft_configuration.ipp"
#include "storesep/aero/aircraft/impl/body_sources.ipp"
#include "storesep/aero/aircraft/impl/compressibility.ipp"
#include "storesep/aero/aircraft/impl/lattice_mesh.ipp"
#include "storesep/aero/aircraft/impl/thickness_sources.ipp"
#include "storesep/aero/aircraft/impl/vortex_lattice.ipp"
#include "storesep/aero/aircraft/impl/wlad_configuration.ipp"
#include "storesep/aero/aircraft/impl/aircraft_flowfield.ipp"
#include "storesep/aero/aircraft/impl/critical_mach.ipp"
#include "storesep/aero/aircraft/impl/flowfield_grid.ipp"
#include "storesep/aero/impl/store_path_samples.ipp"
// aero/panel (src/aero_panel_*.cpp)
#include "storesep/aero/panel/impl/influence.ipp"
#include "storesep/aero/panel/impl/cluster_field.ipp"
#include "storesep/aero/panel/impl/assembly.ipp"
#include "storesep/aero/panel/impl/panel_method.ipp"
#include "storesep/aero/panel/impl/solution.ipp"
#include "storesep/aero/panel/impl/pressure_loads.ipp"
#include "storesep/aero/panel/impl/moving_store.ipp"
// aero/full_potential (src/aero_full_potential_field_solver.cpp, src/aero_full_potential_volume_integral.cpp,
// src/aero_full_potential_flowfield.cpp, src/aero_full_potential_volume_source_field.cpp,
// src/aero_full_potential_band_field.cpp, src/aero_full_potential_field_panel_solver.cpp)
#include "storesep/aero/full_potential/impl/cut_cells.ipp"
#include "storesep/aero/full_potential/impl/field_solver.ipp"
#include "storesep/aero/full_potential/impl/volume_integral.ipp"
#include "storesep/aero/full_potential/impl/full_potential_flowfield.ipp"
#include "storesep/aero/full_potential/impl/volume_source_field.ipp"
#include "storesep/aero/full_potential/impl/band_field.ipp"
#include "storesep/aero/full_potential/impl/field_panel_solver.ipp"
#include "storesep/aero/full_potential/impl/full_potential_aero.ipp"  // src/aero_full_potential_full_potential_aero.cpp
#include "storesep/geometry/impl/airfoil_section.ipp"
#include "storesep/geometry/impl/body_of_revolution.ipp"
#include "storesep/geometry/impl/carriage_clearance.ipp"
#include "storesep/geometry/impl/ejector_rack.ipp"
#include "storesep/geometry/impl/fin_set.ipp"
#include "storesep/geometry/impl/lifting_surface.ipp"
#include "storesep/geometry/impl/placed_body.ipp"
#include "storesep/geometry/impl/store_geometry.ipp"
// aero/panel (the panel method's paneling, mesh checks, junction edges; its VTK surface writer)
#include "storesep/aero/panel/impl/paneling.ipp"
#include "storesep/aero/panel/impl/mesh_checks.ipp"
#include "storesep/aero/panel/impl/junctions.ipp"
#include "storesep/io/output/impl/vtk_surface.ipp"
// io (compiled-io)
#include "storesep/io/case_file/impl/units_spec.ipp"
#include "storesep/io/case_file/impl/csv.ipp"
#include "storesep/io/case_file/impl/policy_catalogue.ipp"
#include "storesep/io/case_file/impl/parse.ipp"
#include "storesep/io/case_file/impl/parse_slender_body.ipp"
#include "storesep/io/case_file/impl/write.ipp"
#include "storesep/io/output/impl/summary_json.ipp"
#include "storesep/io/case_file/impl/build.ipp"
#include "storesep/io/case_file/impl/build_slender_body.ipp"
#include "storesep/io/case_file/impl/build_panel.ipp"
#include "storesep/io/case_file/impl/build_full_potential.ipp"
#include "storesep/io/case_file/impl/parse_synthesis.ipp"
#include "storesep/io/case_file/impl/build_synthesis.ipp"
#include "storesep/io/output/impl/csv_comments.ipp"
#include "storesep/io/output/impl/interrupt.ipp"
#include "storesep/io/output/impl/progress_line.ipp"
#include "storesep/io/output/impl/output_directory.ipp"
#include "storesep/io/output/impl/trajectory_csv.ipp"
#include "storesep/io/output/impl/loads_csv.ipp"
#include "storesep/io/output/impl/run_case.ipp"
#include "storesep/io/case_file/impl/registry.ipp"
#include "storesep/io/case_file/impl/registry_native_basic.ipp"
#include "storesep/io/case_file/impl/registry_native_adaptive.ipp"
#include "storesep/io/case_file/impl/registry_odeint.ipp"
