// The Butcher tableaux of integrators/butcher_tableau.hpp against the order conditions of
// explicit Runge–Kutta methods (Hairer, Nørsett & Wanner, Solving ODE I, Table II.2.2): a
// tableau of order p satisfies every condition up to p, and the first condition of order p + 1
// that it need not satisfy is checked too where the method is known to fail it, so a transposed
// or mistyped coefficient is caught. The sums are of a few exact binary fractions and
// quotients of small integers: |error| <= 1e-15 is round-off (a wrong coefficient moves a sum by
// O(0.01) or more).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "storesep/integrators/butcher_tableau.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

namespace {

using namespace storesep::integrators;

template <class T>
struct order_conditions {
  static constexpr int s = T::stages;
  static double sum_b(const std::array<double, s>& b) {
    double r = 0;
    for (double x : b) r += x;
    return r;
  }
  /// Σ b_i c_i^(k)
  static double b_ck(const std::array<double, s>& b, int k) {
    double r = 0;
    for (int i = 0; i < s; ++i) r += b[i] * std::pow(T::c[i], k);
    return r;
  }
  /// Σ b_i a_ij c_j^(k)
  static double b_a_ck(const std::array<double, s>& b, int k) {
    double r = 0;
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < s; ++j) r += b[i] * T::a[i][j] * std::pow(T::c[j], k);
    return r;
  }
  /// Σ b_i c_i a_ij c_j
  static double b_c_a_c(const std::array<double, s>& b) {
    double r = 0;
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < s; ++j) r += b[i] * T::c[i] * T::a[i][j] * T::c[j];
    return r;
  }
  /// Σ b_i a_ij a_jk c_k
  static double b_a_a_c(const std::array<double, s>& b) {
    double r = 0;
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < s; ++j)
        for (int k = 0; k < s; ++k) r += b[i] * T::a[i][j] * T::a[j][k] * T::c[k];
    return r;
  }
  /// max_i |c_i − Σ_j a_ij| (the row-sum condition every explicit tableau here is built on)
  static double row_sum_error() {
    double worst = 0;
    for (int i = 0; i < s; ++i) {
      double r = 0;
      for (int j = 0; j < s; ++j) r += T::a[i][j];
      worst = std::max(worst, std::abs(r - T::c[i]));
    }
    return worst;
  }
  /// Strictly lower triangular: explicit.
  static bool explicit_method() {
    for (int i = 0; i < s; ++i)
      for (int j = i; j < s; ++j)
        if (T::a[i][j] != 0.0) return false;
    return true;
  }
  /// Every condition of order 1..4 (8 trees) for weights b; returns the largest residual up to
  /// order `p`.
  static double residual_up_to(const std::array<double, s>& b, int p) {
    double r = std::abs(sum_b(b) - 1.0);
    if (p >= 2) r = std::max(r, std::abs(b_ck(b, 1) - 1.0 / 2));
    if (p >= 3) {
      r = std::max(r, std::abs(b_ck(b, 2) - 1.0 / 3));
      r = std::max(r, std::abs(b_a_ck(b, 1) - 1.0 / 6));
    }
    if (p >= 4) {
      r = std::max(r, std::abs(b_ck(b, 3) - 1.0 / 4));
      r = std::max(r, std::abs(b_c_a_c(b) - 1.0 / 8));
      r = std::max(r, std::abs(b_a_ck(b, 2) - 1.0 / 12));
      r = std::max(r, std::abs(b_a_a_c(b) - 1.0 / 24));
    }
    return r;
  }
};

constexpr double round_off = 1e-15;

}  // namespace

TEST_CASE("Classic RK4 satisfies the eight order conditions up to order 4 and fails Σ b c⁴ = 1/5",
          "[integrators][tableau]") {
  using oc = order_conditions<classic_rk4_tableau>;
  CHECK(oc::explicit_method());
  CHECK(oc::row_sum_error() <= round_off);
  CHECK(oc::residual_up_to(classic_rk4_tableau::b, 4) <= round_off);
  // Σ b c⁴ = (0 + 1/3·1/16 + 1/3·1/16 + 1/6) = 5/24, not 1/5: order exactly 4.
  CHECK(std::abs(oc::b_ck(classic_rk4_tableau::b, 4) - 5.0 / 24) <= round_off);
}

TEST_CASE("The 3/4 RK2 of report 004 eq. 5 has order 2 and not 3", "[integrators][tableau]") {
  using oc = order_conditions<three_quarter_rk2_tableau>;
  CHECK(oc::explicit_method());
  CHECK(oc::row_sum_error() <= round_off);
  CHECK(oc::residual_up_to(three_quarter_rk2_tableau::b, 2) <= round_off);
  // Σ b c² = 2/3 · 9/16 = 3/8 ≠ 1/3 (Ralston's choice minimises the error, it does not reach 3).
  CHECK(std::abs(oc::b_ck(three_quarter_rk2_tableau::b, 2) - 3.0 / 8) <= round_off);
}

TEST_CASE("Dormand–Prince 5(4): order conditions to 4 for both weight sets, e = b − b̂ sums to 0",
          "[integrators][tableau]") {
  using T = dormand_prince54_tableau;
  using oc = order_conditions<T>;
  CHECK(oc::explicit_method());
  CHECK(oc::row_sum_error() <= 2 * round_off);
  CHECK(oc::residual_up_to(T::b, 4) <= 2 * round_off);  // the 5th-order weights
  std::array<double, T::stages> b_hat{};
  for (int i = 0; i < T::stages; ++i) b_hat[i] = T::b[i] - T::e[i];
  CHECK(oc::residual_up_to(b_hat, 4) <= 2 * round_off);  // the embedded 4th-order weights
  double sum_e = 0;
  for (double x : T::e) sum_e += x;
  CHECK(std::abs(sum_e) <= round_off);
  // Order 5 of b: Σ b c⁴ = 1/5 (the bushy tree of order 5), which b̂ (order 4) misses.
  CHECK(std::abs(oc::b_ck(T::b, 4) - 1.0 / 5) <= 2 * round_off);
  CHECK(std::abs(oc::b_ck(b_hat, 4) - 1.0 / 5) > 1e-4);
  // FSAL layout: the last row of A is b.
  for (int j = 0; j < T::stages; ++j) CHECK(T::a[T::stages - 1][j] == T::b[j]);
}

}  // namespace STORESEP_UNITY_ID
