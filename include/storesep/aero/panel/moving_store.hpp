#pragma once
/// @file
/// The panel method of an aircraft and a store that moves relative to it (design brief
/// `full_potential.md` §5, stage 1's moving store; report 000 eq. 8 for the store's tangency
/// condition): the unknowns are the aircraft's doublets, then the store's, and the Morino
/// system of the merged configuration (panel_method.hpp) is split in blocks
///
///     [ L_aa  L_as ] [μ_a]   [b_a]        L_xy = C_xy − S_xy D_y G_y  (M > 0: the Göthert
///     [ L_sa  L_ss ] [μ_s] = [b_s]                source–doublet coupling of panel_method.hpp)
///
/// with exactly the merged solver's entries (detail/assembly.hpp's fill, block by block; wakes
/// folded into their own set's columns; one wake length for both sets, `wake_length()`).
///
/// Once, in the constructor:
///  - L_aa, S_aa (aircraft on aircraft) and the LU of L_aa;
///  - L_ss, S_ss (store on store) at the reference attitude (the carriage's) and their LU.
/// Per pose (`solve`):
///  - the store mesh placed in A, its influence set and gradient stencils: O(n_s);
///  - the cross blocks L_as, S_as, L_sa, S_sa: 2 n_a n_s kernel evaluations (the dominant cost);
///  - L_ss, S_ss again only where they depend on the pose: they are invariant under a
///    translation of the store, and under a rotation only when M = 0 and the store sheds no
///    wake. A rotation changes them when M > 0 (Göthert's stretch is along x_A, not x_B: the
///    stretched store changes shape) or when the store has trailing edges (the wakes trail
///    along −x_A, fixed in A): then n_s² evaluations more, but no new factorisation;
///  - GMRES (restarted, modified Gram–Schmidt with Givens rotations; Saad, "Iterative Methods
///    for Sparse Linear Systems", 2nd ed., Alg. 6.9 and §9.3.2) on the whole system, to
///    `iteration.tolerance` in the relative residual, right-preconditioned by the block lower
///    triangle M = [L_aa 0; L_sa L_ss(ref)] (block Gauss–Seidel, Saad §9.2: half the iterations of
///    the block diagonal, which it replaced: 6 and 7 against 11 and 12 in the benchmark below),
///    started from M⁻¹ b (history-free: the same pose gives the same bits whatever was solved
///    before). Per iteration the two cross-block products and one solve pair with each LU: the
///    diagonal blocks are never multiplied, L M⁻¹ v = [v_a + L_as z_s; v_s + ΔL_ss z_s] with
///    ΔL_ss = L_ss − L_ss(ref) (zero unless the store block was rebuilt); the stopping test is
///    confirmed with the true product L μ. The products run over row chunks on `threads` threads
///    (bit-identical for any count). The tolerance stays 1e-12 (the merged solve's equal, below);
///    with the exact diagonal blocks the iteration count is set by the aircraft–store coupling alone;
///  - the strengths, surface velocities and pressures as panel_method::solve gives them
///    (the same functions, detail/solution.hpp).
/// The pose's blocks (~90 MB at 3,000 panels) live in a `workspace` the caller owns, one per
/// trajectory, reused from pose to pose (fresh pages cost 15 % of a pose); the fill overwrites
/// every entry, so a reused workspace gives the bits of a fresh one.
/// Measured (benchmarks/aero_panel_bench.cpp, WL/AD half wing + pylon 1,888 panels, finned store
/// 1,152, M 0.6, 2 threads on a shared 2-core machine): see the figures of BM_PanelNewPose in
/// the benchmark's comment; the cross-block fill (2 n_a n_s kernel evaluations) dominates.
/// A solve at the pose the workspace's blocks were last filled for, by the same system, reuses
/// them (`workspace::filled_by`, `filled_pose`): the full-potential loop (full_potential_aero.hpp)
/// solves one pose once per outer iteration, so the cross blocks are filled once per pose.
/// External velocity (`solve(pose, onset, added_velocity_A, ...)`): the volume sources' u_vol at
/// the centroids of both sets, entering exactly as in panel_method::solve(onset, u_vol) (the
/// same detail/solution.hpp functions per set; tests/aero_panel/moving_store_added_velocity_test.cpp
/// against the merged panel_method, "[added_velocity]").
/// Not supported: the pressure-Kutta iteration (`pressure_kutta` must be false).
///
/// Immutable after construction: `solve` is const and thread-safe (the blocks of a pose are
/// built in the caller's workspace: one per thread at a time; the form without one makes its own).

#include <Eigen/Core>
#include <Eigen/LU>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "storesep/aero/panel/detail/assembly.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/surface_mesh.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::panel {

/// Where the store is: its attitude and CG in A (the store mesh's axes B have their origin at the CG).
struct store_pose {
  Eigen::Matrix3d R_AB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d cg_A = Eigen::Vector3d::Zero();
};

/// The iteration of `aircraft_store_system::solve`.
struct moving_store_options {
  double tolerance = 1e-12;  ///< relative residual |b − Lμ| / |b| at which GMRES stops
  int max_iterations = 200;  ///< in all, over restarts
  int restart = 40;          ///< Krylov vectors kept per cycle
  /// Throws `invalid_input` naming `path`.<field>.
  STORESEP_DECL void validate(const std::string& path) const;
};

/// How a solve went (for reports and tests).
struct moving_store_report {
  int iterations = 0;
  double residual = 0.0;  ///< relative residual reached
  bool store_block_rebuilt = false;
};

class aircraft_store_system {
 public:
  /// @param aircraft_A the aircraft's mesh (A axes); no component on_store
  /// @param store_B the store's mesh (store body axes, origin at the CG); every component on_store
  /// @param mach 0 <= M < 1
  /// @param reference the pose whose store attitude the store block is factorised at (carriage)
  /// @throws invalid_input before any work: meshes, Mach number, options ("aero.…").
  STORESEP_DECL aircraft_store_system(surface_mesh aircraft_A, surface_mesh store_B, double mach,
                                      panel_method_options options = {}, moving_store_options iteration = {},
                                      store_pose reference = {});

  /// Scratch of `solve`: the pose's cross blocks and, when rebuilt, its store block. One
  /// trajectory's (one thread at a time); empty until the first solve, which sizes it.
  struct workspace {
    Eigen::MatrixXd L_as, S_as, L_sa, S_sa, L_ss, S_ss;
    /// The system and pose the blocks were filled for: a solve at the same pose of the same
    /// system reuses them (the coupled field loop solves one pose a few times; the fill is
    /// deterministic, so the bits are those of a fresh fill). 0: none.
    std::uint64_t filled_by = 0;
    store_pose filled_pose;
  };

  /// The combined solution at `pose` for `onset` (its store_cg_A should be pose.cg_A): panels
  /// and wakes of the aircraft, then of the store (the order of `merged_mesh(pose)`), with the
  /// pose's blocks in `scratch` (the same bits whatever it held before).
  STORESEP_DECL panel_solution solve(const store_pose& pose, const onset_flow& onset, workspace& scratch,
                                     moving_store_report* report = nullptr) const;
  /// The same with a workspace of its own (allocated per call).
  STORESEP_DECL panel_solution solve(const store_pose& pose, const onset_flow& onset,
                                     moving_store_report* report = nullptr) const;
  /// The same with an external air velocity per panel centroid added to the onset (3 × all
  /// panels, merged order, physical A axes [m/s]): the tangency of the sum, exactly as
  /// panel_method::solve(onset, added_velocity_A) (panel_method.hpp, "External velocity"; the same
  /// detail/solution.hpp formulas with the set's columns). An all-zero `added_velocity_A` gives
  /// the bits of solve(pose, onset, scratch).
  STORESEP_DECL panel_solution solve(const store_pose& pose, const onset_flow& onset,
                                     const Eigen::Matrix3Xd& added_velocity_A, workspace& scratch,
                                     moving_store_report* report = nullptr) const;

  /// The configuration at `pose`: the aircraft's mesh with the store's appended (A axes).
  STORESEP_DECL surface_mesh merged_mesh(const store_pose& pose) const;

  /// Perturbation velocity (physical, A axes) of a combined solution at `pose` at the points:
  /// with `options().cluster_factor` > 0 through the cluster far field of both sets
  /// (cluster_field.hpp, its tree and moments built per call: O(N log N) work), else the
  /// direct sum.
  STORESEP_DECL void perturbation_velocities(const store_pose& pose, const panel_solution& s,
                                             const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const;

  /// Perturbation potential φ [m²/s] of a combined solution at `pose` at the points (physical,
  /// A axes) by the direct sum over both sets' panels and wake strips (panel_method's
  /// perturbation_potentials for the merged mesh: aircraft panels, store panels, then the wakes).
  STORESEP_DECL void perturbation_potentials(const store_pose& pose, const panel_solution& s,
                                             const Eigen::Matrix3Xd& points_A, Eigen::VectorXd& out) const;
  /// Physical panel geometry (A axes) of the configuration at `pose`: the aircraft's panels,
  /// then the placed store's (the order of `merged_mesh(pose)`).
  STORESEP_DECL std::vector<panel_geometry> physical_panels(const store_pose& pose) const;

  STORESEP_DECL const surface_mesh& aircraft_mesh() const;
  STORESEP_DECL const surface_mesh& store_mesh() const;
  STORESEP_DECL Eigen::Index aircraft_panels() const;
  STORESEP_DECL Eigen::Index store_panels() const;
  STORESEP_DECL double mach() const;
  /// The options with the wake length both sets use [m] (the merged solver's equal).
  STORESEP_DECL const panel_method_options& options() const;
  STORESEP_DECL double wake_length() const;
  /// Whether the store block depends on the store's attitude (M > 0 or store wakes).
  STORESEP_DECL bool store_block_depends_on_attitude() const;

  struct blocks;  // impl/moving_store.ipp

 private:
  STORESEP_DECL panel_solution solve_with(const store_pose& pose, const onset_flow& onset, const Eigen::Matrix3Xd* added,
                                          workspace& scratch, moving_store_report* report) const;
  std::shared_ptr<const blocks> sys_;
};

}  // namespace storesep::aero::panel

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/panel/impl/moving_store.ipp"
#endif
