#pragma once
/// @file
/// Thickness of the wing and pylon by source panels narrow in the streamwise direction
/// (report 002, "Wing-Pylon": "finite length source panels, which are narrow in the streamwise
/// direction, represent the wing thickness effect").
///
/// Linear theory: a planar source sheet of strength q (volume flux per area) has the normal
/// velocity ±q/2 on its two sides, and tangency on the surfaces ±z_t(x) needs
/// ±U dz_t/ds, so q = 2 U dz_t/ds (U = u∞·ĉ the freestream component along the chord; Katz &
/// Plotkin ch. 5). Each lattice panel's strip of the sheet is lumped into one line source along
/// the panel's mid-chord line with density m = q Δs = 2 U Δz_t per unit span (exactly the
/// integral of the sheet across the panel, so the sources of a closed section sum to zero). In
/// the Göthert frame the chordwise width becomes Δs' and m' = 2 U Δz_t Δs'/Δs. The line's
/// core radius δ = Δs'/(2π) makes its peak normal velocity m'/(4πδ) equal to the sheet's q/2,
/// so the field is the sheet's at distances beyond about one panel width and stays bounded
/// nearer. Panels with Δz_t = 0 carry no source.
/// The sources' normal velocity at every lattice control point enters the tangency right-hand
/// side (a planar surface's own sources induce none on itself; the pylon's do on the wing and
/// the wing's on the pylon).

#include <Eigen/Core>
#include <numbers>
#include <vector>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
#include "storesep/aero/aircraft/lattice_mesh.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::aircraft {

struct thickness_source_system {
  detail::line_source_elements elements;  ///< stretched frame
  Eigen::MatrixXd unit_strength;          ///< m' per unit u∞ = x̂, ŷ, ẑ (columns) [m]
  std::vector<int> panel;                 ///< lattice panel of each element
};

STORESEP_DECL thickness_source_system build_thickness_sources(const std::vector<lattice_panel>& panels,
                                                              const gothert_frame& frame);

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/thickness_sources.ipp"
#endif
