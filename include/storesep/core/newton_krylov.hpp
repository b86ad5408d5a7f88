#pragma once
/// @file
/// Jacobian-free Newton–Krylov (JFNK) for a nonlinear system R(x) = 0 (issue 11 stage 2
/// "Solver": the full potential's Newton mode, field_solver.hpp; generic, so it lives in core).
///
/// Each Newton step solves J(x) s = −R(x) inexactly with right-preconditioned flexible GMRES(m)
/// (FGMRES, Saad, SIAM J. Sci. Comput. 14, 1993, Algorithm 2.2): the preconditioner P(r) ≈ J⁻¹ r
/// may change from one Krylov iteration to the next (an inner iterative solve at a loose
/// tolerance), since FGMRES keeps the preconditioned vectors z_j and builds s = Σ y_j z_j.
/// No Jacobian is formed: J v ≈ (R(x + ε v) − R(x))/ε (Knoll & Keyes, JCP 193, 2004, eq. (12)),
/// ε = (b/(n |v|₂)) Σ_i |x_i| + b/|v|₂, b = `difference_scale` (1e-6 for doubles, their eq. (13)
/// with the second term scaled by |v| as in their eq. (14), so that |ε v| ≥ b).
/// The linear tolerance η_k of step k (|R + J s| ≤ η_k |R|) is Eisenstat–Walker's choice 2
/// (SIAM J. Sci. Comput. 17, 1996): η_k = γ (|R_k|/|R_{k−1}|)^α with γ 0.9, α 2, safeguarded by
/// γ η_{k−1}^α when that exceeds 0.1, capped at `max_forcing`, and held above 0.5 τ/|R_k| (Kelley
/// 1995, eq. 6.20: no oversolving of the last step) where τ = `tolerance` > 0.
/// Globalisation: backtracking on the merit |R|₂ with the inexact-Newton Armijo condition
/// |R(x + λ s)| ≤ (1 − t λ (1 − η)) |R(x)|, t = `armijo` (Eisenstat & Walker, SIAM J. Optim. 4,
/// 1994, Algorithm INB), λ reduced by the minimiser of the parabola through |R|² at 0, λ and the
/// slope −2|R|², kept in [0.1 λ, 0.5 λ]; a non-finite trial halves λ.
/// The end is always one of the statuses, never a silent result: `converged` (|R|₂ ≤ tolerance,
/// or the caller's predicate), `line_search_failure` (no acceptable λ in `max_backtracks`
/// reductions: a stationary point of |R| that is no root, or a Krylov step that is no descent
/// direction), `iteration_budget` (`max_iterations` Newton steps), `non_finite` (R not finite at
/// the start or in a Jacobian–vector product). x holds the last accepted iterate on every end,
/// and the last call of the residual was at that x.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "storesep/core/error.hpp"

namespace storesep {

struct newton_krylov_settings {
  int max_iterations = 30;           ///< Newton steps
  double tolerance = 0.0;            ///< stop at |R|₂ ≤ tolerance (0: the predicate alone)
  int restart = 30;                  ///< m of FGMRES(m)
  int max_linear_iterations = 100;   ///< Krylov iterations per Newton step, restarts included
  double initial_forcing = 0.1;      ///< η₀
  double max_forcing = 0.9;          ///< η_max
  double forcing_gamma = 0.9;        ///< Eisenstat–Walker choice 2: γ
  double forcing_alpha = 2.0;        ///< and α (2: quadratic convergence in the end)
  double difference_scale = 1e-6;    ///< b of the finite-difference ε
  double armijo = 1e-4;              ///< t of the sufficient decrease
  int max_backtracks = 20;

  void validate(const std::string& path) const {
    require(max_iterations >= 1, path + ".max_iterations", max_iterations, ">= 1");
    require(tolerance >= 0.0 && std::isfinite(tolerance), path + ".tolerance", tolerance, ">= 0 and finite");
    require(restart >= 1, path + ".restart", restart, ">= 1");
    require(max_linear_iterations >= 1, path + ".max_linear_iterations", max_linear_iterations, ">= 1");
    require(initial_forcing > 0.0 && initial_forcing < 1.0, path + ".initial_forcing", initial_forcing, "in (0, 1)");
    require(max_forcing >= initial_forcing && max_forcing < 1.0, path + ".max_forcing", max_forcing,
            "in [initial_forcing, 1)");
    require(forcing_gamma > 0.0 && forcing_gamma <= 1.0, path + ".forcing_gamma", forcing_gamma, "in (0, 1]");
    require(forcing_alpha > 1.0 && forcing_alpha <= 2.0, path + ".forcing_alpha", forcing_alpha, "in (1, 2]");
    require(difference_scale > 0.0 && difference_scale < 1e-2, path + ".difference_scale", difference_scale,
            "in (0, 1e-2) (about the square root of the residual's rounding)");
    require(armijo > 0.0 && armijo < 0.5, path + ".armijo", armijo, "in (0, 0.5)");
    require(max_backtracks >= 0, path + ".max_backtracks", max_backtracks, ">= 0");
  }
};

enum class newton_krylov_status { converged, line_search_failure, iteration_budget, non_finite };

inline const char* to_string(newton_krylov_status s) {
  switch (s) {
    case newton_krylov_status::converged: return "converged";
    case newton_krylov_status::line_search_failure: return "line-search failure";
    case newton_krylov_status::iteration_budget: return "Newton iteration budget spent";
    case newton_krylov_status::non_finite: return "non-finite residual";
  }
  return "?";
}

/// One accepted (or, last, failed) Newton step.
struct newton_krylov_step {
  double residual_norm = 0.0;   ///< |R|₂ before the step
  double forcing = 0.0;         ///< η asked of FGMRES
  double linear_residual = 0.0; ///< |R + J s|/|R| reached (FGMRES's estimate)
  int linear_iterations = 0;
  double step_length = 0.0;     ///< λ accepted (0: none)
  int backtracks = 0;
};

struct newton_krylov_result {
  newton_krylov_status status = newton_krylov_status::iteration_budget;
  int iterations = 0;             ///< accepted Newton steps
  int linear_iterations = 0;      ///< FGMRES iterations, all steps
  int residual_evaluations = 0;   ///< calls of R (Jacobian–vector products and trials included)
  int preconditioner_applications = 0;
  double initial_residual_norm = 0.0, residual_norm = 0.0;
  std::vector<newton_krylov_step> steps;
  bool converged() const { return status == newton_krylov_status::converged; }
  std::string describe() const {
    std::ostringstream os;
    os << to_string(status) << " after " << iterations << " Newton steps (" << linear_iterations << " FGMRES iterations, "
       << residual_evaluations << " residual evaluations), |R| " << initial_residual_norm << " -> " << residual_norm;
    return os.str();
  }
};

/// Optional hooks of a solve.
struct newton_krylov_hooks {
  /// Called at each accepted iterate x (with its residual r) before its linear solve, e.g. to
  /// rebuild the preconditioner; the last residual call was at this x.
  std::function<void(const Eigen::VectorXd& x, const Eigen::VectorXd& r)> update;
  /// Convergence predicate on (x, R(x)), or-ed with |R|₂ ≤ tolerance.
  std::function<bool(const Eigen::VectorXd& x, const Eigen::VectorXd& r)> converged;
};

/// Solves R(x) = 0 from x (overwritten by the last accepted iterate). `residual(x)` returns R(x);
/// `precondition(r)` returns z ≈ J⁻¹ r (the identity: return r).
template <class Residual, class Preconditioner>
newton_krylov_result newton_krylov(Residual&& residual, Preconditioner&& precondition, Eigen::VectorXd& x,
                                   const newton_krylov_settings& s, const newton_krylov_hooks& hooks = {}) {
  s.validate("newton_krylov");
  using vector = Eigen::VectorXd;
  newton_krylov_result out;
  auto evaluate = [&](const vector& at) {
    ++out.residual_evaluations;
    vector r = residual(at);
    require(r.size() == at.size(), "newton_krylov.residual", r.size(),
            "a residual of the state's size (" + std::to_string(at.size()) + ")");
    return r;
  };
  auto finite = [](const vector& v) { return v.allFinite(); };
  auto done = [&](const vector& at, const vector& r, double norm) {
    return (s.tolerance > 0.0 && norm <= s.tolerance) || (hooks.converged && hooks.converged(at, r));
  };
  const auto n = x.size();
  vector r = evaluate(x);
  double norm = r.norm();
  out.initial_residual_norm = out.residual_norm = norm;
  if (!finite(r)) { out.status = newton_krylov_status::non_finite; return out; }
  double eta = s.initial_forcing, previous_norm = norm;
  const int m = s.restart;
  std::vector<vector> v(static_cast<std::size_t>(m + 1)), z(static_cast<std::size_t>(m));
  Eigen::MatrixXd h(m + 1, m);
  vector g(m + 1), cs(m), sn(m);
  for (int k = 0;; ++k) {
    if (done(x, r, norm)) { out.status = newton_krylov_status::converged; return out; }
    if (k >= s.max_iterations) { out.status = newton_krylov_status::iteration_budget; return out; }
    if (hooks.update) hooks.update(x, r);
    if (k > 0) {  // Eisenstat–Walker choice 2, safeguarded
      const double ratio = norm / previous_norm;
      double next = s.forcing_gamma * std::pow(ratio, s.forcing_alpha);
      const double floor = s.forcing_gamma * std::pow(eta, s.forcing_alpha);
      if (floor > 0.1) next = std::max(next, floor);
      if (s.tolerance > 0.0) next = std::max(next, 0.5 * s.tolerance / norm);
      eta = std::min(next, s.max_forcing);
    }
    newton_krylov_step step;
    step.residual_norm = norm;
    step.forcing = eta;
    // J v by the forward difference about x (Knoll & Keyes eq. 12–14).
    const double mean_abs = x.cwiseAbs().sum() / static_cast<double>(std::max<Eigen::Index>(n, 1));
    bool product_failed = false;
    auto jacobian_times = [&](const vector& w) -> vector {
      const double wn = w.norm();
      if (wn == 0.0) return vector::Zero(n);
      const double eps = s.difference_scale * (mean_abs + 1.0) / wn;
      vector rp = evaluate(x + eps * w);
      if (!finite(rp)) product_failed = true;
      return (rp - r) / eps;
    };
    // FGMRES(m) on J s = −r from s = 0.
    vector sol = vector::Zero(n), b = -r;
    const double target = eta * norm;
    double estimate = norm;
    int its = 0;
    while (its < s.max_linear_iterations && estimate > target && !product_failed) {
      vector r0 = its == 0 ? b : vector(b - jacobian_times(sol));
      const double beta = r0.norm();
      if (product_failed || beta <= target) { estimate = beta; break; }
      v[0] = r0 / beta;
      g.setZero();
      g[0] = beta;
      int j = 0;
      for (; j < m && its < s.max_linear_iterations; ++j) {
        ++its;
        z[static_cast<std::size_t>(j)] = precondition(v[static_cast<std::size_t>(j)]);
        ++out.preconditioner_applications;
        vector w = jacobian_times(z[static_cast<std::size_t>(j)]);
        if (product_failed) break;
        for (int i = 0; i <= j; ++i) {  // modified Gram–Schmidt
          h(i, j) = w.dot(v[static_cast<std::size_t>(i)]);
          w -= h(i, j) * v[static_cast<std::size_t>(i)];
        }
        h(j + 1, j) = w.norm();
        for (int i = 0; i < j; ++i) {  // the earlier Givens rotations
          const double t = cs[i] * h(i, j) + sn[i] * h(i + 1, j);
          h(i + 1, j) = -sn[i] * h(i, j) + cs[i] * h(i + 1, j);
          h(i, j) = t;
        }
        const double d = std::hypot(h(j, j), h(j + 1, j));
        const double hj1 = h(j + 1, j);
        cs[j] = d > 0.0 ? h(j, j) / d : 1.0;
        sn[j] = d > 0.0 ? hj1 / d : 0.0;
        h(j, j) = d;
        h(j + 1, j) = 0.0;
        g[j + 1] = -sn[j] * g[j];
        g[j] = cs[j] * g[j];
        estimate = std::abs(g[j + 1]);
        const bool breakdown = hj1 <= 1e-14 * d;  // the Krylov space holds the solution
        if (!breakdown) v[static_cast<std::size_t>(j + 1)] = w / hj1;
        if (estimate <= target || breakdown) { ++j; break; }
      }
      if (product_failed) break;
      if (j > 0) {  // s += Z y, y from the triangular H
        vector y = g.head(j);
        for (int i = j - 1; i >= 0; --i) {
          for (int l = i + 1; l < j; ++l) y[i] -= h(i, l) * y[l];
          y[i] /= h(i, i);
        }
        for (int i = 0; i < j; ++i) sol += y[i] * z[static_cast<std::size_t>(i)];
      }
      if (j == 0) break;
      if (estimate <= target) break;
      if (its >= s.max_linear_iterations) break;
    }
    step.linear_iterations = its;
    step.linear_residual = estimate / norm;
    out.linear_iterations += its;
    if (product_failed || !sol.allFinite()) {
      evaluate(x);  // leave the caller's state at x
      out.steps.push_back(step);
      out.status = newton_krylov_status::non_finite;
      return out;
    }
    // Backtracking on |R|₂ (inexact Armijo).
    const double reached = std::min(1.0, step.linear_residual);
    double lambda = 1.0;
    bool accepted = false;
    vector trial, rt;
    for (int bt = 0; bt <= s.max_backtracks; ++bt) {
      trial = x + lambda * sol;
      rt = evaluate(trial);
      const double nt = rt.norm();
      if (finite(rt) && nt <= (1.0 - s.armijo * lambda * (1.0 - reached)) * norm) {
        accepted = true;
        step.backtracks = bt;
        step.step_length = lambda;
        previous_norm = norm;
        x = trial;
        r = rt;
        norm = nt;
        break;
      }
      if (!finite(rt)) {
        lambda *= 0.5;
      } else {  // the parabola through |R|²(0), its slope −2|R|², and |R|²(λ)
        const double f0 = norm * norm, ft = nt * nt;
        const double q = f0 * lambda * lambda / (ft - f0 + 2.0 * f0 * lambda);
        lambda = std::clamp(q, 0.1 * lambda, 0.5 * lambda);
      }
    }
    out.steps.push_back(step);
    out.residual_norm = norm;
    if (!accepted) {
      evaluate(x);
      out.status = newton_krylov_status::line_search_failure;
      return out;
    }
    ++out.iterations;
  }
}

}  // namespace storesep
