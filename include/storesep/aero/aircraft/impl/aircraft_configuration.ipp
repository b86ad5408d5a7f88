#pragma once
/// @file
/// Definitions of `aircraft_configuration.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/aircraft_configuration.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::aero::aircraft {

STORESEP_DECL double aircraft_configuration::effective_reference_area() const {
  if (reference_area > 0.0) return reference_area;
  double s = 0.0;
  for (const auto& w : surfaces)
    if (w.kind == geometry::surface_kind::wing) s += w.total_area();
  return s > 0.0 ? s : 1.0;
}

STORESEP_DECL void aircraft_configuration::validate(const std::string& path) const {
  require(!surfaces.empty() || !bodies.empty(), path, "an empty configuration",
          "at least one lifting surface or body");
  for (std::size_t i = 0; i < surfaces.size(); ++i)
    surfaces[i].validate(path + ".surfaces[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < bodies.size(); ++i)
    bodies[i].validate(path + ".bodies[" + std::to_string(i) + "]");
  require(std::isfinite(reference_area) && reference_area >= 0.0, path + ".reference_area",
          reference_area, "a reference area >= 0 m^2 (0: the wings' area)");
  for (std::size_t i = 0; i < surfaces.size(); ++i)
    if (surfaces[i].kind == geometry::surface_kind::pylon)
      for (const auto& w : surfaces)
        if (w.kind == geometry::surface_kind::wing)
          require_pylon_root_on_panel_edge(w, surfaces[i], path + ".surfaces[" + std::to_string(i) + "]");
}

STORESEP_DECL void aircraft_configuration::require_pylon_root_on_panel_edge(const geometry::lifting_surface& wing,
                                                                            const geometry::lifting_surface& pylon,
                                                                            const std::string& path) {
  const Eigen::Vector3d root = pylon.sections.front().leading_edge_A;
  const double y = wing.mirrored ? std::abs(root.y()) : root.y();
  const std::vector<double> nodes = wing.spanwise_nodes();
  const double tol = 1e-6 * wing.span_length();
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    const Eigen::Vector3d a = wing.surface_point(nodes[k], 0.0), b = wing.surface_point(nodes[k + 1], 0.0);
    const double lo = std::min(a.y(), b.y()), hi = std::max(a.y(), b.y());
    if (y <= lo + tol || y >= hi - tol) continue;  // on an edge, or not in this panel column
    const double t = (y - a.y()) / (b.y() - a.y());
    const double eta = nodes[k] + t * (nodes[k + 1] - nodes[k]);
    const Eigen::Vector3d le = wing.surface_point(eta, 0.0), te = wing.surface_point(eta, 1.0);
    const double chord = (te - le).norm();
    const double z_plane = le.z() + (te.z() - le.z()) * std::clamp((le.x() - root.x()) / (le.x() - te.x()), 0.0, 1.0);
    if (std::abs(root.z() - z_plane) > 0.05 * chord) continue;  // not attached to this wing
    require(false, path + ".sections[0].leading_edge_A", root.transpose(),
            "a pylon root on a spanwise panel edge of wing '" + wing.name + "'",
            "add a wing section at y = " + storesep::detail::to_text(y) + " m");
  }
}

STORESEP_DECL void model_options::validate(const std::string& path) const {
  require(std::isfinite(vortex_core_fraction) && vortex_core_fraction > 0.0 &&
              vortex_core_fraction <= 0.25,
          path + ".vortex_core_fraction", vortex_core_fraction,
          "a core fraction in (0, 0.25] of the panel size",
          "the core must stay well inside the panel so that tangency is unaffected");
  require(body_segments >= 4 && body_segments <= 400, path + ".body_segments", body_segments,
          "between 4 and 400 segments per body");
  require(max_panels >= 1, path + ".max_panels", max_panels, "a positive panel limit");
}

}  // namespace storesep::aero::aircraft
