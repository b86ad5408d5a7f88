#pragma once
/// @file
/// Definitions of `critical_mach.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/critical_mach.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace storesep::aero::aircraft {

STORESEP_DECL double korn_drag_divergence_mach(double sweep, double thickness_ratio, double cl,
                                               double technology_factor) {
  const double c = std::cos(sweep);
  return technology_factor / c - thickness_ratio / (c * c) - std::abs(cl) / (10.0 * c * c * c);
}

STORESEP_DECL double critical_mach_from_drag_divergence(double mach_drag_divergence) {
  return mach_drag_divergence - std::cbrt(0.1 / 80.0);
}

STORESEP_DECL critical_mach_estimate estimate_critical_mach(const aircraft_flowfield& f,
                                                            const korn_parameters& k) {
  const aircraft_configuration& c = f.configuration();
  std::vector<std::vector<double>> cl(c.surfaces.size());
  for (std::size_t s = 0; s < c.surfaces.size(); ++s) {
    const std::vector<span_station> a = f.span_loading(static_cast<int>(s), false);
    cl[s].resize(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) cl[s][i] = std::abs(a[i].cl);
    if (c.surfaces[s].mirrored) {
      const std::vector<span_station> b = f.span_loading(static_cast<int>(s), true);
      for (std::size_t i = 0; i < b.size(); ++i) cl[s][i] = std::max(cl[s][i], std::abs(b[i].cl));
    }
  }
  return detail::korn_over_strips(c, k, [&](int s, int col) {
    return cl[static_cast<std::size_t>(s)][static_cast<std::size_t>(col)];
  });
}

STORESEP_DECL critical_mach_estimate estimate_critical_mach(const aircraft_configuration& c,
                                                            double section_lift_coefficient,
                                                            const korn_parameters& k) {
  c.validate();
  return detail::korn_over_strips(c, k, [&](int, int) { return section_lift_coefficient; });
}

STORESEP_DECL std::optional<std::string> compressibility_warning(const critical_mach_estimate& e, double mach) {
  if (!(mach > e.mach_critical)) return std::nullopt;
  // One text for the library's run_result::warnings and the case runner's output.
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "M " << mach << " exceeds the configuration's estimated critical Mach "
     << std::setprecision(3) << e.mach_critical << " (surface '" << e.governing_surface << "', span station "
     << std::setprecision(2) << e.governing_eta
     << "; Korn's equation with simple sweep): the method (report 002: vortex lattice with the "
        "Prandtl-Glauert rule) is valid only below it; results are outside its validity";
  return os.str();
}

}  // namespace storesep::aero::aircraft
