#pragma once
/// @file
/// Issue 11 stage 2: the far field of a closed, non-lifting body on the field box: the
/// freestream plus the body's Prandtl–Glauert dipole.
///
/// Far from the body the perturbation φ = Φ − x obeys β²φ_xx + φ_yy + φ_zz = 0 (the nonlinear
/// terms are O(M² |∇φ|²), i.e. O(r⁻⁶) for a dipole field), Laplace's equation in the stretched
/// ξ = x/β (compressibility.hpp); a closed body has no net source, so the leading term is the
/// dipole φ = m·r'/|r'|³, r' = (ξ − ξ_c, y − y_c, z − z_c). The moment m comes from the
/// solution itself, by Green's identity on any closed surface S around the body in the region
/// where φ is harmonic (stretched coordinates, n' outward):
///   m = (1/4π) ∮_S (φ n' − r' ∂φ/∂n') dS'
/// (exact for the dipole; zero for a source, for any regular harmonic field inside S and for
/// every higher multipole). The error of the Dirichlet value is the next multipole, O(L⁻³)
/// at a box half-width L (O(L⁻⁴) for a body symmetric fore and aft, like the sphere), against
/// the dipole's O(L⁻²). Fixed point: a wrong box moment m_b leaves the measured moment
/// m_b + (m − m_b) O((R/L)³) (the body's image of the error dipole; 1/2 (R/L)³ for a sphere),
/// so updating m from the field each outer iteration converges at once for L ≳ 3R.
/// Extension points: lifting bodies add the wake's horseshoe far field (`wake_far_field`
/// below); the exact far field of the integral representation (panels + the FFT volume integral of the nonlinear sources)
/// replaces this class.

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <vector>

namespace storesep::aero::full_potential {

struct dipole_far_field {
  double beta = 1.0;                                 ///< √(1 − M∞²) of the flow
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< physical [m]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< m, stretched coordinates [m³]

  /// The stretched offset r' of a physical point.
  Eigen::Vector3d stretched_offset(const Eigen::Vector3d& p) const {
    return {(p.x() - centre.x()) / beta, p.y() - centre.y(), p.z() - centre.z()};
  }
  /// Total potential x + φ_dipole at a physical point (U∞ = 1 along +x).
  double potential(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d r = stretched_offset(p);
    const double n = r.norm();
    return p.x() + moment.dot(r) / (n * n * n);
  }
};

/// A lifting body's wake in the far field (field_solver's `settings.wake`): the span load as a
/// doublet sheet of strength Γ_j on strips y ∈ [y_lo, y_hi] (the grid's span columns, mirrored
/// in y = 0), from the column's bound vortex x_start (its quarter chord) to x = +∞ in the sheet's
/// plane: horseshoe vortices (bound + trailing legs) of the Prandtl–Glauert flow. In the
/// stretched ξ = x/β the perturbation obeys Laplace's equation and a doublet sheet keeps its
/// jump, so the potential is the incompressible one at (ξ, y, z):
///   φ = Γ/(4π) ∬ Z / r³ dξ' dy',  Z = z − z_w,
/// whose antiderivative over a rectangle is atan(a b / (Z r)) (a = ξ' − ξ, b = y' − y); for the
/// semi-infinite strip, with a → ∞, F(b) = atan(b/Z) − atan(a₀ b / (Z r₀)). It jumps by Γ across
/// the sheet (upper − lower), the grid's wake jump, so on the downstream box face the Dirichlet
/// values carry the Trefftz-plane potential of the trailing sheet. The chordwise distribution of
/// the bound vortex (lumped at the quarter chord) is an O((c/L)²) error against the dipole-order
/// terms, measured by the box-size test (tests/aero_full_potential/lifting_wing_test.cpp).
struct wake_far_field {
  struct strip {
    double y_low = 0.0, y_high = 0.0, x_start = 0.0;  ///< physical [m]
  };
  double beta = 1.0;
  double z = 0.0;             ///< the sheet's plane [m]
  bool mirrored = true;       ///< add the image strips y → −y (the half-wing box)
  std::vector<strip> strips;

  /// The potential of unit Γ on strip s at the physical point p.
  double unit_potential(const strip& s, const Eigen::Vector3d& p) const {
    const double Z = p.z() - z;
    if (Z == 0.0) return 0.0;  // on the sheet's plane: the mean of the two sides (off the sheet: 0)
    const double a0 = (s.x_start - p.x()) / beta;
    auto part = [&](double y_low, double y_high) {
      auto f = [&](double b) {
        const double r0 = std::sqrt(a0 * a0 + b * b + Z * Z);
        return std::atan(b / Z) - std::atan(a0 * b / (Z * r0));
      };
      return f(y_high - p.y()) - f(y_low - p.y());
    };
    double sum = part(s.y_low, s.y_high);
    if (mirrored) sum += part(-s.y_high, -s.y_low);
    return sum / (4.0 * std::numbers::pi);
  }
  /// Σ_j Γ_j × the unit potential of strip j.
  double potential(const Eigen::Vector3d& p, const std::vector<double>& gamma) const {
    double sum = 0.0;
    for (std::size_t j = 0; j < strips.size(); ++j)
      if (gamma[j] != 0.0) sum += gamma[j] * unit_potential(strips[j], p);
    return sum;
  }
};

}  // namespace storesep::aero::full_potential
