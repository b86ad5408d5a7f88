#pragma once
/// @file
/// The vortex lattice of the wing and pylon (report 002, "Wing-Pylon": "the elementary vortex
/// strengths ... are obtained from the solution to a set of simultaneous equations that result
/// from applying the flow tangency conditions at control points").
///
/// Horseshoe vortices, one per panel (`lattice_mesh.hpp`), unknown circulations Γ_j. All
/// surfaces (wing and pylon, both sides) are in one system, so the wing–pylon interference is
/// complete. The influence matrix
///   A_ij = w_i · q_j(P_i),   w_i = (n_x/β, n_y, n_z)_i      (`compressibility.hpp`)
/// is assembled in the Göthert-stretched frame and depends on the geometry and the Mach number
/// only: it is LU-factorised once per Mach number; every flight condition (V∞, α, β) is a new
/// right-hand side.
///
/// Cores (rational, `detail/singularity_kernels.hpp`; relative error (r_c/h)⁴ at distance h):
///  - trailing legs: one core per spanwise NODE LINE, r_c = core_fraction × the smallest y–z
///    width of all strips that share the line (both neighbours, every row, every surface and
///    side whose legs coincide with it: the pylon root on the wing, the two roots of a mirrored
///    wing). Coincident legs of neighbouring horseshoes then have identical kernels, so their
///    circulations Γ_k − Γ_{k+1} cancel exactly as for singular filaments. (With a core per
///    PANEL, a narrow strip's control point sat inside the wide neighbour's core; the
///    uncancelled difference of the two cores is a velocity ∝ Γ, not ∝ ΔΓ: −7 % lift slope on a
///    cosine-spaced 16×40 clipped delta, growing with refinement.) A control point is at least
///    half its strip's width h from any leg, the leg core at most f × that width: the leg's
///    velocity there is off by (r_c/h)⁴ ≤ (2f)⁴ = 1.6e-3 at f = 0.1 (1.6e-7 at f = 0.01);
///  - bound segment: core_fraction × the smaller of its panel's stretched chord and span (no
///    bound segment coincides with another; the nearest control point is half a chord away).
/// Images of wing horseshoes keep their originals' cores (coincident image legs again share one).
///
/// Wing–fuselage interference by images (report 002, "Wing-Fuselage Interference"): for a
/// circular fuselage whose axis is parallel to x_A, each wing horseshoe (kind `wing`, both
/// sides) gets an image horseshoe of circulation −Γ_j whose ends are the ends' inverse points
/// in the fuselage cross-section at the bound vortex's station, y–z offset d → (a²/|d|²) d
/// (Milne-Thomson circle theorem for the trailing legs). Implemented: one fuselage, wing
/// horseshoes. Not implemented: images of pylon vortices or of thickness sources, and
/// noncircular fuselages (report 002's equivalence-rule method).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <vector>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
#include "storesep/aero/aircraft/lattice_mesh.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/parallel_for.hpp"
#include "storesep/geometry/lifting_surface.hpp"
#include "storesep/geometry/placed_body.hpp"

namespace storesep::aero::aircraft {

/// Horseshoe elements (stretched) and their map to the unknown circulations.
struct horseshoe_system {
  detail::horseshoe_elements elements;
  std::vector<int> owner;     ///< unknown j of element k
  std::vector<double> sign;   ///< +1 for a panel's own horseshoe, −1 for an image
  Eigen::Index unknowns = 0;  ///< = number of panels
  Eigen::Index images = 0;    ///< number of image elements (after the panels' own)
};

/// Core radius of panel p's bound vortex in the stretched frame [m].
STORESEP_DECL double bound_core_radius(const lattice_panel& p, const gothert_frame& frame,
                                       double core_fraction);

/// Disjoint sets (union–find) over indices 0..n−1; the representative is the smallest index.
struct disjoint_sets {
  std::vector<int> parent;
  explicit disjoint_sets(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
  }
  int find(int i) {
    while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
  }
};

/// Joins the points of the y–z plane that lie within `tolerance` [m] of each other (sort by y).
STORESEP_DECL void join_coincident(const std::vector<Eigen::Vector2d>& points, double tolerance, disjoint_sets& sets);

/// Trailing-leg core radii [m] of the A and B ends of every panel (see the file comment): one
/// value per node line, f × the smallest y–z strip width among the strips meeting on the line.
STORESEP_DECL std::vector<Eigen::Vector2d> leg_core_radii(const std::vector<lattice_panel>& panels, double core_fraction);

/// Inverse point of `point` in the circle of radius `a` around the axis through `centre`
/// (axis ∥ x): the y–z offset d becomes (a²/|d|²) d; x is kept.
STORESEP_DECL Eigen::Vector3d fuselage_image_point(const Eigen::Vector3d& point, const Eigen::Vector3d& centre,
                                                   double a);

/// Builds the horseshoes of `panels` and, when `fuselage` is given (axis ∥ x_A), the images of
/// the wing horseshoes whose bound-vortex station lies on the fuselage.
STORESEP_DECL horseshoe_system build_horseshoes(const std::vector<lattice_panel>& panels,
                                                const std::vector<geometry::lifting_surface>& surfaces,
                                                const geometry::placed_body* fuselage,
                                                const gothert_frame& frame, double core_fraction);

/// A_ij = w_i · Σ_{k: owner k = j} sign_k q_k(P_i), the normal velocity at control point i per
/// unit Γ_j (physical, i.e. with the Göthert weights). Written once into the returned matrix,
/// which `aircraft_model` then factorises in place; filled on all cores in tiles of 32 rows,
/// bit-identical for any thread count (core/parallel_for.hpp).
STORESEP_DECL Eigen::MatrixXd influence_matrix(const horseshoe_system& h,
                                               const std::vector<lattice_panel>& panels,
                                               const gothert_frame& frame);

}  // namespace storesep::aero::aircraft

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/aircraft/impl/vortex_lattice.ipp"
#endif
