#pragma once
/// @file
/// The parent aircraft as report 002 models it: lifting surfaces (wing, pylons) and bodies of
/// revolution (fuselage, racks, neighbouring stores), all placed in aircraft axes A, plus the
/// modelling options of `aircraft_model` (`aircraft_flowfield.hpp`).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "storesep/aero/aircraft/body_sources.hpp"
#include "storesep/core/error.hpp"
#include "storesep/geometry/lifting_surface.hpp"
#include "storesep/geometry/placed_body.hpp"

namespace storesep::aero::aircraft {

struct aircraft_configuration {
  std::vector<geometry::lifting_surface> surfaces;
  std::vector<geometry::placed_body> bodies;
  double reference_area = 0.0;  ///< S_ref [m²] for coefficients; 0 → area of the `wing` surfaces

  /// S_ref: `reference_area` when set, else the total area of the wing-kind surfaces (both
  /// sides of mirrored ones), else 1 m².
  double effective_reference_area() const {
    if (reference_area > 0.0) return reference_area;
    double s = 0.0;
    for (const auto& w : surfaces)
      if (w.kind == geometry::surface_kind::wing) s += w.total_area();
    return s > 0.0 ? s : 1.0;
  }

  /// Throws `invalid_input` naming the offending field ("aircraft.surfaces[0].sections[1].chord").
  void validate(const std::string& path = "aircraft") const {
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

 private:
  /// A pylon attached to a wing (its root within 5 % of the local chord of the wing's chord
  /// surface) must start at a spanwise panel edge of the wing, so that its root trailing leg
  /// coincides with the wing's instead of passing next to a wing control point.
  static void require_pylon_root_on_panel_edge(const geometry::lifting_surface& wing,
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

 public:
};

/// Modelling options (defaults follow report 002).
struct model_options {
  /// Horseshoe core radius as a fraction of the smaller panel dimension (stretched frame).
  double vortex_core_fraction = 0.1;
  bool thickness_sources = true;  ///< wing and pylon thickness by source lines
  bool fuselage_images = true;    ///< image the wing lattice in the (first) fuselage
  body_source_method body_sources = body_source_method::surface_tangency;
  int body_segments = 40;         ///< axial segments per body
  int max_panels = 6000;          ///< guard on the dense system size (memory ∝ N²)

  void validate(const std::string& path = "options") const {
    require(std::isfinite(vortex_core_fraction) && vortex_core_fraction > 0.0 &&
                vortex_core_fraction <= 0.25,
            path + ".vortex_core_fraction", vortex_core_fraction,
            "a core fraction in (0, 0.25] of the panel size",
            "the core must stay well inside the panel so that tangency is unaffected");
    require(body_segments >= 4 && body_segments <= 400, path + ".body_segments", body_segments,
            "between 4 and 400 segments per body");
    require(max_panels >= 1, path + ".max_panels", max_panels, "a positive panel limit");
  }
};

}  // namespace storesep::aero::aircraft
