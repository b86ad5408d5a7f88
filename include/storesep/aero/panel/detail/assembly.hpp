#pragma once
/// @file
/// The influence-block fill of the Morino panel method (`panel_method.hpp`), reusable by the
/// moving-store solver: rows are the collocation points of one panel set (Dirichlet rows for
/// closed components, Neumann rows for thin ones), columns the doublet unknowns of another
/// (or the same) set with their wakes folded in by the Kutta condition μ_w = μ_upper − μ_lower,
/// plus the source block. Report 000 eqs. 10–12 (G = 0); design brief §5 stage 1.

#include <Eigen/Core>
#include <vector>

#include "storesep/aero/panel/influence.hpp"
#include "storesep/aero/panel/surface_mesh.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::panel::detail {

/// One flat wake strip (a, b, b − L x̂, a − L x̂) behind a trailing-edge segment, in the frame of
/// the kernels; its doublet is μ_upper − μ_lower (lower = −1: a thin sheet, μ_w = μ_upper).
struct wake_strip {
  panel_geometry geometry;
  int upper = -1;  ///< panel index in its set
  int lower = -1;
};

/// A mesh prepared for the fill: panels in the kernels' (Göthert-stretched) frame, the
/// physical geometry, the flow-tangency weights and the wakes.
struct influence_set {
  double beta = 1.0;                          ///< √(1 − M²)
  std::vector<panel_geometry> stretched;      ///< per panel, x' = x/β
  std::vector<panel_geometry> physical;       ///< per panel, A axes
  std::vector<Eigen::Vector3d> weight;        ///< w = (n_x/β, n_y, n_z): the physical normal velocity is q'·w
  std::vector<char> thin;                     ///< 1: doublet sheet (Neumann row, no source)
  std::vector<char> on_store;                 ///< 1: moves with the store (report 000 eq. 8)
  std::vector<wake_strip> wakes;              ///< trailing-edge segments, components in order
  std::vector<std::vector<int>> wakes_of;     ///< per panel: the wakes it is the upper or lower panel of
  std::size_t size() const { return stretched.size(); }
};

/// 20 × the largest side of the mesh's bounding box [m].
STORESEP_DECL double default_wake_length(const surface_mesh& mesh);

/// Builds the set of a mesh at Mach `mach` (β = √(1 − M²)); wake_length 0: the default.
STORESEP_DECL influence_set make_influence_set(const surface_mesh& mesh, double mach, double wake_length);

/// Fills rows [row_begin, row_begin + doublet.rows()) of `rows` against columns
/// [col_begin, col_begin + doublet.cols()) of `cols`:
///  - Dirichlet row (closed panel i, collocation at its centroid, inner side):
///    doublet(r, c) = φ_μ of panel j (+ its wakes, ±), source(r, c) = φ_σ of panel j;
///    the self term (same_set and i == j) is −½;
///  - Neumann row (thin panel i): doublet(r, c) = ∇φ_μ·w_i (+ wakes), source(r, c) = ∇φ_σ·w_i.
/// Thin columns have no source (0). Parallel over rows (bit-identical for any `threads`).
STORESEP_DECL void fill_influence(const influence_set& rows, int row_begin, const influence_set& cols, int col_begin,
                                  bool same_set, double far_field_factor, int threads,
                                  Eigen::Ref<Eigen::MatrixXd> doublet, Eigen::Ref<Eigen::MatrixXd> source);

/// The influence of each wake strip's doublet alone (unit μ_w) at the rows of `rows` (the
/// pressure-Kutta correction's columns): Dirichlet rows φ_μ, Neumann rows ∇φ_μ·w.
STORESEP_DECL void fill_wake_influence(const influence_set& rows, const influence_set& wakes_from,
                                       double far_field_factor, int threads, Eigen::Ref<Eigen::MatrixXd> out);

/// Least-squares surface gradient of a panel quantity in the panel's plane:
/// ∇_s f_i ≈ Σ_k weight[k] f_{index[k]} + self_weight f_i (first ring of `neighbours`, never
/// across a −1 edge; the second ring joins when the first does not span the plane).
struct gradient_stencil {
  std::vector<int> index;
  std::vector<Eigen::Vector3d> weight;
  Eigen::Vector3d self_weight = Eigen::Vector3d::Zero();

  template <class Vector>
  Eigen::Vector3d apply(const Vector& f, int self) const {
    Eigen::Vector3d g = self_weight * f[self];
    for (std::size_t k = 0; k < index.size(); ++k) g += weight[k] * f[index[k]];
    return g;
  }
};

/// One stencil per panel, in the geometry `panels` (the kernels' frame).
STORESEP_DECL std::vector<gradient_stencil> surface_gradient_stencils(const surface_mesh& mesh,
                                                                      const std::vector<panel_geometry>& panels);

}  // namespace storesep::aero::panel::detail

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/panel/impl/assembly.ipp"
#endif
