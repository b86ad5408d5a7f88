#pragma once
/// @file
/// Angular-rate damping added to any aero model:
///   ΔCl = Clp · pL/(2V∞),  ΔCm = Cmq · qL/(2V∞),  ΔCn = Cnr · rL/(2V∞)
/// with body rates p, q, r [rad/s], L the model's reference length and V∞ the freestream speed,
/// as the CTS procedure applies them (report 003 section 3.2.1 and appendix B.4). Cmq here is
/// the total pitch-damping sum (Cmq + Cmα̇) a tunnel or a handbook gives.

#include <cmath>
#include <utility>

#include "storesep/aero/concepts.hpp"
#include "storesep/loads/forward_hooks.hpp"

namespace storesep::aero {

template <class Scalar>
struct damping_derivatives {
  Scalar Clp = Scalar(0);  ///< roll damping [1/rad]
  Scalar Cmq = Scalar(0);  ///< pitch damping [1/rad]
  Scalar Cnr = Scalar(0);  ///< yaw damping [1/rad]
};

/// `Model` plus rate damping. Satisfies AeroModel when `Model` does; forwards every hook, the
/// `reads_airflow` trait and the workspace of `Model` (loads/forward_hooks.hpp).
template <class Scalar, class Model>
class with_rate_damping : public forward_hooks<with_rate_damping<Scalar, Model>, Scalar> {
  static constexpr bool inner_has_damping() {
    if constexpr (requires { Model::includes_rate_damping; })
      return Model::includes_rate_damping;
    else
      return false;
  }
  static_assert(!inner_has_damping(),
                "this aero model already computes rate damping from its own theory "
                "(includes_rate_damping); wrapping it in with_rate_damping would count damping twice");

 public:
  using policy_kind = aero_model_tag;
  using workspace = workspace_t<Model>;
  /// The damping is added here: a second `with_rate_damping` around this one would count it twice.
  static constexpr bool includes_rate_damping = true;

  with_rate_damping(Model inner, const damping_derivatives<Scalar>& d)
      : inner_(std::move(inner)), d_(d) {
    for (auto [name, v] : {std::pair{"Clp", d.Clp}, {"Cmq", d.Cmq}, {"Cnr", d.Cnr}})
      require(std::isfinite(value_of(v)), std::string("aero.damping.") + name, value_of(v),
              "a finite damping derivative [1/rad]");
  }

  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q, workspace& ws) const {
    aero_coefficients<Scalar> c = evaluate_coefficients(inner_, q, ws);
    const Scalar V = q.flight.airspeed;
    if (value_of(V) > 0.0) {
      const Scalar k = inner_.reference().length / (Scalar(2) * V);
      c.Cl += d_.Clp * q.state.w_WB_B.x() * k;
      c.Cm += d_.Cmq * q.state.w_WB_B.y() * k;
      c.Cn += d_.Cnr * q.state.w_WB_B.z() * k;
    }
    return c;
  }
  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const {
    workspace ws = make_workspace();
    return coefficients(q, ws);
  }
  workspace make_workspace() const { return aero::make_workspace(inner_); }
  reference_geometry<Scalar> reference() const { return inner_.reference(); }

  Model& inner() { return inner_; }
  const Model& inner() const { return inner_; }
  const damping_derivatives<Scalar>& damping() const { return d_; }

 private:
  Model inner_;
  damping_derivatives<Scalar> d_;
};

}  // namespace storesep::aero
