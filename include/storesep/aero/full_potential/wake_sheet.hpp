#pragma once
/// @file
/// Issue 11 stage 2 (lifting bodies): the flat wake sheet of a half wing in the field box (the
/// design brief §5 stage 2 "Body and wake in the grid", P2: flat, steady), in the solver's frame
/// (U∞ = 1 along +x, y spanwise from the symmetry plane y = 0, z up).
///
/// The sheet lies in the plane z = `z`, which must be a node plane of the grid, from the trailing
/// edge x_te(y) downstream to the box face, for 0 ≤ y < `tip`. The chord line of each span
/// station (leading edge (x_le, z_le) to trailing edge (x_te, z)) tells the solver which side of
/// the wing a cell is on (the surface fit must not mix the two sides of a thin lifting section:
/// their potentials differ by the bound circulation). Stations are linear in y between the
/// entries (a straight-tapered wing needs the root and the tip).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "storesep/core/error.hpp"

namespace storesep::aero::full_potential {

/// The chord line of one span station [m].
struct wake_station {
  double y = 0.0;
  double x_leading = 0.0, z_leading = 0.0;
  double x_trailing = 1.0;  ///< the trailing edge, at the sheet's z
};

struct wake_sheet {
  double z = 0.0;    ///< the sheet's plane [m]
  double tip = 1.0;  ///< Γ = 0 for y ≥ tip [m]
  std::vector<wake_station> stations;  ///< increasing y, the first at y = 0

  void validate(const std::string& path) const {
    require(std::isfinite(z), path + ".z", z, "a finite height [m]");
    require(tip > 0.0 && std::isfinite(tip), path + ".tip", tip, "a positive semispan [m]");
    require(stations.size() >= 2, path + ".stations", stations.size(), "at least two span stations (root and tip)");
    require(stations.front().y == 0.0, path + ".stations[0].y", stations.front().y, "0 (the root, on the symmetry plane)");
    for (std::size_t k = 0; k < stations.size(); ++k) {
      const auto& s = stations[k];
      const std::string p = path + ".stations[" + std::to_string(k) + "]";
      if (k > 0) require(s.y > stations[k - 1].y, p + ".y", s.y, "above the previous station's y");
      require(s.x_trailing > s.x_leading, p + ".x_trailing", s.x_trailing, "aft of x_leading " + storesep::detail::to_text(s.x_leading));
    }
  }

  /// The station interpolated (or extrapolated from the last two) at |y|.
  wake_station at(double y) const {
    y = std::abs(y);
    std::size_t k = 1;
    while (k + 1 < stations.size() && stations[k].y < y) ++k;
    const wake_station &a = stations[k - 1], &b = stations[k];
    const double t = (y - a.y) / (b.y - a.y);
    return {y, a.x_leading + t * (b.x_leading - a.x_leading), a.z_leading + t * (b.z_leading - a.z_leading),
            a.x_trailing + t * (b.x_trailing - a.x_trailing)};
  }
  double trailing_edge(double y) const { return at(y).x_trailing; }
  /// Height of the chord line (the sheet aft of the trailing edge, z_le ahead of the nose).
  double chord_height(double x, double y) const {
    const wake_station s = at(y);
    const double t = std::clamp((x - s.x_leading) / (s.x_trailing - s.x_leading), 0.0, 1.0);
    return s.z_leading + t * (z - s.z_leading);
  }
};

}  // namespace storesep::aero::full_potential
