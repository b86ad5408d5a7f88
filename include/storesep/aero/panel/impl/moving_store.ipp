#pragma once
/// @file
/// Definitions of `moving_store.hpp` (the compiled-once form: src/aero_panel_policies.cpp).
/// The entries, sources, right-hand sides and pressures repeat panel_method.ipp's formulas
/// block by block, in the same order of summation, so that a solve equals the merged solver's
/// to the iteration's tolerance.

#include <Eigen/Dense>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/panel/moving_store.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/parallel_for.hpp"

namespace storesep::aero::panel {

STORESEP_DECL void moving_store_options::validate(const std::string& path) const {
  require(std::isfinite(tolerance) && tolerance >= 1e-15 && tolerance <= 1e-3, path + ".tolerance", tolerance,
          "a relative residual in [1e-15, 1e-3]");
  require(max_iterations >= 1 && max_iterations <= 10000, path + ".max_iterations", max_iterations, "1 to 10000");
  require(restart >= 2 && restart <= 500, path + ".restart", restart, "2 to 500 Krylov vectors");
}

namespace detail {

/// One panel set ready for the fill: geometry, stencils and source scales (panel_method.ipp).
struct posed_set {
  influence_set set;
  std::vector<gradient_stencil> gradient;
  std::vector<double> source_scale;  ///< 1/(n'·w)

  posed_set(const surface_mesh& mesh, double mach, double wake_length)
      : set(make_influence_set(mesh, mach, wake_length)) {
    gradient = surface_gradient_stencils(mesh, set.stretched);
    source_scale.resize(set.size());
    for (std::size_t j = 0; j < set.size(); ++j) source_scale[j] = 1.0 / set.stretched[j].normal.dot(set.weight[j]);
  }
  Eigen::Index size() const { return static_cast<Eigen::Index>(set.size()); }
};

/// The block L_RX = C_RX − S_RX D_X G_X of rows R against the columns of set X, and S_RX.
inline void fill_block(const posed_set& rows, const posed_set& cols, bool same_set, bool coupled,
                       const panel_method_options& o, Eigen::MatrixXd& lhs, Eigen::MatrixXd& source) {
  lhs.resize(rows.size(), cols.size());
  source.resize(rows.size(), cols.size());
  fill_influence(rows.set, 0, cols.set, 0, same_set, o.far_field_factor, o.threads, lhs, source);
  if (!coupled) return;
  // as panel_method.ipp: per row, columns j in order, each through its stencil
  parallel_for(rows.size(), o.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t i = begin; i < end; ++i)
      for (std::size_t j = 0; j < cols.set.size(); ++j) {
        if (cols.set.thin[j]) continue;
        const double sij = source(i, static_cast<Eigen::Index>(j)) * cols.source_scale[j];
        const gradient_stencil& g = cols.gradient[j];
        lhs(i, static_cast<Eigen::Index>(j)) -= sij * cols.set.weight[j].dot(g.self_weight);
        for (std::size_t k = 0; k < g.index.size(); ++k) lhs(i, g.index[k]) -= sij * cols.set.weight[j].dot(g.weight[k]);
      }
  });
}

/// σ' without the coupling term (thin: 0), as panel_system::base_sources.
inline Eigen::VectorXd base_sources(const posed_set& p, const onset_flow& onset) {
  Eigen::VectorXd s0 = Eigen::VectorXd::Zero(p.size());
  for (std::size_t j = 0; j < p.set.size(); ++j) {
    if (p.set.thin[j]) continue;
    const Eigen::Vector3d v = onset.relative_velocity(p.set.physical[j].centroid, p.set.on_store[j] != 0);
    s0[static_cast<Eigen::Index>(j)] = -v.dot(p.set.physical[j].normal) * p.source_scale[j];
  }
  return s0;
}

/// r0 = V_rel·n on Neumann rows (0 elsewhere).
inline Eigen::VectorXd neumann_onset(const posed_set& p, const onset_flow& onset) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(p.size());
  for (std::size_t i = 0; i < p.set.size(); ++i)
    if (p.set.thin[i])
      r[static_cast<Eigen::Index>(i)] =
          onset.relative_velocity(p.set.physical[i].centroid, p.set.on_store[i] != 0).dot(p.set.physical[i].normal);
  return r;
}

inline Eigen::VectorXd coupled_sources(const posed_set& p, bool coupled, const Eigen::VectorXd& s0,
                                       const Eigen::VectorXd& mu) {
  Eigen::VectorXd s = s0;
  if (!coupled) return s;
  for (std::size_t j = 0; j < p.set.size(); ++j)
    if (!p.set.thin[j])
      s[static_cast<Eigen::Index>(j)] -= p.source_scale[j] * p.set.weight[j].dot(p.gradient[j].apply(mu, static_cast<int>(j)));
  return s;
}

inline Eigen::VectorXd wake_doublets(const posed_set& p, const Eigen::VectorXd& mu) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(p.set.wakes.size()));
  for (std::size_t k = 0; k < p.set.wakes.size(); ++k) {
    const wake_strip& s = p.set.wakes[k];
    w[static_cast<Eigen::Index>(k)] = mu[s.upper] - (s.lower >= 0 ? mu[s.lower] : 0.0);
  }
  return w;
}

/// Stretched-frame perturbation velocity of both sets at a stretched point: panels of the
/// aircraft, then of the store, then the wakes in the same order (the merged mesh's order).
inline Eigen::Vector3d stretched_velocity(const posed_set& a, const posed_set& s, const panel_solution& sol,
                                          const Eigen::Vector3d& x, double f) {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  const Eigen::Index na = a.size();
  auto panels = [&](const posed_set& p, Eigen::Index offset) {
    for (std::size_t j = 0; j < p.set.size(); ++j) {
      const velocity_influence v = velocity_at(p.set.stretched[j], x, f);
      const Eigen::Index k = offset + static_cast<Eigen::Index>(j);
      q += sol.doublet[k] * v.doublet;
      if (!p.set.thin[j]) q += sol.source[k] * v.source;
    }
  };
  panels(a, 0);
  panels(s, na);
  const Eigen::Index nwa = static_cast<Eigen::Index>(a.set.wakes.size());
  for (std::size_t w = 0; w < a.set.wakes.size(); ++w)
    q += sol.wake_doublet[static_cast<Eigen::Index>(w)] * velocity_at(a.set.wakes[w].geometry, x, f).doublet;
  for (std::size_t w = 0; w < s.set.wakes.size(); ++w)
    q += sol.wake_doublet[nwa + static_cast<Eigen::Index>(w)] * velocity_at(s.set.wakes[w].geometry, x, f).doublet;
  return q;
}

/// Per panel edge: the index (in the mesh's own wake order) of the wake shed there, or −1
/// (panel_method.ipp's trailing_edge_wake).
inline std::vector<std::array<int, 4>> trailing_edge_wakes(const surface_mesh& m) {
  std::vector<std::array<int, 4>> t(m.panel_count(), {-1, -1, -1, -1});
  int w = 0;
  for (const component& c : m.components)
    for (const trailing_edge_segment& te : c.trailing_edge) {
      const auto& q = m.panels[static_cast<std::size_t>(te.upper)];
      const int corners = q[3] < 0 ? 3 : 4;
      for (int k = 0; k < corners; ++k) {
        const int a = q[static_cast<std::size_t>(k)], b = q[static_cast<std::size_t>((k + 1) % corners)];
        if ((a == te.vertex_a && b == te.vertex_b) || (a == te.vertex_b && b == te.vertex_a))
          t[static_cast<std::size_t>(te.upper)][static_cast<std::size_t>(k)] = w;
      }
      ++w;
    }
  return t;
}

inline double isentropic(double mach, double bracket) {
  if (mach == 0.0) return bracket;
  const double g = 1.4, m2 = mach * mach;
  const double base = std::max(1.0 + 0.5 * (g - 1.0) * m2 * bracket, 0.0);  // 0: the vacuum limit
  return 2.0 / (g * m2) * (std::pow(base, g / (g - 1.0)) - 1.0);
}

}  // namespace detail

struct aircraft_store_system::blocks {
  surface_mesh aircraft, store;
  double mach = 0.0;
  aircraft::gothert_frame frame;
  panel_method_options options;
  moving_store_options iteration;
  bool coupled = false;        ///< M > 0
  bool attitude_dependent = false;
  store_pose reference;
  std::optional<detail::posed_set> a;  ///< the aircraft's set (fixed)
  Eigen::MatrixXd L_aa, S_aa;
  Eigen::MatrixXd L_ss, S_ss;          ///< at the reference attitude
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_aa, lu_ss;
};

namespace {
void check_roles(const surface_mesh& m, bool on_store, const std::string& path) {
  require(m.panel_count() > 0, path, 0, "a mesh with panels");
  for (std::size_t c = 0; c < m.components.size(); ++c)
    require(m.components[c].on_store == on_store, path + ".components[" + std::to_string(c) + "].on_store",
            m.components[c].on_store ? "true" : "false",
            on_store ? "every store component on_store (mesh_store)" : "no aircraft component on_store");
}

surface_mesh placed_store(const surface_mesh& store_B, const store_pose& pose) {
  return placed(store_B, pose.R_AB, pose.cg_A);
}
}  // namespace

STORESEP_DECL aircraft_store_system::aircraft_store_system(surface_mesh aircraft_A, surface_mesh store_B, double mach,
                                                           panel_method_options options,
                                                           moving_store_options iteration, store_pose reference) {
  require(std::isfinite(mach) && mach >= 0.0 && mach < 1.0, "flight.mach", mach,
          "a subsonic Mach number 0 <= M < 1 (Prandtl-Glauert / Goethert rule)");
  options.validate("aero");
  iteration.validate("aero.iteration");
  require(!options.pressure_kutta, "aero.pressure_kutta", "true",
          "false: the moving-store solver has no pressure-Kutta iteration (Morino's condition only)",
          "the aircraft-alone panel flowfield (panel_flowfield.hpp) takes it");
  require_panel_budget(aircraft_A.panel_count() + store_B.panel_count(), options, "aero.paneling");
  check_roles(aircraft_A, false, "aircraft mesh");
  check_roles(store_B, true, "store mesh");
  require(reference.R_AB.allFinite() && reference.cg_A.allFinite() &&
              (reference.R_AB.transpose() * reference.R_AB - Eigen::Matrix3d::Identity()).norm() < 1e-9,
          "aero.carriage", "a pose", "a rotation matrix and a finite CG");
  auto b = std::make_shared<blocks>();
  b->mach = mach;
  b->frame = aircraft::gothert_frame{aircraft::prandtl_glauert_factor(mach)};
  if (!(options.wake_length > 0.0)) options.wake_length = detail::default_wake_length(aircraft_A);
  b->options = options;
  b->iteration = iteration;
  b->coupled = mach > 0.0;
  bool store_wakes = false;
  for (const component& c : store_B.components) store_wakes = store_wakes || !c.trailing_edge.empty();
  b->attitude_dependent = b->coupled || store_wakes;
  b->reference = reference;
  b->a.emplace(aircraft_A, mach, options.wake_length);
  for (std::size_t i = 0; i < b->a->set.size(); ++i)
    require(b->a->set.physical[i].area > 0.0, "aircraft mesh.panels[" + std::to_string(i) + "]",
            b->a->set.physical[i].area, "a panel of positive area [m^2]");
  detail::fill_block(*b->a, *b->a, true, b->coupled, options, b->L_aa, b->S_aa);
  b->lu_aa.compute(b->L_aa);
  const detail::posed_set s(placed_store(store_B, reference), mach, options.wake_length);
  for (std::size_t i = 0; i < s.set.size(); ++i)
    require(s.set.physical[i].area > 0.0, "store mesh.panels[" + std::to_string(i) + "]", s.set.physical[i].area,
            "a panel of positive area [m^2]");
  detail::fill_block(s, s, true, b->coupled, options, b->L_ss, b->S_ss);
  b->lu_ss.compute(b->L_ss);
  b->aircraft = std::move(aircraft_A);
  b->store = std::move(store_B);
  sys_ = std::move(b);
}

STORESEP_DECL panel_solution aircraft_store_system::solve(const store_pose& pose, const onset_flow& onset,
                                                          moving_store_report* report) const {
  const blocks& B = *sys_;
  const double v2 = onset.freestream_A.squaredNorm();
  require(std::isfinite(v2) && v2 > 0.0, "onset.freestream_A", onset.freestream_A.transpose(),
          "a finite, non-zero freestream [m/s] (the pressure coefficient's reference)");
  require(pose.R_AB.allFinite() && pose.cg_A.allFinite(), "store pose", pose.cg_A.transpose(), "a finite pose");
  const detail::posed_set& a = *B.a;
  const surface_mesh store_A = placed_store(B.store, pose);
  const detail::posed_set s(store_A, B.mach, B.options.wake_length);
  const Eigen::Index na = a.size(), ns = s.size(), n = na + ns;

  // The blocks of this pose.
  Eigen::MatrixXd L_as, S_as, L_sa, S_sa, L_ss_pose, S_ss_pose;
  detail::fill_block(a, s, false, B.coupled, B.options, L_as, S_as);
  detail::fill_block(s, a, false, B.coupled, B.options, L_sa, S_sa);
  const bool rebuild = B.attitude_dependent && pose.R_AB != B.reference.R_AB;
  if (rebuild) detail::fill_block(s, s, true, B.coupled, B.options, L_ss_pose, S_ss_pose);
  const Eigen::MatrixXd& L_ss = rebuild ? L_ss_pose : B.L_ss;
  const Eigen::MatrixXd& S_ss = rebuild ? S_ss_pose : B.S_ss;

  // Right-hand side −S s0 − r0.
  const Eigen::VectorXd s0a = detail::base_sources(a, onset), s0s = detail::base_sources(s, onset);
  Eigen::VectorXd b(n);
  b.head(na) = -(B.S_aa * s0a + S_as * s0s) - detail::neumann_onset(a, onset);
  b.tail(ns) = -(S_sa * s0a + S_ss * s0s) - detail::neumann_onset(s, onset);

  auto apply = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y.resize(n);
    y.head(na).noalias() = B.L_aa * x.head(na);
    y.head(na).noalias() += L_as * x.tail(ns);
    y.tail(ns).noalias() = L_sa * x.head(na);
    y.tail(ns).noalias() += L_ss * x.tail(ns);
  };
  auto precondition = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd z(n);
    z.head(na) = B.lu_aa.solve(x.head(na));
    z.tail(ns) = B.lu_ss.solve(x.tail(ns));
    return z;
  };

  // Restarted GMRES, right-preconditioned: L M⁻¹ y = b, μ = M⁻¹ y (Saad Alg. 6.9, §9.3.2).
  Eigen::VectorXd mu = precondition(b);  // the block-diagonal solution as the start
  const double bnorm = b.norm();
  int iterations = 0;
  double rel = 0.0;
  Eigen::VectorXd r(n), w(n);
  const int m = B.iteration.restart;
  while (true) {
    apply(mu, w);
    r = b - w;
    double beta = r.norm();
    rel = bnorm > 0.0 ? beta / bnorm : 0.0;
    if (rel <= B.iteration.tolerance || iterations >= B.iteration.max_iterations) break;
    Eigen::MatrixXd V(n, m + 1), H = Eigen::MatrixXd::Zero(m + 1, m);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m);
    V.col(0) = r / beta;
    g[0] = beta;
    int k = 0;
    for (; k < m && iterations < B.iteration.max_iterations; ++k) {
      ++iterations;
      apply(precondition(V.col(k)), w);
      for (int i = 0; i <= k; ++i) {  // modified Gram–Schmidt
        H(i, k) = V.col(i).dot(w);
        w -= H(i, k) * V.col(i);
      }
      H(k + 1, k) = w.norm();
      if (H(k + 1, k) > 0.0) V.col(k + 1) = w / H(k + 1, k);
      for (int i = 0; i < k; ++i) {  // earlier Givens rotations
        const double t = cs[i] * H(i, k) + sn[i] * H(i + 1, k);
        H(i + 1, k) = -sn[i] * H(i, k) + cs[i] * H(i + 1, k);
        H(i, k) = t;
      }
      const double d = std::hypot(H(k, k), H(k + 1, k));
      cs[k] = d > 0.0 ? H(k, k) / d : 1.0;
      sn[k] = d > 0.0 ? H(k + 1, k) / d : 0.0;
      H(k, k) = d;
      H(k + 1, k) = 0.0;
      g[k + 1] = -sn[k] * g[k];
      g[k] = cs[k] * g[k];
      if (std::abs(g[k + 1]) <= B.iteration.tolerance * bnorm || H(k, k) == 0.0) {
        ++k;
        break;
      }
    }
    // y = H⁻¹ g (upper triangular k × k), μ += M⁻¹ V y
    const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    mu += precondition(V.leftCols(k) * y);
  }
  require(rel <= std::max(B.iteration.tolerance, 1e-8), "aero.iteration.max_iterations", B.iteration.max_iterations,
          "enough GMRES iterations to reach the relative residual " + storesep::detail::to_text(B.iteration.tolerance) +
              " (reached " + storesep::detail::to_text(rel) + ")");
  if (report) *report = {iterations, rel, rebuild};

  // Strengths, wakes, velocities and pressures (panel_method.ipp's formulas).
  panel_solution out;
  out.doublet = mu;
  const Eigen::VectorXd mua = mu.head(na), mus = mu.tail(ns);
  out.source.resize(n);
  out.source.head(na) = detail::coupled_sources(a, B.coupled, s0a, mua);
  out.source.tail(ns) = detail::coupled_sources(s, B.coupled, s0s, mus);
  const Eigen::VectorXd wa = detail::wake_doublets(a, mua), ws = detail::wake_doublets(s, mus);
  out.wake_doublet.resize(wa.size() + ws.size());
  out.wake_doublet.head(wa.size()) = wa;
  out.wake_doublet.tail(ws.size()) = ws;
  out.surface_velocity.resize(3, n);
  out.pressure_coefficient.resize(n);
  out.pressure_coefficient_linear.resize(n);
  const double f = B.options.far_field_factor;
  parallel_for(n, B.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k) {
      const bool on_store = k >= na;
      const detail::posed_set& p = on_store ? s : a;
      const std::size_t j = static_cast<std::size_t>(on_store ? k - na : k);
      const Eigen::VectorXd& mu_p = on_store ? mus : mua;
      const Eigen::Vector3d v_rel = onset.relative_velocity(p.set.physical[j].centroid, p.set.on_store[j] != 0);
      const Eigen::Vector3d grad = p.gradient[j].apply(mu_p, static_cast<int>(j));
      auto cp_of = [&](const Eigen::Vector3d& u, double& cp, double& lin) {
        const Eigen::Vector3d q = v_rel + u;
        cp = detail::isentropic(B.mach, (v_rel.squaredNorm() - q.squaredNorm()) / v2);
        lin = -2.0 * v_rel.dot(u) / v2;
      };
      if (p.set.thin[j]) continue;  // below: the ring forces
      const Eigen::Vector3d u = B.frame.to_physical_velocity(grad + out.source[k] * p.set.stretched[j].normal);
      out.surface_velocity.col(k) = v_rel + u;
      cp_of(u, out.pressure_coefficient[k], out.pressure_coefficient_linear[k]);
    }
  });
  // Thin sheets (panel_method.ipp's thin_sheet_loads): the mean velocity at the centroids from
  // every singularity, then ΔCp from the Kutta–Joukowski force of the ring edges.
  auto thin_loads = [&](const surface_mesh& m, const detail::posed_set& p, Eigen::Index offset, Eigen::Index wake_offset) {
    std::vector<std::size_t> thin;
    for (std::size_t i = 0; i < p.set.size(); ++i)
      if (p.set.thin[i]) thin.push_back(i);
    if (thin.empty()) return;
    const std::vector<std::array<int, 4>> te = detail::trailing_edge_wakes(m);
    Eigen::Matrix3Xd v_rel(3, p.size());
    parallel_for(static_cast<std::ptrdiff_t>(thin.size()), B.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t t = begin; t < end; ++t) {
        const std::size_t i = thin[static_cast<std::size_t>(t)];
        const Eigen::Index c = offset + static_cast<Eigen::Index>(i);
        v_rel.col(static_cast<Eigen::Index>(i)) = onset.relative_velocity(p.set.physical[i].centroid, p.set.on_store[i] != 0);
        out.surface_velocity.col(c) = v_rel.col(static_cast<Eigen::Index>(i)) +
                                      B.frame.to_physical_velocity(detail::stretched_velocity(a, s, out, p.set.stretched[i].centroid, f));
      }
    }, 1);
    for (std::size_t i : thin) {
      const auto& q = m.panels[i];
      const int corners = q[3] < 0 ? 3 : 4;
      const Eigen::Index c = offset + static_cast<Eigen::Index>(i);
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), force_linear = Eigen::Vector3d::Zero();
      for (int k = 0; k < corners; ++k) {
        const Eigen::Vector3d dl = m.vertices[static_cast<std::size_t>(q[static_cast<std::size_t>((k + 1) % corners)])] -
                                   m.vertices[static_cast<std::size_t>(q[static_cast<std::size_t>(k)])];
        const int j = m.neighbours[i][static_cast<std::size_t>(k)];
        const int wake = te[i][static_cast<std::size_t>(k)];
        const bool shared = j >= 0 && p.set.thin[static_cast<std::size_t>(j)];
        const double across = shared ? out.doublet[offset + j] : wake >= 0 ? out.wake_doublet[wake_offset + wake] : 0.0;
        const double gamma = (shared ? 0.5 : 1.0) * (out.doublet[c] - across);
        const Eigen::Vector3d v_edge = shared ? Eigen::Vector3d(0.5 * (out.surface_velocity.col(c) + out.surface_velocity.col(offset + j)))
                                              : Eigen::Vector3d(out.surface_velocity.col(c));
        force += gamma * dl.cross(v_edge);
        force_linear += gamma * dl.cross(Eigen::Vector3d(v_rel.col(static_cast<Eigen::Index>(i))));
      }
      const double scale = 2.0 / (v2 * p.set.physical[i].area);
      out.pressure_coefficient[c] = scale * force.dot(p.set.physical[i].normal);
      out.pressure_coefficient_linear[c] = scale * force_linear.dot(p.set.physical[i].normal);
    }
  };
  thin_loads(B.aircraft, a, 0, 0);
  thin_loads(store_A, s, na, static_cast<Eigen::Index>(a.set.wakes.size()));
  return out;
}

STORESEP_DECL surface_mesh aircraft_store_system::merged_mesh(const store_pose& pose) const {
  surface_mesh m = sys_->aircraft;
  append(m, placed_store(sys_->store, pose));
  return m;
}

STORESEP_DECL void aircraft_store_system::perturbation_velocities(const store_pose& pose, const panel_solution& sol,
                                                                  const Eigen::Matrix3Xd& points_A,
                                                                  Eigen::Matrix3Xd& out_A) const {
  const blocks& B = *sys_;
  const detail::posed_set s(placed_store(B.store, pose), B.mach, B.options.wake_length);
  require(sol.doublet.size() == B.a->size() + s.size() && sol.source.size() == sol.doublet.size() &&
              sol.wake_doublet.size() == static_cast<Eigen::Index>(B.a->set.wakes.size() + s.set.wakes.size()),
          "solution.doublet", sol.doublet.size(), "a solution of this aircraft-store system");
  out_A.resize(3, points_A.cols());
  parallel_for(points_A.cols(), B.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k)
      out_A.col(k) = B.frame.to_physical_velocity(
          detail::stretched_velocity(*B.a, s, sol, B.frame.to_stretched(points_A.col(k)), B.options.far_field_factor));
  }, 1);
}

STORESEP_DECL const surface_mesh& aircraft_store_system::aircraft_mesh() const { return sys_->aircraft; }
STORESEP_DECL const surface_mesh& aircraft_store_system::store_mesh() const { return sys_->store; }
STORESEP_DECL Eigen::Index aircraft_store_system::aircraft_panels() const { return sys_->a->size(); }
STORESEP_DECL Eigen::Index aircraft_store_system::store_panels() const {
  return static_cast<Eigen::Index>(sys_->store.panel_count());
}
STORESEP_DECL double aircraft_store_system::mach() const { return sys_->mach; }
STORESEP_DECL const panel_method_options& aircraft_store_system::options() const { return sys_->options; }
STORESEP_DECL double aircraft_store_system::wake_length() const { return sys_->options.wake_length; }
STORESEP_DECL bool aircraft_store_system::store_block_depends_on_attitude() const { return sys_->attitude_dependent; }

}  // namespace storesep::aero::panel
