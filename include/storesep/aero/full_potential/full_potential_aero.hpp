#pragma once
/// @file
/// The store-load model of the coupled full-potential method (issue 11 stage 4; report 000 "AMAR":
/// the panel method plus the field's nonlinear volume sources, field_panel_solver.hpp): the
/// full-potential sibling of panel_aero.hpp. At every query the store, placed at its pose, and
/// the aircraft are solved together with the field's volume sources, and the loads are the
/// surface pressure integrated over the store's panels about the CG, plus the axial force from CA.
///
/// Formulation (per query, `load_query`; frames as panel_aero.hpp, the pieces shared through
/// panel/detail/store_loads.hpp):
///  1. the pose and the onset (panel_aero.hpp steps 1–2: the store's velocity and rate in the
///     tangency condition, report 000 eq. 8);
///  2. the panel side is the `aircraft_store_system` at that pose (moving_store.hpp: aircraft
///     and store blocks factorised once, the cross blocks per pose, filled once per query and
///     reused by every outer iteration), seen by the loop through `store_system_panels`;
///  3. the field box is fixed in the aircraft frame (report 000's configuration-independent grid:
///     `field_panel_box`, the grid and the FFT kernel of the volume integral built once and shared);
///     the band (the cells the surfaces cut or lie near) is classified per pose, the store moves;
///  4. the coupled loop (field_panel_solver.hpp, report 000 "Numerical Procedure" with the
///     under-relaxation of G) from the **carriage G** (below) to the load tolerance on the store's
///     loads (`store_only`, about the CG);
///  5. the store panels' Cp (isentropic or linear, panel_aero.hpp step 3; it includes u_vol, the
///     volume sources' velocity) → wrench (F_B = −q∞ Σ Cp A n, M_B = Σ c × F, the axial force
///     −q̄ S CA) → coefficients (report 003).
///
/// DECISION — the warm start. Construction solves the loop with the store at carriage from G = 0
/// (cold) and keeps its G; every query starts from that carriage G, not from the previous
/// query's. So a query's result depends on its pose and onset alone (history-free): trajectories
/// are bit-identical for any thread count and any order of queries, and a restart is
/// bit-identical without carrying the ~10⁵ doubles of G in the restart file. The price: a pose far
/// from carriage starts further from its solution than the previous step's G would be.
///
/// Statuses. A query whose loop ends `diverged` throws `full_potential_aero_error` (a
/// std::runtime_error: like table_range_error it propagates out of simulator::run, naming the
/// time, the pose and the loop's figures); one that ends on `iteration_budget` throws the same
/// with `unconverged: error` (the default) and, with `unconverged: warn`, returns the last
/// iterate's loads and is counted (`unconverged_queries()`; the run's validity warnings say that
/// such queries are counted, and `last` in the workspace holds each query's figures). The
/// carriage solve at construction: `diverged` is refused (invalid_input), `iteration_budget`
/// refused with `error`, a validity warning with `warn` (the option of the FP flowfield's
/// `unconverged` key, build_full_potential.ipp).
///
/// Validity (`validity_warnings`): a run that does not start at carriage (the model places the
/// store relative to carriage), the fin-root and paneling warnings of panel_aero, an unconverged
/// carriage solve, a supersonic pocket in the carriage field (max local Mach ≥ 1: the bias
/// switching of band_field applies), and the `warn` policy's counting.
///
/// Immutable after construction (the factorised system, the box and the carriage G are shared by
/// copies through shared_ptr<const>; the counters are atomics that no result reads); a query's
/// scratch (the pose's blocks, Cp, the loop's figures) is in a `workspace` the caller owns, one
/// per trajectory. Frames and units: SI; the field in the solver frame S of `solver_placement::
/// for_flight(α, β, carriage CG)` (x_S along u∞), its box given in S's stretched coordinates
/// (ξ = x_S/β), so a query must have the model's airspeed, Mach, α and β (`initialise` checks).
///
/// Measured (tests/aero_full_potential/full_potential_aero_test.cpp, "[fp_aero]", Release, coarse
/// WL/AD half wing + pylon and the finned store (test::coarse_paneling), the box around them and
/// the store's path padded by 1 m, h 0.5 m; the whole tag 3.7 s):
///  - linear limit (band.nonlinear = false): the coefficients equal panel_aero's at carriage and
///    at a displaced, rotated, moving pose (asserted to 1e-10; they are the same bits), one outer
///    iteration;
///  - independent path: at carriage (M 0.6) the loop's store loads equal field_panel_solver on a
///    panel_method of the merged mesh (one LU) to 5.8e-13 relative, both 9 outer iterations
///    (asserted 1e-6: GMRES's 1e-12 against the LU; the loop's tolerance is 1e-4);
///  - M 0.6 (max local Mach 0.66, subcritical): FP against panel_aero at carriage, CY −0.1486 /
///    −0.1509, CN 0.8383 / 0.8374 (+0.11 %), Cl 0.0258 / 0.0259, Cm −1.1675 / −1.1662 (+0.11 %),
///    Cn −0.1962 / −0.1874 (+4.7 %): the nonlinear correction, second order in the perturbation,
///    is small on the normal force and pitching moment (asserted within 10 % and not equal), larger
///    on the small side-plane loads;
///  - warm start: at a displaced pose (0.3 m down, pitched 4.6°, yawed 1.7°, moving), 7 outer
///    iterations from the carriage G against 9 from G = 0, loads within 8.1e-6 relative (asserted:
///    fewer iterations, within 4 × the load tolerance);
///  - 1 and 2 threads bit-identical (the carriage G and a query's coefficients).
/// The example (examples/cases/generic_store_release_m06_fp_aero.json: 960 panels, 7,533 cells,
/// 10 ms held aero step): the model 1.4 s (carriage 8 outer iterations), the 0.4 s release 68 s on
/// 2 shared cores, the final attitude within 0.05° of the panel model's.
/// Benchmark (benchmarks/aero_full_potential_aero_bench.cpp, Release, 2 shared cores): the example's
/// grid: carriage cold 0.79 s, new pose 0.67 s; at 2,424 panels / 59,292 cells: carriage cold
/// 5.95 s (8 outer iterations; the goal ≤ 60 s at ~3,000 panels / 2e5 cells), new pose 6.4 s
/// (10 outer iterations; the goal ≤ 2 s: 3.2× over, 45 % of it the panels' potential at the
/// field's Dirichlet points, a direct sum per outer iteration; see the benchmark's comment).
///
/// Time-accurate mode (issue 11 stage 3, `time_accurate: true`; default false: the quasi-steady
/// model above, its bits unchanged; report 000 eqs. 2, 8, 13). DECISION — the panels stay the
/// steady Prandtl–Glauert operator of the aircraft frame A, and every unsteady term of the field
/// equation goes into the field sources G (report 000: G = G_steady + G_transient): the band's
/// density with ∂Φ/∂t and the mass equation's ∂ρ/∂t (band_field.hpp "Unsteady"), first-order
/// backward differences (BDF1, report 000's; why not BDF2: band_field.hpp) over the aero step,
/// from the previous accepted field Φ^{n−1}, ρ^{n−1}. The store panels' Cp takes the unsteady
/// Bernoulli term in the store frame: ∂φ/∂t|_A = dμ/dt|_B − v_s·∇φ, and the quasi-steady Cp of
/// step 5 (the velocity relative to the moving surface) already holds −v_s·∇φ, so the bracket
/// loses 2 (dμ/dt|_B)/V∞² (closed panels; a store panel is the same body point at every step, so
/// dμ/dt|_B = (μ^n − μ^{n−1})/Δt). The engine rules (simulator/system.hpp, held_aero_step.hpp):
///  - `on_step_accepted(t, x)` advances the field when the aero step (`time_step`, 0: every
///    accepted step) is due: the coupled loop at the accepted pose and onset with the unsteady
///    input over Δt = t − t_n, warm-started from the committed G, then commits G, φ_vol, Φ, ρ, μ
///    and dμ/dt (this trajectory's `time_accurate_state`, `committed()`);
///  - a query (every trial stage included) reads the committed state and never writes it: one
///    panel solve at the query's pose and onset (eq. 8 exact) with the committed G (the field
///    frozen at t_n, `solve_frozen`), and dμ/dt the committed one — ∂φ/∂t lags by one aero step
///    (the design brief §5 stage 3). So a query costs one panel solve, not a loop;
///  - `serialize_state` carries the committed state (4 vectors per box cell, 2 per store panel,
///    as hexadecimal doubles: a restart is bit-identical); `initialise` resets it to the carriage
///    solve at the run's start time (the store at rest at carriage: Φ^{n−1} the carriage field).
/// The model then holds one trajectory's state (one per simulator, which holds it by value);
/// copies share the factorised system, the box and the carriage solve.
/// Measured (tests/aero_full_potential/unsteady_test.cpp, "[fp_unsteady]", M 0.6, the coarse
/// configuration of "[fp_aero]", h 0.5 m):
///  - steady limit: one 10 ms step at carriage from the carriage field, the loads within 3.3e-5
///    relative of the carriage loads (2 outer iterations); the time-accurate model held at
///    carriage for three 10 ms steps: CN 0.838318 both, every coefficient within 1.4e-5 of the
///    quasi-steady model's (asserted 4 × the load tolerance);
///  - the store dropping at 10 m/s from the carriage field (one 10 ms step): C_Fz −1.1233 against
///    the quasi-steady −1.1243 (the largest load change 0.27 %);
///  - trial-stage queries leave the committed state bit-identical; a run continued from its
///    checkpoint is bit-identical to the whole run, with 1 and 2 threads.
/// Limit (measured): the ∂ρ/∂t term makes G stiff in the loop (∂G/∂Φ ~ M²/(V∞Δt)²): at V∞Δt =
/// 0.74 m (4 ms, 1.5 cells) the coupled loop diverged in 11 outer iterations at ω = 0.6; 10 ms
/// (1.86 m) converges in 2–5. A lower `relaxation` is the user's lever (untried).
///
/// Galilean check (measured, FAILS; tests/aero_full_potential/galilean_test.cpp "[fp_galilean]"):
/// the isolated store (the coarse wing 30 m above), pitched 5°, M 0.5, fixed in V∞ against the
/// frame A with the air at 0.8 V∞ and the store at 0.2 V∞ into it (h 0.5 m, 80 ms): the normal force
/// and pitching moment miss the fixed store's by 0.99 % (Δt 10 ms) / 1.00 % (20 ms), the quasi-steady
/// mode (PG at M_A 0.4) by 1.23 %: the unsteady terms recover 19 % of the Mach error (5 % at h 0.25),
/// and the rest falls with neither Δt, h nor the box's pad. Suspected (not verified): G = 0 in the
/// band (one to two cell layers at the store, where the M∞² − M_A² correction is largest) and Φ_t = 0
/// in the cells the store uncovers each step.
/// Not built: in the time-accurate mode, the unsteady term on thin store
/// sheets' ΔCp, a shed (time-stepping) wake, BDF2; the field's own symmetry plane (the volume
/// integral has no mirror, so a half-aircraft mesh is a half aircraft in free air); a box that
/// moves with the store; warm starts from the previous query in the quasi-steady mode (see the
/// decision).

#include <Eigen/Core>

#include <atomic>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "storesep/aero/concepts.hpp"
#include "storesep/aero/full_potential/box_grid.hpp"
#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/panel/detail/store_loads.hpp"
#include "storesep/aero/panel/moving_store.hpp"
#include "storesep/aero/panel/panel_aero.hpp"
#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/restart_archive.hpp"
#include "storesep/geometry/store_geometry.hpp"
#include "storesep/loads/aero_coefficients.hpp"
#include "storesep/loads/load_query.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::aero::full_potential {

/// What a query (or the carriage solve) does when the coupled loop stops on its iteration budget.
enum class unconverged_policy { error, warn };

/// What full_potential_aero needs besides the geometry, the flight condition and the box.
struct full_potential_aero_options {
  panel::paneling_options paneling{};
  panel::panel_method_options solver{};
  panel::moving_store_options iteration{};
  panel::pressure_rule cp = panel::pressure_rule::isentropic;
  /// The loop's settings: airspeed, references, moment reference and store_only are set by the
  /// model (the constructor's airspeed, the store's S and L, its CG; the store's loads).
  field_panel_settings field{};
  unconverged_policy unconverged = unconverged_policy::error;
  /// The queries' outer-iteration budget (0: field.max_outer_iterations, the carriage solve's):
  /// a query starts from the carriage G, so it may be given fewer iterations than the cold start.
  int query_max_outer_iterations = 0;
  /// The unsteady mode (issue 11 stage 3; the file comment, "Time-accurate mode"); false: the
  /// quasi-steady, history-free model (today's bits).
  bool time_accurate = false;
  /// Time-accurate mode: the field advances at the first accepted step at or after t_n + this
  /// [s] (0: every accepted step); the queries between read the committed field.
  double time_step = 0.0;
  /// Throws `invalid_input` naming `path`.<field>.
  STORESEP_DECL void validate(const std::string& path) const;
};

/// A query whose coupled loop diverged, or (unconverged: error) stopped on its iteration budget.
class full_potential_aero_error : public std::runtime_error {
 public:
  full_potential_aero_error(field_panel_status status, double t, int outer_iterations, double load_change,
                            const std::string& where)
      : std::runtime_error(compose(status, t, outer_iterations, load_change, where)),
        status_(status),
        t_(t),
        outer_iterations_(outer_iterations),
        load_change_(load_change) {}
  field_panel_status status() const noexcept { return status_; }
  double time() const noexcept { return t_; }
  int outer_iterations() const noexcept { return outer_iterations_; }
  double load_change() const noexcept { return load_change_; }

 private:
  STORESEP_DECL static std::string compose(field_panel_status status, double t, int outer_iterations,
                                           double load_change, const std::string& where);
  field_panel_status status_;
  double t_;
  int outer_iterations_;
  double load_change_;
};

/// One query's loop figures (the workspace's `last`).
struct full_potential_query_report {
  field_panel_status status = field_panel_status::converged;
  int outer_iterations = 0;
  double load_change = 0.0;     ///< the last iteration's
  double max_local_mach = 0.0;  ///< the last field solve's
};

class full_potential_aero {
 public:
  using policy_kind = aero_model_tag;
  static constexpr bool includes_rate_damping = true;
  static constexpr bool reads_airflow = true;

  /// Scratch of one trajectory's queries: the pose's blocks of the panel solve, the store
  /// panels' Cp and the last query's loop figures.
  struct workspace {
    Eigen::VectorXd cp;
    panel::aircraft_store_system::workspace system;
    full_potential_query_report last;
  };
  workspace make_workspace() const {
    workspace ws;
    ws.cp.setZero(loads_->panels);
    return ws;
  }

  /// @param geometry  store body, fins, reference area and length (`store_geometry::validate`)
  /// @param cg_from_nose  the CG's station aft of the nose tip [m] (the store mesh's origin)
  /// @param axial_force_coefficient  CA, referred to q̄ S_ref
  /// @param carriage  the CG and attitude at carriage in A
  /// @param aircraft  the parent aircraft
  /// @param flight  the freestream the field is solved for (its Mach 0 <= M < 1, airspeed, α, β)
  /// @param grid  the field box in the solver frame S (stretched ξ = x_S/β; S from
  ///              `solver_placement::for_flight(α, β, carriage.cg_A)`), stretch_mach = M
  /// @throws invalid_input naming the field, before any work; and when the carriage solve
  ///         diverges (or, unconverged: error, stops on its budget).
  STORESEP_DECL full_potential_aero(geometry::store_geometry geometry, double cg_from_nose,
                                    double axial_force_coefficient, carriage_placement carriage,
                                    const aircraft::aircraft_configuration& aircraft,
                                    const flight_condition<double>& flight, const box_grid_settings& grid,
                                    full_potential_aero_options options = {});

  reference_geometry<double> reference() const { return {reference_area_, reference_length_}; }

  /// Hook: the flight is the field's (Mach, airspeed, α, β), the query's CG is the mesh's; the
  /// time-accurate state restarts from the carriage field at ctx.start_time.
  STORESEP_DECL void initialise(const run_context<double>& ctx);
  /// Hook (time-accurate mode; nothing otherwise): advances the field to the accepted (t, x) —
  /// the coupled loop with the unsteady terms from the committed field over Δt = t − t_n — and
  /// commits it (G, φ_vol, the field's Φ and ρ, the store's μ and dμ/dt|_B). Throws
  /// full_potential_aero_error on a failed loop (the statuses).
  STORESEP_DECL void on_step_accepted(double t, const rigid_body_state<double>& x);
  /// Hook: the committed time-accurate state (nothing in the quasi-steady mode).
  STORESEP_DECL void serialize_state(io::restart_archive& ar);

  /// The committed state of the time-accurate mode (this trajectory's; the carriage field until
  /// the first accepted step). `t` is NaN before `initialise`.
  struct time_accurate_state {
    double t = std::numeric_limits<double>::quiet_NaN();
    Eigen::VectorXd source, volume_potential;          ///< G [1/m] and φ_vol [m] per box cell
    Eigen::VectorXd field_potential, field_density;    ///< the field's Φ, ρ per box cell (NaN: none)
    Eigen::VectorXd mu, mu_rate;                        ///< the store panels' μ [m²/s], dμ/dt|_B [m²/s²]
    long steps = 0;                                     ///< accepted steps committed since initialise
  };
  const time_accurate_state& committed() const { return state_; }
  /// Hook: the run's validity warnings (see the file comment).
  STORESEP_DECL std::vector<std::string> validity_warnings(const run_context<double>& ctx) const;

  aero_coefficients<double> coefficients(const load_query<double>& q, workspace& ws) const {
    if (!(q.airflow.q_inf > 0.0)) return {};
    return coefficients_from_wrench(wrench(q, ws), reference(), q.airflow.q_inf);
  }
  aero_coefficients<double> coefficients(const load_query<double>& q) const {
    workspace ws = make_workspace();
    return coefficients(q, ws);
  }

  /// The aerodynamic wrench about the CG in body axes [N, N m] (the file comment; throws
  /// full_potential_aero_error on a failed loop, see "Statuses").
  STORESEP_DECL body_wrench<double> wrench(const load_query<double>& q, workspace& ws) const;
  body_wrench<double> wrench(const load_query<double>& q) const {
    workspace ws = make_workspace();
    return wrench(q, ws);
  }

  /// The coupled loop at a pose for an onset (its freestream the field's), from `initial_source`
  /// (null: G = 0, the cold start; queries pass `carriage_source()`), the blocks in `scratch`.
  /// `max_outer_iterations` > 0 replaces the settings' budget (queries: the options'
  /// query_max_outer_iterations). `unsteady` (stage 3, not null): the field's ∂Φ/∂t, ∂ρ/∂t terms
  /// from the previous accepted field (field_panel_solver::set_unsteady; the result's
  /// field_potential / field_density are the next step's input); null: quasi-steady, today's bits.
  STORESEP_DECL field_panel_result solve_pose(const panel::store_pose& pose, const panel::onset_flow& onset,
                                              const Eigen::VectorXd* initial_source,
                                              panel::aircraft_store_system::workspace& scratch,
                                              int max_outer_iterations = 0,
                                              const band_unsteady_input* unsteady = nullptr) const;

  /// The panel solve at a pose with a given (frozen) field source G and its φ_vol: the
  /// time-accurate query (field_panel_solver::solve_panels).
  STORESEP_DECL field_panel_result solve_frozen(const panel::store_pose& pose, const panel::onset_flow& onset,
                                                const Eigen::VectorXd& source, const Eigen::VectorXd& volume_potential,
                                                panel::aircraft_store_system::workspace& scratch) const;

  /// Pressure coefficients of the store's panels (panel_aero.hpp step 3) from a combined solution.
  STORESEP_DECL void store_pressure(const panel::panel_solution& s, Eigen::VectorXd& cp) const;

  /// The store at carriage (its attitude and CG in A).
  panel::store_pose carriage_pose() const {
    return {carriage_.attitude_AB.toRotationMatrix(), carriage_.cg_A};
  }
  /// The carriage solve's G per box cell [1/m] (the warm start of every query).
  const Eigen::VectorXd& carriage_source() const { return solution_->source; }
  /// The carriage solve's figures (its status, outer iterations, history, max local Mach).
  const field_panel_diagnostics& carriage_diagnostics() const { return solution_->diagnostics; }
  /// The carriage solve's store loads (field_panel_iteration::loads: A axes about the CG).
  const std::array<double, 6>& carriage_loads() const { return solution_->loads; }

  const panel::aircraft_store_system& system() const { return *system_; }
  const field_panel_box& box() const { return *box_; }
  const solver_placement& placement() const { return placement_; }
  const field_panel_settings& field_settings() const { return field_; }
  const full_potential_aero_options& options() const { return options_; }
  const carriage_placement& carriage() const { return carriage_; }
  double axial_force_coefficient() const { return CA_; }
  double mach() const { return mach_; }
  double airspeed() const { return airspeed_; }
  /// Queries (over every copy and thread) that stopped on the iteration budget under `warn`.
  long unconverged_queries() const { return counters_->unconverged.load(); }
  /// Queries evaluated (over every copy and thread).
  long queries() const { return counters_->queries.load(); }

  static constexpr const char* warn_policy_warning =
      "full-potential model: unconverged: warn, so a query whose coupled loop stops on its iteration budget runs on "
      "its last iterate (counted in unconverged_queries()) instead of ending the run";

 private:
  struct counters {
    std::atomic<long> queries{0}, unconverged{0};
  };
  struct carriage_solution {
    Eigen::VectorXd source, volume_potential, field_potential, field_density, mu;
    field_panel_diagnostics diagnostics;
    std::array<double, 6> loads{};
  };
  /// Ends a query or the carriage solve per the statuses (the file comment).
  STORESEP_DECL void check_status(const field_panel_diagnostics& d, double t, const std::string& where) const;

  double CA_;
  double cg_from_nose_;
  carriage_placement carriage_;
  full_potential_aero_options options_;
  double mach_ = 0.0, airspeed_ = 0.0, alpha_ = 0.0, sideslip_ = 0.0;
  double reference_area_ = 1, reference_length_ = 1;
  bool free_root_fins_ = false;
  int circumferential_used_ = 0;
  solver_placement placement_;
  field_panel_settings field_;
  std::shared_ptr<const panel::aircraft_store_system> system_;
  std::shared_ptr<const field_panel_box> box_;
  std::shared_ptr<const panel::detail::store_panel_geometry> loads_;
  std::shared_ptr<const carriage_solution> solution_;
  std::shared_ptr<counters> counters_ = std::make_shared<counters>();
  // The time-accurate mode's trajectory state (committed in on_step_accepted only).
  STORESEP_DECL void reset_state(double t);
  time_accurate_state state_;
  std::vector<bool> thin_store_panel_;  ///< store panels of thin sheets (no dμ/dt term in their ΔCp)
  std::optional<flight_condition<double>> flight_;  ///< from initialise
  std::optional<mass_properties<double>> store_;
  panel::aircraft_store_system::workspace commit_scratch_;
};

static_assert(AeroModel<full_potential_aero, double>);

}  // namespace storesep::aero::full_potential

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/aero/full_potential/impl/full_potential_aero.ipp"
#endif
