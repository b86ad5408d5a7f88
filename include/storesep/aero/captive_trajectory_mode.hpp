#pragma once
/// @file
/// Captive-trajectory (quasi-steady) mode, report 003 section 3.2.1: a steady aero model (a
/// grid survey, aero/grid_table_aero.hpp, or any AeroModel) read the way a CTS rig reads its
/// balance. "The loads at each step in the trajectory are those that would exist on the store
/// if the flow were steady at the instantaneous [...] velocities", with two corrections:
///
///  (a) rate damping: "the effects of the instantaneous rotational rates are accounted for [...]
///      by multiplying each damping coefficient by its respective angular velocity", i.e.
///      ΔCl = Clp pL/(2V∞), ΔCm = Cmq qL/(2V∞), ΔCn = Cnr rL/(2V∞), added once by the outer
///      `with_rate_damping` (aero/rate_damping.hpp) from the store's actual rates;
///  (b) induced incidence: "induced changes to the angle of attack and sideslip due to the
///      dynamic translational motion of the cg are accounted for with corrections to the
///      oncoming wind vector by additional physical movement of the store".
///
/// Correction (b), derived. In the tunnel the model is held still at attitude R_WB in the
/// freestream V∞ x̂_W, so its wind direction in body axes is d_g = R_BW x̂_W, at the geometric
/// incidence α_g, sideslip β_g. In flight the store's CG also moves relative to the aircraft at
/// v_WB_W, and the air-relative velocity in B is v_air_B = R_BW (V∞ x̂_W + v_WB_W)
/// (`compute_airflow`), at incidence α = atan2(w, u) and sideslip β = asin(v/V). With
/// C(α, β) = Ry(−α) Rz(β) the body-from-wind rotation (its first column is the wind direction
/// (cα cβ, sβ, sα cβ); Stevens & Lewis eq. 2.3-2), the rig rotates the model by
///   R_WB' = R_WB · C(α_g, β_g) C(α, β)ᵀ,
/// after which the steady freestream seen in B' is C(α, β) x̂: exactly the store's actual α and
/// β, now reached by attitude. The model is then read at the rig's steady state: the same CG
/// position, attitude R_WB', no velocity relative to the aircraft and no rates (those are (a)),
/// so the airflow it sees has incidence α, sideslip β, airspeed V∞ and the freestream Mach.
///
/// Signs. At carriage attitude (R_WB = I) a store moving down at w relative to the aircraft
/// (v_WB_W = (0, 0, w), w > 0 down) has α = atan(w/V∞) > 0 and is read nose-up at
/// θ' = +atan(w/V∞) (Δα = atan(w/V∞)); moving right at v > 0 it has β = asin(v/V) with
/// V = sqrt(V∞² + v²), and is read yawed nose-left, ψ' = −asin(v/V), since in steady flow a
/// nose-right yaw ψ gives β = −ψ. With u ≠ 0 the exact form gives Δα = atan(w/(V∞ + u)).
/// For a store already at an attitude the correction is the body-fixed rotation above, not a
/// sum of Euler angles. As the report notes, this "has the effect of changing the attitude of
/// the store with respect to the inertial coordinate system from that which it would have in
/// free drop": only in the table read, not in the integrated state.
///
/// The steady model receives a query whose `state` and `airflow` are the rig's; `bodies` still
/// holds the stores' actual states (for models of mutual interference).
///
/// With V∞ = 0 there is no oncoming wind to correct, and the model is read at the store's own
/// attitude (q∞ = 0 makes the aero load vanish anyway).

#include <cstddef>
#include <string_view>
#include <utility>

#include "storesep/aero/concepts.hpp"
#include "storesep/aero/rate_damping.hpp"
#include "storesep/loads/forward_hooks.hpp"

namespace storesep::aero {

/// The rig's steady pose for correction (b): the state a steady model is read at.
/// @return the store at the same CG position, attitude R_WB C(α_g, β_g) C(α, β)ᵀ, zero
///         velocity relative to the aircraft and zero rates.
template <class Scalar>
rigid_body_state<Scalar> captive_rig_state(const rigid_body_state<Scalar>& x,
                                           const store_airflow<Scalar>& actual,
                                           const flight_condition<Scalar>& flight) {
  using AA = Eigen::AngleAxis<Scalar>;
  rigid_body_state<Scalar> rig;
  rig.p_WB_W = x.p_WB_W;
  rig.q_WB = x.q_WB;
  if (!(value_of(flight.airspeed) > 0.0) || !(value_of(actual.airspeed) > 0.0)) return rig;
  const store_airflow<Scalar> geometric = compute_airflow(rig, flight);  // v_WB_W = 0
  const vec3<Scalar> ey = vec3<Scalar>::UnitY(), ez = vec3<Scalar>::UnitZ();
  // C(α, β) = Ry(−α) Rz(β);  C(α_g, β_g) C(α, β)ᵀ = Ry(−α_g) Rz(β_g) Rz(−β) Ry(α).
  const quaternion<Scalar> m = quaternion<Scalar>(AA(Scalar(-geometric.alpha), ey)) *
                               quaternion<Scalar>(AA(geometric.beta, ez)) *
                               quaternion<Scalar>(AA(Scalar(-actual.beta), ez)) *
                               quaternion<Scalar>(AA(actual.alpha, ey));
  rig.q_WB = (x.q_WB * m).normalized();
  return rig;
}

/// Correction (b) alone: `Model` read at the rig's steady pose. Forwards every hook and the
/// workspace of `Model` (loads/forward_hooks.hpp); it reads the airflow itself.
template <class Scalar, class Model>
class induced_incidence_correction
    : public forward_hooks<induced_incidence_correction<Scalar, Model>, Scalar> {
  static_assert(AeroModel<Model, Scalar>,
                "induced_incidence_correction wraps an aero model: Model must satisfy AeroModel.");

 public:
  using policy_kind = aero_model_tag;
  using workspace = workspace_t<Model>;
  /// The rig's incidence comes from `load_query::airflow`.
  static constexpr bool reads_airflow = true;
  /// As `Model`: the outer `with_rate_damping` must not add damping to a model that has its own.
  static constexpr bool includes_rate_damping = [] {
    if constexpr (requires { Model::includes_rate_damping; })
      return bool(Model::includes_rate_damping);
    else
      return false;
  }();

  explicit induced_incidence_correction(Model inner) : inner_(std::move(inner)) {}

  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q, workspace& ws) const {
    const rigid_body_state<Scalar> rig = captive_rig_state(q.state, q.airflow, q.flight);
    const store_airflow<Scalar> rig_air = compute_airflow(rig, q.flight);
    const load_query<Scalar> steady{q.t, rig, rig_air, q.flight, q.store, q.body_index, q.bodies};
    return evaluate_coefficients(inner_, steady, ws);
  }
  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const {
    workspace ws = make_workspace();
    return coefficients(q, ws);
  }
  workspace make_workspace() const { return aero::make_workspace(inner_); }
  reference_geometry<Scalar> reference() const { return inner_.reference(); }

  Model& inner() { return inner_; }
  const Model& inner() const { return inner_; }

 private:
  Model inner_;
};

/// The full CTS quasi-steady mode: (b) the induced-incidence correction inside, (a) the rate
/// damping outside, applied once from the store's actual body rates.
template <class Scalar, class Model>
using captive_trajectory_mode = with_rate_damping<Scalar, induced_incidence_correction<Scalar, Model>>;

/// @param steady_model  e.g. a `grid_table_aero<S>` from a grid survey
/// @param damping       Clp, Cmq, Cnr [1/rad] (report 003 Table 1 gives the CTS values)
/// @throws invalid_input for a non-finite damping derivative.
template <class Scalar, class Model>
captive_trajectory_mode<Scalar, Model> make_captive_trajectory_mode(
    Model steady_model, const damping_derivatives<Scalar>& damping) {
  return captive_trajectory_mode<Scalar, Model>(
      induced_incidence_correction<Scalar, Model>(std::move(steady_model)), damping);
}

}  // namespace storesep::aero
