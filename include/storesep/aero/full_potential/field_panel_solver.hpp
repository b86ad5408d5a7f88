#pragma once
/// @file
/// Issue 11 stage 2, "Coupling" (the design brief §1.3 and §5 stage 2; report 000 eqs. 4, 9–15
/// and "Numerical Procedure"): the panel method and the full-potential field, coupled through
/// the field's nonlinear volume sources.
///
/// Formulation. The total perturbation potential is φ = φ_panels + φ_vol, φ_vol = ∭ G_nl K dV
/// (volume_integral.hpp: the PG kernel, i.e. Laplace's in the stretched coordinates of the box),
/// G_nl = L_PG(Φ) − L_FP(Φ) the field's nonlinear remainder (band_field.hpp). The panels carry
/// the Prandtl–Glauert kernel (Göthert's rule, panel_method.hpp) and see φ_vol as an external
/// smooth potential: its sources lie in the band_field's unknown cells, at least a band width
/// from every surface. So each panel solve is `panel_method::solve(onset, u_vol)` with u_vol =
/// ∇φ_vol at the centroids (the tangency of the sum; equivalent to report 000 eq. 12's Σ G D on
/// the right-hand side: panel_method.hpp, "External velocity"), and the field's Dirichlet values
/// (the band's cells next to the unknowns and the box faces: the integral representation,
/// report 000 eq. 4 made explicit) are Φ = x_S + φ_panels/V∞ + φ_vol.
///
/// The loop (report 000 "Numerical Procedure", with under-relaxation of G as the brief asks):
///   G = 0; repeat { u_vol at the centroids; panel solve; Φ at band.dirichlet_points();
///   band.solve(); G ← G + ω (G_nl − G) } until every load coefficient changes by less than
///   `load_tolerance` relative (report 003 §2.2; 4 digits) and the surface potential μ by less
///   than `potential_tolerance` of max |μ|. The loads of iteration k are those of the panel solve
///   with the G of iteration k − 1, so the status `converged` is reached at the earliest in the
///   second iteration — except when G does not change (G_nl = G exactly, e.g. the linear limit
///   `band.nonlinear = false`, G_nl ≡ 0): the next solve would repeat this one, so the loop stops
///   converged after one iteration. Other statuses: `iteration_budget` (the last iterate is
///   returned, flagged) and `diverged` (a non-finite load or source, the band's own divergence,
///   or, from the fourth iteration, a load change above `divergence_factor` × the smallest one
///   so far, floored at `load_tolerance`); never a silent result. ω = 0.6 by default (the brief's 0.5–0.8; measured below).
///   `converged` also needs the field solve behind the last G to have met its own stop
///   (band_field's residual drop); each iteration's field diagnostics are in the history.
///
/// Frames and units. The panel method works in A axes, physical m and m/s. The field works in
/// the solver frame S (full_potential_flowfield.hpp: `solver_placement`, x_S along u∞, U∞ = 1,
/// Φ in m): p_A = origin_A + axes_A p_S, u∞_A = V∞ axes_A e_x. The box (box_grid) must be
/// stretched with the flow's β (stretch_mach = the panel method's Mach), cubic cells h in
/// ξ = x_S/β; the volume integral's box is the same cells in ξ (spacing (h, h, h), origin the
/// stretched lower corner). Velocities: ∂/∂x_S = β⁻¹ ∂/∂ξ, so u_vol_S = (φ_ξ/β, φ_y, φ_z) in
/// freestream units and u_vol_A = V∞ axes_A u_vol_S [m/s]; φ_panels [m²/s]/V∞ is in the field's
/// units. Centroids outside the box or in its outer half cell (where potential_at's stencil is
/// one-sided: volume_integral.hpp) get u_vol from the direct sum over the source cells (the
/// closed-form cell potential's gradient within `near_cells` cells, the point source beyond:
/// the cells are cubes in ξ, whose quadrupole vanishes, so the point form errs by O((h/d)⁴));
/// the rest `volume_integral::potentials_at`. φ_vol at the Dirichlet points: a cell centre takes
/// the FFT's own cell value, a box-face centre the cubic extrapolation from the three cells
/// inside, other points potentials_at.
///
/// Surfaces for the band: every panel (quadrilaterals split into two triangles) and every wake
/// strip, (a, b, b − L x̂_A, a − L x̂_A) with the panel method's wake length L, mapped A → S.
///
/// What is lost: band_field gives G = 0 in its band (the cells within band_width h of a
/// surface), and that layer carries the largest G_nl (on a sphere it falls like r⁻⁶): missing,
/// the nonlinear part is lost at first order in h (band_field.hpp). By default
/// (`fill_band_sources`) each Dirichlet cell takes the mean G_nl of its unknown face neighbours:
/// the part of such a cell that lies inside a body is harmless (a source inside a closed body
/// does not change the outer flow: the panels cancel it, volume_source_test.cpp), the part in
/// the fluid restores most of the layer. Deeper band cells keep G = 0, and the flow inside the
/// band is the panels' (linear PG plus u_vol).
///
/// The panel side (`coupled_panels`): a `panel_method` of one mesh (`method_panels`: the form
/// above, results bit-identical to it) or an `aircraft_store_system` at a store pose
/// (`store_system_panels`, moving_store.hpp: the aircraft and store blocks factorised once, the
/// cross blocks per pose; the store's loads model full_potential_aero.hpp). The box
/// (`field_panel_box`: the grid and the volume integral with its FFT kernel) depends only on the
/// box and the Mach number: built once, shared (shared_ptr<const>) by every solver on it; the
/// band (the surfaces' classification of the cells) depends on the pose and is built by each
/// solver. The box stays fixed in the aircraft frame (report 000's configuration-independent
/// grid). Warm start: `solve(initial_source)` starts the loop from a given G instead of 0 (its
/// cell potential computed first); everything else is the loop above.
///
/// Unsteady (stage 3, `set_unsteady`): the band's ∂Φ/∂t and ∂ρ/∂t terms (band_field.hpp,
/// "Unsteady") enter G_nl, so the panels keep the steady PG operator of the aircraft frame and
/// the loop is unchanged; each result carries its last field Φ and ρ (the next step's input).
///
/// Not built: symmetry planes (the volume integral has no mirror: refused), the field as an
/// AircraftFlowfield (the products are here for it).
///
/// Measured (tests/aero_full_potential/field_panel_test.cpp, "[field_panel]", Release):
///  - linear limit: G ≡ 0, loads and μ equal to `solve(onset)` bit for bit, one iteration; the
///    field's Φ against the panels' at the unknown cells within 4 % of max |φ| (h = 0.2 m).
///  - sphere, Janzen–Rayleigh slope of q_eq against M² (exact 0.31307; the cut-cell solver
///    0.3052 at R/8): 0.2979 (−4.8 %) at 1,152 panels, h = R/6 (band filled; 0.2798 with G = 0
///    in the band), 0.3089 (−1.3 %) at 512 panels, R/12; the panels alone 0.218. The brief's
///    3 % needs R/12.
///  - wing (M 0.7, α 4°, max local Mach 0.83): the box grown 1.5× in y and z changes C_Fz by
///    2e-4 relative, against the coupling's 2.7 %; the loop contracts by ≈ 0.44 per iteration at
///    ω = 0.6. Outer iterations to the stop against ω ("[field_panel_slow]"): 0.5: 12, 0.6: 10,
///    0.8: 7, 1.0: 5 (C_Fz within 1e-5). ω stays 0.6, inside the brief's 0.5–0.8: ω = 1 is
///    untried with a supersonic pocket, where G_nl is the stiff part.
///  - u_vol: the direct sum meets potential_at across the outer cells' centres within 4.2e-3
///    of the peak |∇φ| and the monopole far away within 1e-8; results bit-identical for 1 and 2
///    threads.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "storesep/aero/full_potential/band_field.hpp"
#include "storesep/aero/full_potential/box_grid.hpp"
#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/full_potential/volume_integral.hpp"
#include "storesep/aero/panel/moving_store.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/core/config.hpp"

namespace storesep::aero::full_potential {

struct field_panel_settings {
  double airspeed = 1.0;             ///< V∞ [m/s]
  double relaxation = 0.6;           ///< ω: G ← G + ω (G_nl − G), the brief's 0.5–0.8
  double load_tolerance = 1e-4;      ///< relative change of every load coefficient (report 003 §2.2)
  /// Each coefficient's change is relative to max(|c|, load_floor): a load that is zero by
  /// symmetry converges on the floor (coefficient units).
  double load_floor = 1e-3;
  double potential_tolerance = 1e-4;  ///< max |Δμ| / max |μ| between iterations
  int max_outer_iterations = 30;
  double divergence_factor = 100.0;  ///< a load change above this × max(the smallest one, load_tolerance): diverged
  /// The loads: every component's panels, or the on_store components' only.
  bool store_only = false;
  Eigen::Vector3d moment_reference_A = Eigen::Vector3d::Zero();  ///< [m]
  double reference_area = 1.0;       ///< S_ref [m²]: C_F = F/(q S_ref)
  double reference_length = 1.0;     ///< l_ref [m]: C_M = M/(q S_ref l_ref)
  /// Cells (largest stretched edge) within which an outside centroid's u_vol uses the closed-form
  /// cell gradient.
  double near_cells = 6.0;
  /// Extrapolate G_nl into the band's Dirichlet cells (each the mean of its unknown face
  /// neighbours' G_nl) instead of leaving them 0 (the file comment, "What is lost").
  bool fill_band_sources = true;
  band_field_settings band;          ///< its `mach` is set from the panel method
  volume_integral_options volume;
  int threads = 1;                   ///< volume-integral evaluations (bit-identical for any count)

  /// Throws `invalid_input` naming `path`.<field>.
  STORESEP_DECL void validate(const std::string& path) const;
};

enum class field_panel_status { converged, iteration_budget, diverged };

struct field_panel_iteration {
  std::array<double, 6> loads{};  ///< C_Fx, C_Fy, C_Fz, C_Mx, C_My, C_Mz (A axes) of this iteration's panel solve
  double load_change = 0.0;       ///< max relative change against the previous iteration (0 in the first)
  double potential_change = 0.0;  ///< max |Δμ| / max |μ| (0 in the first)
  double source_change = 0.0;     ///< max |G_nl − G| before the relaxation [1/m]
  band_field_diagnostics band;    ///< the field solve's
};

struct field_panel_diagnostics {
  field_panel_status status = field_panel_status::iteration_budget;
  int outer_iterations = 0;
  std::vector<field_panel_iteration> history;
  double max_local_mach = 0.0;  ///< the last field solve's, over the unknown cells
  int supersonic_cells = 0;
  double panel_seconds = 0.0, band_seconds = 0.0, volume_seconds = 0.0, boundary_seconds = 0.0;  ///< wall time
};

struct field_panel_result {
  panel::panel_solution panels;   ///< the last panel solve (its Cp includes u_vol)
  std::array<double, 6> loads{};  ///< its load coefficients (field_panel_iteration::loads)
  Eigen::VectorXd source;         ///< G per box cell (the relaxed one the last panel solve saw) [1/m]
  Eigen::VectorXd volume_potential;  ///< φ_vol per box cell [m]
  Eigen::Matrix3Xd added_velocity_A;  ///< u_vol at the centroids [m/s]
  /// The last field solve's Φ and cell density per box cell (band_field::cell_potential and
  /// cell_density; NaN off its cells; empty when no field solve ran): the next step's unsteady input.
  Eigen::VectorXd field_potential, field_density;
  field_panel_diagnostics diagnostics;
};

/// The panel side of the coupled loop (the file comment): the configuration's panels in A axes,
/// solved with an external velocity at their centroids. Called a few times per outer iteration.
class coupled_panels {
 public:
  virtual ~coupled_panels() = default;
  /// Every panel, in the solution's order (A axes, physical).
  virtual const panel::surface_mesh& mesh() const = 0;
  /// Physical panel geometry (A axes) in the same order.
  virtual const std::vector<panel::panel_geometry>& physical_panels() const = 0;
  virtual double mach() const = 0;
  /// The wake strips' length along −x_A [m] (the band's wake surfaces).
  virtual double wake_length() const = 0;
  /// The tangency of the sum: panel_method::solve(onset, u_vol)'s formulas.
  virtual panel::panel_solution solve(const panel::onset_flow& onset, const Eigen::Matrix3Xd& u_vol_A) const = 0;
  /// φ_panels [m²/s] of a solution at points of A (physical).
  virtual void perturbation_potentials(const panel::panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                       Eigen::VectorXd& out) const = 0;
};

/// A panel_method of one mesh (kept by reference: it must outlive the adapter).
class method_panels final : public coupled_panels {
 public:
  explicit method_panels(const panel::panel_method& method) : method_(method) {}
  const panel::surface_mesh& mesh() const override { return method_.mesh(); }
  const std::vector<panel::panel_geometry>& physical_panels() const override { return method_.physical_panels(); }
  double mach() const override { return method_.mach(); }
  STORESEP_DECL double wake_length() const override;
  panel::panel_solution solve(const panel::onset_flow& onset, const Eigen::Matrix3Xd& u_vol_A) const override {
    return method_.solve(onset, u_vol_A);
  }
  void perturbation_potentials(const panel::panel_solution& s, const Eigen::Matrix3Xd& points_A,
                               Eigen::VectorXd& out) const override {
    method_.perturbation_potentials(s, points_A, out);
  }
  const panel::panel_method& method() const { return method_; }

 private:
  const panel::panel_method& method_;
};

/// An aircraft_store_system at one store pose, its pose's blocks in the caller's workspace (one
/// trajectory's; the system and the workspace must outlive the adapter). `last_report()`: the
/// last solve's GMRES figures.
class store_system_panels final : public coupled_panels {
 public:
  STORESEP_DECL store_system_panels(const panel::aircraft_store_system& system, const panel::store_pose& pose,
                                    panel::aircraft_store_system::workspace& scratch);
  const panel::surface_mesh& mesh() const override { return mesh_; }
  const std::vector<panel::panel_geometry>& physical_panels() const override { return physical_; }
  double mach() const override { return system_.mach(); }
  double wake_length() const override { return system_.wake_length(); }
  STORESEP_DECL panel::panel_solution solve(const panel::onset_flow& onset, const Eigen::Matrix3Xd& u_vol_A) const override;
  STORESEP_DECL void perturbation_potentials(const panel::panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                             Eigen::VectorXd& out) const override;
  const panel::store_pose& pose() const { return pose_; }
  const panel::moving_store_report& last_report() const { return report_; }

 private:
  const panel::aircraft_store_system& system_;
  panel::store_pose pose_;
  panel::aircraft_store_system::workspace& scratch_;
  panel::surface_mesh mesh_;
  std::vector<panel::panel_geometry> physical_;
  mutable panel::moving_store_report report_;
};

/// What depends on the box alone: the grid and the volume integral (its FFT kernel). Immutable,
/// shared by every solver on the box (thread-safe: each solve has its own workspaces).
class field_panel_box {
 public:
  /// Validates the grid (stretch_mach = `mach`, no symmetry plane) and builds the volume
  /// integral on the stretched cells (the file comment, "Frames and units").
  STORESEP_DECL field_panel_box(const box_grid_settings& grid, double mach, const volume_integral_options& volume = {});
  const box_grid& grid() const { return grid_; }
  const volume_integral& volume() const { return *volume_; }
  double mach() const { return mach_; }
  double beta() const { return beta_; }

 private:
  box_grid grid_;
  double mach_ = 0.0, beta_ = 1.0;
  std::unique_ptr<const volume_integral> volume_;
};

class field_panel_solver {
 public:
  /// `method` must outlive the solver (a reference is kept). Validates the settings, the
  /// placement, the grid (stretch_mach = the method's Mach, no symmetry plane), then classifies
  /// the band and builds the volume integral (its own box, with `settings.volume`).
  STORESEP_DECL field_panel_solver(const panel::panel_method& method, const solver_placement& placement,
                                   const box_grid_settings& grid, const field_panel_settings& settings);
  /// Any panel side on a shared box: `panels` must outlive the solver; the box's Mach is the
  /// panels' (`settings.volume` is unused: the box's integral is built). Classifies the band
  /// for the panels' surfaces.
  STORESEP_DECL field_panel_solver(const coupled_panels& panels, const solver_placement& placement,
                                   std::shared_ptr<const field_panel_box> box, const field_panel_settings& settings);

  /// The coupled loop from G = 0 (the file comment).
  STORESEP_DECL field_panel_result solve();
  /// The loop from the source `initial_source` (one value per box cell [1/m]; the warm start).
  STORESEP_DECL field_panel_result solve(const Eigen::VectorXd& initial_source);
  /// The loop for `onset` (its freestream must be the field's, airspeed × the placement's x_S;
  /// the store's velocity and rate may be set), from `initial_source` (null: G = 0).
  STORESEP_DECL field_panel_result solve(const panel::onset_flow& onset, const Eigen::VectorXd* initial_source);

  /// One panel solve for `onset` with a given source G and its cell potential φ_vol (no field
  /// solve, no loop): the loop's first panel solve from that G (the time-accurate queries of
  /// full_potential_aero: the field frozen at the last accepted step). Status converged, one
  /// outer iteration; field_potential / field_density empty.
  STORESEP_DECL field_panel_result solve_panels(const panel::onset_flow& onset, const Eigen::VectorXd& source,
                                                const Eigen::VectorXd& volume_potential);
  /// The field's unsteady terms from the previous accepted field (band_field::set_unsteady, issue
  /// 11 stage 3): every later solve() includes them in G_nl; the panels stay the steady PG operator.
  STORESEP_DECL void set_unsteady(const band_unsteady_input& input);

  /// Φ = x_S + φ_panels/V∞ + φ_vol at points of S inside the box (the Dirichlet formula), for a
  /// panel solution and a source G with its cell potential.
  STORESEP_DECL void total_potentials(const panel::panel_solution& s, const Eigen::VectorXd& source,
                                      const Eigen::VectorXd& volume_potential, const Eigen::Matrix3Xd& points_S,
                                      Eigen::VectorXd& out) const;
  /// ∇φ_vol [freestream units, S axes] at points of S for a source G and its cell potential:
  /// inside the box volume_integral::potentials_at, outside the direct sum (the file comment).
  STORESEP_DECL void volume_velocities_S(const Eigen::Matrix3Xd& points_S, const Eigen::VectorXd& source,
                                         const Eigen::VectorXd& volume_potential, Eigen::Matrix3Xd& out_S) const;
  /// u_vol [m/s, A axes] at the panel centroids for a source G and its cell potential.
  STORESEP_DECL void volume_velocities(const Eigen::VectorXd& source, const Eigen::VectorXd& volume_potential,
                                       Eigen::Matrix3Xd& out_A) const;

  const band_field& band() const { return *band_; }
  const volume_integral& volume() const { return box_->volume(); }
  const box_grid& grid() const { return box_->grid(); }
  const coupled_panels& panels() const { return *panels_; }
  const solver_placement& placement() const { return placement_; }
  const field_panel_settings& settings() const { return s_; }
  /// The surface triangles given to the band (S, physical).
  const std::vector<band_field::triangle>& surfaces_S() const { return surfaces_; }

 private:
  /// The band, its Dirichlet cells' neighbour lists (after the settings and the box are set).
  STORESEP_DECL void classify();
  std::unique_ptr<const coupled_panels> own_panels_;  ///< the panel_method form's adapter
  const coupled_panels* panels_ = nullptr;
  solver_placement placement_;
  field_panel_settings s_;
  std::shared_ptr<const field_panel_box> box_;
  double beta_ = 1.0;
  std::vector<band_field::triangle> surfaces_;
  std::unique_ptr<band_field> band_;
  /// Per Dirichlet cell: the cell, then its unknown face neighbours (fill_band_sources).
  std::vector<std::vector<int>> band_neighbours_;
};

}  // namespace storesep::aero::full_potential

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/full_potential/impl/field_panel_solver.ipp"
#endif
