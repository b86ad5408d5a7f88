#pragma once
/// @file
/// Freestream stability-derivative model: the store alone in uniform flow, its coefficients a
/// low-order polynomial of its own incidence α and sideslip β,
///
///   CA = CA0 + CAα² α²        CY = CYβ β           CN = CN0 + CNα α
///   Cl = Cl0 + Clβ β          Cm = Cm0 + Cmα α     Cn = Cnβ β
///
/// (report 003 conventions, loads/aero_coefficients.hpp; derivatives per radian). α = atan2(w, u) and
/// β = asin(v/V) are read from `load_query::airflow`, the store's velocity relative to the air
/// in body axes (environment/flight_condition.hpp, `compute_airflow`), so the incidence induced
/// by the store's own translation is included: a store moving down at w relative to the
/// aircraft sees v_air_B = R_BW (V∞ + 0, 0, w) and, at carriage attitude, Δα = atan(w/V∞) > 0.
///
/// Signs of a statically stable store: CNα > 0, Cmα < 0 (nose-up α gives a nose-down moment),
/// CYβ < 0 and Cnβ > 0 (the nose turns into the relative wind). In pure pitch at zero CN the
/// attitude θ equals α and the motion is θ̈ = Cmα q∞ S L θ / Iyy, a pitch oscillation at
/// ω_n = sqrt(−Cmα q∞ S L / Iyy).
///
/// Damping (Clp, Cmq, Cnr) is not part of this model: `make_stability_derivative_model` wraps it
/// in `with_rate_damping` (aero/rate_damping.hpp), the single place where ΔCl = Clp pL/(2V∞),
/// ΔCm = Cmq qL/(2V∞), ΔCn = Cnr rL/(2V∞) are added, so nothing is counted twice.

#include <cmath>
#include <string>
#include <utility>

#include "storesep/aero/concepts.hpp"
#include "storesep/aero/rate_damping.hpp"

namespace storesep::aero {

/// The static (rate-independent) coefficients and derivatives [1, 1/rad, 1/rad²].
template <class Scalar>
struct static_derivatives {
  Scalar CA0 = Scalar(0);        ///< axial force at zero incidence
  Scalar CA_alpha2 = Scalar(0);  ///< ∂CA/∂(α²), induced axial force [1/rad²]
  Scalar CN0 = Scalar(0);        ///< normal force at zero incidence
  Scalar CN_alpha = Scalar(0);   ///< ∂CN/∂α [1/rad]
  Scalar Cm0 = Scalar(0);        ///< pitching moment at zero incidence
  Scalar Cm_alpha = Scalar(0);   ///< ∂Cm/∂α [1/rad]
  Scalar CY_beta = Scalar(0);    ///< ∂CY/∂β [1/rad]
  Scalar Cn_beta = Scalar(0);    ///< ∂Cn/∂β [1/rad]
  Scalar Cl0 = Scalar(0);        ///< rolling moment at zero sideslip (fin cant, asymmetry)
  Scalar Cl_beta = Scalar(0);    ///< ∂Cl/∂β [1/rad]

  /// @throws invalid_input naming the first non-finite entry.
  void validate(const std::string& field = "aero.stability") const {
    const std::pair<const char*, const Scalar*> entries[] = {
        {"CA0", &CA0},         {"CA_alpha2", &CA_alpha2}, {"CN0", &CN0},
        {"CN_alpha", &CN_alpha}, {"Cm0", &Cm0},           {"Cm_alpha", &Cm_alpha},
        {"CY_beta", &CY_beta}, {"Cn_beta", &Cn_beta},     {"Cl0", &Cl0},
        {"Cl_beta", &Cl_beta}};
    for (const auto& [name, v] : entries)
      require(std::isfinite(value_of(*v)), field + "." + name, value_of(*v), "a finite number");
  }
};

/// The static model alone (no rate damping): an AeroModel of the store's incidence and sideslip.
template <class Scalar>
class static_stability_model {
 public:
  using policy_kind = aero_model_tag;

  /// @throws invalid_input for a non-finite derivative or a bad reference geometry.
  static_stability_model(const static_derivatives<Scalar>& d, const reference_geometry<Scalar>& ref,
                         const std::string& field = "aero.stability")
      : d_(d), ref_(ref) {
    d_.validate(field);
    ref_.validate(field + ".reference");
  }

  aero_coefficients<Scalar> coefficients(const load_query<Scalar>& q) const {
    return at(q.airflow.alpha, q.airflow.beta);
  }
  /// The polynomial at a given incidence and sideslip [rad].
  aero_coefficients<Scalar> at(const Scalar& alpha, const Scalar& beta) const {
    aero_coefficients<Scalar> c;
    c.CA = d_.CA0 + d_.CA_alpha2 * alpha * alpha;
    c.CY = d_.CY_beta * beta;
    c.CN = d_.CN0 + d_.CN_alpha * alpha;
    c.Cl = d_.Cl0 + d_.Cl_beta * beta;
    c.Cm = d_.Cm0 + d_.Cm_alpha * alpha;
    c.Cn = d_.Cn_beta * beta;
    return c;
  }
  reference_geometry<Scalar> reference() const { return ref_; }
  const static_derivatives<Scalar>& derivatives() const { return d_; }

 private:
  static_derivatives<Scalar> d_;
  reference_geometry<Scalar> ref_;
};

/// Static derivatives plus rate damping, damping added once by `with_rate_damping`.
template <class Scalar>
using stability_derivative_model = with_rate_damping<Scalar, static_stability_model<Scalar>>;

/// @throws invalid_input for a non-finite derivative or damping, or a bad reference geometry.
template <class Scalar>
stability_derivative_model<Scalar> make_stability_derivative_model(
    const static_derivatives<Scalar>& d, const damping_derivatives<Scalar>& damping,
    const reference_geometry<Scalar>& ref) {
  return stability_derivative_model<Scalar>(static_stability_model<Scalar>(d, ref), damping);
}

}  // namespace storesep::aero
