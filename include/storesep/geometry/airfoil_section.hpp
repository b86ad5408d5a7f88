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
  monotone_cubic(std::vector<double> u, std::vector<double> y) : u_(std::move(u)), y_(std::move(y)) {
    const std::size_t n = u_.size();
    std::vector<double> delta(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) delta[i] = (y_[i + 1] - y_[i]) / (u_[i + 1] - u_[i]);
    d_.assign(n, 0.0);
    d_[0] = delta[0];
    d_[n - 1] = delta[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (delta[i - 1] * delta[i] <= 0.0) {
        d_[i] = 0.0;
      } else {  // weighted harmonic mean (Fritsch–Butland), keeps the interpolant monotone
        const double h0 = u_[i] - u_[i - 1], h1 = u_[i + 1] - u_[i];
        const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
        d_[i] = (w0 + w1) / (w0 / delta[i - 1] + w1 / delta[i]);
      }
    }
  }
  double operator()(double u) const {
    const std::size_t n = u_.size();
    if (u <= u_.front()) return y_.front();
    if (u >= u_.back()) return y_.back();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(u_.begin(), u_.end(), u) - u_.begin()) - 1;
    const std::size_t j = std::min(i, n - 2);
    const double h = u_[j + 1] - u_[j], s = (u - u_[j]) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    return h00 * y_[j] + h10 * h * d_[j] + h01 * y_[j + 1] + h11 * h * d_[j + 1];
  }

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
inline double tangent_ogive_ordinate(double u, double l, double R) {
  if (R <= 0.0) return 0.0;
  const double rho = (R * R + l * l) / (2.0 * R);
  return std::sqrt(std::max(0.0, rho * rho - (l - u) * (l - u))) - (rho - R);
}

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
  static camber_line naca_four_digit(double max_camber, double max_camber_position) {
    camber_line c;
    c.kind_ = camber_kind::naca_four_digit;
    c.m_ = max_camber;
    c.p_ = max_camber_position;
    return c;
  }
  /// A user mean line given by its slope dz_c/dx as a function of x/c.
  static camber_line from_slope(std::function<double(double)> slope) {
    camber_line c;
    c.kind_ = camber_kind::user_slope;
    c.user_ = std::make_shared<const std::function<double(double)>>(std::move(slope));
    return c;
  }

  camber_kind kind() const { return kind_; }

  /// dz_c/dx at chord fraction x ∈ [0, 1].
  double slope(double x) const {
    switch (kind_) {
      case camber_kind::none: return 0.0;
      case camber_kind::naca_four_digit:
        if (m_ == 0.0) return 0.0;
        return x < p_ ? 2.0 * m_ / (p_ * p_) * (p_ - x)
                      : 2.0 * m_ / ((1.0 - p_) * (1.0 - p_)) * (p_ - x);
      case camber_kind::user_slope: return (*user_)(x);
    }
    return 0.0;
  }

  /// Throws `invalid_input` naming `path` when the parameters are out of range.
  void validate(const std::string& path) const {
    if (kind_ == camber_kind::naca_four_digit) {
      require(std::isfinite(m_) && m_ >= 0.0 && m_ < 0.1, path + ".max_camber", m_,
              "a maximum camber in [0, 0.1) (fraction of chord)");
      require(std::isfinite(p_) && p_ > 0.0 && p_ < 1.0, path + ".max_camber_position", p_,
              "a position of maximum camber in (0, 1) (fraction of chord)");
    } else if (kind_ == camber_kind::user_slope) {
      require(static_cast<bool>(user_) && static_cast<bool>(*user_), path + ".slope", "empty",
              "a callable dz_c/dx(x/c)");
      for (int k = 0; k <= 10; ++k) {
        const double x = 0.1 * k, s = (*user_)(x);
        require(std::isfinite(s) && std::abs(s) < 1.0, path + ".slope(" + detail::to_text(x) + ")",
                s, "a finite mean-line slope |dz_c/dx| < 1 (linear theory)");
      }
    }
  }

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
  static thickness_distribution naca_four_digit(bool closed_trailing_edge = true) {
    thickness_distribution t;
    t.kind_ = thickness_kind::naca_four_digit;
    t.a4_ = closed_trailing_edge ? 0.1036 : 0.1015;
    return t;
  }
  /// NACA 64A-series thickness form (64A010 ordinates scaled by τ / 0.10).
  static thickness_distribution naca_64a() {
    thickness_distribution t;
    t.kind_ = thickness_kind::naca_64a;
    std::vector<double> u, y;
    for (std::size_t i = 0; i < detail::naca64a010_station_pct.size(); ++i) {
      u.push_back(std::sqrt(detail::naca64a010_station_pct[i] / 100.0));
      y.push_back(detail::naca64a010_half_thickness_pct[i] / 100.0 / 0.10);  // per unit τ
    }
    t.table_ = std::make_shared<const detail::monotone_cubic>(std::move(u), std::move(y));
    return t;
  }
  /// Sharp tangent-ogive leading portion over chord fraction `nose_fraction`, constant thickness,
  /// tangent-ogive trailing portion over `tail_fraction` (report 003 §3.2.1 pylon section).
  static thickness_distribution ogive_flat_ogive(double nose_fraction, double tail_fraction) {
    thickness_distribution t;
    t.kind_ = thickness_kind::ogive_flat_ogive;
    t.nose_ = nose_fraction;
    t.tail_ = tail_fraction;
    return t;
  }
  /// User shape g(x/c) with z_t/c = τ g (g(0) = g(1) = 0 and max g = 0.5 expected).
  static thickness_distribution from_function(std::function<double(double)> shape) {
    thickness_distribution t;
    t.kind_ = thickness_kind::user;
    t.user_ = std::make_shared<const std::function<double(double)>>(std::move(shape));
    return t;
  }

  thickness_kind kind() const { return kind_; }

  /// Half-thickness z_t/c at chord fraction x ∈ [0, 1] for thickness ratio τ = t/c.
  double half_thickness(double x, double thickness_ratio) const {
    if (thickness_ratio == 0.0) return 0.0;
    x = std::clamp(x, 0.0, 1.0);
    switch (kind_) {
      case thickness_kind::naca_four_digit:
        return 5.0 * thickness_ratio *
               (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                a4_ * x * x * x * x);
      case thickness_kind::naca_64a: return thickness_ratio * (*table_)(std::sqrt(x));
      case thickness_kind::ogive_flat_ogive: {
        const double R = 0.5 * thickness_ratio;
        if (x < nose_) return detail::tangent_ogive_ordinate(x, nose_, R);
        if (x > 1.0 - tail_) return detail::tangent_ogive_ordinate(1.0 - x, tail_, R);
        return R;
      }
      case thickness_kind::user: return thickness_ratio * (*user_)(x);
    }
    return 0.0;
  }

  void validate(const std::string& path) const {
    if (kind_ == thickness_kind::ogive_flat_ogive) {
      require(std::isfinite(nose_) && nose_ > 0.0 && nose_ < 1.0, path + ".nose_fraction", nose_,
              "a tangent-ogive nose fraction in (0, 1)");
      require(std::isfinite(tail_) && tail_ > 0.0 && tail_ < 1.0, path + ".tail_fraction", tail_,
              "a tangent-ogive tail fraction in (0, 1)");
      require(nose_ + tail_ <= 1.0, path + ".nose_fraction", nose_ + tail_,
              "nose_fraction + tail_fraction <= 1");
    } else if (kind_ == thickness_kind::user) {
      require(static_cast<bool>(user_) && static_cast<bool>(*user_), path + ".shape", "empty",
              "a callable g(x/c)");
      for (int k = 0; k <= 10; ++k) {
        const double x = 0.1 * k, g = (*user_)(x);
        require(std::isfinite(g) && g >= 0.0 && g <= 1.0,
                path + ".shape(" + detail::to_text(x) + ")", g,
                "a finite half-thickness shape 0 <= g <= 1");
      }
    }
  }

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
  static airfoil_section naca_64a(double thickness_ratio) {
    return {camber_line::none(), thickness_distribution::naca_64a(), thickness_ratio};
  }
  /// NACA 4-digit section "mpxx": camber m, position p, thickness τ (all fractions of chord).
  static airfoil_section naca_four_digit(double max_camber, double max_camber_position,
                                         double thickness_ratio) {
    return {camber_line::naca_four_digit(max_camber, max_camber_position),
            thickness_distribution::naca_four_digit(), thickness_ratio};
  }
  /// A flat plate (zero thickness, no camber).
  static airfoil_section flat_plate() { return {}; }

  void validate(const std::string& path) const {
    require(std::isfinite(thickness_ratio) && thickness_ratio >= 0.0 && thickness_ratio <= 0.3,
            path + ".thickness_ratio", thickness_ratio,
            "a thickness ratio t/c in [0, 0.3] (thin-airfoil theory)");
    camber.validate(path + ".camber");
    thickness.validate(path + ".thickness");
  }
};

}  // namespace storesep::geometry
