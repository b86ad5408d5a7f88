#pragma once
/// @file
/// A set of identical trapezoidal fins spaced evenly around a body (cruciform "+" or "×").
/// Planform (one panel, measured from the body surface outward): root chord c_r at the body,
/// tip chord c_t, exposed semispan s (root to tip), leading-edge sweep Λ_LE; the root leading
/// edge sits at station x_le (aft of the nose tip).
/// Roll orientation: fin k lies at angle φ_k = φ_0 + 2πk/n around the body axis, measured from
/// body +z (down) towards body +y (starboard); its span direction is (0, sin φ_k, cos φ_k) in
/// body axes. "+" has φ_0 = 0 (vertical and horizontal fins), "×" has φ_0 = 45°.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"

namespace storesep::geometry {

enum class fin_arrangement { plus, cross };

struct trapezoidal_planform {
  double root_chord = 0;       ///< c_r [m]
  double tip_chord = 0;        ///< c_t [m]
  double semispan = 0;         ///< exposed span of one panel, body surface to tip [m]
  double leading_edge_sweep = 0;  ///< Λ_LE [rad]

  double area() const { return 0.5 * (root_chord + tip_chord) * semispan; }
  double taper() const { return tip_chord / root_chord; }
  /// Aspect ratio of the two-panel wing formed by joining two panels: (2s)² / (2 S_panel).
  double aspect_ratio() const { return 2.0 * semispan * semispan / area(); }
  /// Sweep of the chord line at fraction `f` of the chord (f = 0.5: mid-chord).
  double sweep_at(double f) const {
    return std::atan(std::tan(leading_edge_sweep) - f * (root_chord - tip_chord) / semispan);
  }
  /// Mean aerodynamic chord and the spanwise station of its leading edge from the root.
  double mean_aerodynamic_chord() const {
    const double l = taper();
    return 2.0 / 3.0 * root_chord * (1 + l + l * l) / (1 + l);
  }
  double mac_span_station() const {
    const double l = taper();
    return semispan / 3.0 * (1 + 2 * l) / (1 + l);
  }
};

struct fin_set {
  int count = 4;
  fin_arrangement arrangement = fin_arrangement::cross;
  trapezoidal_planform planform{};
  double root_leading_edge_station = 0;  ///< x_le [m] aft of the nose tip

  /// Angle φ_k of fin k [rad], from body +z towards body +y.
  double roll_angle(int k) const {
    const double phi0 = arrangement == fin_arrangement::plus ? 0.0 : std::numbers::pi / 4.0;
    return phi0 + 2.0 * std::numbers::pi * k / count;
  }
  /// Unit vector in body axes along fin k's span (outward): (0, sin φ_k, cos φ_k) — fin 0 of a
  /// "+" set points down (+z_B), fin 1 (φ = 90°) to starboard (+y_B).
  void panel_direction(int k, double& y, double& z) const {
    y = std::sin(roll_angle(k));
    z = std::cos(roll_angle(k));
  }

  /// Station of the root trailing edge x_le + c_r [m].
  double root_trailing_edge_station() const {
    return root_leading_edge_station + planform.root_chord;
  }
  /// Station of the root chord's midpoint [m] (where the body radius for the interference
  /// factors is taken).
  double root_mid_chord_station() const {
    return root_leading_edge_station + 0.5 * planform.root_chord;
  }
  /// Station of a panel's centre of pressure [m]: the quarter chord of the mean aerodynamic
  /// chord, x_le + y_mac tan Λ_LE + c_mac / 4 (subsonic thin-wing value).
  double centre_of_pressure_station() const {
    return root_leading_edge_station +
           planform.mac_span_station() * std::tan(planform.leading_edge_sweep) +
           0.25 * planform.mean_aerodynamic_chord();
  }

  void validate(const std::string& field = "store.fins") const;
};

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/fin_set.ipp"
#endif
