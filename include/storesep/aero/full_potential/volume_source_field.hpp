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
/// Outside the box: the sources' multipole expansion about the box centre to the quadrupole,
/// with each cell's own second moment V h_a²/12 (a uniform cell is not a point):
///   φ = −(1/4π) [Q/r + D·r/r³ + ½ Σ M_ab (3 r_a r_b − r² δ_ab)/r⁵],
/// Q = Σ G V, D = Σ G V s, M_ab = Σ G V (s_a s_b + δ_ab h_a²/12), s = q_j − c. Its relative
/// error falls as (a/r)³ with a the box's half-diagonal; continuity at the box face is therefore
/// only as good as the sources are small near the faces — the coupling's box must hold the
/// region where the flow is nonlinear (the driver's choice, field_panel_solver.hpp).
///
/// Cost: 106 ns a point (64 gradient nodes) against `potential_at`'s 90 µs, set-up one pass
/// over the cells (benchmarks/aero_full_potential_flowfield_bench.cpp, BM_VolumeSourceFieldLookup);
/// memory 24 bytes a cell. Immutable after construction and cheap to copy (a shared_ptr):
/// queries are thread-safe.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "storesep/aero/full_potential/volume_integral.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::full_potential {

class volume_source_field {
 public:
  /// An empty field (no sources: zero velocity everywhere).
  volume_source_field() = default;
  /// From a box's sources and the cell potential `integral.compute_cell_potential` gave for
  /// them; `stretch` = β of the box's x (ξ = x/β), in (0, 1].
  /// @throws invalid_input naming "volume_field.source", ".cell_potential" or ".stretch".
  STORESEP_DECL volume_source_field(const volume_integral& integral, std::span<const double> source,
                                    std::span<const double> cell_potential, double stretch);

  /// The physical perturbation velocity ∇φ_vol at a point of S [freestream units].
  STORESEP_DECL Eigen::Vector3d velocity(const Eigen::Vector3d& p_S) const;
  /// Whether the point of S lies inside the box (else the multipole expansion answers).
  STORESEP_DECL bool in_box(const Eigen::Vector3d& p_S) const;
  /// Q = Σ G V (the sources' total, stretched volume).
  double total_source() const { return d_ ? d_->monopole : 0.0; }
  bool empty() const { return !d_; }

 private:
  struct data {
    cartesian_box box;
    double beta = 1.0;
    std::vector<Eigen::Vector3d> gradient;  ///< ∂φ/∂(ξ, y, z) per cell centre
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), dipole = Eigen::Vector3d::Zero();
    Eigen::Matrix3d quadrupole = Eigen::Matrix3d::Zero();
    double monopole = 0.0;
  };
  std::shared_ptr<const data> d_;
};

}  // namespace storesep::aero::full_potential

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/full_potential/impl/volume_source_field.ipp"
#endif
