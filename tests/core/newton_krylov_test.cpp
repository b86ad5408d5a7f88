// Jacobian-free Newton–Krylov (core/newton_krylov.hpp) on the 2-D Bratu problem with a
// manufactured source, −Δu − λ eᵘ = f on the unit square (5-point stencil, N × N interior
// nodes, u = 0 on the edge), f chosen so that the discrete root is exactly u*(x, y) =
// sin πx sin πy: against that root and against an independent plain Newton with the exact sparse
// Jacobian and a direct solve, written here; quadratic convergence from the residual ratios;
// the statuses (no root, budget, non-finite). Reproduce: build/tests/storesep_core_tests
// "[newton_krylov]" -s
#include <catch2/catch.hpp>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "storesep/core/error.hpp"
#include "storesep/core/newton_krylov.hpp"

namespace STORESEP_UNITY_ID {

using storesep::newton_krylov;
using storesep::newton_krylov_settings;
using storesep::newton_krylov_status;

/// The discrete Bratu system scaled by h²: F_i = 4u_i − Σ_nb u − h²λ e^{u_i} − h² f_i.
struct bratu {
  int n = 16;
  double lambda = 5.0;
  Eigen::VectorXd source, root;  // h² f and u* at the nodes
  explicit bratu(int nodes) : n(nodes) {
    const double h = 1.0 / (n + 1);
    root.resize(n * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        root[index(i, j)] = std::sin(std::numbers::pi * (i + 1) * h) * std::sin(std::numbers::pi * (j + 1) * h);
    source = Eigen::VectorXd::Zero(n * n);
    source = laplacian_part(root) - h * h * lambda * root.array().exp().matrix();  // F(u*) = 0
  }
  int index(int i, int j) const { return i + n * j; }
  Eigen::VectorXd laplacian_part(const Eigen::VectorXd& u) const {
    Eigen::VectorXd a(u.size());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double s = 4.0 * u[index(i, j)];
        if (i > 0) s -= u[index(i - 1, j)];
        if (i + 1 < n) s -= u[index(i + 1, j)];
        if (j > 0) s -= u[index(i, j - 1)];
        if (j + 1 < n) s -= u[index(i, j + 1)];
        a[index(i, j)] = s;
      }
    return a;
  }
  Eigen::VectorXd residual(const Eigen::VectorXd& u) const {
    const double h = 1.0 / (n + 1);
    return laplacian_part(u) - h * h * lambda * u.array().exp().matrix() - source;
  }
  Eigen::SparseMatrix<double> jacobian(const Eigen::VectorXd& u) const {
    const double h = 1.0 / (n + 1);
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int r = index(i, j);
        t.emplace_back(r, r, 4.0 - h * h * lambda * std::exp(u[r]));
        if (i > 0) t.emplace_back(r, index(i - 1, j), -1.0);
        if (i + 1 < n) t.emplace_back(r, index(i + 1, j), -1.0);
        if (j > 0) t.emplace_back(r, index(i, j - 1), -1.0);
        if (j + 1 < n) t.emplace_back(r, index(i, j + 1), -1.0);
      }
    Eigen::SparseMatrix<double> m(n * n, n * n);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  }
  /// An inexact inner solve as the preconditioner: 4 unpreconditioned CG iterations on the
  /// Laplacian part (a nonlinear function of r: FGMRES's flexibility is needed).
  Eigen::VectorXd inner_solve(const Eigen::VectorXd& r) const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(r.size()), res = r, p = r;
    double rr = res.squaredNorm();
    for (int it = 0; it < 4 && rr > 0.0; ++it) {
      const Eigen::VectorXd ap = laplacian_part(p);
      const double alpha = rr / p.dot(ap);
      x += alpha * p;
      res -= alpha * ap;
      const double next = res.squaredNorm();
      p = res + (next / rr) * p;
      rr = next;
    }
    return x;
  }
};

/// Plain Newton with the exact Jacobian and a sparse Cholesky solve (J is SPD here: the
/// Laplacian's smallest eigenvalue 2π²h² exceeds h²λ e^{max u} below λ ≈ 7).
Eigen::VectorXd plain_newton(const bratu& p, std::vector<double>& norms) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(p.n * p.n);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd r = p.residual(u);
    norms.push_back(r.norm());
    if (r.norm() < 1e-14) break;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(p.jacobian(u));
    REQUIRE(solver.info() == Eigen::Success);
    u -= solver.solve(r);
  }
  return u;
}

TEST_CASE("newton_krylov: 2-D Bratu (manufactured root): JFNK against the exact root and a plain Newton",
          "[newton_krylov]") {
  // N = 16 (256 unknowns), λ = 5, from u = 0. The discrete root is u* by construction (the source
  // is F's value at u* without it), so both solvers must land on it to their stopping residual:
  // |u − u*| ≤ |J⁻¹| |R| with |J⁻¹| ≤ 1/(2π²h² − h²λe) ≈ 1/0.05 here, so |R| ≤ 1e-13 gives
  // 2e-12; asserted 1e-10 (the brief's figure). Quadratic convergence: once |R| < 1e-3 |R₀|,
  // each step's log-ratio log(|R_{k+1}|/|R₀|)/log(|R_k|/|R₀|) should approach 2 (Eisenstat–
  // Walker choice 2 with α = 2); a linearly convergent iteration (fixed η) keeps it near 1. The
  // last step is left out when it ends within 1e3 τ: its η is held at 0.5 τ/|R| (no oversolving).
  // Measured: |R| 0.36, 0.059, 3.2e-3, 1.7e-5, 5.8e-10, 3.9e-14 (5 steps, 95 FGMRES iterations
  // unpreconditioned; 32 with the 4-CG inner solve), log-ratio 2.03 on the step 1.7e-5 → 5.8e-10;
  // the plain Newton 5 steps. Asserted: ≥ 1.5.
  const bratu p(16);
  std::vector<double> plain_norms;
  const Eigen::VectorXd reference = plain_newton(p, plain_norms);
  const double plain_error = (reference - p.root).lpNorm<Eigen::Infinity>();
  WARN("plain Newton: " << plain_norms.size() - 1 << " steps, |u - u*| " << plain_error);
  REQUIRE(plain_error < 1e-10);
  for (const bool preconditioned : {false, true}) {
    newton_krylov_settings s;
    s.tolerance = 1e-13;
    s.restart = 30;
    s.max_linear_iterations = 300;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(p.n * p.n);
    const auto result = newton_krylov([&](const Eigen::VectorXd& x) { return p.residual(x); },
                                      [&](const Eigen::VectorXd& r) -> Eigen::VectorXd {
                                        return preconditioned ? p.inner_solve(r) : r;
                                      },
                                      u, s);
    std::ostringstream history;
    for (const auto& st : result.steps)
      history << " |R| " << st.residual_norm << " (eta " << st.forcing << ", " << st.linear_iterations << " FGMRES, lambda "
              << st.step_length << ");";
    history << " final " << result.residual_norm;
    WARN((preconditioned ? "preconditioned" : "unpreconditioned") << ": " << result.describe() << "\n" << history.str());
    REQUIRE(result.converged());
    CHECK((u - p.root).lpNorm<Eigen::Infinity>() < 1e-10);
    CHECK((u - reference).lpNorm<Eigen::Infinity>() < 1e-10);
    // The residual ratios.
    std::vector<double> norms;
    for (const auto& st : result.steps) norms.push_back(st.residual_norm);
    norms.push_back(result.residual_norm);
    const double r0 = norms.front();
    double last_order = 0.0;
    for (std::size_t k = 0; k + 1 < norms.size(); ++k)
      if (norms[k] < 1e-3 * r0 && norms[k + 1] > 1e3 * s.tolerance)
        last_order = std::log(norms[k + 1] / r0) / std::log(norms[k] / r0);
    WARN("last log-ratio " << last_order);
    CHECK(last_order >= 1.5);
    if (preconditioned) CHECK(result.linear_iterations < 100);
  }
}

TEST_CASE("newton_krylov: the statuses: no root, budget, non-finite, bad settings", "[newton_krylov]") {
  auto identity = [](const Eigen::VectorXd& r) -> Eigen::VectorXd { return r; };
  newton_krylov_settings s;
  s.tolerance = 1e-12;
  SECTION("x² + 1 = 0 has no real root: never converged, x finite, |R| not below its minimum √n") {
    // |R|₂ ≥ √n everywhere with equality at x = 0, a stationary point of |R| where J = 2 diag(x)
    // is singular: the Newton steps grow without bound there and the backtracking finds no
    // decrease. Measured: line-search failure after 13 steps at x ≈ 2e-7, |R| = √3.
    Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 1.0);
    s.max_iterations = 200;
    const auto r = newton_krylov([](const Eigen::VectorXd& v) -> Eigen::VectorXd { return (v.array().square() + 1.0).matrix(); },
                                 identity, x, s);
    WARN("x^2 + 1: " << r.describe() << ", x " << x.transpose());
    CHECK_FALSE(r.converged());
    CHECK(r.status == newton_krylov_status::line_search_failure);
    CHECK(x.allFinite());
    CHECK(r.residual_norm >= std::sqrt(3.0));
  }
  SECTION("the Newton budget") {
    const bratu p(8);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(64);
    s.max_iterations = 2;
    const auto r = newton_krylov([&](const Eigen::VectorXd& x) { return p.residual(x); }, identity, u, s);
    CHECK(r.status == newton_krylov_status::iteration_budget);
    CHECK(r.iterations == 2);
    CHECK(r.residual_norm < r.initial_residual_norm);
    CHECK(r.residual_norm == Approx(p.residual(u).norm()).epsilon(1e-14));  // x is the last iterate
  }
  SECTION("a non-finite start, and a non-finite trial step that the backtracking steps back from") {
    Eigen::VectorXd x = Eigen::VectorXd::Constant(2, -1.0);
    auto log_residual = [](const Eigen::VectorXd& v) -> Eigen::VectorXd { return v.array().log().matrix(); };
    auto r = newton_krylov(log_residual, identity, x, s);
    CHECK(r.status == newton_krylov_status::non_finite);
    CHECK(x == Eigen::VectorXd::Constant(2, -1.0));
    x = Eigen::VectorXd::Constant(2, 3.0);  // the full Newton step lands at 3 − 3 ln 3 < 0
    r = newton_krylov(log_residual, identity, x, s);
    WARN("log x = 0 from 3: " << r.describe() << ", first step's lambda " << r.steps.front().step_length);
    CHECK(r.converged());
    CHECK(r.steps.front().backtracks >= 1);
    CHECK(x.isApprox(Eigen::VectorXd::Constant(2, 1.0), 1e-10));
  }
  SECTION("bad settings are refused before any work, naming the key") {
    int calls = 0;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
    s.restart = 0;
    CHECK_THROWS_WITH(newton_krylov([&](const Eigen::VectorXd& v) -> Eigen::VectorXd { ++calls; return v; }, identity, x, s),
                      Catch::Contains("newton_krylov.restart"));
    s.restart = 30;
    s.initial_forcing = 1.0;
    CHECK_THROWS_AS(newton_krylov([&](const Eigen::VectorXd& v) -> Eigen::VectorXd { ++calls; return v; }, identity, x, s),
                    storesep::invalid_input);
    CHECK(calls == 0);
  }
}

}  // namespace STORESEP_UNITY_ID
