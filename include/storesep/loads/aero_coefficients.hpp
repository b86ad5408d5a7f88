#pragma once
/// @file
/// Aerodynamic force and moment coefficients with report 003's conventions (appendix G and
/// Nomenclature), and their conversion to a body wrench:
///
///   CA  axial force,   positive along −x_B      F_B = q∞ S (−CA, CY, −CN)
///   CY  side force,    positive along +y_B
///   CN  normal force,  positive along −z_B
///   Cl, Cm, Cn  rolling, pitching, yawing moments, positive about +x_B, +y_B, +z_B
///                                              M_B = q∞ S L (Cl, Cm, Cn)
///
/// q∞ = ½ ρ∞ V∞² is the freestream dynamic pressure (report 003 Nomenclature; reports 001 and
/// 002 likewise), S the reference area and L the reference length. Moments are about the CG.

#include <string>

#include "storesep/core/error.hpp"
#include "storesep/core/scalar.hpp"
#include "storesep/dynamics/wrench.hpp"

namespace storesep {

template <class Scalar>
struct aero_coefficients {
  Scalar CA = Scalar(0), CY = Scalar(0), CN = Scalar(0);
  Scalar Cl = Scalar(0), Cm = Scalar(0), Cn = Scalar(0);

  aero_coefficients& operator+=(const aero_coefficients& o) {
    CA += o.CA; CY += o.CY; CN += o.CN; Cl += o.Cl; Cm += o.Cm; Cn += o.Cn;
    return *this;
  }
  friend aero_coefficients operator+(aero_coefficients a, const aero_coefficients& b) {
    return a += b;
  }
  friend aero_coefficients operator-(aero_coefficients a, const aero_coefficients& b) {
    a.CA -= b.CA; a.CY -= b.CY; a.CN -= b.CN; a.Cl -= b.Cl; a.Cm -= b.Cm; a.Cn -= b.Cn;
    return a;
  }
  friend aero_coefficients operator*(const Scalar& s, aero_coefficients a) {
    a.CA *= s; a.CY *= s; a.CN *= s; a.Cl *= s; a.Cm *= s; a.Cn *= s;
    return a;
  }
  /// In the order CA, CY, CN, Cl, Cm, Cn.
  Eigen::Matrix<Scalar, 6, 1> as_vector() const {
    Eigen::Matrix<Scalar, 6, 1> v;
    v << CA, CY, CN, Cl, Cm, Cn;
    return v;
  }
};

/// Reference area and length the coefficients are made non-dimensional with.
template <class Scalar>
struct reference_geometry {
  Scalar area = Scalar(1);    ///< S [m²]
  Scalar length = Scalar(1);  ///< L [m]

  void validate(const std::string& field = "aero.reference") const {
    require(std::isfinite(value_of(area)) && value_of(area) > 0.0, field + ".area", value_of(area),
            "a reference area > 0 m^2");
    require(std::isfinite(value_of(length)) && value_of(length) > 0.0, field + ".length",
            value_of(length), "a reference length > 0 m");
  }
};

/// F_B = q∞ S (−CA, CY, −CN), M_B = q∞ S L (Cl, Cm, Cn) about the CG.
template <class Scalar>
body_wrench<Scalar> wrench_from_coefficients(const aero_coefficients<Scalar>& c,
                                             const reference_geometry<Scalar>& ref,
                                             const Scalar& q_inf) {
  const Scalar qS = q_inf * ref.area;
  const Scalar qSL = qS * ref.length;
  return body_wrench<Scalar>{vec3<Scalar>(-qS * c.CA, qS * c.CY, -qS * c.CN),
                             vec3<Scalar>(qSL * c.Cl, qSL * c.Cm, qSL * c.Cn)};
}

/// Inverse of `wrench_from_coefficients` (for reporting loads as coefficients).
template <class Scalar>
aero_coefficients<Scalar> coefficients_from_wrench(const body_wrench<Scalar>& w,
                                                   const reference_geometry<Scalar>& ref,
                                                   const Scalar& q_inf) {
  const Scalar qS = q_inf * ref.area;
  const Scalar qSL = qS * ref.length;
  aero_coefficients<Scalar> c;
  c.CA = -w.force_B.x() / qS;
  c.CY = w.force_B.y() / qS;
  c.CN = -w.force_B.z() / qS;
  c.Cl = w.moment_B.x() / qSL;
  c.Cm = w.moment_B.y() / qSL;
  c.Cn = w.moment_B.z() / qSL;
  return c;
}

}  // namespace storesep
