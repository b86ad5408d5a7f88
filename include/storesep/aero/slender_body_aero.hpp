#pragma once
/// @file
/// The store aero model of report 002: slender-body loads on the store's body and cruciform fins
/// in the aircraft's nonuniform flowfield, with only the axial-force coefficient CA as an input.
///
/// For each query (see `load_query`):
///  1. the fixed stations (Gauss nodes of every body segment, the end of the apparent-mass
///     integral, the base, and each fin panel's control point) are placed in W from the store
///     state, then in A (`point_in_aircraft_axes`, C_AW from the aircraft's α and β);
///  2. the flowfield's perturbation velocity is queried for all of them at once and turned into
///     body axes, f_B = R_BW C_WA u′_A;
///  3. the local body-relative-to-air velocity at each station is
///     v = v_air_B + ω × r − f_B  (translation, rotation: the q (x − x_cg)/V terms, flowfield);
///  4. body: slender-body apparent-mass and buoyancy loads, `aero/store/slender_body.hpp`;
///     viscous crossflow, `aero/store/viscous_crossflow.hpp`;
///  5. fins: panel normal forces with body interference, `aero/store/fin_loads.hpp`;
///  6. axial force −q_bar S_ref CA along the axis (report 002: "only the axial drag coefficient
///     is an input"); q_bar = ½ ρ |v_air|²;
///  7. the wrench about the CG → coefficients referred to q∞ (report 003 conventions).
///
/// Rate damping is part of the model: the rotation term ω × r of step 3 gives the body's and the
/// fins' damping moments (Cmq, Cnr, Clp) from the same theory. Do not wrap this model in
/// `aero::with_rate_damping` with handbook derivatives unless `rotation_terms` is off, or the
/// damping is counted twice (`includes_rate_damping` says so; `equivalent_damping_derivatives`
/// in `aero/store/damping.hpp` extracts the equivalent derivatives for reporting). What the
/// quasi-steady model leaves out: the α̇ (unsteady apparent-mass, ∂w/∂t) terms, so its Cmq is
/// the rate part only, not Cmq + Cmα̇.
///
/// Frames and reference point: the geometry's stations run aft from the nose tip, which must be
/// the mass properties' reference point (`cg_from_reference_B` = CG relative to the nose tip,
/// body axes). The carriage placement gives W's origin (the CG at carriage) in aircraft axes A.
///
/// Cost: everything that does not depend on the state (stations, S, dS/dx, r, weights, fin
/// geometry and interference factors) is built in the constructor; `coefficients` does no
/// allocation (for `double`) and evaluates the flowfield once for all stations. The station
/// coordinates and flowfield velocities go into a `workspace` (STYLE section 4) that the caller
/// owns: the simulator's system holds one per trajectory (`aero/concepts.hpp`), so the model is
/// immutable after construction and one model serves many trajectories on many threads. The
/// one-argument `coefficients(q)` and `wrench(q)` use a workspace per thread.
///
/// Checks before the run (`initialise`): a subsonic freestream, and a flowfield computed for
/// this flight's V∞ and, where the flowfield states them (`alpha()`, `sideslip()`), its α and β.
/// Warnings for the run (`validity_warnings`, returned in `run_result::warnings`): a run that
/// does not start at the carriage pose in an aircraft flowfield (the flowfield is placed around
/// the carriage, so that is another problem), and the flowfield's own (critical Mach, found by
/// argument-dependent lookup as `flowfield_validity_warnings(flowfield, mach)`).
///
/// Scalar: the store side is templated (an AutoDiff scalar differentiates through the store's
/// own motion); the flowfield is `double` and queried with `value_of` of the positions, so
/// derivatives through the interference field are not propagated.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "storesep/aero/concepts.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/flowfield/concepts.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/store/fin_loads.hpp"
#include "storesep/aero/store/slender_body.hpp"
#include "storesep/aero/store/viscous_crossflow.hpp"
#include "storesep/core/error.hpp"
#include "storesep/geometry/store_geometry.hpp"
#include "storesep/loads/run_context.hpp"

namespace storesep::aero {

/// Where the store sits on the aircraft at release.
struct carriage_placement {
  /// The store CG at carriage in aircraft axes A [m] (= W's origin).
  Eigen::Vector3d cg_A = Eigen::Vector3d::Zero();
  /// The store's attitude at carriage relative to A: maps body axes B to A.
  Eigen::Quaterniond attitude_AB = Eigen::Quaterniond::Identity();

  /// q_WB at carriage for an aircraft at incidence α and sideslip β: C_WA q_AB.
  Eigen::Quaterniond attitude_WB(double alpha, double beta) const {
    const Eigen::Matrix3d C_WA = aircraft_from_flight_path(alpha, beta).transpose();
    return Eigen::Quaterniond(C_WA * attitude_AB.toRotationMatrix()).normalized();
  }
  /// The state at carriage: at W's origin, at rest in W, attitude `attitude_WB`.
  template <class Scalar>
  rigid_body_state<Scalar> carriage_state(const flight_condition<Scalar>& f) const {
    rigid_body_state<Scalar> x;
    x.q_WB = attitude_WB(value_of(f.angle_of_attack), value_of(f.sideslip)).template cast<Scalar>();
    return x;
  }
  void validate(const std::string& field) const {
    require(all_finite(cg_A), field + ".cg_A", cg_A.transpose(), "finite coordinates [m]");
    const double n = attitude_AB.norm();
    require(std::isfinite(n) && std::abs(n - 1.0) <= 1e-9, field + ".attitude_AB", n,
            "a unit quaternion (norm 1 within 1e-9)");
  }
};

/// Modelling choices of `slender_body_aero`.
struct slender_body_options {
  int gauss_points_per_segment = 6;  ///< quadrature nodes on each profile segment
  /// Where the slender-body load ends (see `aero/store/slender_body.hpp`).
  store::afterbody_loading afterbody = store::afterbody_loading::none_aft_of_max_area;
  bool buoyancy = true;               ///< the flowfield's pressure-gradient force on the volume
  bool rotation_terms = true;         ///< ω × r in the local flow: the model's own damping
  bool fin_body_interference = true;  ///< K_W(B), K_B(W); false: isolated panels
  store::viscous_crossflow_options viscous{};

  void validate(const std::string& field) const {
    require(gauss_points_per_segment >= 1 && gauss_points_per_segment <= 16,
            field + ".gauss_points_per_segment", gauss_points_per_segment, "1 to 16");
    viscous.validate(field + ".viscous");
  }
};

/// Slender-body store aero model (report 002) in an aircraft flowfield.
/// @tparam Scalar     the simulation scalar (double or an AutoDiff scalar)
/// @tparam Flowfield  an `AircraftFlowfield`, held by shared pointer (evaluated once per flight
///                    condition, queried many times; copies of the model share it)
template <class Scalar, class Flowfield>
class slender_body_aero {
  static_assert(AircraftFlowfield<Flowfield>,
                "slender_body_aero needs an AircraftFlowfield: perturbation_velocity(p_A), "
                "perturbation_velocities(points_A, out) and freestream_speed().");

 public:
  using policy_kind = aero_model_tag;
  using flowfield_type = Flowfield;
  /// The rotation terms already give rate damping: do not add `with_rate_damping` on top.
  static constexpr bool includes_rate_damping = true;
  /// Reads `load_query::airflow` (the store's air-relative velocity) in every call.
  static constexpr bool reads_airflow = true;

  /// Scratch for one evaluation: the stations in A and the flowfield's velocities there, and
  /// C_AW for the last α, β seen (recomputed only when they change).
  struct workspace {
    Eigen::Matrix3Xd points_A, velocities_A;
    Eigen::Matrix3d C_AW = Eigen::Matrix3d::Identity();
    double alpha = 0, beta = 0;
  };
  /// A workspace sized for this model's stations.
  workspace make_workspace() const {
    workspace ws;
    ws.points_A.setZero(3, points_);
    ws.velocities_A.setZero(3, points_);
    return ws;
  }

  /// @param geometry   body, fins, reference area and length (`store_geometry::validate`)
  /// @param axial_force_coefficient  CA (report 002's one input), referred to q_bar S_ref
  /// @param carriage   CG position and attitude at carriage in aircraft axes
  /// @param flowfield  the aircraft's perturbation field (non-null)
  /// @throws invalid_input naming the field ("aero.geometry.fins[0].root_chord",
  ///         "aero.axial_force_coefficient", "aero.carriage.cg_A", "aero.flowfield", ...).
  slender_body_aero(geometry::store_geometry geometry, double axial_force_coefficient,
                    carriage_placement carriage, std::shared_ptr<const Flowfield> flowfield,
                    slender_body_options options = {})
      : geometry_(std::move(geometry)), CA_(axial_force_coefficient), carriage_(carriage),
        flowfield_(std::move(flowfield)), options_(options) {
    geometry_.validate("aero.geometry");
    require(std::isfinite(CA_), "aero.axial_force_coefficient", CA_,
            "a finite axial-force coefficient CA", "report 002's one aerodynamic input");
    carriage_.validate("aero.carriage");
    require(flowfield_ != nullptr, "aero.flowfield", "null", "a flowfield (uniform_flowfield for none)");
    options_.validate("aero.options");
    build();
  }
  /// The same, taking the flowfield by value.
  slender_body_aero(geometry::store_geometry geometry, double axial_force_coefficient,
                    carriage_placement carriage, Flowfield flowfield,
                    slender_body_options options = {})
      : slender_body_aero(std::move(geometry), axial_force_coefficient, carriage,
                          std::make_shared<const Flowfield>(std::move(flowfield)), options) {}

  /// The same model on another scalar (sharing the flowfield).
  template <class NewScalar>
  slender_body_aero<NewScalar, Flowfield> cast() const {
    return slender_body_aero<NewScalar, Flowfield>(geometry_, CA_, carriage_, flowfield_, options_);
  }

  reference_geometry<Scalar> reference() const {
    return {Scalar(reference_area_), Scalar(reference_length_)};
  }

  /// Hook: the method is subsonic ("valid up to the critical speed", report 002), and the
  /// flowfield must have been computed for this flight's airspeed and, where it states them,
  /// its incidence and sideslip. Changes nothing (one model may serve several runs at once).
  /// @throws invalid_input for a supersonic freestream or a flowfield computed for another V∞,
  ///         α or β ("aero.flowfield.freestream_speed", "aero.flowfield.alpha", "aero.flowfield.sideslip").
  void initialise(const run_context<Scalar>& ctx) const {
    const double M = value_of(ctx.flight.mach());
    require(M < 1.0, "flight.mach", M, "a subsonic freestream (M < 1)",
            "slender_body_aero is report 002's subsonic method");
    const double Vf = flowfield_->freestream_speed(), V = value_of(ctx.flight.airspeed);
    require(Vf == 0.0 || std::abs(Vf - V) <= 1e-6 * std::max(1.0, V), "aero.flowfield.freestream_speed", Vf,
            "the flight's airspeed " + detail::to_text(V) + " m/s (or 0 for no perturbation)",
            "evaluate the flowfield for this flight condition");
    const auto& source = incidence_source(*flowfield_);
    if constexpr (requires { { source.alpha() } -> std::convertible_to<double>;
                             { source.sideslip() } -> std::convertible_to<double>; }) {
      // The field is built from the flight's own α, β (case files: bit-equal); 1e-9 rad allows a
      // round trip through degrees.
      const double a = value_of(ctx.flight.angle_of_attack), b = value_of(ctx.flight.sideslip);
      require(std::abs(source.alpha() - a) <= 1e-9, "aero.flowfield.alpha", source.alpha(),
              "the flight's angle of attack " + detail::to_text(a) + " rad",
              "evaluate the flowfield for this flight condition");
      require(std::abs(source.sideslip() - b) <= 1e-9, "aero.flowfield.sideslip", source.sideslip(),
              "the flight's sideslip " + detail::to_text(b) + " rad",
              "evaluate the flowfield for this flight condition");
    }
  }

  /// Hook: the run's validity warnings (see the file comment).
  std::vector<std::string> validity_warnings(const run_context<Scalar>& ctx) const {
    std::vector<std::string> out;
    if constexpr (!std::is_same_v<Flowfield, uniform_flowfield>) {
      if (auto w = start_pose_warning(ctx)) out.push_back(*w);
    }
    if constexpr (requires(const Flowfield& f) {
                    { flowfield_validity_warnings(f, 0.5) } -> std::convertible_to<std::vector<std::string>>;
                  }) {
      for (std::string& w : flowfield_validity_warnings(*flowfield_, value_of(ctx.flight.mach())))
        out.push_back(std::move(w));
    }
    return out;
  }

  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q, workspace& ws) const {
    if (!(value_of(q.airflow.q_inf) > 0.0)) return {};
    return coefficients_from_wrench(wrench(q, ws), reference(), q.airflow.q_inf);
  }
  /// The same with this thread's workspace.
  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const {
    return coefficients(q, thread_workspace());
  }
  /// The aerodynamic wrench about the CG in body axes [N, N m], with this thread's workspace.
  body_wrench<Scalar> wrench(const load_query<Scalar>& q) const { return wrench(q, thread_workspace()); }

  /// The aerodynamic wrench about the CG in body axes [N, N m] (what `coefficients` scales).
  body_wrench<Scalar> wrench(const load_query<Scalar>& q, workspace& ws) const {
    using std::sqrt;
    body_wrench<Scalar> out;
    const store_airflow<Scalar>& air = q.airflow;
    if (!(value_of(air.airspeed) > 0.0)) return out;

    const Scalar rho = q.flight.density;
    const vec3<Scalar>& v_air = air.v_air_B;
    const Scalar U = v_air.x();
    const Scalar speed = air.airspeed;
    const vec3<Scalar> omega =
        options_.rotation_terms ? vec3<Scalar>(q.state.w_WB_B) : vec3<Scalar>::Zero();
    const vec3<Scalar> nose = -q.store.cg_from_reference_B();  // nose tip relative to the CG, B
    const mat3<Scalar> R_WB = q.state.q_WB.toRotationMatrix();

    // 1. stations in A.
    const Eigen::Matrix3d& C_AW = aircraft_axes(value_of(q.flight.angle_of_attack),
                                                value_of(q.flight.sideslip), ws);
    Eigen::Matrix3d R_WB_d;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WB_d(r, c) = value_of(R_WB(r, c));
    const Eigen::Matrix3d M_AB = C_AW * R_WB_d;
    const Eigen::Vector3d p_WB_W(value_of(q.state.p_WB_W.x()), value_of(q.state.p_WB_W.y()),
                                 value_of(q.state.p_WB_W.z()));
    const Eigen::Vector3d origin_A = carriage_.cg_A + C_AW * p_WB_W;
    const Eigen::Vector3d nose_d(value_of(nose.x()), value_of(nose.y()), value_of(nose.z()));
    const std::size_t nb = stations_.size();
    for (std::size_t i = 0; i < nb; ++i)
      ws.points_A.col(static_cast<Eigen::Index>(i)) =
          origin_A + M_AB * (nose_d - Eigen::Vector3d(stations_.x[i], 0, 0));
    ws.points_A.col(static_cast<Eigen::Index>(nb)) =
        origin_A + M_AB * (nose_d - Eigen::Vector3d(stations_.apparent_mass_end, 0, 0));
    ws.points_A.col(static_cast<Eigen::Index>(nb + 1)) =
        origin_A + M_AB * (nose_d - Eigen::Vector3d(stations_.base, 0, 0));
    Eigen::Index col = static_cast<Eigen::Index>(nb + 2);
    for (const store::fin_set_aero& fs : fins_)
      for (const store::fin_panel& p : fs.panels)
        ws.points_A.col(col++) =
            origin_A + M_AB * (nose_d + Eigen::Vector3d(-fs.control_point_station,
                                                        fs.control_point_radius * p.span_y,
                                                        fs.control_point_radius * p.span_z));

    // 2. the flowfield, once for all stations; into body axes.
    flowfield_->perturbation_velocities(ws.points_A, ws.velocities_A);
    const mat3<Scalar> R_BA = R_WB.transpose() * C_AW.transpose().template cast<Scalar>();
    auto perturbation_B = [&](Eigen::Index i) -> vec3<Scalar> {
      return R_BA * ws.velocities_A.col(i).template cast<Scalar>();
    };
    auto at_axis = [&](double xi) {
      return vec3<Scalar>(nose.x() - Scalar(xi), nose.y(), nose.z());
    };

    // 3–4. body.
    using vec2 = Eigen::Matrix<Scalar, 2, 1>;
    auto crossflow = [](const vec3<Scalar>& v) { return vec2(v.y(), v.z()); };
    vec2 apparent_sum = vec2::Zero();   // Σ w S c over [0, x_e]
    vec2 buoyancy_force = vec2::Zero(); // Σ w S′ f
    vec2 buoyancy_arm = vec2::Zero();   // Σ w (a S′ − S) f
    vec2 viscous_force = vec2::Zero();  // Σ w η C_dc r |c| c
    vec2 viscous_arm = vec2::Zero();    // Σ w a η C_dc r |c| c
    const Scalar inv_sound = Scalar(1) / q.flight.speed_of_sound;
    for (std::size_t i = 0; i < nb; ++i) {
      const vec3<Scalar> r = at_axis(stations_.x[i]);
      const vec3<Scalar> f = perturbation_B(static_cast<Eigen::Index>(i));
      const vec2 c = crossflow(vec3<Scalar>(v_air + omega.cross(r) - f));
      const Scalar w(stations_.weight[i]);
      if (i < stations_.apparent_mass_nodes) apparent_sum += w * Scalar(stations_.area[i]) * c;
      if (options_.buoyancy) {
        const vec2 ff = crossflow(f);
        buoyancy_force += w * Scalar(stations_.area_slope[i]) * ff;
        buoyancy_arm += w * (r.x() * Scalar(stations_.area_slope[i]) - Scalar(stations_.area[i])) * ff;
      }
      if (options_.viscous.enabled) {
        const Scalar c2 = c.squaredNorm();
        if (value_of(c2) > 0.0) {
          const Scalar cm = sqrt(c2);
          const Scalar k = w * Scalar(eta_ * stations_.radius[i]) *
                           store::crossflow_drag_coefficient(Scalar(cm * inv_sound)) * cm;
          viscous_force += k * c;
          viscous_arm += k * r.x() * c;
        }
      }
    }
    const vec3<Scalar> r_e = at_axis(stations_.apparent_mass_end);
    const vec2 c_e = crossflow(vec3<Scalar>(
        v_air + omega.cross(r_e) - perturbation_B(static_cast<Eigen::Index>(nb))));
    const vec3<Scalar> r_l = at_axis(stations_.base);
    const vec2 f_l = crossflow(perturbation_B(static_cast<Eigen::Index>(nb + 1)));

    Scalar k_apparent = rho * U;
    if (options_.viscous.enabled && options_.viscous.jorgensen_cos_half_alpha)
      k_apparent *= sqrt(Scalar(0.5) * (Scalar(1) + U / speed));  // cos(α/2), cos α = U/V
    const Scalar S_e(stations_.apparent_mass_end_area), S_l(stations_.base_area);
    vec2 force = -k_apparent * S_e * c_e;                                        // eq. (2)
    vec2 arm = -k_apparent * (r_e.x() * S_e * c_e + apparent_sum);               // eq. (3)
    if (options_.buoyancy) {
      force += rho * U * (S_l * f_l - buoyancy_force);
      arm += rho * U * (r_l.x() * S_l * f_l - buoyancy_arm);
    }
    if (options_.viscous.enabled) {
      force -= rho * viscous_force;
      arm -= rho * viscous_arm;
    }
    vec3<Scalar> F(Scalar(0), force.x(), force.y());
    // r × F′ with r = (a, y0, z0): M_x = y0 F_z − z0 F_y, M_y = −∫a F′_z, M_z = ∫a F′_y.
    vec3<Scalar> M(nose.y() * force.y() - nose.z() * force.x(), -arm.y(), arm.x());

    // 5. fins.
    col = static_cast<Eigen::Index>(nb + 2);
    for (const store::fin_set_aero& fs : fins_) {
      const Scalar cn_alpha = store::panel_normal_force_slope(fs.aspect_ratio,
                                                              fs.tan_half_chord_sweep, air.mach);
      const Scalar k = Scalar(0.5) * rho * cn_alpha * Scalar(fs.panel_area);
      const vec3<Scalar> r_axis = at_axis(fs.control_point_station);
      const vec3<Scalar> v_axis = v_air + omega.cross(r_axis);
      for (const store::fin_panel& p : fs.panels) {
        const vec3<Scalar> span(Scalar(0), Scalar(fs.control_point_radius * p.span_y),
                                Scalar(fs.control_point_radius * p.span_z));
        const vec3<Scalar> v_body = v_axis - perturbation_B(col++);
        const vec3<Scalar> v_roll = omega.cross(span);
        store::add_panel_load(fs, p, k, v_body, v_roll, r_axis, vec3<Scalar>(r_axis + span), F, M);
      }
    }

    // 6. axial force along the axis.
    const Scalar Fx = -air.q_bar * Scalar(reference_area_) * Scalar(CA_);
    F.x() += Fx;
    M.y() += nose.z() * Fx;
    M.z() -= nose.y() * Fx;
    out.force_B = F;
    out.moment_B = M;
    return out;
  }

  /// One station's section loads, for reporting (not the hot path).
  struct section_load {
    double x = 0;       ///< station aft of the nose tip [m]
    double dCN_dx = 0;  ///< normal-force coefficient per unit length [1/m] (referred to q∞ S_ref)
    double dCY_dx = 0;  ///< side-force coefficient per unit length [1/m]
  };
  /// The body's load distribution (slender-body, buoyancy and viscous parts of eq. (1);
  /// fins excluded) at the given stations, with the flow's ξ-derivatives by central
  /// differences (step 10⁻⁴ l; exact for crossflows linear in ξ).
  std::vector<section_load> body_load_distribution(const load_query<Scalar>& q,
                                                   const std::vector<double>& stations) const {
    using std::sqrt;
    std::vector<section_load> out;
    const auto& air = q.airflow;
    const double qinf = value_of(air.q_inf);
    if (!(qinf > 0.0)) return out;
    const double rho = value_of(q.flight.density), U = value_of(air.v_air_B.x());
    const double speed = value_of(air.airspeed);
    const Eigen::Vector3d v_air(value_of(air.v_air_B.x()), value_of(air.v_air_B.y()),
                                value_of(air.v_air_B.z()));
    const Eigen::Vector3d omega =
        options_.rotation_terms ? Eigen::Vector3d(value_of(q.state.w_WB_B.x()),
                                                  value_of(q.state.w_WB_B.y()),
                                                  value_of(q.state.w_WB_B.z()))
                                : Eigen::Vector3d::Zero();
    const Eigen::Vector3d nose(-value_of(q.store.cg_from_reference_B().x()),
                               -value_of(q.store.cg_from_reference_B().y()),
                               -value_of(q.store.cg_from_reference_B().z()));
    Eigen::Matrix3d R_WB;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WB(r, c) = value_of(q.state.q_WB.toRotationMatrix()(r, c));
    workspace axes;  // C_AW only (no stations): no allocation
    const Eigen::Matrix3d C_AW = aircraft_axes(value_of(q.flight.angle_of_attack),
                                               value_of(q.flight.sideslip), axes);
    const Eigen::Vector3d p_WB_W(value_of(q.state.p_WB_W.x()), value_of(q.state.p_WB_W.y()),
                                 value_of(q.state.p_WB_W.z()));
    auto sample = [&](double xi, Eigen::Vector2d& c, Eigen::Vector2d& f) {
      const Eigen::Vector3d r = nose - Eigen::Vector3d(xi, 0, 0);
      const Eigen::Vector3d p_A = point_in_aircraft_axes(p_WB_W + R_WB * r, C_AW, carriage_.cg_A);
      const Eigen::Vector3d fB = R_WB.transpose() * C_AW.transpose() *
                                 Eigen::Vector3d(flowfield_->perturbation_velocity(p_A));
      const Eigen::Vector3d v = v_air + omega.cross(r) - fB;
      c = Eigen::Vector2d(v.y(), v.z());
      f = Eigen::Vector2d(fB.y(), fB.z());
    };
    double k_apparent = rho * U;
    if (options_.viscous.enabled && options_.viscous.jorgensen_cos_half_alpha)
      k_apparent *= std::sqrt(0.5 * (1.0 + U / speed));
    const geometry::body_of_revolution& body = geometry_.body;
    const double h = 1e-4 * body.length();
    for (double xi : stations) {
      Eigen::Vector2d c, f, cm, fm, cp, fp;
      sample(xi, c, f);
      sample(xi - h, cm, fm);
      sample(xi + h, cp, fp);
      const Eigen::Vector2d dc = (cp - cm) / (2 * h), df = (fp - fm) / (2 * h);
      Eigen::Vector2d Fp = Eigen::Vector2d::Zero();
      if (xi <= stations_.apparent_mass_end)
        Fp -= k_apparent * (body.area_slope(xi) * c + body.area(xi) * dc);
      if (options_.buoyancy) Fp += rho * U * body.area(xi) * df;
      if (options_.viscous.enabled && c.norm() > 0)
        Fp -= rho * eta_ * body.radius(xi) *
              store::crossflow_drag_coefficient(c.norm() / value_of(q.flight.speed_of_sound)) *
              c.norm() * c;
      out.push_back({xi, -Fp.y() / (qinf * reference_area_), Fp.x() / (qinf * reference_area_)});
    }
    return out;
  }

  const geometry::store_geometry& geometry() const { return geometry_; }
  double axial_force_coefficient() const { return CA_; }
  const carriage_placement& carriage() const { return carriage_; }
  const slender_body_options& options() const { return options_; }
  const std::shared_ptr<const Flowfield>& flowfield() const { return flowfield_; }
  const store::body_stations& body_stations() const { return stations_; }
  const std::vector<store::fin_set_aero>& fin_sets() const { return fins_; }
  /// η used by the viscous crossflow.
  double crossflow_eta() const { return eta_; }
  /// Number of points the flowfield is evaluated at per query.
  std::size_t flowfield_points() const { return static_cast<std::size_t>(points_); }

 private:
  void build() {
    reference_area_ = geometry_.reference_area_or_default();
    reference_length_ = geometry_.reference_length_or_default();
    stations_ = store::body_stations::build(geometry_.body, options_.gauss_points_per_segment,
                                            options_.afterbody);
    fins_.clear();
    std::size_t panels = 0;
    for (const geometry::fin_set& f : geometry_.fins) {
      fins_.push_back(store::fin_set_aero::build(f, geometry_.body, options_.fin_body_interference));
      panels += fins_.back().panels.size();
    }
    eta_ = std::isnan(options_.viscous.eta)
               ? store::crossflow_drag_proportionality(geometry_.body.fineness_ratio())
               : options_.viscous.eta;
    points_ = static_cast<Eigen::Index>(stations_.size() + 2 + panels);
  }

  /// C_AW for the aircraft's α, β, recomputed only when they change.
  static const Eigen::Matrix3d& aircraft_axes(double alpha, double beta, workspace& ws) {
    if (!(alpha == ws.alpha && beta == ws.beta)) {
      ws.C_AW = aircraft_from_flight_path(alpha, beta);
      ws.alpha = alpha;
      ws.beta = beta;
    }
    return ws.C_AW;
  }

  /// This thread's workspace for the one-argument calls, sized for this model, its C_AW cache
  /// as a fresh workspace's (so a call gives what it gives with a new workspace).
  workspace& thread_workspace() const {
    static thread_local workspace ws;
    if (ws.points_A.cols() != points_) ws = make_workspace();
    ws.C_AW.setIdentity();
    ws.alpha = ws.beta = 0;
    return ws;
  }

  /// The flowfield that states the α and β it was computed for (a grid's direct field).
  template <class F>
  static const auto& incidence_source(const F& f) {
    if constexpr (requires { f.direct(); })
      return incidence_source(f.direct());
    else
      return f;
  }

  /// A run that starts away from the carriage pose in an aircraft flowfield (1 µm, 1 µrad).
  std::optional<std::string> start_pose_warning(const run_context<Scalar>& ctx) const {
    const rigid_body_state<Scalar> c = carriage_.carriage_state(ctx.flight);
    const Eigen::Vector3d dp(value_of(ctx.carriage.p_WB_W.x() - c.p_WB_W.x()),
                             value_of(ctx.carriage.p_WB_W.y() - c.p_WB_W.y()),
                             value_of(ctx.carriage.p_WB_W.z() - c.p_WB_W.z()));
    const Eigen::Quaterniond q0(value_of(ctx.carriage.q_WB.w()), value_of(ctx.carriage.q_WB.x()),
                                value_of(ctx.carriage.q_WB.y()), value_of(ctx.carriage.q_WB.z()));
    const Eigen::Quaterniond qc(value_of(c.q_WB.w()), value_of(c.q_WB.x()), value_of(c.q_WB.y()),
                                value_of(c.q_WB.z()));
    const double angle = q0.angularDistance(qc);
    if (!(dp.norm() > 1e-6 || angle > 1e-6)) return std::nullopt;
    std::ostringstream os;
    os.precision(6);
    os << "the run starts " << dp.norm() << " m and " << angle
       << " rad away from the carriage pose of aero.carriage (CG at W's origin, q_WB = "
          "carriage_placement::carriage_state(flight)): the aircraft flowfield is placed around "
          "the carriage, so this is a different problem; start from the carriage state";
    return os.str();
  }

  geometry::store_geometry geometry_;
  double CA_;
  carriage_placement carriage_;
  std::shared_ptr<const Flowfield> flowfield_;
  slender_body_options options_;

  double reference_area_ = 1, reference_length_ = 1, eta_ = 0.6;
  store::body_stations stations_;
  std::vector<store::fin_set_aero> fins_;

  Eigen::Index points_ = 0;  ///< flowfield points per query (columns of a workspace)
};

}  // namespace storesep::aero
