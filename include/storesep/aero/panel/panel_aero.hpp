#pragma once
/// @file
/// The store-load model of the 3-D panel method (design brief `full_potential.md` §5): at every
/// query the store, placed at its pose, and the aircraft are solved together
/// (`aircraft_store_system`, moving_store.hpp: the aircraft and store blocks factorised once,
/// the cross blocks per pose), and the loads are the surface pressure integrated over the
/// store's panels about the CG, plus the axial force from CA.
///
/// For each query (`load_query`, frames as slender_body_aero.hpp):
///  1. the pose in A: R_AB = C_AW R_WB, cg_A = carriage.cg_A + C_AW p_WB_W (C_AW from the
///     aircraft's α, β; W's origin is the CG at carriage);
///  2. the onset flow in A: the freestream u∞_A = −V∞ C_AW x̂ (aircraft_axes.hpp), the store's
///     velocity relative to the aircraft C_AW v_WB_W and its rate R_AB ω_B about cg_A
///     (report 000 eq. 8: the store's tangency condition V^l);
///  3. the combined solution and, on every store panel, its pressure coefficient as
///     panel_method.hpp defines it: quasi-steady Bernoulli for a moving surface,
///        Cp_inc = (|V_rel|² − |q|²) / V∞²,
///     V_rel the air's velocity relative to the surface point, q the air's velocity relative to
///     the surface (`surface_velocity`; 1 − q²/V∞² at rest in A); `cp: isentropic` its
///     compressible isentropic form, `cp: linear` the linearised −2 V_rel·u′/V∞²; thin sheets
///     (thin fins) carry ΔCp = Cp_lower − Cp_upper. Left out (quasi-steady): ∂φ/∂t in the
///     store's frame (the α̇ / apparent-mass acceleration terms, as slender_body_aero) and the
///     aircraft potential's convection by the store's motion relative to A, of relative order
///     |V_rel − u∞|/V∞ (a few m/s against 290 m/s in the flagship);
///  4. F_B = −q∞ Σ Cp_i A_i n_i (+ΔCp on thin sheets, as pressure_loads.hpp) and
///     M_B = Σ c_i × F_i over the store's panels (n into the fluid, c_i the centroids in B
///     about the CG: the store mesh's own axes, so no rotation);
///  5. the axial force is CA's alone, −q̄ S CA along −x_B (q̄ = ½ρ|v_air|², as report 002 and
///     slender_body_aero): potential flow gives no drag, and the flat base's potential-flow
///     pressure is no base pressure, so the integrated x-force is replaced (its moments kept);
///  6. the wrench about the CG → coefficients referred to q∞ S and q∞ S L (report 003).
///
/// Scalar: double only (the panel solution is not templated; `any_aero_model<double>`).
/// Rate damping: the rotation enters the tangency condition (step 2), so the quasi-steady
/// damping moments are part of the model (`includes_rate_damping`).
/// Immutable after construction (the factorised system is shared by copies; `coefficients` is
/// const and thread-safe); the scratch of a query is in a `workspace` the caller owns.
/// Cost per query: one pose of aircraft_store_system (moving_store.hpp: the cross blocks, two
/// triangular solves per iteration) plus O(store panels).
///
/// **Fin–body junction** (paneling.hpp, "Store fins"): a thin fin whose root trailing edge is at
/// the base is conformal with the body: its root vertices are body vertices, the body's μ = φ
/// jumps across the root line by the sheet's Δφ (left to the integral equation: the body's
/// Dirichlet rows see the sheet's root vortex and cancel it, network abutment), and the jump
/// leaves the body through radial cuts of the base disc with their wake strips, continuing the
/// fin's wake to the axis. So the fins' circulation is carried into the body and the body carries
/// the fin-induced lift (tests/aero_panel/fin_junction_test.cpp: the planar-wing limit against the
/// lattice, K_W(B) and K_B(W) against slender-body theory, the jump, the paneling convergence).
/// Thick fins, and thin fins whose trailing edge is forward of the base, keep a free root edge
/// (the fin's circulation shed at the root, the body without fin-induced lift: about half the
/// fins' lift) and get `fin_root_warning`.
///
/// Validity (`validity_warnings`): a run that does not start at the carriage pose, the fin-root
/// warning above for a store with a free-root fin, the count around the body when the paneling
/// rounded it up (meridians through the fin angles, paneling.hpp), and the
/// supercritical warning of panel_flowfield.hpp from the carriage solution's smallest wing
/// surface Cp against Cp*(M∞).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "storesep/aero/concepts.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/panel/detail/store_loads.hpp"
#include "storesep/aero/panel/moving_store.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/core/error.hpp"
#include "storesep/dynamics/wrench.hpp"
#include "storesep/geometry/store_geometry.hpp"
#include "storesep/loads/aero_coefficients.hpp"
#include "storesep/loads/load_query.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::aero::panel {

/// How the store's surface pressure follows from the panel velocities (see the file comment).
enum class pressure_rule { isentropic, linear };

/// What panel_aero needs besides the geometry.
struct panel_aero_options {
  paneling_options paneling{};
  panel_method_options solver{};
  moving_store_options iteration{};
  pressure_rule cp = pressure_rule::isentropic;
  void validate(const std::string& path) const {
    paneling.validate(path + ".paneling");
    solver.validate(path);
    iteration.validate(path + ".iteration");
  }
};

class panel_aero {
 public:
  using policy_kind = aero_model_tag;
  static constexpr bool includes_rate_damping = true;
  static constexpr bool reads_airflow = true;

  /// Scratch of one trajectory's queries (aero/concepts.hpp: the system owns one per
  /// trajectory): the store panels' pressure coefficients and the pose's blocks of the solve
  /// (moving_store.hpp, reused from query to query).
  struct workspace {
    Eigen::VectorXd cp;
    aircraft_store_system::workspace system;
  };
  workspace make_workspace() const {
    workspace ws;
    ws.cp.setZero(store_panels_);
    return ws;
  }

  /// @param geometry  store body, fins, reference area and length (`store_geometry::validate`)
  /// @param cg_from_nose  the CG's station aft of the nose tip [m] (the store mesh's origin)
  /// @param axial_force_coefficient  CA, referred to q̄ S_ref
  /// @param carriage  the CG and attitude at carriage in A
  /// @param aircraft  the parent aircraft
  /// @param mach  the freestream Mach number (0 <= M < 1), the one the blocks are factorised at
  /// @throws invalid_input naming the field, before any work.
  panel_aero(geometry::store_geometry geometry, double cg_from_nose, double axial_force_coefficient,
             carriage_placement carriage, const aircraft::aircraft_configuration& aircraft, double mach,
             panel_aero_options options = {})
      : CA_(axial_force_coefficient), cg_from_nose_(cg_from_nose), carriage_(carriage), options_(options) {
    geometry.validate("aero.geometry");
    require(std::isfinite(CA_), "aero.CA", CA_, "a finite axial-force coefficient CA");
    require(std::isfinite(cg_from_nose) && cg_from_nose > 0.0 && cg_from_nose < geometry.body.length(),
            "store.cg_from_nose", cg_from_nose, "a CG station strictly inside the body");
    carriage_.validate("aero.carriage");
    require(std::isfinite(mach) && mach >= 0.0 && mach < 1.0, "flight.mach", mach, "a subsonic freestream (0 <= M < 1)",
            "the panel method is a subsonic (Prandtl-Glauert / Goethert) method");
    options_.validate("aero");
    reference_area_ = geometry.reference_area;
    reference_length_ = geometry.reference_length;
    surface_mesh store_B = mesh_store(geometry, cg_from_nose, options_.paneling);
    circumferential_used_ = store_circumferential_panels(geometry, options_.paneling);
    system_ = std::make_shared<const aircraft_store_system>(mesh_aircraft(aircraft, options_.paneling), std::move(store_B),
                                                             mach, options_.solver, options_.iteration,
                                                             store_pose{carriage_.attitude_AB.toRotationMatrix(), carriage_.cg_A});
    const surface_mesh& s = system_->store_mesh();
    // A free root: a thick fin, or a thin one not attached to the body (mesh_store).
    for (const component& c : s.components)
      if (c.role == component_role::fin && (c.type == surface_type::closed || c.host < 0)) free_root_fins_ = true;
    store_panels_ = static_cast<Eigen::Index>(s.panel_count());
    loads_ = std::make_shared<const detail::store_panel_geometry>(s);
  }

  reference_geometry<double> reference() const { return {reference_area_, reference_length_}; }

  /// Hook: subsonic, the factorised Mach number is the flight's, the query's CG is the mesh's.
  void initialise(const run_context<double>& ctx) const {
    const double M = ctx.flight.mach();
    require(std::abs(M - system_->mach()) <= 1e-9, "flight.mach", M,
            "the Mach number the panel model was factorised at, " + storesep::detail::to_text(system_->mach()));
    const Eigen::Vector3d cg = ctx.store.cg_from_reference_B();  // the CG from the nose tip, B: (−x_cg, 0, 0)
    require(std::abs(-cg.x() - cg_from_nose_) <= 1e-9 * std::max(1.0, cg_from_nose_) && cg.y() == 0.0 && cg.z() == 0.0,
            "store.cg_from_nose", -cg.x(),
            "the CG station the store was paneled about, " + storesep::detail::to_text(cg_from_nose_) + " m, on the axis");
  }

  /// Hook: the run's validity warnings (see the file comment).
  std::vector<std::string> validity_warnings(const run_context<double>& ctx) const {
    std::vector<std::string> out;
    if (auto w = start_pose_warning(ctx)) out.push_back(*w);
    if (free_root_fins_) out.push_back(fin_root_warning);
    if (auto w = circumferential_warning()) out.push_back(*w);
    const double M = ctx.flight.mach();
    const double V = ctx.flight.airspeed;
    if (V > 0.0) {
      onset_flow onset;
      onset.freestream_A = freestream_in_aircraft_axes(V, ctx.flight.angle_of_attack, ctx.flight.sideslip);
      const store_pose pose = carriage_pose(ctx.flight.angle_of_attack, ctx.flight.sideslip);
      onset.store_cg_A = pose.cg_A;
      const panel_solution s = system_->solve(pose, onset);
      if (auto w = supercritical_warning(system_->merged_mesh(pose), s.pressure_coefficient, M)) out.push_back(*w);
    }
    return out;
  }

  aero_coefficients<double> coefficients(const load_query<double>& q, workspace& ws) const {
    if (!(q.airflow.q_inf > 0.0)) return {};
    return coefficients_from_wrench(wrench(q, ws), reference(), q.airflow.q_inf);
  }
  aero_coefficients<double> coefficients(const load_query<double>& q) const {
    workspace ws = make_workspace();
    return coefficients(q, ws);
  }

  /// The aerodynamic wrench about the CG in body axes [N, N m].
  body_wrench<double> wrench(const load_query<double>& q, workspace& ws) const {
    if (!(q.airflow.airspeed > 0.0) || !(q.flight.airspeed > 0.0)) return {};
    const detail::store_query_frame f = detail::query_frame(carriage_, q);  // steps 1–2
    const panel_solution s = system_->solve(f.pose, f.onset, ws.system);
    store_pressure(s, ws.cp);
    // 4–5. the axial force is CA's (the store axis runs through the CG: mesh_store's origin).
    return loads_->wrench(ws.cp, q.flight.dynamic_pressure(), q.airflow.q_bar, reference_area_, CA_);
  }
  body_wrench<double> wrench(const load_query<double>& q) const {
    workspace ws = make_workspace();
    return wrench(q, ws);
  }

  /// Pressure coefficients of the store's panels (see the file comment, step 3) from a combined
  /// solution whose store block follows the aircraft's panels.
  void store_pressure(const panel_solution& s, Eigen::VectorXd& cp) const {
    const Eigen::Index first = system_->aircraft_panels();
    const Eigen::VectorXd& all = options_.cp == pressure_rule::linear ? s.pressure_coefficient_linear : s.pressure_coefficient;
    cp = all.segment(first, store_panels_);
  }

  /// The store at carriage for the aircraft's α, β: R_AB = C_AW R_WB(carriage), CG at carriage.
  store_pose carriage_pose(double alpha, double beta) const {
    flight_condition<double> f;
    f.angle_of_attack = alpha;
    f.sideslip = beta;
    const rigid_body_state<double> x = carriage_.carriage_state(f);
    return {aircraft_from_flight_path(alpha, beta) * x.q_WB.toRotationMatrix(), carriage_.cg_A};
  }

  const aircraft_store_system& system() const { return *system_; }
  double axial_force_coefficient() const { return CA_; }
  const carriage_placement& carriage() const { return carriage_; }
  const panel_aero_options& options() const { return options_; }

  /// Said in every run of a store with a free-root fin (see the file comment: thick fins, or
  /// thin fins whose trailing edge is forward of the base).
  static constexpr const char* fin_root_warning =
      "panel model: a fin's root edge is a free edge on the body (thick fins, or a fin whose trailing edge is "
      "forward of the base: the fin-body junction is modelled for thin fins ending at the base only), so its "
      "circulation is not carried into the body and the body carries no lift from it: that fin acts as an isolated "
      "low-aspect-ratio panel with about half its lift, and the store's static stability is underestimated";

 private:
  std::optional<std::string> start_pose_warning(const run_context<double>& ctx) const {
    const rigid_body_state<double> c = carriage_.carriage_state(ctx.flight);
    const double d = (ctx.carriage.p_WB_W - c.p_WB_W).norm();
    const double angle = ctx.carriage.q_WB.angularDistance(c.q_WB);
    if (!(d > 1e-6 || angle > 1e-6)) return std::nullopt;
    std::ostringstream os;
    os.precision(6);
    os << "the run starts " << d << " m and " << angle
       << " rad away from the carriage pose of aero.carriage: the panel model places the store relative to the "
          "carriage, so this is a different problem; start from the carriage state";
    return os.str();
  }

  /// When mesh_store rounded the count around the body up (paneling.hpp: the meridians through
  /// the fin angles of the fin–body junction).
  std::optional<std::string> circumferential_warning() const {
    const int asked = options_.paneling.body.circumferential;
    if (circumferential_used_ == asked) return std::nullopt;
    return "paneling.body.circumferential: " + std::to_string(asked) + " asked, " +
           std::to_string(circumferential_used_) + " used (meridians through the fin angles)";
  }

  bool free_root_fins_ = false;
  int circumferential_used_ = 0;  ///< panels around the store body (store_circumferential_panels)
  double CA_;
  double cg_from_nose_;
  carriage_placement carriage_;
  panel_aero_options options_;
  double reference_area_ = 1, reference_length_ = 1;
  std::shared_ptr<const aircraft_store_system> system_;
  Eigen::Index store_panels_ = 0;
  std::shared_ptr<const detail::store_panel_geometry> loads_;  ///< ∓A_i n_i and c_i of the store's panels, B about the CG
};

static_assert(AeroModel<panel_aero, double>);

}  // namespace storesep::aero::panel
