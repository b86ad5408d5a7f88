#pragma once
/// @file
/// The 3-D source–doublet panel method in Morino's form (design brief `full_potential.md` §5
/// stage 1; report 000 "Formulation" eqs. 4–8 and "Numerical Procedure" eqs. 10–12 with G = 0).
///
/// Unknowns: one constant doublet μ_j per panel (μ = φ_outer − φ_inner).
///  - **closed** components: internal Dirichlet condition (report 000 eq. 6) at each centroid,
///    inner side: Σ_j μ_j C_ij + Σ_w μ_w C_iw + Σ_j σ_j B_ij = 0 with C_ii = −½ (the kernel's
///    principal value is 0, the inner limit −½). The source is the normal velocity jump,
///    σ_j = −V_rel(x_j)·n_j (eq. 7), V_rel = u∞ for fixed components and
///    V_rel = u∞ − V^l − Ω×(x − x_cg) for `on_store` ones (eq. 8: the air velocity relative to
///    the moving surface). Then μ = φ on the surface (eq. 6).
///  - **thin** components (doublet sheets, σ = 0): flow tangency at the centroid,
///    (V_rel + Σ velocities of all doublets, wakes and sources)·n = 0.
///  - **Kutta** (Morino): each trailing-edge segment sheds one flat wake strip
///    (a, b, b − L x̂, a − L x̂) along −x_A of doublet μ_w = μ_upper − μ_lower (thin sheet:
///    μ_w = μ_edge panel); the wake columns are folded into the upper/lower columns. An optional
///    pressure-Kutta iteration (`pressure_kutta`) then adds a correction δ_w per strip so that
///    ΔCp across each trailing-edge segment vanishes (Newton on δ, Jacobian by differences).
///  - **Compressibility**: Prandtl–Glauert in Göthert's form (`aircraft/compressibility.hpp`):
///    panels and collocation points in the stretched frame x' = x/β, incompressible kernels,
///    physical velocities u = u'/β. Flow tangency on the true geometry reads
///    q'·w = −V_rel·n with w = (n_x/β, n_y, n_z); with the outer gradient
///    q' = ∇'_s μ + σ' n' (n' the stretched normal) the Dirichlet source is
///    σ'_j = (−V_rel·n_j − w_j·∇'_s μ_j)/(n'_j·w_j): the tangential part couples σ' to μ through
///    the surface-gradient stencil (exact linear theory; at M = 0, w = n' and σ' = −V_rel·n).
///  - **Surface velocity** (closed components): the surface gradient ∇_s μ (Green–Gauss over the
///    panel's edges with distance-weighted edge values from its `neighbours`; nothing is
///    differenced across a −1 edge: μ_e = μ_i at a trailing-edge cut, least-squares extrapolation
///    at other open edges; least squares on pole-fan triangles and their neighbours; see
///    `detail::surface_gradient_stencils`), q = V_rel + u(∇'_s μ + σ' n').
///  - **Pressure** (closed): Cp = (|V_rel|² − |q|²)/V∞² (quasi-steady Bernoulli in A axes for a
///    surface moving with V_rel ≠ u∞; 1 − q²/V∞² on fixed components; Katz & Plotkin eq. 13.28
///    without the −2 ∂φ/∂t/V∞² term, which the caller adds with `potential_rate`); at M > 0 the
///    isentropic form of the same bracket (γ = 1.4); `pressure_coefficient_linear` −2 V_rel·u/V∞².
///  - **Thin sheets**: `surface_velocity` is the mean of the two sides at the centroid (all
///    singularities, the own panel's principal value); the load ΔCp = Cp_lower − Cp_upper comes
///    from the Kutta–Joukowski force on the doublet rings' edges (the vortex lattice's force,
///    which keeps the free leading edge's load): with the local mean velocity in
///    `pressure_coefficient`, with V_rel in `pressure_coefficient_linear` (no isentropic form).
///
/// **External (volume-source) velocity** (`solve(onset, added_velocity_A)`; the coupling with the
/// full-potential field, design brief §5 stage 2, report 000 eq. 12): the total perturbation is
/// φ = φ_panels + φ_vol, φ_vol = ∭ G_nl K dV a smooth potential near the surfaces (its sources sit
/// at least a cell away from them). The panels solve the tangency of the sum, so V_rel becomes
/// V_rel + u_vol(x_j) at each centroid: σ_j = −(V_rel + u_vol)·n_j on closed components (with
/// Göthert's σ' formula above unchanged), (V_rel + u_vol + the singularities' velocity)·n = 0 on
/// thin sheets; q and the linear Cp get u + u_vol; the bracket keeps |V_rel|². The wake jump is
/// the panels' own (φ_vol is continuous across the sheet). Equivalence with report 000 eq. 12
/// (Σ μ C = Σ σ B + Σ G D): Green's third identity for φ_vol on the outer domain, at a point inside
/// a body, gives ∭ G K dV = −∮(φ_vol ∂K/∂n − ∂φ_vol/∂n K) dS; put into eq. 12 the volume term
/// becomes a surface layer, and eq. 12 is this system for μ' = μ − φ_vol and σ' = σ − ∂φ_vol/∂n,
/// i.e. the panels carry φ_panels = φ − φ_vol (harmonic outside, 0 inside) and see u_vol as part
/// of the onset. So `doublet` is φ_panels on the surface (the total surface potential is
/// μ + φ_vol), and `perturbation_potentials` / `perturbation_velocities` stay the panels' part only:
/// the caller adds φ_vol / u_vol.
///
/// One dense LU (Eigen::PartialPivLU, in place) of the doublet system serves every onset: the
/// onset enters the right-hand side only (through the sources), so `solve` is const and
/// thread-safe. The fill runs over rows on `threads` threads (core/parallel_for.hpp) and is
/// bit-identical for any count.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "storesep/aero/panel/cluster_field.hpp"
#include "storesep/aero/panel/influence.hpp"
#include "storesep/aero/panel/surface_mesh.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::panel {

namespace detail {
struct panel_system;
}

struct panel_method_options {
  double far_field_factor = default_far_field_factor;  ///< multipole switch [panel diameters]
  double wake_length = 0.0;       ///< [m]; 0: 20 × the mesh's largest extent
  bool pressure_kutta = false;    ///< iterate the wake doublets until ΔCp_TE → 0
  int pressure_kutta_iterations = 10;
  int threads = 0;                ///< 0: all cores; results bit-identical for any count
  /// Guard on the dense system (memory 16 N² bytes for the doublet and source matrices:
  /// 1 GB at 8,000 panels), checked before any work.
  int max_panels = 8000;
  /// Field points' cluster far field (cluster_field.hpp): a cluster's multipole expansion beyond
  /// this many cluster radii; 0: the direct sum over every panel and wake strip.
  double cluster_factor = default_cluster_factor;

  /// Throws `invalid_input` naming `path`.<field>.
  STORESEP_DECL void validate(const std::string& path) const;
};

/// Throws `invalid_input` naming `path` when `panels` exceeds `options.max_panels` (before any
/// work: the message gives the memory the dense matrices would take).
STORESEP_DECL void require_panel_budget(std::size_t panels, const panel_method_options& options,
                                        const std::string& path);

/// The onset flow, A axes, physical (report 000 eqs. 7–8).
struct onset_flow {
  Eigen::Vector3d freestream_A = Eigen::Vector3d::Zero();      ///< u∞_A: air velocity relative to A [m/s]
  Eigen::Vector3d store_velocity_A = Eigen::Vector3d::Zero();  ///< V^l of on_store components rel. A [m/s]
  Eigen::Vector3d store_rate_A = Eigen::Vector3d::Zero();      ///< Ω [rad/s]
  Eigen::Vector3d store_cg_A = Eigen::Vector3d::Zero();        ///< fulcrum [m]

  /// The air velocity relative to a surface point x_A (physical) of a fixed or on_store component.
  Eigen::Vector3d relative_velocity(const Eigen::Vector3d& x_A, bool on_store) const {
    if (!on_store) return freestream_A;
    return freestream_A - store_velocity_A - store_rate_A.cross(x_A - store_cg_A);
  }
};

struct panel_solution {
  Eigen::VectorXd doublet;               ///< μ per panel [m²/s] (= φ on closed components)
  Eigen::VectorXd source;                ///< σ' per panel, in the (stretched) frame of the kernels [m/s]; 0 on thin sheets
  Eigen::VectorXd wake_doublet;          ///< per trailing-edge segment, components in order [m²/s]
  Eigen::Matrix3Xd surface_velocity;     ///< air velocity relative to the surface at each centroid, A axes [m/s]
                                         ///< (thin sheets: the mean of the two sides)
  Eigen::VectorXd pressure_coefficient;  ///< Cp per panel (isentropic when M > 0); thin sheets: ΔCp = Cp_lower − Cp_upper
                                         ///< (Kutta–Joukowski edge loads, see the file comment)
  Eigen::VectorXd pressure_coefficient_linear;  ///< −2 V_rel·u/V∞² (thin sheets: the linear ΔCp)
  int pressure_kutta_iterations = 0;     ///< iterations the pressure-Kutta condition took (0: off)
  double pressure_kutta_residual = 0.0;  ///< max |ΔCp| over the trailing-edge segments after them
};

class panel_method {
 public:
  /// Validates the Mach number (0 <= M < 1), the options and the mesh (`validate_mesh`,
  /// mesh_checks.hpp), then assembles and factorises (memory: two N × N matrices, the LU and
  /// the source influence).
  STORESEP_DECL panel_method(surface_mesh mesh_A, double mach, panel_method_options options = {});

  /// Strengths, surface velocities and pressures for one onset (|u∞| > 0). Const: thread-safe.
  STORESEP_DECL panel_solution solve(const onset_flow& onset) const;
  /// The same with an external air velocity per panel centroid added to the onset (3 × panels,
  /// physical, A axes [m/s]; the volume sources' u_vol, see the file comment): the sources, the
  /// thin-sheet tangency, the surface velocity and Cp include it; `doublet` and the perturbation
  /// fields stay the panels' part. An all-zero `added_velocity_A` gives `solve(onset)` exactly.
  STORESEP_DECL panel_solution solve(const onset_flow& onset, const Eigen::Matrix3Xd& added_velocity_A) const;

  /// The surface potential's time derivative ∂μ/∂t at fixed geometry (the body-fixed ∂φ/∂t on
  /// closed components) for the rate of change of the onset (its freestream, store velocity and
  /// rate fields replaced by their time derivatives): φ is linear in the onset. The unsteady
  /// Bernoulli term −2 ∂φ/∂t/V∞² of a moving surface uses it. u∞ may be zero here.
  STORESEP_DECL Eigen::VectorXd potential_rate(const onset_flow& onset_rate) const;

  /// Perturbation velocity (physical, A axes) of every singularity of `s` at the points: with
  /// `options().cluster_factor` > 0 through the cluster far field (cluster_field.hpp), whose
  /// moments this builds per call (O(N log N) work: for repeated calls keep
  /// `cluster_field_of(s)`, as panel_flowfield does), else the direct sum. Parallel over the
  /// points with `options().threads`; bit-identical for any count.
  STORESEP_DECL void perturbation_velocities(const panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                             Eigen::Matrix3Xd& out_A) const;
  STORESEP_DECL Eigen::Vector3d perturbation_velocity(const panel_solution& s, const Eigen::Vector3d& p_A) const;
  /// The same through a solution's prebuilt cluster field (`cluster_field_of`).
  STORESEP_DECL void perturbation_velocities(const cluster_field& f, const Eigen::Matrix3Xd& points_A,
                                             Eigen::Matrix3Xd& out_A) const;
  /// The cluster field of a solution of this method (immutable, thread-safe queries); null when
  /// `cluster_factor` is 0.
  STORESEP_DECL std::shared_ptr<const cluster_field> cluster_field_of(const panel_solution& s) const;
  /// Perturbation potential φ [m²/s] of every singularity of `s` at the points (physical, A
  /// axes), by the direct sum over the panels and wake strips. The Göthert stretch maps the
  /// potential unchanged, φ(x, y, z) = φ'(x/β, y, z), so that ∇φ is `perturbation_velocities`.
  /// Inside a closed component it is 0 (the internal Dirichlet condition, report 000 eq. 6), on
  /// its outer surface μ; it jumps by the wake's μ_w across a wake sheet. The field-box boundary
  /// of the full-potential model takes it (report 000 eq. 4: the far field from the integral
  /// representation). Parallel over the points with `options().threads`; bit-identical for any
  /// count.
  STORESEP_DECL void perturbation_potentials(const panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                             Eigen::VectorXd& out) const;
  /// The direct sum over every panel and wake strip (the cluster field's reference).
  STORESEP_DECL void direct_perturbation_velocities(const panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                                    Eigen::Matrix3Xd& out_A) const;

  STORESEP_DECL const surface_mesh& mesh() const;
  STORESEP_DECL double mach() const;
  STORESEP_DECL const panel_method_options& options() const;
  /// Physical panel geometry (A axes): centroids, normals, areas.
  STORESEP_DECL const std::vector<panel_geometry>& physical_panels() const;

 private:
  std::shared_ptr<const detail::panel_system> sys_;
};

}  // namespace storesep::aero::panel

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/panel/impl/panel_method.ipp"
#endif
