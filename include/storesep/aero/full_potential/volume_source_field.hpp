#pragma once
/// @file
/// Issue 11 stage 4 (the coupled method's flowfield): the velocity of the volume potential
/// φ_vol = ∭ G K dV (report 000 eq. 4, its field-source term; volume_integral.hpp) of a solved
/// field–panel coupling, as a cheap lookup anywhere in the solver's frame S (U∞ = 1 along +x_S,
/// lengths in metres). The panels' part of the perturbation comes from the panel method
/// (panel_flowfield.hpp); field_panel_flowfield.hpp adds the two.
///
/// Frames and units. The volume integral's box is in Göthert-stretched coordinates
/// q = (x_S/β, y_S, z_S) (box_grid.hpp), its kernel Laplace's there, and G the source density per
/// stretched volume, so φ_vol(q) = Σ_j G_j W(q − q_j) [freestream units × m]. The physical
/// perturbation velocity in S is (∂φ/∂ξ / β, ∂φ/∂y, ∂φ/∂z) [freestream units].
///
/// Inside the box: the gradient of the cell potential by fourth-order differences at the cell
/// centres, interpolated by tricubic Lagrange polynomials on the 4 × 4 × 4 centres around the
/// point (extrapolated into the outer half cell), so the lookup adds O(h⁴) to the cell-constant
/// representation's own O(h²) error in the smooth part. φ_vol is only C¹ where G jumps (a
/// shock's sources): there the differences are first order. (Central differences with trilinear
/// interpolation were tried first: 2.5–4× the error of `potential_at` on the blob below.)
/// Measured against the exact field of a Gaussian source (σ/h 2.4 → 4.8; tests/
/// aero_full_potential/volume_source_field_test.cpp): 4.6 % → 0.95 % of the peak velocity,
/// where `volume_integral::potential_at` (closed-form near field + tricubic far part) gives
/// 5.7 % → 1.2 %.
///
/// Outside the lookup region (the box less its outer half cells, i.e. beyond the outer cells'
/// centres, and everywhere outside the box): the direct sum over the source cells,
/// `volume_direct_sum` below, the SAME evaluation field_panel_solver uses for its centroids there
/// (one formula for the solver's u_vol and the flowfield's). Each cell contributes its closed-form
/// box gradient within `near_cells` cells (exact for the cell-constant sources) and the point
/// source beyond (the cells are cubes in ξ, whose quadrupole vanishes: the point form errs by
/// O((h/d)⁴)); cells are grouped in blocks of 4 × 4 × 4, and a block farther than 4 of its
/// half-diagonals answers with its own multipole to the quadrupole (each cell's second moment
/// V h²/12 included), a relative error of about (1/4)³ of that block's distant contribution.
/// Why not the box's quadrupole (the previous form): about the box centre its error falls only as
/// (a/r)³ with a the box's half-diagonal, so at the face (r ≈ a) it jumped by several % where
/// sources lie near the face (the blob test below: 2.7 % at 1.8 a, the face ~6 %). The direct sum
/// near the box is dearer (measured below), but points outside the lookup are rare: the default
/// case box holds the store's path with a 1 m margin.
/// Continuity at the lookup's edge (tests/aero_full_potential/volume_source_field_test.cpp,
/// "[volume_field]"): the lookup's interpolation error against the exact cell-source field, a
/// fraction of the lookup's O(h²) error (measured there).
/// Cost: 106 ns a point (64 gradient nodes) against `potential_at`'s 90 µs, set-up one pass
/// over the cells (benchmarks/aero_full_potential_flowfield_bench.cpp, BM_VolumeSourceFieldLookup);
/// memory 24 bytes a cell plus 32 bytes a source cell. The direct sum: one pass over the blocks
/// plus the cells of the near blocks (tens of µs a point at 10⁴ source cells). Immutable after construction and cheap to copy (a shared_ptr):
/// queries are thread-safe.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "storesep/aero/full_potential/volume_integral.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::full_potential {

/// ∇_ξ φ_vol by the direct sum over a box's source cells (the file comment, "Outside"):
/// closed-form cell gradients within `near_cells` largest spacings, point sources beyond, and
/// 4 × 4 × 4 blocks by their own quadrupole expansion beyond 4 block half-diagonals. Immutable;
/// thread-safe queries. Used by volume_source_field outside its lookup and by
/// field_panel_solver for its centroids there.
class volume_direct_sum {
 public:
  volume_direct_sum() = default;
  /// @throws invalid_input naming "volume_field.source" (size, finiteness) or ".near_cells" (< 2).
  STORESEP_DECL volume_direct_sum(const cartesian_box& box, std::span<const double> source, double near_cells = 6.0);
  /// ∂φ/∂(ξ, y, z) at a stretched point q (anywhere; exact for the cell-constant sources up to the
  /// point form's and the block expansion's truncation).
  STORESEP_DECL Eigen::Vector3d gradient(const Eigen::Vector3d& q) const;
  bool empty() const { return cells_.empty(); }

 private:
  struct block {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), dipole = Eigen::Vector3d::Zero();
    Eigen::Matrix3d quadrupole = Eigen::Matrix3d::Zero();
    double monopole = 0.0, radius = 0.0;
    int first = 0, count = 0;  ///< its cells in cells_
  };
  struct cell {
    Eigen::Vector3d centre;
    double source;  ///< G [1/m]
  };
  Eigen::Vector3d spacing_ = Eigen::Vector3d::Ones();
  double volume_ = 1.0, near_ = 0.0;
  std::vector<block> blocks_;
  std::vector<cell> cells_;
};

class volume_source_field {
 public:
  /// An empty field (no sources: zero velocity everywhere).
  volume_source_field() = default;
  /// From a box's sources and the cell potential `integral.compute_cell_potential` gave for
  /// them; `stretch` = β of the box's x (ξ = x/β), in (0, 1].
  /// @throws invalid_input naming "volume_field.source", ".cell_potential" or ".stretch".
  /// `near_cells`: the direct sum's closed-form radius (volume_direct_sum; field_panel_settings'
  /// `near_cells`, 6 by default).
  STORESEP_DECL volume_source_field(const volume_integral& integral, std::span<const double> source,
                                    std::span<const double> cell_potential, double stretch, double near_cells = 6.0);

  /// The physical perturbation velocity ∇φ_vol at a point of S [freestream units].
  STORESEP_DECL Eigen::Vector3d velocity(const Eigen::Vector3d& p_S) const;
  /// Whether the point of S lies inside the box.
  STORESEP_DECL bool in_box(const Eigen::Vector3d& p_S) const;
  /// Whether the lookup answers at the point of S (inside the box, between the outer cells'
  /// centres on every axis); else the direct sum.
  STORESEP_DECL bool in_lookup(const Eigen::Vector3d& p_S) const;
  /// Q = Σ G V (the sources' total, stretched volume).
  double total_source() const { return d_ ? d_->monopole : 0.0; }
  bool empty() const { return !d_; }

 private:
  struct data {
    cartesian_box box;
    double beta = 1.0;
    std::vector<Eigen::Vector3d> gradient;  ///< ∂φ/∂(ξ, y, z) per cell centre
    volume_direct_sum direct;               ///< outside the lookup
    double monopole = 0.0;
  };
  std::shared_ptr<const data> d_;
};

}  // namespace storesep::aero::full_potential

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/full_potential/impl/volume_source_field.ipp"
#endif
