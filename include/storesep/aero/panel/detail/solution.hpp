#pragma once
/// @file
/// The solution formulas of the Morino panel method (panel_method.hpp's file comment) shared by
/// `panel_method` and the moving-store solver (`aircraft_store_system`, moving_store.hpp), so
/// that both compute the sources, wake doublets, surface velocities, pressures and thin-sheet
/// loads with the same arithmetic: the σ' coupling of Göthert's rule (report 000 eq. 7 with the
/// stretched frame), q = V_rel + u(∇'μ + σ' n'), the quasi-steady Bernoulli Cp (isentropic when
/// M > 0) and the Kutta–Joukowski ring-edge loads of thin sheets.
/// Each function works on one panel set (its `influence_set`, gradient stencils and source
/// scales); `offset` and `wake_offset` place the set's panels and wakes in a combined solution.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/panel/detail/assembly.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/parallel_for.hpp"

namespace storesep::aero::panel::detail {

/// The isentropic pressure coefficient from the incompressible bracket (|V_rel|² − |q|²)/V∞²
/// at Mach `mach` (γ = 1.4; the bracket itself at M = 0; 0 below the vacuum limit's base).
STORESEP_DECL double isentropic_pressure(double mach, double bracket);

/// 1/(n'·w) per panel: σ' = (−V_rel·n − w·∇'μ)/(n'·w).
STORESEP_DECL std::vector<double> source_scales(const influence_set& set);

/// σ' without the coupling term (thin: 0). `added` (3 × panels, physical A axes, or null): an
/// external air velocity at each centroid (panel_method::solve's volume-source velocity), added
/// to V_rel in the tangency; null keeps the arithmetic of the onset alone.
STORESEP_DECL Eigen::VectorXd base_sources(const influence_set& set, const std::vector<double>& source_scale,
                                           const onset_flow& onset, const Eigen::Matrix3Xd* added = nullptr);

/// r0 = (V_rel + added)·n on Neumann (thin) rows, 0 elsewhere: the right-hand side is −S s0 − r0.
STORESEP_DECL Eigen::VectorXd neumann_onset(const influence_set& set, const onset_flow& onset,
                                            const Eigen::Matrix3Xd* added = nullptr);

/// σ' = s0 − (w·∇'μ)/(n'·w) on closed panels when `coupled` (M > 0), else s0.
STORESEP_DECL Eigen::VectorXd coupled_sources(const influence_set& set, const std::vector<gradient_stencil>& gradient,
                                              const std::vector<double>& source_scale, bool coupled,
                                              const Eigen::VectorXd& s0, const Eigen::VectorXd& mu);

/// μ_w = μ_upper − μ_lower per wake strip (thin sheets: μ_upper).
STORESEP_DECL Eigen::VectorXd wake_doublets(const influence_set& set, const Eigen::VectorXd& mu);

/// Per panel edge: the index of the wake shed there (the mesh's own wake order), or −1; or
/// `junction_edge` (−2) on a thin sheet's root edge that lies on its host's mesh line (the
/// fin–body junction, paneling.hpp; the edges of `junction_edges`, junctions.hpp): its bound
/// vortex continues into the host as the jump of the host's μ across the root line, whose load
/// the host's surface pressure carries, so the edge gets no Kutta–Joukowski load of its own.
inline constexpr int junction_edge = -2;
STORESEP_DECL std::vector<std::array<int, 4>> trailing_edge_wakes(const surface_mesh& mesh);

struct panel_pressure {
  Eigen::Vector3d velocity;  ///< the air's velocity relative to the surface
  double cp, cp_linear;
};

/// Closed panel j of the set: q = V_rel + u(∇'μ + σ' n'), Cp from the quasi-steady Bernoulli
/// bracket (isentropic at M > 0), the linear −2 V_rel·u/V∞²; `mu` the set's doublets. With
/// `added` (non-null: the external velocity u_add at this centroid) the perturbation is
/// u + u_add in q and in the linear Cp; the bracket keeps |V_rel|².
STORESEP_DECL panel_pressure closed_panel_pressure(const influence_set& set, const gradient_stencil& gradient,
                                                   const aircraft::gothert_frame& frame, double mach, std::size_t j,
                                                   const Eigen::VectorXd& mu, double source, const onset_flow& onset,
                                                   double v2, const Eigen::Vector3d* added = nullptr);

/// Thin sheets of the set: the mean air velocity at each centroid (V_rel + the physical
/// perturbation of every singularity, `stretched_velocity(x')` in the kernels' frame) into
/// `out.surface_velocity`, and the load ΔCp from the Kutta–Joukowski force on the ring edges,
/// F = ρ V_e × Γ_e with Γ_e = μ_i − μ_across (0 across a free edge, μ_w across the trailing
/// edge; none on a junction edge), shared half and half by the two panels of an edge: ΔCp_i = F_i·n_i/(q A_i); with the
/// mean velocity in `pressure_coefficient`, with V_rel in `pressure_coefficient_linear`.
/// `te`: trailing_edge_wakes(mesh). The centroid velocities run on `threads` threads
/// (bit-identical for any count). `added` (3 × the set's panels, or null): the external
/// velocity at each centroid, added to the mean velocity (so to the edge loads); the linear
/// load keeps V_rel.
template <class StretchedVelocity>
void thin_sheet_loads(const surface_mesh& mesh, const influence_set& set, const std::vector<std::array<int, 4>>& te,
                      const aircraft::gothert_frame& frame, const onset_flow& onset, double v2, int threads,
                      Eigen::Index offset, Eigen::Index wake_offset, StretchedVelocity&& stretched_velocity,
                      panel_solution& out, const Eigen::Matrix3Xd* added = nullptr) {
  std::vector<std::size_t> thin;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set.thin[i]) thin.push_back(i);
  if (thin.empty()) return;
  Eigen::Matrix3Xd v_rel(3, static_cast<Eigen::Index>(set.size()));
  parallel_for(static_cast<std::ptrdiff_t>(thin.size()), threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t t = begin; t < end; ++t) {
      const std::size_t i = thin[static_cast<std::size_t>(t)];
      const Eigen::Index local = static_cast<Eigen::Index>(i);
      v_rel.col(local) = onset.relative_velocity(set.physical[i].centroid, set.on_store[i] != 0);
      out.surface_velocity.col(offset + local) =
          v_rel.col(local) + frame.to_physical_velocity(stretched_velocity(set.stretched[i].centroid));
      if (added) out.surface_velocity.col(offset + local) += added->col(local);
    }
  }, 1);
  for (std::size_t i : thin) {
    const auto& q = mesh.panels[i];
    const int corners = q[3] < 0 ? 3 : 4;
    const Eigen::Index c = offset + static_cast<Eigen::Index>(i);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), force_linear = Eigen::Vector3d::Zero();
    for (int k = 0; k < corners; ++k) {
      const Eigen::Vector3d dl = mesh.vertices[static_cast<std::size_t>(q[static_cast<std::size_t>((k + 1) % corners)])] -
                                 mesh.vertices[static_cast<std::size_t>(q[static_cast<std::size_t>(k)])];
      const int j = mesh.neighbours[i][static_cast<std::size_t>(k)];
      const int wake = te[i][static_cast<std::size_t>(k)];
      if (wake == junction_edge) continue;
      const bool shared = j >= 0 && set.thin[static_cast<std::size_t>(j)];
      const double across = shared ? out.doublet[offset + j] : wake >= 0 ? out.wake_doublet[wake_offset + wake] : 0.0;
      const double gamma = (shared ? 0.5 : 1.0) * (out.doublet[c] - across);
      const Eigen::Vector3d v_edge =
          shared ? Eigen::Vector3d(0.5 * (out.surface_velocity.col(c) + out.surface_velocity.col(offset + j)))
                 : Eigen::Vector3d(out.surface_velocity.col(c));
      force += gamma * dl.cross(v_edge);
      force_linear += gamma * dl.cross(Eigen::Vector3d(v_rel.col(static_cast<Eigen::Index>(i))));
    }
    const double scale = 2.0 / (v2 * set.physical[i].area);
    out.pressure_coefficient[c] = scale * force.dot(set.physical[i].normal);
    out.pressure_coefficient_linear[c] = scale * force_linear.dot(set.physical[i].normal);
  }
}

}  // namespace storesep::aero::panel::detail

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/panel/impl/solution.ipp"
#endif
