#pragma once
/// @file
/// Critical-Mach estimate of the configuration's lifting surfaces, and the warning that the
/// flowfield is used outside the method's validity (report 002: "valid up to the critical
/// speed"; Prandtl–Glauert linear theory knows nothing of shocks).
///
/// Korn's equation with simple sweep theory (Korn 1975 for the airfoil; extended to sweep by
/// Mason, "Configuration Aerodynamics", Virginia Tech, ch. 7, and Malone & Mason, J. Aircraft
/// 32(2), 1995), per spanwise strip of each surface:
///   M_dd   = κ_A / cos Λ − (t/c) / cos² Λ − c_l / (10 cos³ Λ),
///   M_crit = M_dd − (0.1/80)^{1/3}
/// (the second relation from Lock's empirical drag rise C_D,wave = 20 (M − M_crit)⁴ with
/// dC_D/dM = 0.1 at M_dd). κ_A = 0.87 for conventional (NACA 6-series) sections, 0.95 for
/// supercritical ones. Λ is the sweep of the strip's quarter-chord line (parameter), t/c and
/// |c_l| the strip's thickness ratio and section lift coefficient (from the vortex lattice at
/// the flight condition, or given). The configuration's estimate is the smallest strip value.
/// Accuracy: a conceptual-design correlation, typically ±0.02–0.05 in Mach number; it ignores
/// junction and body interference (which lower M_crit further) — treat it as an upper bound of
/// the method's validity.

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::aircraft {

struct korn_parameters {
  double technology_factor = 0.87;    ///< κ_A (0.87 conventional, 0.95 supercritical)
  double sweep_chord_fraction = 0.25;  ///< chord line whose sweep is Λ (0.25: quarter chord)
};

struct strip_critical_mach {
  int surface = 0;
  std::string surface_name;
  double eta = 0.0;              ///< span station of the strip (0 root, 1 tip)
  double sweep = 0.0;            ///< Λ [rad]
  double thickness_ratio = 0.0;  ///< t/c
  double section_lift_coefficient = 0.0;  ///< |c_l|
  double mach_drag_divergence = 0.0;
  double mach_critical = 0.0;
};

struct critical_mach_estimate {
  std::vector<strip_critical_mach> strips;
  double mach_critical = 1.0;       ///< smallest strip value
  std::string governing_surface;    ///< the surface where it occurs
  double governing_eta = 0.0;
};

/// Korn's M_dd for one strip.
STORESEP_DECL double korn_drag_divergence_mach(double sweep, double thickness_ratio, double cl,
                                               double technology_factor = 0.87);
/// M_crit = M_dd − (0.1/80)^{1/3}.
STORESEP_DECL double critical_mach_from_drag_divergence(double mach_drag_divergence);

namespace detail {
template <class LiftOfColumn>
critical_mach_estimate korn_over_strips(const aircraft_configuration& c, const korn_parameters& k,
                                        LiftOfColumn&& cl_of) {
  critical_mach_estimate e;
  for (std::size_t s = 0; s < c.surfaces.size(); ++s) {
    const geometry::lifting_surface& w = c.surfaces[s];
    const std::vector<double> nodes = w.spanwise_nodes();
    for (std::size_t col = 0; col + 1 < nodes.size(); ++col) {
      strip_critical_mach m;
      m.surface = static_cast<int>(s);
      m.surface_name = w.name;
      m.eta = 0.5 * (nodes[col] + nodes[col + 1]);
      std::size_t strip;
      double t;
      w.locate(m.eta, strip, t);
      m.sweep = w.strip_sweep(strip, k.sweep_chord_fraction);
      m.thickness_ratio = (1 - t) * w.sections[strip].airfoil.thickness_ratio +
                          t * w.sections[strip + 1].airfoil.thickness_ratio;
      m.section_lift_coefficient = std::abs(cl_of(static_cast<int>(s), static_cast<int>(col)));
      m.mach_drag_divergence = korn_drag_divergence_mach(m.sweep, m.thickness_ratio,
                                                         m.section_lift_coefficient, k.technology_factor);
      m.mach_critical = critical_mach_from_drag_divergence(m.mach_drag_divergence);
      if (m.mach_critical < e.mach_critical) {
        e.mach_critical = m.mach_critical;
        e.governing_surface = w.name;
        e.governing_eta = m.eta;
      }
      e.strips.push_back(m);
    }
  }
  return e;
}
}  // namespace detail

/// Estimate with the section lift coefficients of the flowfield's flight condition (both
/// sides of mirrored surfaces are checked; the larger |c_l| is used).
STORESEP_DECL critical_mach_estimate estimate_critical_mach(const aircraft_flowfield& f,
                                                            const korn_parameters& k = {});

/// Estimate from the geometry alone with one section lift coefficient everywhere.
STORESEP_DECL critical_mach_estimate estimate_critical_mach(const aircraft_configuration& c,
                                                            double section_lift_coefficient,
                                                            const korn_parameters& k = {});

/// A warning text when `mach` exceeds the estimated critical Mach number, else nothing.
STORESEP_DECL std::optional<std::string> compressibility_warning(const critical_mach_estimate& e, double mach);

/// The flowfield's validity warnings at Mach `mach` (the compressibility warning): what
/// `slender_body_aero` returns in `run_result::warnings`, found by argument-dependent lookup
/// (aircraft_flowfield.hpp includes this file, so every user of the flowfield sees it).
inline std::vector<std::string> flowfield_validity_warnings(const aircraft_flowfield& f, double mach) {
  std::vector<std::string> out;
  if (auto w = compressibility_warning(estimate_critical_mach(f), mach)) out.push_back(*w);
  return out;
}
/// The same for a grid: its direct flowfield's.
template <class Direct>
auto flowfield_validity_warnings(const flowfield_grid<Direct>& g, double mach)
    -> decltype(flowfield_validity_warnings(g.direct(), mach)) {
  return flowfield_validity_warnings(g.direct(), mach);
}

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/critical_mach.ipp"
#endif
