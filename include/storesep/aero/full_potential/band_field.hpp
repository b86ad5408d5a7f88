#pragma once
/// @file
/// Issue 11 stage 2, "Coupling" (the design brief §1.3 and §5 stage 2): the field of report 000's
/// coupled method. The full-potential finite volumes on the uniform box, with the body and its
/// wakes as a band of Dirichlet cells whose total potential Φ comes from outside (the coupling
/// driver evaluates the integral representation, panels + volume integral, R000 eq. 4), and the
/// nonlinear field source G_nl = L_PG(Φ) − L_FP(Φ) that the driver feeds back (R000 eq. 12).
///
/// Why a Dirichlet band and not cut cells (field_solver.hpp): cut cells need the grid to resolve
/// the body. A wing tip 0.1 m thick or a pylon 0.2 m thick (examples/cases/
/// generic_store_release.json) needs h ≤ 0.05 m, millions of cells. Report 000's method does not:
/// the surface panels carry the body, the field only holds the potential. So here every cell
/// whose centre lies within `band_width` × h (h the largest physical cell edge) of any surface
/// triangle (body panels and wake panels alike) is a band cell. The unknown cells are those
/// reached from the box boundary by a flood fill through non-band cells; cells enclosed by a band
/// are interior (excluded). Band cells next to an unknown cell are the Dirichlet cells.
///  - No face of an unknown cell crosses a surface: the segment between the centres of two
///    neighbours is at most h long, so if it met a triangle, the unknown end would lie within h
///    ≤ band_width h of it (band_width ≥ 1 is required). So a Dirichlet cell's centre is a fluid
///    point on the same side of a thin sheet as its unknown neighbours, at least
///    (band_width − 1) h from every surface; there are no cut cells, no wake jump and no Kutta
///    rows in the field: the jump and the Kutta condition live in the panels' values.
///  - What is lost: G_nl = 0 in the band (one to two cell layers at the surface), so the
///    nonlinearity of that layer is dropped from the integral representation. G_nl ≈ M² q'²/L
///    (q' the perturbation speed, L the body's length scale) over a layer of volume ≈ 2 h S, so
///    the potential it misses, ≈ G_nl h S/L, is O(M² q' h/L) of the disturbance potential q' L:
///    first order in h, zero in linear flow. Near a supersonic pocket on the wall it is the
///    largest part of G_nl: the band must then be thin against the pocket (h ≪ its height).
///  - For the driver: a Dirichlet cell's centre can be as close as (band_width − 1) h to a
///    panel (0.01 h by default), so its near-field quadrature must hold that close (or raise
///    band_width: 1.5 keeps the points 0.5 h off every panel, at a thicker band).
///  - Memory: about 0.6 kB a cell (measured: 76 MB at 1.1×10⁵ cells), so the 2×10⁷-cell guard
///    is about 12 GB.
///
/// Discretisation (the cut-cell solver's, field_solver.hpp; R000 eqs. 13–14): per unknown cell
/// Σ_faces ρ̃_f A_f (Φ_nb − Φ_P)/d_f = 0, d_f the centre distance (h_d to a Dirichlet cell, h_d/2
/// to the box face, whose Dirichlet value is given at the face centre). Face density: isentropic
/// (isentropic_density.hpp) from the face speed, its normal part the face difference and the two
/// tangential parts the mean of the unknown cells' centred velocities (each cell's mean of its two
/// face differences in that direction); ρ̃ is Holst's per-direction upwind bias with ν from the
/// upwind unknown cell (none when the upwind neighbour is a Dirichlet cell or the box).
/// field_solver's loops are members, not free functions, so they are written again here (the
/// same arithmetic; field_solver.hpp/.ipp untouched). Solve: Picard on ρ; each step solves the
/// frozen-ρ operator (a weighted graph Laplacian with the Dirichlet rows eliminated: symmetric
/// positive definite) by conjugate gradients preconditioned with the incomplete Cholesky of the
/// solve's first operator, kept for that solve (as field_solver). The stop: |R|₂ ≤
/// residual_drop × |R₀|₂, R₀ the residual of the freestream Φ = x in the unknowns with the
/// current Dirichlet values (the disturbance those values impose; a fixed scale, so a warm start
/// in the coupling loop is not asked to drop 1e-8 below an already small residual), plus 1e-4
/// of one x face's freestream flux, so that undisturbed values (Φ = x) stop at round-off.
///
/// Operators and G_nl (units and frames): the solver frame S, physical metres, U∞ = 1 along +x,
/// Φ in m (U∞ = 1 units × m). The box is uniform in Göthert-stretched ξ = x/β (box_grid.hpp) with
/// β = √(1 − M∞²) required, so the linear operator L_PG = β²∂_xx + ∂_yy + ∂_zz is the Laplacian in
/// stretched coordinates: on the face stencil L_PG(Φ)_P = V⁻¹ Σ κ_f A_f (Φ_nb − Φ_P)/d_f with
/// κ = β² on x faces and 1 on y, z faces (V, A, d physical; this is the 7-point Laplacian of
/// spacing h in ξ), and L_FP(Φ)_P = V⁻¹ Σ ρ̃_f A_f (Φ_nb − Φ_P)/d_f. Linearised about the
/// freestream, ρ_f (1 + φ_x) = 1 + β² φ_x + O(φ²) on an x face, so the discrete L_FP is the
/// discrete L_PG + O(φ²) face by face, and G_nl = Σ (κ_f − ρ̃_f) A_f (Φ_nb − Φ_P)/(d_f V) is
/// O(M² φ²) (each face's difference formed once: no cancellation of the large fluxes). ∇²_ξ φ =
/// G_nl, so φ = ∭ G_nl K dV_ξ (volume_integral.hpp: K = −1/(4π r) in stretched coordinates, the
/// same cell layout i + n_x (j + n_y k); a per-volume density, the same number in either frame).
/// `nonlinear = false`: ρ̃ ≡ κ, the operator is L_PG exactly and G_nl ≡ 0.
///
/// Newton (`settings.newton`, default off: Picard, every earlier result unchanged): Jacobian-free
/// Newton–Krylov (core/newton_krylov.hpp; field_solver.hpp "Newton" without the Kutta rows, which
/// live in the panels here). The state is Φ of the unknowns, R(x) evaluate()'s mass residuals:
/// the equations Picard converges, so both reach one discrete solution (tested: the fields within
/// 1e-8). The stop is Picard's (|R|₂ ≤ residual_drop |R₀|₂, at every accepted iterate). The
/// preconditioner is one Picard linear step, z = −L⁻¹ v (R ≈ −L δΦ with L the frozen-density
/// operator), L assembled at each Newton iterate, CG at the loose `preconditioner_tolerance`
/// (1e-2) with the incomplete Cholesky of the Newton solve's first operator; the finite-difference
/// J v brings in what L leaves out (∂ρ/∂∇Φ, the upwind bias). `picard_iterations` (3) Picard
/// steps first: from the freestream against fixed Dirichlet values Newton alone stalls (the
/// M 0.5 sphere: 30 steps spent, where 3 Picard steps then 3 Newton steps converge), as
/// field_solver's author found with fixed box values. Diagnostics: `iterations` counts the
/// Picard steps, `newton_steps`, `krylov_iterations`, `residual_evaluations` and
/// `newton_status` the JFNK's; `diverged` is a non-finite residual or |R| above 1e6 |R₀|.
/// Measured (Release; band_field_test.cpp "[band_newton]"): M 0.5 sphere (R/6, 27,000 cells)
/// 3 + 3 against Picard's 13; the coupled wing of field_panel_test.cpp at M 0.85, h = 0.2 m (126
/// supersonic cells, shock Mach 1.16): first solve 3 + 6 against 67 Picard iterations, later
/// ones 3 + 3 against 23–63, the outer loop (21 iterations) and C_Fz unchanged; the band's time
/// 1.55 s against 1.93 s (M 0.8: 0.92 s against 1.69 s); at h = 0.1 m, M 0.8 (320 supersonic
/// cells, shock Mach 1.22): first solve 3 + 7 against 64, 25 outer iterations both, the band
/// 27 s against 37 s (wall times on a shared 2-core machine: the ratios, not the seconds; the
/// wing's figures: "[band_newton_slow]"). Not a case for either: the
/// incompressible sphere field as the band above M∞ ≈ 0.6 (the band then asks a mass flux the
/// sonic throat cannot pass, ρq being largest at M = 1): Picard and Newton both fail, the local
/// Mach runs away.
/// Shock diagnostics: shock_diagnostics.hpp (`shock_diagnostics(const band_field&)`: the unknown
/// cells as control volumes, field_solver's definition of the shock Mach and the P4 warning).
///
/// Unsteady (issue 11 stage 3; report 000 eqs. 2 and 13; `set_unsteady`, default absent: every
/// steady result is unchanged bit for bit). With the previous accepted field Φ^{n−1}, ρ^{n−1}
/// per cell and the step Δτ = V∞ Δt (time in metres of travel at U∞ = 1), Φ_t = (Φ − Φ^{n−1})/Δτ
/// enters the density, ρ = [1 + (γ−1)/2 M∞² (1 − |∇Φ|² − 2 Φ_t)]^{1/(γ−1)} (eq. 2; a face takes the
/// mean Φ_t of its unknown cells, as its tangential velocity), and the mass equation of a cell
/// gains V (ρ − ρ^{n−1})/Δτ (eq. 13's −D₀ ∂ρ/∂t) with ρ the cell-centred density. DECISION:
/// first-order backward differences (BDF1), report 000's own ("∂ρ/∂t is obtained by first-order
/// backward time-differencing"): one previous state to carry (the restart's size), and a cell
/// the moving store uncovers has no Φ^{n−2}; BDF2 (the design brief's) is not built. A cell
/// with no previous value (NaN: it was in the band or inside a body) takes Φ_t = 0 and
/// ∂ρ/∂t = 0. The Picard operator gains the diagonal V M∞² ρ/(a² Δτ²) (the exact ∂R/∂Φ of the
/// ∂ρ/∂t term through Φ_t; it keeps the operator positive definite); G_nl = L_PG(Φ) − L_FP(Φ) −
/// ∂ρ/∂τ, so every unsteady term reaches the panels through the volume sources (report 000:
/// G = G_steady + G_transient). In the linear limit (`nonlinear` = false) the unsteady input is
/// ignored (ρ ≡ κ, G ≡ 0: the steady PG panels). Measured (tests/aero_full_potential/
/// unsteady_test.cpp, "[fp_unsteady]"): G of a Gaussian bump translating at s = −0.25 (M 0.5)
/// against the closed form ρ[∇²φ − (M²/a²)(∇Φ − s e_x)·H(∇Φ − s e_x)] (a² with Φ_t = −s φ_x:
/// the relative velocity appears, Galilean invariance), s = −0.5, Δτ = h: 0.182 / 0.084 of max |G|
/// at h = 0.125, 0.0625 (ratio 2.2: BDF1's first order), where the steady band misses by 0.91; the
/// steady limit (Φ^{n−1} = Φ, ρ^{n−1} = ρ): the steady G bit for bit, the unsteady Picard solve
/// returns the steady field within 1.2e-9 (17 Picard iterations against 13).
///
/// Threads: the residual's loops run on `threads` (each face or cell written by one thread, the
/// residual a gather over each cell's six faces: bit-identical for any count, tested in
/// band_field_test.cpp "[band_threads]"); the conjugate gradients and the incomplete Cholesky
/// (the bulk of the time) are serial.
/// Not built: symmetry planes (refused).
///
/// Measured (tests/aero_full_potential/band_field_test.cpp, Release):
///  - M 0, the unit sphere (1280 flat triangles) with the exact Dirichlet band, box ±2R: max
///    |Φ − Φ_exact| over the unknowns 2.2e-3 / 9.9e-4 / 3.5e-4 at h = R/3, R/6, R/12 (over
///    r ≥ 1.5R: 2.2e-3 / 7.5e-4 / 2.2e-4, ratios 2.9, 3.4): second order, approached from below
///    since the unknowns reach closer to the sphere as h falls. 3 Picard iterations (the
///    inexact CG), 97 CG iterations at R/12 (10⁵ unknowns).
///  - nonlinear = false at M 0.5, the Göthert-stretched sphere's dipole as the band, R/6:
///    9.94e-4 (the M 0 sphere's 9.91e-4: the same problem in stretched coordinates).
///  - The volume integral of the discrete L_PG of a Gaussian bump (M 0.5) returns the bump within
///    4.0e-2 / 1.1e-2 of its peak at h = s/2.4, s/4.8: the 7-point stencil's (h²/12)∇²φ.
///  - G_nl of a prescribed M 0.5 field against ρ[∇²φ − M²/a² ∇Φ·H∇Φ] of the exact field:
///    9.8e-2 / 2.7e-2 of max |G| at h = s/2.4, s/4.8 (second order).
///  - M 0.5, the incompressible sphere field as the band, R/6: 13 Picard iterations to the 1e-8
///    drop (227 CG); the mass balance around the band closes to round-off.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <array>
#include <string>
#include <vector>

#include "storesep/aero/full_potential/box_grid.hpp"
#include "storesep/aero/full_potential/isentropic_density.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/newton_krylov.hpp"

namespace storesep::aero::full_potential {

/// The Newton mode of `band_field::solve()` ("Newton" in the file comment; field_solver's
/// `field_newton_settings` without the Kutta rows).
struct band_newton_settings {
  bool enabled = false;                    ///< false: Picard (every earlier result unchanged)
  double preconditioner_tolerance = 1e-2;  ///< η of the CG inside each preconditioner application
  /// Picard iterations before the Newton steps (with the fixed Dirichlet values Newton alone can
  /// stall from a far start: field_solver.hpp "Newton"); 0: none.
  int picard_iterations = 3;
  /// The JFNK's own budget and tolerances (its stop is band_field's: `residual_drop`).
  newton_krylov_settings krylov = [] {
    newton_krylov_settings k;
    k.max_iterations = 30;
    k.restart = 30;
    k.max_linear_iterations = 60;
    return k;
  }();

  void validate(const std::string& path) const {
    require(preconditioner_tolerance > 0.0 && preconditioner_tolerance < 1.0, path + ".preconditioner_tolerance",
            preconditioner_tolerance, "in (0, 1)");
    require(picard_iterations >= 0, path + ".picard_iterations", picard_iterations, ">= 0");
    krylov.validate(path + ".krylov");
  }
};

struct band_field_settings {
  double mach = 0.0;                ///< M∞ (subsonic); the grid's stretch must be √(1 − M∞²)
  double gamma = 1.4;
  density_bias bias{1.0, 0.95};     ///< Holst's C, M_c (field_solver's)
  double band_width = 1.01;         ///< band half-width in cells of the largest physical edge (≥ 1)
  bool nonlinear = true;            ///< false: ρ̃ ≡ κ, the operator is L_PG exactly (the linear limit)
  int max_iterations = 100;         ///< Picard iterations per solve()
  /// Stop at |R|₂ ≤ residual_drop |R₀|₂, R₀ the residual of Φ = x in the unknowns with the
  /// current Dirichlet values (the file comment).
  double residual_drop = 1e-8;
  double linear_tolerance = 1e-3;   ///< η of each conjugate-gradient solve (relative)
  int max_linear_iterations = 2000;
  /// The residual's face and cell loops (evaluate: every Picard step and Newton residual) on
  /// this many threads, bit-identical for any count; the conjugate gradients stay serial.
  int threads = 1;
  /// Refused above this many cell–triangle distance tests (the triangles' padded boxes).
  double classification_budget = 5e8;
  /// Newton–Krylov instead of Picard (default off).
  band_newton_settings newton;

  void validate(const std::string& path) const {
    require(mach >= 0.0 && mach < 1.0, path + ".mach", mach, "in [0, 1) (a subsonic freestream)");
    require(gamma > 1.0, path + ".gamma", gamma, "> 1");
    require(bias.coefficient >= 0.0, path + ".bias.coefficient", bias.coefficient, ">= 0");
    require(bias.switching_mach > 0.0, path + ".bias.switching_mach", bias.switching_mach, "> 0");
    require(band_width >= 1.0 && band_width <= 8.0, path + ".band_width", band_width,
            "in [1, 8] cells (at least 1: no unknown cell's face may cross a surface)");
    require(max_iterations >= 1, path + ".max_iterations", max_iterations, ">= 1");
    require(residual_drop > 0.0 && residual_drop < 1.0, path + ".residual_drop", residual_drop, "in (0, 1)");
    require(linear_tolerance > 0.0 && linear_tolerance < 1.0, path + ".linear_tolerance", linear_tolerance, "in (0, 1)");
    require(max_linear_iterations >= 1, path + ".max_linear_iterations", max_linear_iterations, ">= 1");
    require(threads >= 1, path + ".threads", threads, ">= 1");
    require(classification_budget > 0.0, path + ".classification_budget", classification_budget, "> 0");
    newton.validate(path + ".newton");
  }
};

struct band_field_diagnostics {
  int iterations = 0;            ///< Picard iterations of the last solve() (Newton: those before it)
  int linear_iterations = 0;     ///< conjugate-gradient iterations of the last solve() (all)
  double residual_drop = 1.0;    ///< final |R|₂ / |R₀|₂
  bool converged = false;
  bool diverged = false;         ///< |R|₂ not finite, or above 1e6 |R₀|₂
  double max_local_mach = 0.0;   ///< over the unknown cells' centred velocities
  int supersonic_cells = 0;      ///< unknown cells with local Mach > 1
  // The Newton mode (settings.newton; zero and empty under Picard).
  int newton_steps = 0;          ///< accepted Newton steps
  int krylov_iterations = 0;     ///< FGMRES iterations
  int residual_evaluations = 0;  ///< evaluations of R (Jacobian–vector products, line search)
  std::string newton_status;     ///< newton_krylov's status (empty: Picard, or Picard's divergence)
};

/// The previous accepted field for the unsteady terms (the file comment, "Unsteady").
struct band_unsteady_input {
  double time_step = 0.0;              ///< Δτ = V∞ Δt [m] (freestream units)
  Eigen::VectorXd previous_potential;  ///< Φ^{n−1} per box cell (NaN: none there, Φ_t = 0)
  Eigen::VectorXd previous_density;    ///< ρ^{n−1} per box cell (NaN: none there, ∂ρ/∂t = 0)
};

/// Net mass outflow through a closed surface of faces, and its inflow alone (its scale).
struct band_mass_balance {
  double net = 0.0, inflow = 0.0;
};

enum class band_cell_kind : unsigned char {
  unknown,    ///< the field's unknowns
  dirichlet,  ///< a band cell next to an unknown cell: Φ given
  interior    ///< the rest: enclosed cells and band cells with no unknown neighbour
};

class band_field {
 public:
  using triangle = std::array<Eigen::Vector3d, 3>;

  /// @param grid a uniform box with stretch √(1 − M∞²) and no symmetry planes
  /// @param surfaces triangles in the solver frame S (physical metres; U∞ = 1 along +x_S), body
  ///        and wake panels; they may reach outside the box (only the cells inside are marked)
  /// @throws invalid_input (before any work) on bad settings, another stretch, a symmetry plane,
  ///         a box over 2×10⁷ cells, a non-finite vertex, a classification over its budget; and
  ///         after the classification when no cell is unknown.
  STORESEP_DECL band_field(const box_grid& grid, const std::vector<triangle>& surfaces, const band_field_settings& settings);

  /// Where Φ is needed (physical S coordinates): the Dirichlet cells' centres (increasing cell
  /// index), then the box-face centres of the unknown cells' faces on the box boundary (by
  /// direction x, y, z, then the face's index k, j, i). Fixed after construction.
  const Eigen::Matrix3Xd& dirichlet_points() const { return points_; }
  /// Φ at dirichlet_points(), same order (total, U∞ = 1 units × m). The first call also starts
  /// the unknowns at the freestream Φ = x; later calls keep them (warm start).
  /// @throws invalid_input on a wrong size or a non-finite value.
  STORESEP_DECL void set_dirichlet_potentials(const Eigen::VectorXd& phi);
  /// Φ of the unknown cells from a per-cell field (box layout; other cells ignored): a smooth
  /// start, or a prescribed field for the operators below. Needs the Dirichlet values first.
  STORESEP_DECL void set_unknown_potentials(const Eigen::VectorXd& cell_potential);
  /// The unsteady terms from the previous accepted field (the file comment, "Unsteady"); kept
  /// for every later evaluation. @throws invalid_input on a step that is not positive and
  /// finite, or a vector that is not one value per box cell.
  STORESEP_DECL void set_unsteady(const band_unsteady_input& input);
  bool unsteady() const { return unsteady_; }
  /// The nonlinear finite-volume solve on the unknowns (Picard, the settings' stop).
  STORESEP_DECL band_field_diagnostics solve();

  /// G_nl = L_PG(Φ) − L_FP(Φ) per box cell (volume_integral's layout and units, the file
  /// comment) at the unknown cells, 0 elsewhere [1/m].
  STORESEP_DECL void nonlinear_sources(Eigen::VectorXd& g) const;
  /// L_PG(Φ) and L_FP(Φ) per box cell, the same stencil (0 off the unknown cells) [1/m].
  STORESEP_DECL void linear_operator(Eigen::VectorXd& l) const;
  STORESEP_DECL void field_operator(Eigen::VectorXd& l) const;

  const box_grid& grid() const { return grid_; }
  const band_field_settings& settings() const { return s_; }
  band_cell_kind kind(int cell) const { return kind_[static_cast<std::size_t>(cell)]; }
  int unknown_count() const { return static_cast<int>(unknown_cells_.size()); }
  int dirichlet_count() const { return static_cast<int>(dirichlet_cells_.size()); }
  int interior_count() const { return grid_.cell_count() - unknown_count() - dirichlet_count(); }
  /// Cells whose centre is within band_width h of a surface (Dirichlet or not).
  int band_count() const { return band_count_; }
  /// Φ per box cell: the unknowns' and the Dirichlet cells' values, NaN at interior cells.
  STORESEP_DECL Eigen::VectorXd cell_potential() const;
  /// The cell-centred density per box cell (eq. 2 with Φ_t when unsteady, from the centred
  /// velocity; κ-free: 1 in the linear limit), NaN off the unknown cells.
  STORESEP_DECL Eigen::VectorXd cell_density() const;
  bool has_values() const { return has_values_; }
  /// Centred velocity of an unknown cell (freestream units); NaN at other cells.
  STORESEP_DECL Eigen::Vector3d velocity(int cell) const;
  /// The net residual of the current field (net mass outflow per unknown cell [m²], unknown order).
  const Eigen::VectorXd& residual() const { return residual_; }
  /// Grid cell of unknown a.
  int unknown_cell(int a) const { return unknown_cells_[static_cast<std::size_t>(a)]; }
  /// Mass flux out of the faces around the grid cells [lo, hi) (index ranges per axis), over the
  /// faces that have an unknown cell on one side.
  STORESEP_DECL band_mass_balance mass_flux(const std::array<int, 3>& lo, const std::array<int, 3>& hi) const;
  /// Net mass outflow of the Dirichlet cells into the unknown cells [m²].
  STORESEP_DECL double dirichlet_outflow() const;

 private:
  struct face {
    int lo = -1, hi = -1;       ///< unknown indices; −1: a Dirichlet value (cell or box face)
    int value = -1;             ///< the Dirichlet value's index in points_ when lo or hi is −1
    int cell_lo = -1, cell_hi = -1;  ///< grid cells; −1: the box face
    int dir = 0;
    double area = 0.0;          ///< A [m²]
    double distance = 0.0;      ///< d [m]
    double kappa = 1.0;         ///< L_PG's coefficient: β² on x faces
    int upstream_lo = -1, upstream_hi = -1;  ///< the faces before lo / after hi along dir
    int value_ll = -1, value_hh = -1, value_lh = -1, value_hl = -1;  ///< offsets into the matrix
  };
  STORESEP_DECL void evaluate();
  STORESEP_DECL void assemble();
  /// Picard iterations from the current field, at most `budget`; returns the final |R|₂.
  STORESEP_DECL double picard(int budget, band_field_diagnostics& out);
  STORESEP_DECL band_field_diagnostics solve_newton();
  STORESEP_DECL void field_figures(band_field_diagnostics& out) const;
  STORESEP_DECL int conjugate_gradient(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const;
  STORESEP_DECL void require_values(const char* what) const;

  box_grid grid_;
  band_field_settings s_;
  isentropic_gas gas_;
  double beta_ = 1.0;
  int band_count_ = 0;
  std::vector<band_cell_kind> kind_;
  std::vector<int> unknown_of_;                       ///< per cell: unknown index or −1
  std::vector<int> unknown_cells_, dirichlet_cells_;  ///< grid cells
  Eigen::Matrix3Xd points_;
  std::vector<face> faces_;
  std::vector<int> cell_faces_;  ///< 6 per unknown: low/high face per direction
  Eigen::SparseMatrix<double> operator_;
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> preconditioner_;
  Eigen::VectorXd phi_, values_, residual_;
  std::vector<double> gradient_, rho_, rho_biased_, mach2_;
  std::vector<Eigen::Vector3d> velocity_;
  double reference_residual_ = 1.0;
  bool has_values_ = false;
  // The unsteady terms (set_unsteady): per unknown, Φ^{n−1} and ρ^{n−1} (NaN: none), and the
  // current Φ_t and cell density.
  bool unsteady_ = false;
  double time_step_ = 0.0;
  Eigen::VectorXd previous_phi_, previous_rho_;
  std::vector<double> phi_t_, cell_rho_;
};

}  // namespace storesep::aero::full_potential

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/full_potential/impl/band_field.ipp"
#endif
