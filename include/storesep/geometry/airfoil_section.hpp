#pragma once
/// @file
/// Airfoil sections for lifting surfaces (wings, pylons): a mean (camber) line and a thickness
/// distribution, both as functions of the chord fraction x/c ∈ [0, 1] measured from the leading
/// edge to the trailing edge. Linear (thin-airfoil) theory uses only two things from a section
/// (report 002, "Wing-Pylon"): the camber slope dz_c/dx, which enters the vortex-lattice flow
/// tangency, and the half-thickness z_t(x), whose streamwise slope sets the thickness source
/// strengths. Both are dimensionless (per unit chord).
///
/// Thickness forms (half-thickness z_t/c at thickness ratio τ = t/c):
///  - NACA 4-digit (Abbott & von Doenhoff, "Theory of Wing Sections", 1959, §6.4):
///      z_t/c = 5τ (0.2969√x − 0.1260x − 0.3516x² + 0.2843x³ − a₄x⁴),
///    a₄ = 0.1015 (published, open trailing edge 0.21τ thick) or 0.1036 (closed trailing edge);
///  - NACA 64A-series: the 64A010 basic thickness form (ordinates below), scaled linearly with τ
///    (exact for 64A010, the usual approximation for other 64A0xx thicknesses);
///  - tangent-ogive / flat / tangent-ogive: sharp circular-arc (tangent-ogive) leading and
///    trailing portions joined by a constant-thickness middle — report 003 §3.2.1's pylon section
///    ("symmetrical section with sharp tangent-ogive leading and trailing edges");
///  - a user function g(x) with z_t/c = τ g(x) (max g = 0.5 for τ to be the thickness ratio).
/// Mean lines: none, the NACA 4-digit mean line (Abbott & von Doenhoff §6.4), or a user slope
/// function dz_c/dx (x/c).

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "storesep/core/config.hpp"
#include "storesep/core/error.hpp"

// Helpers live in storesep::detail (STYLE §1); a storesep::geometry::detail namespace would hide
// storesep::detail from other geometry headers' `detail::` lookups.
namespace storesep::detail {

/// Monotone piecewise-cubic Hermite interpolant (Fritsch & Carlson, SIAM J. Numer. Anal. 17,
/// 1980) through (u_i, y_i), u strictly increasing. Used in u = √(x/c) for tabulated airfoil
/// ordinates, so that the √x behaviour at a round leading edge becomes linear in u.
class monotone_cubic {
 public:
  monotone_cubic() = default;
  monotone_cubic(std::vector<double> u, std::vector<double> y);
  double operator()(double u) const;

 private:
  std::vector<double> u_, y_, d_;
};

/// NACA 64A010 half-thickness in per cent of chord at the standard stations, as recomputed from
/// the defining procedure by R. Carmichael (Public Domain Aeronautical Software, naca456,
/// "Appendix I – Profiles"; the same table as Abbott & von Doenhoff Appendix I within ±0.01 %c),
/// with a closed trailing edge.
inline constexpr std::array<double, 26> naca64a010_station_pct = {
    0.0,  0.5,  0.75, 1.25, 2.5,  5.0,  7.5,  10.0, 15.0, 20.0, 25.0, 30.0, 35.0,
    40.0, 45.0, 50.0, 55.0, 60.0, 65.0, 70.0, 75.0, 80.0, 85.0, 90.0, 95.0, 100.0};
inline constexpr std::array<double, 26> naca64a010_half_thickness_pct = {
    0.0,    0.8148, 0.9803, 1.2351, 1.6938, 2.3307, 2.8075, 3.2010, 3.8152,
    4.2731, 4.6073, 4.8361, 4.9672, 4.9946, 4.8920, 4.6822, 4.3855, 4.0198,
    3.5954, 3.1228, 2.6192, 2.1010, 1.5817, 1.0620, 0.5393, 0.0};

/// Tangent-ogive arc of length l rising from 0 to R, tangent to the flat at its end, at distance
/// u from its pointed end: √(ρ² − (l − u)²) − (ρ − R), ρ = (R² + l²)/(2R) (as in
/// `body_of_revolution`).
STORESEP_DECL double tangent_ogive_ordinate(double u, double l, double R);

}  // namespace storesep::detail

namespace storesep::geometry {

enum class camber_kind { none, naca_four_digit, user_slope };

/// The mean line of a section; only its slope dz_c/dx is used (linear theory).
class camber_line {
 public:
  /// A flat (uncambered) mean line.
  static camber_line none() { return camber_line{}; }
  /// NACA 4-digit mean line: maximum camber m (fraction of chord, "2" of a 2412 → 0.02) at
  /// chordwise position p (fraction, "4" → 0.4). Abbott & von Doenhoff §6.4.
  static camber_line naca_four_digit(double max_camber, double max_camber_position);
  /// A user mean line given by its slope dz_c/dx as a function of x/c.
  static camber_line from_slope(std::function<double(double)> slope);

  camber_kind kind() const { return kind_; }

  /// dz_c/dx at chord fraction x ∈ [0, 1].
  double slope(double x) const;

  /// Throws `invalid_input` naming `path` when the parameters are out of range.
  void validate(const std::string& path) const;

 private:
  camber_kind kind_ = camber_kind::none;
  double m_ = 0.0, p_ = 0.4;
  std::shared_ptr<const std::function<double(double)>> user_;
};

enum class thickness_kind { naca_four_digit, naca_64a, ogive_flat_ogive, user };

/// A thickness distribution: half-thickness z_t/c as a function of x/c and the thickness ratio.
class thickness_distribution {
 public:
  /// NACA 4-digit thickness form; `closed_trailing_edge` selects a₄ = 0.1036 (else 0.1015).
  static thickness_distribution naca_four_digit(bool closed_trailing_edge = true);
  /// NACA 64A-series thickness form (64A010 ordinates scaled by τ / 0.10).
  static thickness_distribution naca_64a();
  /// Sharp tangent-ogive leading portion over chord fraction `nose_fraction`, constant thickness,
  /// tangent-ogive trailing portion over `tail_fraction` (report 003 §3.2.1 pylon section).
  static thickness_distribution ogive_flat_ogive(double nose_fraction, double tail_fraction);
  /// User shape g(x/c) with z_t/c = τ g (g(0) = g(1) = 0 and max g = 0.5 expected).
  static thickness_distribution from_function(std::function<double(double)> shape);

  thickness_kind kind() const { return kind_; }

  /// Half-thickness z_t/c at chord fraction x ∈ [0, 1] for thickness ratio τ = t/c.
  double half_thickness(double x, double thickness_ratio) const;

  void validate(const std::string& path) const;

 private:
  thickness_kind kind_ = thickness_kind::naca_four_digit;
  double a4_ = 0.1036;
  double nose_ = 0.25, tail_ = 0.25;
  std::shared_ptr<const detail::monotone_cubic> table_;
  std::shared_ptr<const std::function<double(double)>> user_;
};

/// A section: mean line, thickness form and thickness ratio τ = t/c.
struct airfoil_section {
  camber_line camber = camber_line::none();
  thickness_distribution thickness = thickness_distribution::naca_four_digit();
  double thickness_ratio = 0.0;  ///< t/c [-]

  /// Uncambered NACA 64A0xx section (64A010: τ = 0.10, the WL/AD wing; report 003 §3.2.1).
  static airfoil_section naca_64a(double thickness_ratio);
  /// NACA 4-digit section "mpxx": camber m, position p, thickness τ (all fractions of chord).
  static airfoil_section naca_four_digit(double max_camber, double max_camber_position,
                                         double thickness_ratio);
  /// A flat plate (zero thickness, no camber).
  static airfoil_section flat_plate() { return {}; }

  void validate(const std::string& path) const;
};

}  // namespace storesep::geometry

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/geometry/impl/airfoil_section.ipp"
#endif
