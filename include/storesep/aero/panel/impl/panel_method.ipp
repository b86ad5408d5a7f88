#pragma once
/// @file
/// Definitions of `panel_method.hpp` (the compiled-once form: src/aero_panel_method.cpp).

#include <Eigen/Dense>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/panel/detail/assembly.hpp"
#include "storesep/aero/panel/detail/solution.hpp"
#include "storesep/aero/panel/mesh_checks.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/parallel_for.hpp"

namespace storesep::aero::panel {

STORESEP_DECL void panel_method_options::validate(const std::string& path) const {
  require(std::isfinite(far_field_factor) && far_field_factor >= 1.0, path + ".far_field_factor", far_field_factor,
          "a finite multipole switch distance >= 1 panel diameter");
  require(std::isfinite(wake_length) && wake_length >= 0.0, path + ".wake_length", wake_length,
          "a finite wake length >= 0 m (0: 20 x the mesh's extent)");
  require(pressure_kutta_iterations >= 1 && pressure_kutta_iterations <= 100, path + ".pressure_kutta_iterations",
          pressure_kutta_iterations, "1 to 100 Newton iterations");
  require(threads >= 0, path + ".threads", threads, "a thread count >= 0 (0: all cores)");
  require(cluster_factor == 0.0 || (std::isfinite(cluster_factor) && cluster_factor >= 2.0), path + ".cluster_factor",
          cluster_factor, "0 (the direct sum) or a finite cluster opening distance >= 2 cluster radii");
  require(max_panels >= 1 && max_panels <= 40000, path + ".max_panels", max_panels,
          "a panel budget from 1 to 40,000 (the dense matrices take 16 N^2 bytes: 25 GB at 40,000)");
}

STORESEP_DECL void require_panel_budget(std::size_t panels, const panel_method_options& options,
                                        const std::string& path) {
  const double gigabytes = 16.0 * double(panels) * double(panels) / 1e9;
  require(panels <= static_cast<std::size_t>(options.max_panels), path, panels,
          "at most max_panels = " + std::to_string(options.max_panels) + " panels (this paneling's dense matrices would take " +
              std::to_string(static_cast<long long>(std::ceil(gigabytes))) + " GB)",
          "coarsen the paneling, or raise max_panels");
}

namespace detail {

struct panel_system {
  surface_mesh mesh;
  double mach = 0.0;
  aircraft::gothert_frame frame;
  panel_method_options options;
  influence_set set;
  std::vector<gradient_stencil> gradient;
  std::vector<double> source_scale;  ///< 1/(n'·w): σ' = (−V_rel·n − w·∇'μ)/(n'·w)
  bool coupled_sources = false;      ///< M > 0: σ' depends on μ through the gradient
  Eigen::MatrixXd lhs;               ///< factorised in place
  Eigen::MatrixXd source_influence;  ///< S (rows × panels)
  Eigen::MatrixXd wake_response;     ///< pressure Kutta: ∂μ/∂δ_w (panels × wakes)
  std::vector<std::array<int, 4>> trailing_edge_wake;  ///< per panel edge: the wake shed there, −1, or detail::junction_edge
  std::optional<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>> lu;
  std::shared_ptr<const cluster_tree> tree;  ///< field points' clusters (null: cluster_factor 0)

  // The solution formulas are detail/solution.hpp's (shared with the moving-store solver).
  /// σ' without the coupling term (thin: 0).
  /// `added`: the external velocity per centroid (solve's second argument) or null.
  Eigen::VectorXd base_sources(const onset_flow& onset, const Eigen::Matrix3Xd* added = nullptr) const {
    return detail::base_sources(set, source_scale, onset, added);
  }
  /// Right-hand side −S s0 − r0 (r0 = (V_rel + added)·n on Neumann rows).
  Eigen::VectorXd rhs(const onset_flow& onset, const Eigen::VectorXd& s0, const Eigen::Matrix3Xd* added = nullptr) const {
    return -(source_influence * s0) - detail::neumann_onset(set, onset, added);
  }
  /// σ' = s0 − (w·∇'μ)/(n'·w) on closed panels when compressible.
  Eigen::VectorXd sources(const Eigen::VectorXd& s0, const Eigen::VectorXd& mu) const {
    return detail::coupled_sources(set, gradient, source_scale, coupled_sources, s0, mu);
  }
  Eigen::VectorXd wake_doublets(const Eigen::VectorXd& mu) const { return detail::wake_doublets(set, mu); }
  /// Stretched-frame perturbation velocity at a stretched point.
  Eigen::Vector3d stretched_velocity(const panel_solution& s, const Eigen::Vector3d& x) const {
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    const double f = options.far_field_factor;
    for (std::size_t j = 0; j < set.size(); ++j) {
      const velocity_influence v = velocity_at(set.stretched[j], x, f);
      const Eigen::Index k = static_cast<Eigen::Index>(j);
      q += s.doublet[k] * v.doublet;
      if (!set.thin[j]) q += s.source[k] * v.source;
    }
    for (std::size_t w = 0; w < set.wakes.size(); ++w)
      q += s.wake_doublet[static_cast<Eigen::Index>(w)] * velocity_at(set.wakes[w].geometry, x, f).doublet;
    return q;
  }

  /// Stretched-frame perturbation potential at a stretched point (report 000 eq. 4 without the
  /// field term: Σ σ K_σ + Σ μ K_μ over the panels and the wake strips).
  double stretched_potential(const panel_solution& s, const Eigen::Vector3d& x) const {
    double phi = 0.0;
    const double f = options.far_field_factor;
    for (std::size_t j = 0; j < set.size(); ++j) {
      const potential_influence p = potential_at(set.stretched[j], x, f);
      const Eigen::Index k = static_cast<Eigen::Index>(j);
      phi += s.doublet[k] * p.doublet;
      if (!set.thin[j]) phi += s.source[k] * p.source;
    }
    for (std::size_t w = 0; w < set.wakes.size(); ++w)
      phi += s.wake_doublet[static_cast<Eigen::Index>(w)] * potential_at(set.wakes[w].geometry, x, f).doublet;
    return phi;
  }

  /// Closed panel j: q = V_rel + u(∇'μ + σ' n'), Cp from the quasi-steady Bernoulli bracket.
  panel_pressure pressure_at(const panel_solution& s, const onset_flow& onset, double v2, std::size_t j,
                             const Eigen::Matrix3Xd* added = nullptr) const {
    if (!added)
      return detail::closed_panel_pressure(set, gradient[j], frame, mach, j, s.doublet,
                                           s.source[static_cast<Eigen::Index>(j)], onset, v2);
    const Eigen::Vector3d a = added->col(static_cast<Eigen::Index>(j));
    return detail::closed_panel_pressure(set, gradient[j], frame, mach, j, s.doublet,
                                         s.source[static_cast<Eigen::Index>(j)], onset, v2, &a);
  }
  /// Thin sheets: the mean velocity at the centroids and the Kutta–Joukowski ring-edge loads.
  void thin_sheet_loads(panel_solution& s, const onset_flow& onset, double v2,
                        const Eigen::Matrix3Xd* added = nullptr) const {
    detail::thin_sheet_loads(mesh, set, trailing_edge_wake, frame, onset, v2, options.threads, 0, 0,
                             [&](const Eigen::Vector3d& x) { return stretched_velocity(s, x); }, s, added);
  }
  /// ΔCp across each trailing-edge segment of a closed component: Cp_upper − Cp_lower (thin: 0).
  Eigen::VectorXd trailing_edge_jumps(const panel_solution& s, const onset_flow& onset, double v2,
                                      const Eigen::Matrix3Xd* added = nullptr) const {
    Eigen::VectorXd r(static_cast<Eigen::Index>(set.wakes.size()));
    for (std::size_t k = 0; k < set.wakes.size(); ++k) {
      const wake_strip& w = set.wakes[k];
      r[static_cast<Eigen::Index>(k)] =
          w.lower < 0 ? 0.0  // a thin sheet's trailing edge carries no load by construction
                      : pressure_at(s, onset, v2, static_cast<std::size_t>(w.upper), added).cp -
                            pressure_at(s, onset, v2, static_cast<std::size_t>(w.lower), added).cp;
    }
    return r;
  }
};

namespace {
void check_mesh(const surface_mesh& m) {
  const int nv = static_cast<int>(m.vertices.size()), np = static_cast<int>(m.panel_count());
  require(np > 0, "mesh.panels", np, "at least one panel");
  require(m.neighbours.size() == m.panels.size(), "mesh.neighbours", m.neighbours.size(),
          "one entry per panel (" + std::to_string(np) + ")");
  for (int i = 0; i < np; ++i) {
    const auto& p = m.panels[static_cast<std::size_t>(i)];
    for (int k = 0; k < 4; ++k) {
      const int v = p[static_cast<std::size_t>(k)];
      require((v >= 0 && v < nv) || (k == 3 && v == -1), "mesh.panels[" + std::to_string(i) + "]", v,
              "vertex indices in [0, " + std::to_string(nv) + ") (the fourth may be -1: a triangle)");
      const int nb = m.neighbours[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
      require(nb >= -1 && nb < np, "mesh.neighbours[" + std::to_string(i) + "]", nb,
              "-1 or a panel index below " + std::to_string(np));
    }
  }
  for (const auto& v : m.vertices) require(v.allFinite(), "mesh.vertices", v.transpose(), "finite coordinates [m]");
  int covered = 0;
  for (std::size_t c = 0; c < m.components.size(); ++c) {
    const component& k = m.components[c];
    const std::string path = "mesh.components[" + std::to_string(c) + "]";
    require(k.first_panel == covered && k.panel_count > 0, path + ".first_panel", k.first_panel,
            "components covering the panels in order, each with panels (next expected " + std::to_string(covered) + ")");
    covered += k.panel_count;
    for (std::size_t t = 0; t < k.trailing_edge.size(); ++t) {
      const trailing_edge_segment& s = k.trailing_edge[t];
      const std::string tp = path + ".trailing_edge[" + std::to_string(t) + "]";
      auto inside = [&](int p) { return p >= k.first_panel && p < k.first_panel + k.panel_count; };
      require(inside(s.upper), tp + ".upper", s.upper, "a panel of the component");
      require(k.type == surface_type::thin ? s.lower == -1 : inside(s.lower), tp + ".lower", s.lower,
              k.type == surface_type::thin ? "-1 on a thin sheet" : "a panel of the component");
      require(s.vertex_a >= 0 && s.vertex_a < nv && s.vertex_b >= 0 && s.vertex_b < nv && s.vertex_a != s.vertex_b,
              tp + ".vertex_a", s.vertex_a, "two distinct vertex indices");
    }
  }
  require(covered == np, "mesh.components", covered, "components covering all " + std::to_string(np) + " panels");
}
}  // namespace

}  // namespace detail

STORESEP_DECL panel_method::panel_method(surface_mesh mesh_A, double mach, panel_method_options options) {
  require(std::isfinite(mach) && mach >= 0.0 && mach < 1.0, "mach", mach,
          "a subsonic Mach number 0 <= M < 1 (Prandtl-Glauert / Goethert rule)");
  options.validate("panel_method");
  require_panel_budget(mesh_A.panel_count(), options, "mesh.panels");
  detail::check_mesh(mesh_A);
  validate_mesh(mesh_A, "mesh");  // closure, edges, orientation, neighbours, trailing edges (mesh_checks.hpp)
  auto sys = std::make_shared<detail::panel_system>();
  sys->mesh = std::move(mesh_A);
  sys->mach = mach;
  sys->options = options;
  sys->set = detail::make_influence_set(sys->mesh, mach, options.wake_length);
  sys->frame = aircraft::gothert_frame{sys->set.beta};
  for (std::size_t i = 0; i < sys->set.size(); ++i)
    require(sys->set.physical[i].area > 0.0, "mesh.panels[" + std::to_string(i) + "]", sys->set.physical[i].area,
            "a panel of positive area [m^2]");
  sys->gradient = detail::surface_gradient_stencils(sys->mesh, sys->set.stretched);
  sys->trailing_edge_wake = detail::trailing_edge_wakes(sys->mesh);
  const Eigen::Index n = static_cast<Eigen::Index>(sys->set.size());
  sys->source_scale = detail::source_scales(sys->set);
  sys->coupled_sources = mach > 0.0;
  sys->lhs.resize(n, n);
  sys->source_influence.resize(n, n);
  detail::fill_influence(sys->set, 0, sys->set, 0, true, options.far_field_factor, options.threads, sys->lhs,
                         sys->source_influence);
  if (sys->coupled_sources) {
    // lhs += S·G with σ'_j = s0_j + Σ_k G_jk μ_k, G_jk = −(w_j·weight_jk)/(n'_j·w_j); per row (deterministic)
    const detail::panel_system& s = *sys;
    Eigen::MatrixXd& lhs = sys->lhs;
    parallel_for(n, options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t i = begin; i < end; ++i)
        for (std::size_t j = 0; j < s.set.size(); ++j) {
          if (s.set.thin[j]) continue;
          const double sij = s.source_influence(i, static_cast<Eigen::Index>(j)) * s.source_scale[j];
          const detail::gradient_stencil& g = s.gradient[j];
          lhs(i, static_cast<Eigen::Index>(j)) -= sij * s.set.weight[j].dot(g.self_weight);
          for (std::size_t k = 0; k < g.index.size(); ++k) lhs(i, g.index[k]) -= sij * s.set.weight[j].dot(g.weight[k]);
        }
    });
  }
  if (options.pressure_kutta && !sys->set.wakes.empty()) {
    sys->wake_response.resize(n, static_cast<Eigen::Index>(sys->set.wakes.size()));
    detail::fill_wake_influence(sys->set, sys->set, options.far_field_factor, options.threads, sys->wake_response);
  }
  sys->lu.emplace(sys->lhs);
  if (options.cluster_factor > 0.0) {
    std::vector<char> has_source(sys->set.size());
    std::vector<panel_geometry> wakes;
    for (std::size_t j = 0; j < sys->set.size(); ++j) has_source[j] = sys->set.thin[j] ? 0 : 1;
    for (const detail::wake_strip& w : sys->set.wakes) wakes.push_back(w.geometry);
    sys->tree = std::make_shared<const cluster_tree>(sys->set.stretched, has_source, wakes, options.cluster_factor,
                                                     options.far_field_factor);
  }
  if (sys->wake_response.size() > 0) sys->wake_response = -sys->lu->solve(sys->wake_response);  // ∂μ/∂δ
  sys_ = std::move(sys);
}

STORESEP_DECL Eigen::VectorXd panel_method::potential_rate(const onset_flow& onset_rate) const {
  require(onset_rate.freestream_A.allFinite() && onset_rate.store_velocity_A.allFinite() &&
              onset_rate.store_rate_A.allFinite() && onset_rate.store_cg_A.allFinite(),
          "onset_rate.freestream_A", onset_rate.freestream_A.transpose(), "finite onset rates");
  const Eigen::VectorXd s0 = sys_->base_sources(onset_rate);
  return sys_->lu->solve(sys_->rhs(onset_rate, s0));
}

namespace detail {
namespace {
/// panel_method::solve with the external velocity `added` (null: the onset alone).
panel_solution solve_with(const panel_system& s, const onset_flow& onset, const Eigen::Matrix3Xd* added) {
  const double v2 = onset.freestream_A.squaredNorm();
  require(std::isfinite(v2) && v2 > 0.0, "onset.freestream_A", onset.freestream_A.transpose(),
          "a finite, non-zero freestream [m/s] (the pressure coefficient's reference)",
          "panel_method::potential_rate solves without one");
  require(onset.store_velocity_A.allFinite() && onset.store_rate_A.allFinite() && onset.store_cg_A.allFinite(),
          "onset.store_velocity_A", onset.store_velocity_A.transpose(), "finite store velocity, rate and CG");
  const Eigen::VectorXd s0 = s.base_sources(onset, added);
  panel_solution out;
  out.doublet = s.lu->solve(s.rhs(onset, s0, added));
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s.set.wakes.size()));
  const Eigen::VectorXd mu0 = out.doublet;
  auto evaluate = [&](const Eigen::VectorXd& d) {
    panel_solution t;
    t.doublet = s.wake_response.size() > 0 ? Eigen::VectorXd(mu0 + s.wake_response * d) : mu0;
    t.source = s.sources(s0, t.doublet);
    t.wake_doublet = s.wake_doublets(t.doublet) + d;
    return t;
  };
  panel_solution base = evaluate(delta);
  if (s.wake_response.size() > 0) {
    // Newton on the wake corrections δ: R(δ) = ΔCp_TE, Jacobian by forward differences
    Eigen::VectorXd r = s.trailing_edge_jumps(base, onset, v2, added);
    const Eigen::Index nw = delta.size();
    int it = 0;
    const double h = 1e-6 * std::max(mu0.lpNorm<Eigen::Infinity>(), std::sqrt(v2));  // [m²/s]
    for (; it < s.options.pressure_kutta_iterations && r.lpNorm<Eigen::Infinity>() > 1e-10; ++it) {
      Eigen::MatrixXd J(nw, nw);
      for (Eigen::Index k = 0; k < nw; ++k) {
        Eigen::VectorXd dk = delta;
        dk[k] += h;
        J.col(k) = (s.trailing_edge_jumps(evaluate(dk), onset, v2, added) - r) / h;
      }
      for (Eigen::Index k = 0; k < nw; ++k)  // thin sheets' wakes keep δ = 0 (their residual is 0)
        if (s.set.wakes[static_cast<std::size_t>(k)].lower < 0) {
          J.row(k).setZero();
          J(k, k) = 1.0;
        }
      delta -= J.partialPivLu().solve(r);
      base = evaluate(delta);
      r = s.trailing_edge_jumps(base, onset, v2, added);
    }
    base.pressure_kutta_iterations = it;
    base.pressure_kutta_residual = r.lpNorm<Eigen::Infinity>();
  }
  out = std::move(base);
  const Eigen::Index n = out.doublet.size();
  out.surface_velocity.resize(3, n);
  out.pressure_coefficient.resize(n);
  out.pressure_coefficient_linear.resize(n);
  parallel_for(n, s.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t j = begin; j < end; ++j) {
      if (s.set.thin[static_cast<std::size_t>(j)]) continue;
      const auto p = s.pressure_at(out, onset, v2, static_cast<std::size_t>(j), added);
      out.surface_velocity.col(j) = p.velocity;
      out.pressure_coefficient[j] = p.cp;
      out.pressure_coefficient_linear[j] = p.cp_linear;
    }
  });
  s.thin_sheet_loads(out, onset, v2, added);
  return out;
}
}  // namespace
}  // namespace detail

STORESEP_DECL panel_solution panel_method::solve(const onset_flow& onset) const {
  return detail::solve_with(*sys_, onset, nullptr);
}

STORESEP_DECL panel_solution panel_method::solve(const onset_flow& onset, const Eigen::Matrix3Xd& added_velocity_A) const {
  const Eigen::Index n = static_cast<Eigen::Index>(sys_->set.size());
  require(added_velocity_A.cols() == n, "added_velocity_A", added_velocity_A.cols(),
          "one added air velocity per panel centroid (" + std::to_string(n) + " columns, A axes [m/s])");
  require(added_velocity_A.allFinite(), "added_velocity_A", "a non-finite entry", "finite added velocities [m/s]");
  return detail::solve_with(*sys_, onset, &added_velocity_A);
}

namespace {
void require_solution_of(const detail::panel_system& sys, const panel_solution& s) {
  require(s.doublet.size() == static_cast<Eigen::Index>(sys.set.size()) && s.source.size() == s.doublet.size() &&
              s.wake_doublet.size() == static_cast<Eigen::Index>(sys.set.wakes.size()),
          "solution.doublet", s.doublet.size(), "a solution of this panel method (one doublet and source per panel)");
}
}  // namespace

STORESEP_DECL void panel_method::direct_perturbation_velocities(const panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                                                Eigen::Matrix3Xd& out_A) const {
  const detail::panel_system& sys = *sys_;
  require_solution_of(sys, s);
  out_A.resize(3, points_A.cols());
  parallel_for(points_A.cols(), sys.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k)
      out_A.col(k) = sys.frame.to_physical_velocity(
          sys.stretched_velocity(s, sys.frame.to_stretched(points_A.col(k))));
  }, 1);
}

STORESEP_DECL void panel_method::perturbation_potentials(const panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                                         Eigen::VectorXd& out) const {
  const detail::panel_system& sys = *sys_;
  require_solution_of(sys, s);
  out.resize(points_A.cols());
  parallel_for(points_A.cols(), sys.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k)
      out[k] = sys.stretched_potential(s, sys.frame.to_stretched(points_A.col(k)));
  }, 1);
}

STORESEP_DECL std::shared_ptr<const cluster_field> panel_method::cluster_field_of(const panel_solution& s) const {
  require_solution_of(*sys_, s);
  if (!sys_->tree) return nullptr;
  return std::make_shared<const cluster_field>(sys_->tree, s.doublet, s.source, s.wake_doublet);
}

STORESEP_DECL void panel_method::perturbation_velocities(const cluster_field& f, const Eigen::Matrix3Xd& points_A,
                                                         Eigen::Matrix3Xd& out_A) const {
  const detail::panel_system& sys = *sys_;
  require(&f.tree() == sys.tree.get(), "cluster_field", "another tree", "a cluster field of this panel method's solution");
  out_A.resize(3, points_A.cols());
  parallel_for(points_A.cols(), sys.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k)
      out_A.col(k) = sys.frame.to_physical_velocity(f.velocity(sys.frame.to_stretched(points_A.col(k))));
  }, 1);
}

STORESEP_DECL void panel_method::perturbation_velocities(const panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                                         Eigen::Matrix3Xd& out_A) const {
  if (const auto f = cluster_field_of(s)) return perturbation_velocities(*f, points_A, out_A);
  direct_perturbation_velocities(s, points_A, out_A);
}

STORESEP_DECL Eigen::Vector3d panel_method::perturbation_velocity(const panel_solution& s,
                                                                  const Eigen::Vector3d& p_A) const {
  Eigen::Matrix3Xd pts(3, 1), out;
  pts.col(0) = p_A;
  perturbation_velocities(s, pts, out);
  return out.col(0);
}

STORESEP_DECL const surface_mesh& panel_method::mesh() const { return sys_->mesh; }
STORESEP_DECL double panel_method::mach() const { return sys_->mach; }
STORESEP_DECL const panel_method_options& panel_method::options() const { return sys_->options; }
STORESEP_DECL const std::vector<panel_geometry>& panel_method::physical_panels() const { return sys_->set.physical; }

}  // namespace storesep::aero::panel
