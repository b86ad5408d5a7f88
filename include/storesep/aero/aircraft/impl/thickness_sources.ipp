#pragma once
/// @file
/// Definitions of `thickness_sources.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/thickness_sources.hpp"

#include <numbers>

namespace storesep::aero::aircraft {

STORESEP_DECL thickness_source_system build_thickness_sources(const std::vector<lattice_panel>& panels,
                                                              const gothert_frame& frame) {
  thickness_source_system t;
  for (std::size_t j = 0; j < panels.size(); ++j)
    if (panels[j].thickness_change != 0.0) t.panel.push_back(static_cast<int>(j));
  const Eigen::Index n = static_cast<Eigen::Index>(t.panel.size());
  t.elements.resize(n);
  t.unit_strength.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const lattice_panel& p = panels[static_cast<std::size_t>(t.panel[static_cast<std::size_t>(k)])];
    const double stretched_chord = frame.to_stretched(p.chord * p.chord_direction).norm();
    t.elements.set(k, frame.to_stretched(p.source_a), frame.to_stretched(p.source_b),
                   stretched_chord / (2.0 * std::numbers::pi));
    const double per_unit_speed = 2.0 * p.thickness_change * stretched_chord / p.chord;
    t.unit_strength.row(k) = per_unit_speed * p.chord_direction.transpose();
  }
  return t;
}

}  // namespace storesep::aero::aircraft
