#pragma once
/// @file
/// A panel mesh (aero/panel/surface_mesh.hpp) with per-panel fields, and optionally wake
/// panels, as a surface file ParaView opens: the legacy ASCII VTK format (".vtk", DATASET
/// POLYDATA; "The VTK User's Guide", 11th ed., "VTK File Formats") or the XML PolyData format
/// (".vtp", ASCII data arrays), chosen by the file's extension.
///
/// Cells: the mesh's panels in order (quads, triangles), then the wake quads. Cell fields: the
/// caller's, each with one value (scalar) or three (vector) per surface panel, or per panel and
/// wake quad; wake cells of a field given for the panels only get 0. Two fields are always
/// written: "component" (the panel's component index, −1 on wake cells) and "wake" (1 on wake
/// cells). Written atomically: into `<file>.tmp-<pid>` beside the file, flushed to disk, then
/// renamed over it (as output_directory.hpp publishes), so a reader never sees half a file.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "storesep/aero/panel/surface_mesh.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"

namespace storesep::io::output {

struct vtk_cell_field {
  std::string name;           ///< letters, digits and _ . - (no spaces: the legacy format's rule)
  int components = 1;         ///< 1 (scalar) or 3 (vector)
  std::vector<double> values; ///< components × (panels) or components × (panels + wake quads)
};

/// One wake panel's corners (a, b, b − L x̂, a − L x̂ for a trailing-edge strip).
using vtk_quad = std::array<Eigen::Vector3d, 4>;

/// Writes `mesh`, `fields` and `wake` to `file` (".vtk" or ".vtp").
/// @throws invalid_input naming "file" or "fields[i]" (bad extension, name, size or a
///         non-finite value) before anything is written; output_write_error when writing fails.
STORESEP_DECL void write_vtk_surface(const std::filesystem::path& file, const aero::panel::surface_mesh& mesh,
                                     const std::vector<vtk_cell_field>& fields = {},
                                     const std::vector<vtk_quad>& wake = {});

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/vtk_surface.ipp"
#endif
