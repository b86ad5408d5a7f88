#pragma once
/// @file
/// Everything one derivative evaluation computes, kept for observers and controllers:
/// the loads by source, the aerodynamic coefficients, the airflow and the accelerations
/// (the content of SIXDOF's COEFHST and VELHST files, report 003 appendix D).

#include "storesep/loads/aero_coefficients.hpp"
#include "storesep/core/state.hpp"
#include "storesep/dynamics/wrench.hpp"
#include "storesep/environment/flight_condition.hpp"

namespace storesep {

template <class Scalar>
struct load_breakdown {
  store_airflow<Scalar> airflow{};
  aero_coefficients<Scalar> coefficients{};  ///< as the aero model returned them (damping included)
  body_wrench<Scalar> aero{};
  body_wrench<Scalar> ejector{};
  body_wrench<Scalar> gravity{};
  body_wrench<Scalar> user{};
  body_wrench<Scalar> total{};
  state_rate<Scalar> rate{};  ///< accelerations after the constraint
};

}  // namespace storesep
