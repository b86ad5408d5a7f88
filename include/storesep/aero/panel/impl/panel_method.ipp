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
  std::vector<std::array<int, 4>> trailing_edge_wake;  ///< per panel edge: the wake shed there, or −1
  std::optional<Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>> lu;

  /// σ' without the coupling term (thin: 0).
  Eigen::VectorXd base_sources(const onset_flow& onset) const {
    const Eigen::Index n = static_cast<Eigen::Index>(set.size());
    Eigen::VectorXd s0 = Eigen::VectorXd::Zero(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      if (set.thin[u]) continue;
      const Eigen::Vector3d v = onset.relative_velocity(set.physical[u].centroid, set.on_store[u] != 0);
      s0[j] = -v.dot(set.physical[u].normal) * source_scale[u];
    }
    return s0;
  }
  /// Right-hand side −S s0 − r0 (r0 = V_rel·n on Neumann rows).
  Eigen::VectorXd rhs(const onset_flow& onset, const Eigen::VectorXd& s0) const {
    Eigen::VectorXd b = -(source_influence * s0);
    for (std::size_t i = 0; i < set.size(); ++i)
      if (set.thin[i])
        b[static_cast<Eigen::Index>(i)] -=
            onset.relative_velocity(set.physical[i].centroid, set.on_store[i] != 0).dot(set.physical[i].normal);
    return b;
  }
  /// σ' = s0 − (w·∇'μ)/(n'·w) on closed panels when compressible.
  Eigen::VectorXd sources(const Eigen::VectorXd& s0, const Eigen::VectorXd& mu) const {
    Eigen::VectorXd s = s0;
    if (!coupled_sources) return s;
    for (std::size_t j = 0; j < set.size(); ++j)
      if (!set.thin[j])
        s[static_cast<Eigen::Index>(j)] -= source_scale[j] * set.weight[j].dot(gradient[j].apply(mu, static_cast<int>(j)));
    return s;
  }
  Eigen::VectorXd wake_doublets(const Eigen::VectorXd& mu) const {
    Eigen::VectorXd w(static_cast<Eigen::Index>(set.wakes.size()));
    for (std::size_t k = 0; k < set.wakes.size(); ++k) {
      const wake_strip& s = set.wakes[k];
      w[static_cast<Eigen::Index>(k)] = mu[s.upper] - (s.lower >= 0 ? mu[s.lower] : 0.0);
    }
    return w;
  }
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

  struct panel_pressure {
    Eigen::Vector3d velocity;  // relative air velocity (thin: mean)
    double cp, cp_linear;      // thin: ΔCp = lower − upper
  };
  double isentropic(double bracket) const {
    if (mach == 0.0) return bracket;
    const double g = 1.4, m2 = mach * mach;
    const double base = std::max(1.0 + 0.5 * (g - 1.0) * m2 * bracket, 0.0);  // 0: the vacuum limit
    return 2.0 / (g * m2) * (std::pow(base, g / (g - 1.0)) - 1.0);
  }
  /// Closed panel j: q = V_rel + u(∇'μ + σ' n'), Cp from the quasi-steady Bernoulli bracket.
  panel_pressure pressure_at(const panel_solution& s, const onset_flow& onset, double v2, std::size_t j) const {
    const Eigen::Index k = static_cast<Eigen::Index>(j);
    const Eigen::Vector3d v_rel = onset.relative_velocity(set.physical[j].centroid, set.on_store[j] != 0);
    const Eigen::Vector3d grad = gradient[j].apply(s.doublet, static_cast<int>(j));
    const Eigen::Vector3d u = frame.to_physical_velocity(grad + s.source[k] * set.stretched[j].normal);
    panel_pressure p{};
    p.velocity = v_rel + u;
    p.cp = isentropic((v_rel.squaredNorm() - p.velocity.squaredNorm()) / v2);
    p.cp_linear = -2.0 * v_rel.dot(u) / v2;
    return p;
  }
  /// Thin sheets: the mean air velocity at each centroid (all singularities, own panel's
  /// principal value) and the load ΔCp from the Kutta–Joukowski force on the ring edges,
  /// F = ρ V_e × Γ_e, the ring's circulation Γ_e = −μ dl_e along its edges (a doublet μ of
  /// normal n is a ring circulating clockwise seen from +n), Γ_e = μ_i − μ_across (0 across a free edge, μ_w across the
  /// trailing edge), shared half and half by the two panels of an edge; ΔCp_i = F_i·n_i/(q A_i).
  /// This is the vortex lattice's force, and it keeps the leading-edge vortex's load, which a
  /// gradient of μ inside the panels would miss. Linear: V_e = V_rel; else V_e the mean velocity.
  void thin_sheet_loads(panel_solution& s, const onset_flow& onset, double v2) const {
    const std::size_t n = set.size();
    std::vector<std::size_t> thin_panels;
    for (std::size_t i = 0; i < n; ++i)
      if (set.thin[i]) thin_panels.push_back(i);
    if (thin_panels.empty()) return;
    Eigen::Matrix3Xd v_rel(3, static_cast<Eigen::Index>(n));
    parallel_for(static_cast<std::ptrdiff_t>(thin_panels.size()), options.threads,
                 [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
                   for (std::ptrdiff_t t = begin; t < end; ++t) {
                     const std::size_t i = thin_panels[static_cast<std::size_t>(t)];
                     const Eigen::Index c = static_cast<Eigen::Index>(i);
                     v_rel.col(c) = onset.relative_velocity(set.physical[i].centroid, set.on_store[i] != 0);
                     s.surface_velocity.col(c) =
                         v_rel.col(c) + frame.to_physical_velocity(stretched_velocity(s, set.stretched[i].centroid));
                   }
                 }, 1);
    for (std::size_t i : thin_panels) {
      const auto& q = mesh.panels[i];
      const int corners = q[3] < 0 ? 3 : 4;
      const Eigen::Index c = static_cast<Eigen::Index>(i);
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), force_linear = Eigen::Vector3d::Zero();
      for (int k = 0; k < corners; ++k) {
        const Eigen::Vector3d dl = mesh.vertices[static_cast<std::size_t>(q[static_cast<std::size_t>((k + 1) % corners)])] -
                                   mesh.vertices[static_cast<std::size_t>(q[static_cast<std::size_t>(k)])];
        const int j = mesh.neighbours[i][static_cast<std::size_t>(k)];
        const int wake = trailing_edge_wake[i][static_cast<std::size_t>(k)];
        const bool shared = j >= 0 && set.thin[static_cast<std::size_t>(j)];
        const double across = shared ? s.doublet[j] : wake >= 0 ? s.wake_doublet[wake] : 0.0;
        const double gamma = (shared ? 0.5 : 1.0) * (s.doublet[c] - across);
        const Eigen::Vector3d v_edge = shared ? Eigen::Vector3d(0.5 * (s.surface_velocity.col(c) + s.surface_velocity.col(j)))
                                              : Eigen::Vector3d(s.surface_velocity.col(c));
        force += gamma * dl.cross(v_edge);
        force_linear += gamma * dl.cross(Eigen::Vector3d(v_rel.col(c)));
      }
      const double scale = 2.0 / (v2 * set.physical[i].area);
      s.pressure_coefficient[c] = scale * force.dot(set.physical[i].normal);
      s.pressure_coefficient_linear[c] = scale * force_linear.dot(set.physical[i].normal);
    }
  }
  /// ΔCp across each trailing-edge segment of a closed component: Cp_upper − Cp_lower (thin: 0).
  Eigen::VectorXd trailing_edge_jumps(const panel_solution& s, const onset_flow& onset, double v2) const {
    Eigen::VectorXd r(static_cast<Eigen::Index>(set.wakes.size()));
    for (std::size_t k = 0; k < set.wakes.size(); ++k) {
      const wake_strip& w = set.wakes[k];
      r[static_cast<Eigen::Index>(k)] =
          w.lower < 0 ? 0.0  // a thin sheet's trailing edge carries no load by construction
                      : pressure_at(s, onset, v2, static_cast<std::size_t>(w.upper)).cp -
                            pressure_at(s, onset, v2, static_cast<std::size_t>(w.lower)).cp;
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
  sys->trailing_edge_wake.assign(sys->set.size(), {-1, -1, -1, -1});
  {
    int w = 0;
    for (const component& c : sys->mesh.components)
      for (const trailing_edge_segment& te : c.trailing_edge) {
        const auto& q = sys->mesh.panels[static_cast<std::size_t>(te.upper)];
        const int corners = q[3] < 0 ? 3 : 4;
        for (int k = 0; k < corners; ++k) {
          const int a = q[static_cast<std::size_t>(k)], b = q[static_cast<std::size_t>((k + 1) % corners)];
          if ((a == te.vertex_a && b == te.vertex_b) || (a == te.vertex_b && b == te.vertex_a))
            sys->trailing_edge_wake[static_cast<std::size_t>(te.upper)][static_cast<std::size_t>(k)] = w;
        }
        ++w;
      }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(sys->set.size());
  sys->source_scale.resize(sys->set.size());
  for (std::size_t j = 0; j < sys->set.size(); ++j)
    sys->source_scale[j] = 1.0 / sys->set.stretched[j].normal.dot(sys->set.weight[j]);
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

STORESEP_DECL panel_solution panel_method::solve(const onset_flow& onset) const {
  const detail::panel_system& s = *sys_;
  const double v2 = onset.freestream_A.squaredNorm();
  require(std::isfinite(v2) && v2 > 0.0, "onset.freestream_A", onset.freestream_A.transpose(),
          "a finite, non-zero freestream [m/s] (the pressure coefficient's reference)",
          "panel_method::potential_rate solves without one");
  require(onset.store_velocity_A.allFinite() && onset.store_rate_A.allFinite() && onset.store_cg_A.allFinite(),
          "onset.store_velocity_A", onset.store_velocity_A.transpose(), "finite store velocity, rate and CG");
  const Eigen::VectorXd s0 = s.base_sources(onset);
  panel_solution out;
  out.doublet = s.lu->solve(s.rhs(onset, s0));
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
    Eigen::VectorXd r = s.trailing_edge_jumps(base, onset, v2);
    const Eigen::Index nw = delta.size();
    int it = 0;
    const double h = 1e-6 * std::max(mu0.lpNorm<Eigen::Infinity>(), std::sqrt(v2));  // [m²/s]
    for (; it < s.options.pressure_kutta_iterations && r.lpNorm<Eigen::Infinity>() > 1e-10; ++it) {
      Eigen::MatrixXd J(nw, nw);
      for (Eigen::Index k = 0; k < nw; ++k) {
        Eigen::VectorXd dk = delta;
        dk[k] += h;
        J.col(k) = (s.trailing_edge_jumps(evaluate(dk), onset, v2) - r) / h;
      }
      for (Eigen::Index k = 0; k < nw; ++k)  // thin sheets' wakes keep δ = 0 (their residual is 0)
        if (s.set.wakes[static_cast<std::size_t>(k)].lower < 0) {
          J.row(k).setZero();
          J(k, k) = 1.0;
        }
      delta -= J.partialPivLu().solve(r);
      base = evaluate(delta);
      r = s.trailing_edge_jumps(base, onset, v2);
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
      const auto p = s.pressure_at(out, onset, v2, static_cast<std::size_t>(j));
      out.surface_velocity.col(j) = p.velocity;
      out.pressure_coefficient[j] = p.cp;
      out.pressure_coefficient_linear[j] = p.cp_linear;
    }
  });
  s.thin_sheet_loads(out, onset, v2);
  return out;
}

STORESEP_DECL void panel_method::perturbation_velocities(const panel_solution& s, const Eigen::Matrix3Xd& points_A,
                                                         Eigen::Matrix3Xd& out_A) const {
  const detail::panel_system& sys = *sys_;
  require(s.doublet.size() == static_cast<Eigen::Index>(sys.set.size()) && s.source.size() == s.doublet.size() &&
              s.wake_doublet.size() == static_cast<Eigen::Index>(sys.set.wakes.size()),
          "solution.doublet", s.doublet.size(), "a solution of this panel method (one doublet and source per panel)");
  out_A.resize(3, points_A.cols());
  parallel_for(points_A.cols(), sys.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k)
      out_A.col(k) = sys.frame.to_physical_velocity(
          sys.stretched_velocity(s, sys.frame.to_stretched(points_A.col(k))));
  }, 1);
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
