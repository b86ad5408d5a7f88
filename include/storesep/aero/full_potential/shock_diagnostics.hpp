#pragma once
/// @file
/// Issue 11 stage 2 "Diagnostics" (the design brief §5, pitfall P4): the supersonic region and
/// the shocks of a solved `field_solver` or `band_field` (the coupled method's field), and the
/// full potential's validity warning. The shock search works on a lattice of cell Mach numbers
/// (`locate_shocks`), which both solvers fill.
///
/// The local Mach number of a control volume: the wall fit's (`field_solver::surface`) for a
/// cut one — its centred velocity is first order and high (field_solver.hpp: 1.04 against the
/// wall's 0.95 on the sphere at M 0.55, R/8) — and the centred velocity's for the others.
/// Merged slivers take their host's.
///
/// Shock Mach M_s (the definition): the freestream is along +x, so a shock is a compression
/// along x: on each grid line along x, each pair of neighbouring fluid cells (i, i + 1) with
/// M_i > 1 ≥ M_{i+1} is a supersonic→subsonic transition, and its M_s is the largest M over
/// the supersonic cells of the same run within `upstream_cells` cells before it (a captured
/// shock is smeared over two or three cells: the last supersonic cell may sit inside the
/// jump). A smooth (shock-free) recompression gives M_s → 1 as h → 0; a shock gives its
/// upstream Mach. The report's M_s is the largest over all transitions; the downstream Mach
/// beside it (the smallest M within `upstream_cells` cells after the transition) checks the
/// jump: the isentropic potential shock keeps ρq (and the tangential velocity), so its M₂
/// solves the area–Mach relation A/A*(M₂) = A/A*(M_s) on the subsonic branch
/// (`potential_shock_downstream_mach`). It is below Rankine–Hugoniot's M₂ — the isentropic
/// jump is too strong, brief P4 — by 2.6 % at M_s 1.2 and 5.4 % at 1.3 (0.8201 against
/// 0.8422, 0.7432 against 0.7860).
///
/// Validity (P4): isentropic full potential puts the shock too strong and too far aft once
/// M_s ≳ 1.3 (the entropy jump grows as (M_s − 1)³, Crovato FPMdoc §1): `validity_warning`
/// says so, in the pattern of the linear methods' critical-Mach warning
/// (aero/aircraft/critical_mach.hpp).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/aero/full_potential/band_field.hpp"
#include "storesep/aero/full_potential/field_solver.hpp"
#include "storesep/core/error.hpp"

namespace storesep::aero::full_potential {

struct shock_diagnostic_settings {
  int upstream_cells = 3;              ///< the smear allowed for on either side of a transition
  double validity_shock_mach = 1.3;    ///< warn above this M_s (P4)

  void validate(const std::string& path) const {
    require(upstream_cells >= 1 && upstream_cells <= 16, path + ".upstream_cells", upstream_cells, "in [1, 16]");
    require(validity_shock_mach >= 1.0 && std::isfinite(validity_shock_mach), path + ".validity_shock_mach",
            validity_shock_mach, ">= 1");
  }
};

struct shock_report {
  double max_local_mach = 0.0;   ///< over all control volumes (cut ones: the wall's)
  int supersonic_cells = 0;      ///< control volumes with M > 1
  int transitions = 0;           ///< supersonic→subsonic pairs along x, all grid lines
  double shock_mach = 0.0;       ///< the largest M_s (0: no transition)
  double downstream_mach = 0.0;  ///< the smallest M just behind that transition
  Eigen::Vector3d shock_point = Eigen::Vector3d::Zero();  ///< the face between its two cells [m]
  double validity_shock_mach = 1.3;                       ///< the threshold it was judged against
  std::optional<std::string> warning;                     ///< when shock_mach > validity_shock_mach
};

/// The isentropic potential shock's downstream Mach number: the subsonic M₂ with
/// A/A*(M₂) = A/A*(M₁) (equal ρq), for M₁ ≥ 1; bisection to 1e-12.
inline double potential_shock_downstream_mach(double upstream_mach, double gamma = 1.4) {
  require(upstream_mach >= 1.0 && std::isfinite(upstream_mach), "shock.upstream_mach", upstream_mach, ">= 1");
  auto mass_flux = [gamma](double m) {  // ρq / (ρ* a*)
    return m * std::pow((gamma + 1.0) / 2.0 / (1.0 + 0.5 * (gamma - 1.0) * m * m), (gamma + 1.0) / (2.0 * (gamma - 1.0)));
  };
  const double target = mass_flux(upstream_mach);
  double lo = 0.0, hi = 1.0;
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (mass_flux(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The warning text when `r.shock_mach` exceeds its threshold, else nothing.
inline std::optional<std::string> validity_warning(const shock_report& r) {
  if (!(r.shock_mach > r.validity_shock_mach)) return std::nullopt;
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "full potential: shock Mach " << r.shock_mach << " (at x "
     << r.shock_point.x() << " m, y " << r.shock_point.y() << " m, z " << r.shock_point.z() << " m; local Mach up to "
     << r.max_local_mach << ", " << r.supersonic_cells << " supersonic cells) exceeds " << r.validity_shock_mach
     << ": isentropic full potential puts such a shock too strong and too far aft (the entropy jump, "
        "∝ (M_s − 1)³, is left out); results are outside its validity";
  return os.str();
}

/// The local Mach numbers of `solver`'s control volumes, per active index (see the file comment).
inline std::vector<double> control_volume_mach(const field_solver& solver) {
  const cut_cells& cells = solver.cells();
  const isentropic_gas gas{solver.settings().mach, solver.settings().gamma};
  std::vector<double> mach(static_cast<std::size_t>(solver.unknowns()));
  for (int a = 0; a < solver.unknowns(); ++a)
    mach[static_cast<std::size_t>(a)] = std::sqrt(gas.local_mach_squared(solver.velocity(a).squaredNorm()));
  const auto surface = solver.surface();  // cut_cells::walls() order
  for (std::size_t w = 0; w < surface.size(); ++w)
    mach[static_cast<std::size_t>(solver.active(cells.walls()[w].cell))] = surface[w].local_mach;
  return mach;
}

/// The shock figures of a lattice of local Mach numbers: `cell_mach` per box cell of `g` (its
/// layout i + n_x (j + n_y k)), negative where no fluid control volume is. Fills
/// `transitions`, `shock_mach`, `downstream_mach` and `shock_point` of `r` (the definition in
/// the file comment; both solvers' diagnostics use it).
inline void locate_shocks(const box_grid& g, const std::vector<double>& cell_mach, int upstream_cells, shock_report& r) {
  require(static_cast<int>(cell_mach.size()) == g.cell_count(), "shock_diagnostics.cell_mach", cell_mach.size(),
          "one Mach number per box cell (" + std::to_string(g.cell_count()) + ")");
  require(upstream_cells >= 1, "shock_diagnostics.upstream_cells", upstream_cells, ">= 1");
  const int nx = g.count(0), w = upstream_cells;
  std::vector<double> line(static_cast<std::size_t>(nx));  // M along the line, < 0 off the fluid
  for (int k = 0; k < g.count(2); ++k)
    for (int j = 0; j < g.count(1); ++j) {
      for (int i = 0; i < nx; ++i) line[static_cast<std::size_t>(i)] = cell_mach[static_cast<std::size_t>(g.index(i, j, k))];
      for (int i = 0; i + 1 < nx; ++i) {
        const double up = line[static_cast<std::size_t>(i)], down = line[static_cast<std::size_t>(i + 1)];
        if (!(up > 1.0 && down >= 0.0 && down <= 1.0)) continue;
        ++r.transitions;
        double ms = up;
        for (int b = i - 1; b >= 0 && b > i - w && line[static_cast<std::size_t>(b)] > 1.0; --b)
          ms = std::max(ms, line[static_cast<std::size_t>(b)]);
        if (ms <= r.shock_mach) continue;
        double m2 = down;
        for (int b = i + 2; b < nx && b <= i + w && line[static_cast<std::size_t>(b)] >= 0.0; ++b)
          m2 = std::min(m2, line[static_cast<std::size_t>(b)]);
        r.shock_mach = ms;
        r.downstream_mach = m2;
        r.shock_point = 0.5 * (g.centre(i, j, k) + g.centre(i + 1, j, k));
      }
    }
}

/// Maximum local Mach, supersonic cells, the shock Mach and the validity warning of the
/// solver's current field.
inline shock_report shock_diagnostics(const field_solver& solver, const shock_diagnostic_settings& settings = {}) {
  settings.validate("shock_diagnostics");
  const std::vector<double> mach = control_volume_mach(solver);
  const box_grid& g = solver.cells().grid();
  shock_report r;
  r.validity_shock_mach = settings.validity_shock_mach;
  for (double m : mach) {  // per control volume (a merged sliver's cells share their host's)
    r.max_local_mach = std::max(r.max_local_mach, m);
    if (m > 1.0) ++r.supersonic_cells;
  }
  std::vector<double> cell_mach(static_cast<std::size_t>(g.cell_count()), -1.0);
  for (int c = 0; c < g.cell_count(); ++c) {
    const int a = solver.active(c);
    if (a >= 0) cell_mach[static_cast<std::size_t>(c)] = mach[static_cast<std::size_t>(a)];
  }
  locate_shocks(g, cell_mach, settings.upstream_cells, r);
  r.warning = validity_warning(r);
  return r;
}

/// The local Mach number per box cell of a band_field: the unknown cells' centred velocities
/// (the Mach numbers of band_field_diagnostics), −1 at the Dirichlet and interior cells.
inline std::vector<double> band_cell_mach(const band_field& field) {
  const isentropic_gas gas{field.settings().mach, field.settings().gamma};
  std::vector<double> mach(static_cast<std::size_t>(field.grid().cell_count()), -1.0);
  for (int a = 0; a < field.unknown_count(); ++a) {
    const int c = field.unknown_cell(a);
    mach[static_cast<std::size_t>(c)] = std::sqrt(gas.local_mach_squared(field.velocity(c).squaredNorm()));
  }
  return mach;
}

/// The same figures for the coupled method's field (band_field.hpp): its unknown cells are the
/// control volumes; the band (the body's and the wakes' cells) takes no part, so a shock is
/// found where it stands off the band by at least a cell.
inline shock_report shock_diagnostics(const band_field& field, const shock_diagnostic_settings& settings = {}) {
  settings.validate("shock_diagnostics");
  const std::vector<double> mach = band_cell_mach(field);
  shock_report r;
  r.validity_shock_mach = settings.validity_shock_mach;
  for (double m : mach) {
    r.max_local_mach = std::max(r.max_local_mach, m);
    if (m > 1.0) ++r.supersonic_cells;
  }
  locate_shocks(field.grid(), mach, settings.upstream_cells, r);
  r.warning = validity_warning(r);
  return r;
}

}  // namespace storesep::aero::full_potential
