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
#include "storesep/core/config.hpp"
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
  double effective_reference_area() const;

  /// Throws `invalid_input` naming the offending field ("aircraft.surfaces[0].sections[1].chord").
  void validate(const std::string& path = "aircraft") const;

 private:
  /// A pylon attached to a wing (its root within 5 % of the local chord of the wing's chord
  /// surface) must start at a spanwise panel edge of the wing, so that its root trailing leg
  /// coincides with the wing's instead of passing next to a wing control point.
  static void require_pylon_root_on_panel_edge(const geometry::lifting_surface& wing,
                                               const geometry::lifting_surface& pylon,
                                               const std::string& path);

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

  void validate(const std::string& path = "options") const;
};

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/aircraft_configuration.ipp"
#endif
