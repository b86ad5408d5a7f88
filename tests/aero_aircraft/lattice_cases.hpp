#pragma once
// Planforms and reference formulas shared by the aircraft-flowfield tests.

#include <cmath>
#include <numbers>

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/core/units.hpp"

namespace storesep::test {

using aero::aircraft::aircraft_configuration;
using aero::aircraft::aircraft_model;
using geometry::airfoil_section;
using geometry::lifting_surface;
using geometry::panel_spacing;

/// Helmbold / DATCOM lift-curve slope (USAF DATCOM §4.1.3.2):
/// C_Lα = 2πA / (2 + √(A²β²/κ² (1 + tan²Λ_c/2 / β²) + 4)), κ = c_lα / 2π.
inline double helmbold_lift_slope(double aspect_ratio, double beta, double tan_half_chord_sweep,
                                  double kappa = 1.0) {
  const double A = aspect_ratio;
  return 2.0 * std::numbers::pi * A /
         (2.0 + std::sqrt(A * A * beta * beta / (kappa * kappa) *
                              (1.0 + tan_half_chord_sweep * tan_half_chord_sweep / (beta * beta)) +
                          4.0));
}

/// dC_L/dα of the model at its Mach number by a central difference over ±0.5° (the lattice is
/// linear in α up to the cos α of the freestream: the difference errs by O(δ²) ≈ 1e-5).
inline double lift_slope(const aircraft_model& m) {
  const double d = 0.5 * units::degree;
  return (m.flowfield(100.0, d).lift_coefficient() - m.flowfield(100.0, -d).lift_coefficient()) / (2.0 * d);
}

/// A flat-plate trapezoidal wing, both sides.
inline lifting_surface flat_wing(double root_chord, double tip_chord, double semispan, double le_sweep,
                                 int chordwise, int spanwise, panel_spacing spanwise_spacing = panel_spacing::uniform) {
  lifting_surface w = lifting_surface::trapezoidal_wing("wing", Eigen::Vector3d::Zero(), root_chord, tip_chord,
                                                        semispan, le_sweep, 0.0, airfoil_section::flat_plate(), true);
  w.chordwise_panels = chordwise;
  w.spanwise_panels = spanwise;
  w.spanwise_spacing = spanwise_spacing;
  return w;
}

/// A wing whose chord at span station η = y/s is chord_of(η), with the chord line at fraction
/// `aligned_fraction` straight (x = 0), one section per spanwise node (uniform spacing). The
/// tip chord is replaced by a sliver (`tip_chord`) since sections need a positive chord.
template <class ChordOf>
lifting_surface sectioned_wing(double semispan, int spanwise, int chordwise, ChordOf chord_of,
                               double aligned_fraction, double tip_chord) {
  lifting_surface w;
  w.name = "wing";
  w.mirrored = true;
  for (int k = 0; k <= spanwise; ++k) {
    const double eta = static_cast<double>(k) / spanwise;
    const double c = k == spanwise ? tip_chord : chord_of(eta);
    w.sections.push_back({Eigen::Vector3d(aligned_fraction * c, semispan * eta, 0.0), c, 0.0,
                          airfoil_section::flat_plate()});
  }
  w.spanwise_panels = spanwise;
  w.chordwise_panels = chordwise;
  return w;
}

inline aircraft_configuration single_surface(const lifting_surface& w, double reference_area = 0.0) {
  aircraft_configuration c;
  c.surfaces.push_back(w);
  c.reference_area = reference_area;
  return c;
}

}  // namespace storesep::test
