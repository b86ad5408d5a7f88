#pragma once
// Shared test helpers: the generic store of report 003 Table 1 / report 001 Table 1 in SI,
// matchers for quaternions up to sign and vectors within a tolerance.

#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "storesep/dynamics/generic_store_mass_properties.hpp"
#include "storesep/environment/generic_store_flight.hpp"

namespace storesep::test {

/// Runs `f` and returns the field named by the `invalid_input` it throws ("" if none).
template <class F>
std::string field_of_error(F&& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e.field();
  }
  return "";
}

/// The WL/AD generic store (report 003 Table 1), the library's factory.
inline mass_properties<double> generic_store() { return generic_store_mass_properties<double>(); }

/// Report 003 D.5 flight condition: M 0.95, V = 961.3 ft/s, rho = 0.0010292 slug/ft³.
inline flight_condition<double> generic_flight() { return generic_store_flight<double>(); }

/// Quaternions equal up to sign, within `tol` on every component.
class quaternion_matcher : public Catch::MatcherBase<Eigen::Quaterniond> {
 public:
  quaternion_matcher(const Eigen::Quaterniond& q, double tol) : q_(q), tol_(tol) {}
  bool match(const Eigen::Quaterniond& q) const override {
    const double d1 = (q.coeffs() - q_.coeffs()).cwiseAbs().maxCoeff();
    const double d2 = (q.coeffs() + q_.coeffs()).cwiseAbs().maxCoeff();
    return std::min(d1, d2) <= tol_;
  }
  std::string describe() const override {
    std::ostringstream os;
    os << "equals (w,x,y,z) = (" << q_.w() << ", " << q_.x() << ", " << q_.y() << ", " << q_.z()
       << ") up to sign within " << tol_;
    return os.str();
  }

 private:
  Eigen::Quaterniond q_;
  double tol_;
};
inline quaternion_matcher equals_up_to_sign(const Eigen::Quaterniond& q, double tol) {
  return {q, tol};
}

/// Vectors equal within an absolute tolerance on every component.
template <int N>
class vector_matcher : public Catch::MatcherBase<Eigen::Matrix<double, N, 1>> {
 public:
  vector_matcher(const Eigen::Matrix<double, N, 1>& v, double tol) : v_(v), tol_(tol) {}
  bool match(const Eigen::Matrix<double, N, 1>& v) const override {
    return (v - v_).cwiseAbs().maxCoeff() <= tol_;
  }
  std::string describe() const override {
    std::ostringstream os;
    os.precision(12);
    os << "equals [" << v_.transpose() << "] within " << tol_;
    return os.str();
  }

 private:
  Eigen::Matrix<double, N, 1> v_;
  double tol_;
};
template <int N>
vector_matcher<N> is_close_to(const Eigen::Matrix<double, N, 1>& v, double tol) {
  return {v, tol};
}

}  // namespace storesep::test
