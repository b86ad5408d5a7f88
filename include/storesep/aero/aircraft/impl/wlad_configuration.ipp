#pragma once
/// @file
/// Definitions of `wlad_configuration.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/wlad_configuration.hpp"

namespace storesep::aero::aircraft {

STORESEP_DECL aircraft_configuration wlad_wing_pylon(const wlad_options& options,
                                                     const wlad_dimensions& d) {
  aircraft_configuration c;
  const geometry::airfoil_section wing_section = geometry::airfoil_section::naca_64a(d.wing_thickness_ratio);
  geometry::lifting_surface wing;
  wing.name = "wing";
  wing.kind = geometry::surface_kind::wing;
  wing.mirrored = options.mirrored;
  const auto section_at = [&](double y) {
    const double chord = d.root_chord + (d.tip_chord - d.root_chord) * y / d.semispan;
    return geometry::surface_section{Eigen::Vector3d(d.wing_leading_edge_x(y), y, 0.0), chord, 0.0,
                                     wing_section};
  };
  wing.sections = {section_at(0.0), section_at(d.pylon_station), section_at(d.semispan)};
  wing.chordwise_panels = options.wing_chordwise_panels;
  wing.spanwise_panels = options.wing_spanwise_panels;
  wing.spanwise_spacing = geometry::panel_spacing::half_cosine_tip;
  c.surfaces.push_back(wing);

  if (options.pylon) {
    const geometry::airfoil_section pylon_section{
        geometry::camber_line::none(), geometry::thickness_distribution::ogive_flat_ogive(0.25, 0.25),
        d.pylon_thickness / d.pylon_chord};
    geometry::lifting_surface pylon = geometry::lifting_surface::pylon(
        "pylon", Eigen::Vector3d(d.pylon_leading_edge_x(), d.pylon_station, 0.0), d.pylon_chord,
        d.pylon_depth, pylon_section, options.mirrored);
    pylon.chordwise_panels = options.pylon_chordwise_panels;
    pylon.spanwise_panels = options.pylon_spanwise_panels;
    c.surfaces.push_back(pylon);
  }
  if (options.port_dummy_store) {
    geometry::placed_body dummy;
    dummy.name = "dummy_store";
    dummy.kind = geometry::body_kind::store;
    const double R = 0.5 * d.store_diameter;
    dummy.shape.tangent_ogive_nose(0.762, R).cylinder(d.store_length - 0.762 - 0.508).frustum(0.508, 0.127);
    Eigen::Vector3d nose = d.store_nose_at_carriage_A();
    nose.y() = -nose.y();
    dummy.nose_A = nose;
    c.bodies.push_back(dummy);
  }
  c.reference_area = c.surfaces.front().total_area();
  return c;
}

}  // namespace storesep::aero::aircraft
