#pragma once
/// @file
/// Mass properties of a rigid store: mass, CG location and the full inertia tensor about the
/// CG in body axes, products of inertia included (report 002: the principal axes need not be the
/// symmetry axes).
///
/// Sign convention of the products (report 003 eq. A-10, after its Ref. 8 appendix A.3): with
/// products defined as P_xy = ∫ x y dm etc. in Body axes, the tensor is
///
///     I = [  Ixx  −Pxy  −Pxz ]
///         [ −Pxy   Iyy  −Pyz ]
///         [ −Pxz  −Pyz   Izz ]
///
/// In CFD Body axes (180° about y) Pxy and Pyz change sign and Pxz does not (report 003 A.2.2).

#include <Eigen/Eigenvalues>
#include <string>

#include "storesep/core/error.hpp"
#include "storesep/core/frames.hpp"
#include "storesep/core/scalar.hpp"

namespace storesep {

/// Which inertia tensors are accepted. `physical` (the default) also demands the triangle
/// inequalities of a real mass distribution; `positive_definite_only` drops them, for the
/// mathematical test bodies of validation cases such as report 003's "completely asymmetrical
/// body" (appendix B.3, principal moments 16.1, 326.3, 397.6 slug ft²: 16.1 + 326.3 < 397.6).
/// Euler's equations and their invariants hold for any symmetric positive definite tensor.
enum class inertia_check { physical, positive_definite_only };

/// Validated mass properties. Invariants (checked at construction, `invalid_input` otherwise):
/// mass finite and > 0; CG position finite; inertia finite, symmetric, positive definite, and (unless
/// `inertia_check::positive_definite_only`) its principal moments obey the triangle
/// inequalities I1 + I2 ≥ I3 (a real mass distribution).
template <class Scalar>
class mass_properties {
 public:
  /// @param[in] mass          [kg]
  /// @param[in] inertia_B     inertia tensor about the CG in body axes [kg m²]
  /// @param[in] cg_from_reference_B  CG position relative to the store's reference point (its
  ///            nose, for instance) in body axes [m]; used to place ejector feet, fins, ...
  /// @param[in] field         key path used in error messages
  /// @param[in] check         which inertia tensors are accepted
  /// @throws invalid_input naming the field, the value and what was expected.
  mass_properties(const Scalar& mass, const mat3<Scalar>& inertia_B,
                  const vec3<Scalar>& cg_from_reference_B = vec3<Scalar>::Zero(),
                  const std::string& field = "store", inertia_check check = inertia_check::physical)
      : mass_(mass), inertia_B_(inertia_B), cg_from_reference_B_(cg_from_reference_B),
        check_(check) {
    validate(field);
    inertia_inv_B_ = inertia_B_.inverse();
  }

  /// From moments and products of inertia in body axes with report 003's sign convention.
  static mass_properties from_products(const Scalar& mass, const Scalar& Ixx, const Scalar& Iyy,
                                       const Scalar& Izz, const Scalar& Pxy, const Scalar& Pxz,
                                       const Scalar& Pyz,
                                       const vec3<Scalar>& cg_from_reference_B = vec3<Scalar>::Zero(),
                                       const std::string& field = "store") {
    mat3<Scalar> I;
    I << Ixx, -Pxy, -Pxz, -Pxy, Iyy, -Pyz, -Pxz, -Pyz, Izz;
    return mass_properties(mass, I, cg_from_reference_B, field);
  }

  /// From an inertia tensor given in CFD Body axes (as report 003 lists its inputs).
  static mass_properties from_cfd_body_tensor(const Scalar& mass, const mat3<Scalar>& inertia_CB,
                                              const vec3<Scalar>& cg_from_reference_B = vec3<Scalar>::Zero(),
                                              const std::string& field = "store",
                                              inertia_check check = inertia_check::physical) {
    const mat3<Scalar> R = frames::cfd_body_from_body<Scalar>().matrix();  // R_CB_B
    return mass_properties(mass, mat3<Scalar>(R.transpose() * inertia_CB * R), cg_from_reference_B,
                           field, check);
  }

  const Scalar& mass() const { return mass_; }
  const mat3<Scalar>& inertia_B() const { return inertia_B_; }
  const mat3<Scalar>& inertia_inverse_B() const { return inertia_inv_B_; }
  const vec3<Scalar>& cg_from_reference_B() const { return cg_from_reference_B_; }

  /// Body-axis position of a point given relative to the reference point, relative to the CG.
  vec3<Scalar> from_cg(const vec3<Scalar>& point_from_reference_B) const {
    return point_from_reference_B - cg_from_reference_B_;
  }

  template <class NewScalar>
  mass_properties<NewScalar> cast() const {
    return mass_properties<NewScalar>(NewScalar(mass_), inertia_B_.template cast<NewScalar>(),
                                      cg_from_reference_B_.template cast<NewScalar>(), "store",
                                      check_);
  }

 private:
  void validate(const std::string& field) const {
    const double m = value_of(mass_);
    require(std::isfinite(m) && m > 0.0, field + ".mass", m, "a finite mass > 0 kg");
    const Eigen::Vector3d cg(value_of(cg_from_reference_B_.x()), value_of(cg_from_reference_B_.y()),
                             value_of(cg_from_reference_B_.z()));
    require(cg.allFinite(), field + ".cg_from_reference_B", detail::to_text(cg.transpose()),
            "a finite CG position [m]");
    Eigen::Matrix3d I;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) I(r, c) = value_of(inertia_B_(r, c));
    require(all_finite(I), field + ".inertia", format(I), "finite entries");
    const double scale = I.cwiseAbs().maxCoeff();
    require(scale > 0.0, field + ".inertia", format(I), "a non-zero tensor");
    const double asym = (I - I.transpose()).cwiseAbs().maxCoeff();
    require(asym <= 1e-12 * scale, field + ".inertia", format(I),
            "a symmetric tensor (I(r,c) == I(c,r))");
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
    const Eigen::Vector3d e = es.eigenvalues();  // ascending
    require(e(0) > 1e-12 * scale, field + ".inertia", format(I),
            "a positive definite tensor (principal moments " + detail::to_text(e.transpose()) +
                ")");
    // Triangle inequality: the largest principal moment cannot exceed the sum of the others.
    if (check_ == inertia_check::positive_definite_only) return;
    require(e(0) + e(1) >= e(2) * (1.0 - 1e-12), field + ".inertia", format(I),
            "principal moments obeying I1 + I2 >= I3 (got " + detail::to_text(e.transpose()) + ")",
            "no real mass distribution has these moments");
  }
  static std::string format(const Eigen::Matrix3d& I) {
    std::ostringstream os;
    os.precision(10);
    os << "[[" << I(0, 0) << ", " << I(0, 1) << ", " << I(0, 2) << "], [" << I(1, 0) << ", "
       << I(1, 1) << ", " << I(1, 2) << "], [" << I(2, 0) << ", " << I(2, 1) << ", " << I(2, 2)
       << "]]";
    return os.str();
  }

  Scalar mass_;
  mat3<Scalar> inertia_B_;
  mat3<Scalar> inertia_inv_B_;
  vec3<Scalar> cg_from_reference_B_;
  inertia_check check_ = inertia_check::physical;
};

}  // namespace storesep
