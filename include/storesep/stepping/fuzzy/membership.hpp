#pragma once
/// @file
/// Triangular membership functions and linguistic variables for the fuzzy time-step controller
/// (report 000, "Fuzzy-Logic Control of optimum time step size": "triangular membership
/// functions, linguistic rule definitions and centre-of-area defuzzifier").
///
/// A term's shape is a triangle (a, b, c), a ≤ b ≤ c, a < c:
///
///   μ(x) = 0                 for x < a or x > c,
///   μ(x) = (x − a)/(b − a)   for a ≤ x ≤ b   (1 where a = b: a vertical left edge),
///   μ(x) = (c − x)/(c − b)   for b < x ≤ c   (1 where b = c: a vertical right edge).
///
/// A *shoulder* is a triangle with its peak on a universe end (a = b = lower, or b = c = upper).
/// Inputs are clamped to their universe before fuzzification, so a shoulder term holds
/// membership 1 for every value beyond its end of the universe.
///
/// These are control quantities, never differentiated: everything here is `double` (STYLE
/// section 4, "never-differentiated parameters may stay double").

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/core/error.hpp"

namespace storesep::stepping::fuzzy {

/// Triangular membership function with corners a ≤ b ≤ c (peak at b, membership 1).
struct triangle {
  double a = 0.0;  ///< left foot (μ = 0)
  double b = 0.5;  ///< peak (μ = 1)
  double c = 1.0;  ///< right foot (μ = 0)
  bool operator==(const triangle&) const = default;

  /// Membership μ(x) ∈ [0, 1].
  double operator()(double x) const {
    if (x < a || x > c) return 0.0;
    if (x <= b) return b > a ? (x - a) / (b - a) : 1.0;
    return c > b ? (c - x) / (c - b) : 1.0;
  }

  /// @throws invalid_input unless a, b, c are finite with a ≤ b ≤ c and a < c.
  void validate(const std::string& field) const {
    require(std::isfinite(a) && std::isfinite(b) && std::isfinite(c), field,
            "(" + detail::to_text(a) + ", " + detail::to_text(b) + ", " + detail::to_text(c) + ")",
            "finite corners (a, b, c)");
    require(a <= b, field + ".a", a, "a <= b = " + detail::to_text(b),
            "the left foot of a triangle lies left of its peak");
    require(b <= c, field + ".c", c, "c >= b = " + detail::to_text(b),
            "the right foot of a triangle lies right of its peak");
    require(a < c, field + ".c", c, "c > a = " + detail::to_text(a),
            "a triangle needs a support of non-zero width");
  }
};

/// One linguistic term: a name ("slow", "stable", …) and its triangle.
struct fuzzy_term {
  std::string name;
  triangle shape{};
  bool operator==(const fuzzy_term&) const = default;
};

/// A linguistic variable: a universe [lower, upper] and its terms.
/// Invariant (after `validate`): lower < upper; every triangle lies inside the universe;
/// term names are unique and none is "any" (the rule wildcard).
struct linguistic_variable {
  std::string name;
  double lower = 0.0;  ///< universe lower end
  double upper = 1.0;  ///< universe upper end
  std::vector<fuzzy_term> terms;
  bool operator==(const linguistic_variable&) const = default;

  /// The value clamped to the universe (shoulders then hold beyond the ends).
  double clamp(double x) const { return std::clamp(x, lower, upper); }

  /// Index of the term with that name, if any.
  std::optional<std::size_t> find(std::string_view term) const {
    for (std::size_t i = 0; i < terms.size(); ++i)
      if (terms[i].name == term) return i;
    return std::nullopt;
  }

  /// Memberships of a (clamped) value in every term, in term order.
  std::vector<double> fuzzify(double x) const {
    const double xc = clamp(x);
    std::vector<double> mu(terms.size());
    for (std::size_t i = 0; i < terms.size(); ++i) mu[i] = terms[i].shape(xc);
    return mu;
  }

  /// @throws invalid_input naming `field` (e.g. "step_controller.coefficient_rate.terms[1]").
  void validate(const std::string& field) const {
    require(std::isfinite(lower) && std::isfinite(upper), field + ".lower", lower,
            "a finite universe [lower, upper]");
    require(lower < upper, field + ".upper", upper, "upper > lower = " + detail::to_text(lower));
    require(!terms.empty(), field + ".terms", "no terms", "at least one linguistic term");
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const std::string f = field + ".terms[" + std::to_string(i) + "]";
      const fuzzy_term& t = terms[i];
      require(!t.name.empty(), f + ".name", "''", "a non-empty term name");
      require(t.name != "any", f + ".name", t.name, "a name other than 'any'",
              "'any' is the rule wildcard");
      for (std::size_t j = 0; j < i; ++j)
        require(terms[j].name != t.name, f + ".name", t.name, "a name unique within " + field);
      t.shape.validate(f + ".shape");
      require(t.shape.a >= lower && t.shape.c <= upper, f + ".shape",
              std::string("(").append(detail::to_text(t.shape.a)).append(", ").append(
                  detail::to_text(t.shape.b)).append(", ").append(detail::to_text(t.shape.c)).append(")"),
              "a triangle inside the universe [" + detail::to_text(lower) + ", " +
                  detail::to_text(upper) + "]");
    }
  }
};

/// Terms with peaks evenly spaced over [lower, upper], each reaching 0 at its neighbours' peaks
/// (a partition of unity: memberships sum to 1 everywhere), the first and last as shoulders.
/// @pre at least two names, lower < upper.
inline linguistic_variable evenly_spaced_terms(std::string name, double lower, double upper,
                                               const std::vector<std::string>& term_names) {
  linguistic_variable v{std::move(name), lower, upper, {}};
  const std::size_t n = term_names.size();
  require(n >= 2, "fuzzy.evenly_spaced_terms", n, "at least two term names");
  // Peak k; the ends exactly on the universe ends so that the shoulders stay inside it.
  auto peak = [&](std::size_t k) {
    if (k == 0) return lower;
    if (k + 1 >= n) return upper;
    return lower + (upper - lower) * static_cast<double>(k) / static_cast<double>(n - 1);
  };
  for (std::size_t i = 0; i < n; ++i)
    v.terms.push_back({term_names[i], triangle{peak(i == 0 ? 0 : i - 1), peak(i), peak(i + 1)}});
  return v;
}

}  // namespace storesep::stepping::fuzzy
