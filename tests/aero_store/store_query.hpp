#pragma once
// Helpers shared by the aero_store tests: a load query for a store state in a flight condition,
// coefficients of a model at a given incidence and sideslip, and simple test bodies.
#include <cmath>
#include <numbers>
#include <span>

#include "storesep/loads/aero_coefficients.hpp"
#include "storesep/core/state.hpp"
#include "storesep/dynamics/mass_properties.hpp"
#include "storesep/environment/flight_condition.hpp"
#include "storesep/loads/load_query.hpp"

namespace storesep::test {

/// A query that owns what it refers to.
struct owned_query {
  rigid_body_state<double> state;
  flight_condition<double> flight;
  mass_properties<double> store;
  store_airflow<double> airflow;
  owned_query(const rigid_body_state<double>& x, const flight_condition<double>& f,
              const mass_properties<double>& m)
      : state(x), flight(f), store(m), airflow(compute_airflow(x, f)) {}
  load_query<double> query() const {
    return load_query<double>{0.0, state, airflow, flight, store, 0,
                              std::span<const rigid_body_state<double>>(&state, 1)};
  }
};

/// A store at rest in W, pitched by `alpha` (nose up) and then yawed by `beta` (nose left for
/// beta > 0, so that the air comes from the right), with body rates `w_B`.
inline rigid_body_state<double> store_at(double alpha, double beta = 0.0,
                                         const Eigen::Vector3d& w_B = Eigen::Vector3d::Zero()) {
  rigid_body_state<double> x;
  x.q_WB = Eigen::AngleAxisd(-beta, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitY());
  x.w_WB_B = w_B;
  return x;
}

/// Mass properties with the CG `cg_station` aft of the nose tip (only the CG matters here).
inline mass_properties<double> cg_at(double cg_station) {
  return mass_properties<double>::from_products(100.0, 1.0, 10.0, 10.0, 0, 0, 0,
                                                Eigen::Vector3d(-cg_station, 0, 0));
}

template <class Model>
aero_coefficients<double> coefficients_at(const Model& m, const rigid_body_state<double>& x,
                                          const flight_condition<double>& f,
                                          const mass_properties<double>& mp) {
  const owned_query oq(x, f, mp);
  return m.coefficients(oq.query());
}

/// Flight condition: sea-level air at Mach `mach`.
inline flight_condition<double> flight_at_mach(double mach) {
  flight_condition<double> f;
  f.airspeed = mach * f.speed_of_sound;
  return f;
}

/// Tangent-ogive volume, length l, base radius R (closed form):
/// V = π [ρ² l − l³/3 − (ρ − R) ρ² asin(l/ρ)], ρ = (R² + l²)/(2R).
inline double tangent_ogive_volume(double l, double R) {
  const double rho = (R * R + l * l) / (2 * R);
  return std::numbers::pi * (rho * rho * l - l * l * l / 3.0 - (rho - R) * rho * rho * std::asin(l / rho));
}
/// Tangent-ogive planform area ∫ 2r dx = ρ² asin(l/ρ) − (ρ − R) l.
inline double tangent_ogive_planform(double l, double R) {
  const double rho = (R * R + l * l) / (2 * R);
  return rho * rho * std::asin(l / rho) - (rho - R) * l;
}

/// Composite Simpson rule with n (even) intervals.
template <class F>
double simpson(F&& f, double a, double b, int n = 4000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

}  // namespace storesep::test
