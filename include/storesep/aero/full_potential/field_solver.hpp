#pragma once
/// @file
/// Issue 11 stage 2 (first part): the steady 3-D conservative full potential on the cut-cell box
/// (`cut_cells`) around a closed, non-lifting body, with the dipole far field (far_field.hpp).
///
/// Discretisation (report 000 eqs. 13–14): per fluid cell Σ_faces ρ̃_f a_f A_f (Φ_nb − Φ_P)/d_f = 0
/// for the total potential Φ (U∞ = 1 along +x; lengths in metres), d_f the centre distance
/// (half a cell to a box face). The face density ρ_f is isentropic (isentropic_density.hpp)
/// from the face speed: the normal part the face difference, the two tangential parts the mean
/// of the two cells' centred values (each a cell's mean of its two face differences in that
/// direction: a closed face does not count, a symmetry face counts as zero); ρ̃ is ρ biased
/// upwind (Holst). Wall: zero mass flux through the cut faces' closed part (the apertures).
/// Box faces: Dirichlet Φ = x + the PG dipole; the low faces of symmetry axes are closed.
///
/// Kept from the 2-D prototype (detail/planar_*.hpp): apertures and no cell volumes (steady),
/// total potential, the face density from the face velocity, Holst's per-direction bias with
/// (C, M_c), Picard on ρ from the freestream. Changed for 3-D, and why:
///  - The linear solve: the frozen-ρ operator is a weighted graph Laplacian (one coefficient per
///    face, Dirichlet rows), symmetric positive definite, so preconditioned conjugate gradients
///    replace 2-D's sparse LU, whose fill grows as n^{4/3} in 3-D. The preconditioner is an
///    incomplete Cholesky of the first iteration's operator, kept for the whole solve (the
///    density changes by O(M²) between iterations: measured, the CG counts do not grow).
///  - Inexact Picard: each outer step solves L(ρ_k) δ = R(Φ_k) only to a relative η
///    (`linear_tolerance`, 1e-3), since the outer residual falls no faster than the Picard
///    contraction anyway; the stop is on the nonlinear residual, |R|₂ ≤ `residual_drop` ×
///    |R(freestream)|₂ (the flux the body blocks), 1e-8 by default.
///  - Picard converges to the 1e-8 drop up to the sphere at M 0.60 with its small supersonic
///    pocket (R/8, box 2R, from the M 0.57 field: 43 iterations, about 21 CG iterations each;
///    M 0.25: 8; M 0.5: 19; M 0: 8, the far-field moment's fixed point), slows down beyond (M 0.7
///    from 0.65: a 2e-6 drop after 100), and on the ONERA M6 converges to M 0.76, stalls at 0.80
///    and diverges at 0.84: the lagged density drops the hyperbolic part of the operator. Open
///    point: from the freestream at once, M 0.5 converges at R/8 (21 iterations) and R/12 (24)
///    but diverges at R/16 (200 iterations, residual up, the CG-scaling and sliver-velocity
///    fixes tried did not help); the same grid converges by Mach continuation (0 → 0.1 → … →
///    0.5: 21 iterations at 0.5, 39 at 0.55). Start fine grids that way: continuation.hpp
///    (`continue_to`, adaptive steps, the divergence guard `divergence_factor`,
///    `state`/`restore` of the last converged field).
///  - Newton (`settings.newton`, default off; core/newton_krylov.hpp, Jacobian-free Newton–Krylov
///    with FGMRES, Eisenstat–Walker forcing and Armijo backtracking): the state x = (Φ on the
///    fluid cells, Γ_j), R(x) = (evaluate()'s mass residuals, w × the Kutta residuals Γ_j −
///    (Φ_u − Φ_l)), w = h_x h_y/h_z (a full z face's a A/d: a unit of Φ weighs alike in both
///    rows). These are the equations Picard converges, so both reach one solution (tested: the
///    loads within 1e-6; measured Γ within 5e-11). The stop is Picard's (`residual_drop` on the
///    mass rows, the Kutta tolerance below), at every accepted iterate. The preconditioner is
///    one Picard linear step, z = J_P⁻¹ v with J_P = [−L, B; −C, I]: y = −L⁻¹ v_Φ by CG at the
///    loose `preconditioner_tolerance` (1e-2), S z_Γ = v_Γ/w + C y, z_Φ = y + W z_Γ, with L
///    assembled at each Newton iterate and its incomplete Cholesky, W and S kept from the
///    solve's first iterate (as Picard keeps them). FGMRES absorbs the inexact CG (a variable
///    preconditioner); the finite-difference J v brings in what L leaves out — ∂ρ/∂∇Φ, the
///    upwind bias, the far field — the hyperbolic part Picard drops.
///    Far field: the dipole moment is measured from x inside R (Picard's outer fixed point
///    folded into the residual) rather than frozen per Newton solve with an outer loop: one
///    solve, no outer tolerance, the same converged point as Picard's, and J v sees it; the cost,
///    a Green-surface sum per evaluation, is small beside evaluate(). Measured on the sphere
///    (R/8, box 2R, from the freestream; the frozen variant in a scratch driver, not kept): in R,
///    M 0 in 3 Newton steps and M 0.5 in 4 (quadratic to a 1e-13 drop); frozen per solve, M 0
///    needs 8 outer solves (16 Newton steps, the moment's fixed point as in Picard) and at M 0.5
///    the Newton solves at the frozen moments stalled (budget, line-search failures; not
///    understood) and the outer loop did not settle in 40 solves. So the moment stays in R.
///    Start: from a field far from the solution Newton can stall: fixed box values
///    (`boundary_potentials`) at the sphere's M 0.5 dipole against the freestream start (they
///    jump at the box's half cells): the 30-step budget spent at a 2e-2 drop, where Picard
///    converges in 18 and 3 Picard iterations first (`newton.picard_iterations`) then Newton
///    converge in 3 + 3 (tested). The default is 0 (every start in the tests converges without).
///    Divergence guard: the line search keeps |R| (the weighted norm) from rising, so the guard
///    never fires; a Newton failure is the JFNK's status in `newton_status` (line-search failure
///    or budget: not converged; non-finite: `diverged`), the field the last accepted iterate, so
///    continue_to treats it as a failed step unchanged.
///    Measured (Release, one core; Newton steps / FGMRES / R evaluations, wall time, against
///    Picard's iterations and time from the same start):
///      sphere R/8 M 0.5 from the freestream   4 / 24 / 29    0.08 s    Picard 21, 0.08 s
///      sphere R/8 M 0.6  from M 0.5           3 / 23 / 27    0.08 s    Picard 45, 0.17 s
///      sphere R/8 M 0.65 from 0.6             4 / 45 / 50    0.14 s    Picard 63, 0.24 s
///      sphere R/8 M 0.7  from 0.65            5 / 82 / 89    0.24 s    Picard 100: a 2e-6 drop
///      AR 5 c/6 M 0.5 from the freestream     4 / 24 / 29    0.50 s    Picard 19, 0.41 s
///      ONERA M6 c_r/8 M 0.76 → 0.82 → 0.8395  4 + 4 (34 FGMRES, 39 R in the last)   3.4 s
///      ONERA M6 c_r/12 M 0.5 → … → 0.8395     3+3+4+5+6 (71 FGMRES in the last)    63 s
///    (a Newton step costs about as many FGMRES iterations as Picard iterations would, each an
///    evaluate() and a loose CG; the gain is past the critical Mach). ONERA M6 at M 0.8395,
///    α 3.06°: C_L 0.249 (c_r/8), 0.253 (c_r/12) against the published inviscid 0.27–0.32, the
///    coarse grids' lift deficit (24 %, 18 % at M 0.5) taken out 0.329, 0.307; shock Mach 1.24,
///    1.29 (tests/aero_full_potential/lifting_wing_test.cpp, [fpnewton_slow]).
///  - The far field: 2-D's vortex + implicit Γ becomes the dipole updated from the field each
///    outer iteration (far_field.hpp argues the error and the convergence).
///  - Surface velocity: the cut cell's centred velocity is first order and noisy in 3-D (a
///    sliver's velocity comes from one face), so the wall speed is a weighted least-squares fit
///    of Φ on the cell's neighbours (3 × 3 × 3, or 5 × 5 × 5 when fewer than 14 are fluid),
///    quadratic, with the wall condition ∂Φ/∂n = 0 built in (the gradient at the wall point is
///    tangent by construction). Cp isentropic.
/// Wake and Kutta (issue 11 stage 2, part 3: `settings.wake`, wake_sheet.hpp, implicit_wing.hpp;
/// tests/aero_full_potential/lifting_wing_test.cpp):
///  - Stencil: the flat sheet lies on the node plane z = z_w (a half box, mirror plane y = 0).
///    Each z face of that plane in span column j (cell centre y_j < tip) that reaches aft of the
///    trailing edge x_te(y_j) carries the unknown jump Γ_j = Φ_upper − Φ_lower: its gradient is
///    (Φ_hi − Φ_lo − Γ_j)/d (the 2-D prototype's s_f Γ). A face holding the trailing edge counts
///    whole, since its part ahead of the edge is inside the wing. No other face crosses the sheet;
///    Γ = 0 beyond the tip (the tip vortex sits on the last column's edge).
///  - Kutta, Morino's form per column: Γ_j = Φ_u − Φ_l of the cells above and below z_w in the
///    last chord column (the last whose z face lies wholly ahead of the trailing edge);
///    `kutta_extrapolated` takes that difference linearly to x_te from the last two columns.
///  - Solve: the frozen-ρ operator L stays symmetric (CG as before); the few Γ are eliminated by
///    a Schur complement. With B = ∂R/∂Γ and C the Kutta rows, one Picard step is
///    y = L⁻¹R, S δΓ = C y − K, δΦ = y + W δΓ, where W = L⁻¹B (one CG solve per column) and
///    S = I − C W (dense LU) are computed at the first iteration of solve() and kept (ρ moves by
///    O(M²) afterwards, like the kept preconditioner). B includes the box faces' Dirichlet
///    values' dependence on Γ (the horseshoes below), so the step moves the far field with Γ
///    (lagging it instead: 15 iterations against 12 at M 0.3, 12 against 8 at M 0). Measured:
///    AR 5 at M 0.3, c/8, 20 columns: 12 Picard iterations to the 1e-8 drop (the closed sphere:
///    8 at M 0.25), 8 at M 0 (the lagged dipole), 19 at M 0.5; the 20 column solves cost about
///    twice the CG of the Picard steps. Converged when the mass residual meets `residual_drop`
///    and every |Γ_j − (Φ_u − Φ_l)| ≤ 1e3 residual_drop h.
///  - Far field: the box faces add the wake's horseshoes (far_field.hpp `wake_far_field`: each
///    column's doublet strip from its quarter chord to +∞, mirrored, the PG potential in
///    stretched coordinates); the dipole moment is measured from Φ less that potential. Measured: C_L changes by −0.009 % when the box grows
///    1.5× in y and z (AR 5, c/8; the brief's P2 target is 0.5 %).
///  - Loads: C_L = 2 ∫Γ dy / (U∞ S) (circulation_integral) and the pressure force Σ Cp W
///    (pressure_force). The surface fit of a lifting body keeps only neighbours on the wall's own
///    side of the chord line (their potentials differ by the bound circulation across a thin
///    section), and takes the tangent plane from the cell's wall vector within half a cell of the
///    trailing edge (the projected point sits on the edge). The two lifts agree within 5–13 % at
///    c/8–c/16 (AR 5); the pressure drag is not usable (0.01–0.05 at zero lift: the nose cells).
///  - Weaker than asked: the lift converges slowly in h (AR 5 at M 0.3 below the thin lattice by
///    14 % at c/8, 7.7 % at c/12, 1.6 % at c/16, still rising; the swept tapered wing 24 % at
///    c_r/8, 14 % at c_r/12); the ONERA M6 at M 0.8395 is out of Picard's reach (converges to
///    M 0.76, stalls at 0.80, diverges at 0.84; the Newton mode above reaches it); merged slivers are
///    refused with a wake; the sheet is flat (no relaxation).
/// Not built here (next parts): the panel coupling (cut cells
/// taking the surface potential from the panels), the exact far field from the integral
/// representation, parallel residuals (core/parallel_for.hpp: the face loops are independent).

#include <Eigen/Core>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/Sparse>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "storesep/aero/full_potential/cut_cells.hpp"
#include "storesep/aero/full_potential/far_field.hpp"
#include "storesep/aero/full_potential/isentropic_density.hpp"
#include "storesep/aero/full_potential/wake_sheet.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/newton_krylov.hpp"

namespace storesep::aero::full_potential {

/// The Newton mode of `field_solver::solve()` (see "Newton" in the file comment).
struct field_newton_settings {
  bool enabled = false;                  ///< false: Picard (every earlier result unchanged)
  double preconditioner_tolerance = 1e-2;  ///< η of the CG inside each preconditioner application
  /// Picard iterations before the Newton steps (a start far from the solution, e.g. fixed box
  /// values the start field does not meet: see "Newton" in the file comment); 0: none.
  int picard_iterations = 0;
  /// The JFNK's own budget and tolerances (the stop is the field solver's: `residual_drop` and
  /// the Kutta rows, the same as Picard's).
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

struct field_solver_settings {
  double mach = 0.0;                ///< M∞ (subsonic)
  double gamma = 1.4;
  density_bias bias{1.0, 0.95};     ///< C, M_c (the 2-D prototype's final stage)
  int max_iterations = 200;         ///< Picard iterations per solve()
  double residual_drop = 1e-8;      ///< stop at |R|₂ ≤ residual_drop |R(freestream)|₂
  double moment_tolerance = 0.0;    ///< or when the dipole moment changes by less (relative); 0: off
  double linear_tolerance = 1e-3;   ///< η of each conjugate-gradient solve (relative)
  int max_linear_iterations = 2000;
  bool dipole_far_field = true;     ///< false: the freestream alone on the box faces
  /// The box faces' Dirichlet values given from outside and fixed for the solve: the total
  /// potential Φ at the columns of `points` (physical, this solver's frame, U∞ = 1), e.g.
  /// panel_boundary.hpp's integral representation (report 000 eq. 4). Called once, at
  /// construction, with every box face's centre. Absent: the dipole (and the wake's horseshoe)
  /// far field, updated from the field. Closed bodies only: with a wake the box faces' jump must
  /// be the field's own Γ, which needs the panel coupling (not built yet).
  std::function<void(const Eigen::Matrix3Xd& points, Eigen::VectorXd& potentials)> boundary_potentials;
  /// Divergence guard (continuation.hpp): stop early once |R|₂ exceeds both this × the smallest
  /// |R|₂ of the solve() so far and the |R|₂ it started from (`field_diagnostics::diverged`);
  /// 0: off (run to max_iterations). A rise that stays below the start can be Picard's own
  /// transient: the spheroid a/b 4 at b/6, M 0.5 → 0.55 rises 10× and then converges.
  double divergence_factor = 0.0;
  /// A lifting body's flat wake (absent: a closed, non-lifting body, Γ ≡ 0).
  std::optional<wake_sheet> wake;
  /// Kutta from the potentials' difference extrapolated linearly to the trailing edge from the
  /// last two chord columns, instead of the last column's difference.
  bool kutta_extrapolated = false;
  /// Newton–Krylov instead of Picard (default off).
  field_newton_settings newton;

  void validate(const std::string& path) const {
    require(mach >= 0.0 && mach < 1.0, path + ".mach", mach, "in [0, 1) (a subsonic freestream)");
    require(gamma > 1.0, path + ".gamma", gamma, "> 1");
    require(bias.coefficient >= 0.0, path + ".bias.coefficient", bias.coefficient, ">= 0");
    require(bias.switching_mach > 0.0, path + ".bias.switching_mach", bias.switching_mach, "> 0");
    require(max_iterations >= 1, path + ".max_iterations", max_iterations, ">= 1");
    require(residual_drop > 0.0 && residual_drop < 1.0, path + ".residual_drop", residual_drop, "in (0, 1)");
    require(moment_tolerance >= 0.0, path + ".moment_tolerance", moment_tolerance, ">= 0");
    require(linear_tolerance > 0.0 && linear_tolerance < 1.0, path + ".linear_tolerance", linear_tolerance, "in (0, 1)");
    require(max_linear_iterations >= 1, path + ".max_linear_iterations", max_linear_iterations, ">= 1");
    require(divergence_factor == 0.0 || divergence_factor > 1.0, path + ".divergence_factor", divergence_factor,
            "0 (off) or > 1");
    if (wake) wake->validate(path + ".wake");
    newton.validate(path + ".newton");
    require(!(wake && boundary_potentials), path + ".boundary_potentials", "given",
            "absent for a lifting body (a wake's jump on the box faces needs the panel coupling, not built yet)");
  }
};

struct field_diagnostics {
  int iterations = 0;            ///< Picard iterations of the last solve()
  int linear_iterations = 0;     ///< conjugate-gradient iterations, all of them
  double residual_drop = 1.0;    ///< final |R|₂ / |R(freestream)|₂
  bool converged = false;
  bool diverged = false;         ///< stopped by the divergence guard, or |R|₂ not finite
  /// Over the fluid cells, from the cell-centred velocities. A cut cell's centred velocity is
  /// first order (from one face where the other is closed): on the sphere at M 0.55, R/8, the
  /// maximum over all cells is 1.04 where the wall fit gives 0.95, so `max_uncut_mach` and the
  /// wall's figure are the ones to read for a sonic point.
  double max_local_mach = 0.0;
  double max_uncut_mach = 0.0;   ///< the same over the cells the wall does not cut
  int supersonic_cells = 0;      ///< cells with local Mach > 1 (all cells)
  double max_surface_mach = 0.0; ///< over the cut cells' wall velocities
  Eigen::Vector3d dipole = Eigen::Vector3d::Zero();  ///< the far field's moment (stretched) [m³]
  double kutta_residual = 0.0;   ///< max |Γ − (Φ_u − Φ_l)| over the span columns [m] (lifting)
  // The Newton mode (`iterations` counts its Newton steps and any Picard iterations before them;
  // `linear_iterations` the CG of its preconditioner and of the jump responses).
  int krylov_iterations = 0;     ///< FGMRES iterations of the last solve()
  int residual_evaluations = 0;  ///< evaluations of R (Jacobian–vector products, line search)
  std::string newton_status;     ///< newton_krylov's status (empty: Picard)
};

/// The flow at one cut cell's wall point.
struct surface_sample {
  Eigen::Vector3d point, normal, wall;  ///< cell_wall's point, normal (into the fluid), W
  Eigen::Vector3d velocity;             ///< tangent, freestream units
  double speed = 0.0, pressure_coefficient = 0.0, local_mach = 0.0;
};

/// Mass flux out of a closed surface: the net, and the inflow alone (its scale).
struct mass_balance {
  double net = 0.0, inflow = 0.0;
};

class field_solver {
 public:
  STORESEP_DECL field_solver(const cut_cells& cells, const field_solver_settings& settings);

  /// Changes M∞ and the bias keeping the current field (continuation, a Mach sweep).
  STORESEP_DECL void set_conditions(double mach, density_bias bias);
  /// Picard iterations (or Newton steps, `settings().newton`) from the current field to the
  /// settings' stop.
  STORESEP_DECL field_diagnostics solve();
  /// Switches the Newton mode on or off keeping the field (a Picard start, then Newton).
  void set_newton(const field_newton_settings& newton) {
    newton.validate("field_solver.newton");
    s_.newton = newton;
  }
  /// The wall flow at every cut control volume (cut_cells::walls() order).
  STORESEP_DECL std::vector<surface_sample> surface() const;
  /// Mass flux out of the faces around the grid cells [lo, hi) (index ranges per axis; the
  /// closed wall and symmetry faces carry none).
  STORESEP_DECL mass_balance mass_flux(const std::array<int, 3>& lo, const std::array<int, 3>& hi) const;
  /// The residual of the current field (net mass outflow per fluid cell).
  const Eigen::VectorXd& residual() const { return residual_; }

  const cut_cells& cells() const { return cells_; }
  const field_solver_settings& settings() const { return s_; }
  const dipole_far_field& far_field() const { return far_; }
  int unknowns() const { return static_cast<int>(cell_of_.size()); }
  /// Active (unknown) index of grid cell c, −1 if solid.
  int active(int c) const { return active_[static_cast<std::size_t>(c)]; }
  const Eigen::VectorXd& potential() const { return phi_; }
  /// The field alone (Φ, the far-field moment and the wake's Γ): a continuation keeps the last
  /// converged one and puts it back after a failed step (continuation.hpp); the conditions are
  /// not part of it.
  struct field_state {
    Eigen::VectorXd potential;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    std::vector<double> circulation;
  };
  field_state state() const { return {phi_, far_.moment, gamma_}; }
  void restore(const field_state& state) {
    require(state.potential.size() == phi_.size() && state.circulation.size() == gamma_.size(), "field_solver.state",
            state.potential.size(), "a field of this solver's " + storesep::detail::to_text(phi_.size()) + " unknowns and " +
                                        storesep::detail::to_text(gamma_.size()) + " wake columns");
    phi_ = state.potential;
    far_.moment = state.moment;
    gamma_ = state.circulation;
    evaluate();  // residual(), mass_flux() and velocity() of the restored field
  }
  /// Cell-centred velocity of active cell a (freestream units).
  Eigen::Vector3d velocity(int a) const { return velocity_[static_cast<std::size_t>(a)]; }

  /// Lifting bodies: the wake jump Γ of each spanwise cell column [m] (freestream units: U∞ = 1),
  /// at the columns' centres y (circulation_stations), each a cell wide (column_width).
  const std::vector<double>& circulation() const { return gamma_; }
  const std::vector<double>& circulation_stations() const { return column_y_; }
  double column_width() const { return cells_.grid().spacing().y(); }
  /// ∫ Γ dy over the half span [m²]: C_L = 2 ∫Γ dy / (U∞ S_half) (Kutta–Joukowski).
  STORESEP_DECL double circulation_integral() const;
  /// The pressure force Σ Cp W over the walls, divided by q∞ [m²] (z: lift, x: drag in the
  /// solver's frame; a half body's symmetry-plane section carries none).
  STORESEP_DECL Eigen::Vector3d pressure_force() const;

 private:
  struct face {
    int lo = -1, hi = -1;   ///< active cells; −1: the box face (Dirichlet)
    int dir = 0;
    double area = 0.0;      ///< a A [m²]
    double distance = 0.0;  ///< [m]
    double fixed_boundary = 0.0;  ///< a box face's Dirichlet value from `boundary_potentials`
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int upstream_lo = -1, upstream_hi = -1;  ///< the faces before lo / after hi along dir
    int value_ll = -1, value_hh = -1, value_lh = -1, value_hl = -1;  ///< offsets into the matrix
  };
  struct green_face {
    int lo, hi, dir;
    double sign, area;
    Eigen::Vector3d centre;
  };
  STORESEP_DECL void evaluate();
  STORESEP_DECL void assemble();
  STORESEP_DECL Eigen::Vector3d measured_moment() const;
  STORESEP_DECL int conjugate_gradient(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const;
  STORESEP_DECL field_diagnostics solve_newton();
  STORESEP_DECL void field_figures(field_diagnostics& out) const;
  STORESEP_DECL double boundary_value(const face& f) const;
  STORESEP_DECL void setup_wake();
  STORESEP_DECL double wake_potential(const Eigen::Vector3d& p) const;
  STORESEP_DECL void kutta_residuals();
  STORESEP_DECL double kutta_jump(const Eigen::VectorXd& x, std::size_t column) const;
  STORESEP_DECL void factor_jump_response();
  STORESEP_DECL bool at_trailing_edge(const cell_wall& wall) const;
  STORESEP_DECL bool same_side(const Eigen::Vector3d& wall, const Eigen::Vector3d& p) const;

  const cut_cells& cells_;
  field_solver_settings s_;
  isentropic_gas gas_;
  dipole_far_field far_;
  std::vector<int> active_, cell_of_;
  std::vector<face> faces_;
  std::vector<int> cell_faces_;  ///< 6 per active cell: face, −1 closed, −2 symmetry
  std::vector<green_face> green_;
  std::array<double, 3> green_multiplicity_{1.0, 1.0, 1.0};
  Eigen::SparseMatrix<double> operator_;
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> preconditioner_;
  Eigen::VectorXd phi_, residual_;
  std::vector<double> gradient_, rho_, rho_biased_, mach2_;
  std::vector<Eigen::Vector3d> velocity_;
  double reference_residual_ = 1.0;
  int linear_iterations_ = 0;
  // Lifting bodies (empty without a wake).
  struct kutta_cells {
    int upper = -1, lower = -1, upper2 = -1, lower2 = -1;  ///< the last chord column, and the one before
    double weight = 1.5;  ///< the extrapolation's: 1 + (x_te − x_last)/h_x
  };
  std::vector<int> face_jump_;           ///< per face: its span column if the sheet crosses it, else −1
  std::vector<double> gamma_, column_y_, kutta_;
  std::vector<kutta_cells> kutta_cells_;
  wake_far_field wake_far_;
  Eigen::MatrixXd jump_response_;        ///< L⁻¹ B: the field's response to a unit jump per column
  Eigen::MatrixXd schur_;                ///< I − C L⁻¹ B (LU-factored below)
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_lu_;
};

}  // namespace storesep::aero::full_potential

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/full_potential/impl/field_solver.ipp"
#endif
