#pragma once
/// @file
/// Definitions of `lattice_mesh.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/lattice_mesh.hpp"

namespace storesep::aero::aircraft {

STORESEP_DECL std::vector<lattice_panel> build_lattice_panels(const geometry::lifting_surface& s,
                                                              int surface_index) {
  const std::vector<double> eta = s.spanwise_nodes();
  const std::vector<double> f = s.chordwise_nodes();
  std::vector<lattice_panel> panels;
  panels.reserve((eta.size() - 1) * (f.size() - 1) * (s.mirrored ? 2 : 1));
  for (std::size_t k = 0; k + 1 < eta.size(); ++k) {
    const double e0 = eta[k], e1 = eta[k + 1], em = 0.5 * (e0 + e1);
    for (std::size_t r = 0; r + 1 < f.size(); ++r) {
      const double f0 = f[r], f1 = f[r + 1], df = f1 - f0;
      lattice_panel p;
      p.surface = surface_index;
      p.column = static_cast<int>(k);
      p.row = static_cast<int>(r);
      p.eta = em;
      const Eigen::Vector3d c00 = s.surface_point(e0, f0), c01 = s.surface_point(e1, f0);
      const Eigen::Vector3d c10 = s.surface_point(e0, f1), c11 = s.surface_point(e1, f1);
      p.bound_a = s.surface_point(e0, f0 + 0.25 * df);
      p.bound_b = s.surface_point(e1, f0 + 0.25 * df);
      const double fc = f0 + 0.75 * df;
      p.control_point = 0.5 * (s.surface_point(e0, fc) + s.surface_point(e1, fc));
      const Eigen::Vector3d chord_vec =
          0.5 * (c10 + c11) - 0.5 * (c00 + c01);  // mid-span, LE → TE of the panel
      p.chord = chord_vec.norm();
      p.chord_direction = chord_vec / p.chord;
      p.width = (p.bound_b - p.bound_a).norm();
      const Eigen::Vector3d n0 = (c11 - c00).cross(c01 - c10).normalized();
      p.normal = (n0 - s.camber_slope(em, fc) * p.chord_direction).normalized();
      const double fm = f0 + 0.5 * df;
      p.source_a = s.surface_point(e0, fm);
      p.source_b = s.surface_point(e1, fm);
      p.thickness_change = s.half_thickness(em, f1) - s.half_thickness(em, f0);
      panels.push_back(p);
    }
  }
  if (s.mirrored) {
    const std::size_t n = panels.size();
    for (std::size_t i = 0; i < n; ++i) {
      lattice_panel m = panels[i];
      m.mirrored = true;
      m.bound_a = mirror_in_y(panels[i].bound_b);
      m.bound_b = mirror_in_y(panels[i].bound_a);
      m.control_point = mirror_in_y(panels[i].control_point);
      m.normal = mirror_in_y(panels[i].normal);
      m.chord_direction = mirror_in_y(panels[i].chord_direction);
      m.source_a = mirror_in_y(panels[i].source_b);
      m.source_b = mirror_in_y(panels[i].source_a);
      panels.push_back(m);
    }
  }
  return panels;
}

}  // namespace storesep::aero::aircraft
