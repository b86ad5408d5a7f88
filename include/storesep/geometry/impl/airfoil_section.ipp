#pragma once
/// @file
/// Definitions of `airfoil_section.hpp` (the compiled-once form: src/geometry.cpp; see core/config.hpp).

#include "storesep/geometry/airfoil_section.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace storesep::detail {

STORESEP_DECL monotone_cubic::monotone_cubic(std::vector<double> u, std::vector<double> y)
    : u_(std::move(u)), y_(std::move(y)) {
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

STORESEP_DECL double monotone_cubic::operator()(double u) const {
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

STORESEP_DECL double tangent_ogive_ordinate(double u, double l, double R) {
  if (R <= 0.0) return 0.0;
  const double rho = (R * R + l * l) / (2.0 * R);
  return std::sqrt(std::max(0.0, rho * rho - (l - u) * (l - u))) - (rho - R);
}

}  // namespace storesep::detail

namespace storesep::geometry {

STORESEP_DECL camber_line camber_line::naca_four_digit(double max_camber, double max_camber_position) {
  camber_line c;
  c.kind_ = camber_kind::naca_four_digit;
  c.m_ = max_camber;
  c.p_ = max_camber_position;
  return c;
}

STORESEP_DECL camber_line camber_line::from_slope(std::function<double(double)> slope) {
  camber_line c;
  c.kind_ = camber_kind::user_slope;
  c.user_ = std::make_shared<const std::function<double(double)>>(std::move(slope));
  return c;
}

STORESEP_DECL double camber_line::slope(double x) const {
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

STORESEP_DECL void camber_line::validate(const std::string& path) const {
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

STORESEP_DECL thickness_distribution thickness_distribution::naca_four_digit(bool closed_trailing_edge) {
  thickness_distribution t;
  t.kind_ = thickness_kind::naca_four_digit;
  t.a4_ = closed_trailing_edge ? 0.1036 : 0.1015;
  return t;
}

STORESEP_DECL thickness_distribution thickness_distribution::naca_64a() {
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

STORESEP_DECL thickness_distribution thickness_distribution::ogive_flat_ogive(double nose_fraction, double tail_fraction) {
  thickness_distribution t;
  t.kind_ = thickness_kind::ogive_flat_ogive;
  t.nose_ = nose_fraction;
  t.tail_ = tail_fraction;
  return t;
}

STORESEP_DECL thickness_distribution thickness_distribution::from_function(std::function<double(double)> shape) {
  thickness_distribution t;
  t.kind_ = thickness_kind::user;
  t.user_ = std::make_shared<const std::function<double(double)>>(std::move(shape));
  return t;
}

STORESEP_DECL double thickness_distribution::half_thickness(double x, double thickness_ratio) const {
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

STORESEP_DECL void thickness_distribution::validate(const std::string& path) const {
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

STORESEP_DECL airfoil_section airfoil_section::naca_64a(double thickness_ratio) {
  return {camber_line::none(), thickness_distribution::naca_64a(), thickness_ratio};
}

STORESEP_DECL airfoil_section airfoil_section::naca_four_digit(double max_camber, double max_camber_position,
                                                               double thickness_ratio) {
  return {camber_line::naca_four_digit(max_camber, max_camber_position),
          thickness_distribution::naca_four_digit(), thickness_ratio};
}

STORESEP_DECL void airfoil_section::validate(const std::string& path) const {
  require(std::isfinite(thickness_ratio) && thickness_ratio >= 0.0 && thickness_ratio <= 0.3,
          path + ".thickness_ratio", thickness_ratio,
          "a thickness ratio t/c in [0, 0.3] (thin-airfoil theory)");
  camber.validate(path + ".camber");
  thickness.validate(path + ".thickness");
}

}  // namespace storesep::geometry
