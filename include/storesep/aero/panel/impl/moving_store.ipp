#pragma once
/// @file
/// Definitions of `moving_store.hpp` (the compiled-once form: src/aero_panel_policies.cpp).
/// The entries repeat panel_method.ipp's fill block by block, in the same order of summation,
/// and the sources, right-hand sides, velocities and pressures are the same functions
/// (detail/solution.hpp), so that a solve equals the merged solver's to the iteration's tolerance.

#include <Eigen/Dense>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <optional>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/panel/detail/solution.hpp"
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
    source_scale = source_scales(set);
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
  // As panel_method.ipp, entry by entry: lhs(i, c) −= (S(i, j) D_j)(w_j·weight_jc) over the
  // columns j in order, each through its stencil; here as column updates (contiguous in the
  // column-major blocks instead of one cache line per entry), with the same products and the
  // same order of the subtractions per entry, so the same bits.
  parallel_for(rows.size(), o.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    const Eigen::Index len = static_cast<Eigen::Index>(end - begin);
    Eigen::VectorXd sij(len);
    for (std::size_t j = 0; j < cols.set.size(); ++j) {
      if (cols.set.thin[j]) continue;
      const Eigen::Index jj = static_cast<Eigen::Index>(j);
      sij = source.col(jj).segment(begin, len) * cols.source_scale[j];
      const gradient_stencil& g = cols.gradient[j];
      lhs.col(jj).segment(begin, len) -= sij * cols.set.weight[j].dot(g.self_weight);
      for (std::size_t k = 0; k < g.index.size(); ++k)
        lhs.col(g.index[k]).segment(begin, len) -= sij * cols.set.weight[j].dot(g.weight[k]);
    }
  }, 64);
}

/// y = M x, parallel over row chunks: each row's sum is Eigen's column-major kernel's over the
/// same column blocks whatever the cut, so the result is bit-identical for any thread count.
inline void parallel_product(const Eigen::MatrixXd& M, const Eigen::VectorXd& x, Eigen::VectorXd& y, int threads) {
  y.resize(M.rows());
  parallel_for(M.rows(), threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    const Eigen::Index len = static_cast<Eigen::Index>(end - begin);
    y.segment(begin, len).noalias() = M.middleRows(begin, len) * x;
  }, 256);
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

/// Stretched-frame perturbation potential of both sets at a stretched point (the order of
/// stretched_velocity; panel_method.ipp's stretched_potential per set).
inline double stretched_potential(const posed_set& a, const posed_set& s, const panel_solution& sol,
                                  const Eigen::Vector3d& x, double f) {
  double phi = 0.0;
  const Eigen::Index na = a.size();
  auto panels = [&](const posed_set& p, Eigen::Index offset) {
    for (std::size_t j = 0; j < p.set.size(); ++j) {
      const potential_influence v = potential_at(p.set.stretched[j], x, f);
      const Eigen::Index k = offset + static_cast<Eigen::Index>(j);
      phi += sol.doublet[k] * v.doublet;
      if (!p.set.thin[j]) phi += sol.source[k] * v.source;
    }
  };
  panels(a, 0);
  panels(s, na);
  const Eigen::Index nwa = static_cast<Eigen::Index>(a.set.wakes.size());
  for (std::size_t w = 0; w < a.set.wakes.size(); ++w)
    phi += sol.wake_doublet[static_cast<Eigen::Index>(w)] * potential_at(a.set.wakes[w].geometry, x, f).doublet;
  for (std::size_t w = 0; w < s.set.wakes.size(); ++w)
    phi += sol.wake_doublet[nwa + static_cast<Eigen::Index>(w)] * potential_at(s.set.wakes[w].geometry, x, f).doublet;
  return phi;
}

}  // namespace detail

struct aircraft_store_system::blocks {
  /// A serial number per system (the workspace's `filled_by`), never 0.
  std::uint64_t id = [] {
    static std::atomic<std::uint64_t> next{0};
    return ++next;
  }();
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
  workspace scratch;
  return solve(pose, onset, scratch, report);
}

STORESEP_DECL panel_solution aircraft_store_system::solve(const store_pose& pose, const onset_flow& onset,
                                                          workspace& scratch, moving_store_report* report) const {
  return solve_with(pose, onset, nullptr, scratch, report);
}

STORESEP_DECL panel_solution aircraft_store_system::solve(const store_pose& pose, const onset_flow& onset,
                                                          const Eigen::Matrix3Xd& added_velocity_A, workspace& scratch,
                                                          moving_store_report* report) const {
  const Eigen::Index n = sys_->a->size() + static_cast<Eigen::Index>(sys_->store.panel_count());
  require(added_velocity_A.cols() == n, "added_velocity_A", added_velocity_A.cols(),
          "one added air velocity per panel centroid of the aircraft and the store (" + std::to_string(n) +
              " columns, A axes [m/s])");
  require(added_velocity_A.allFinite(), "added_velocity_A", "a non-finite entry", "finite added velocities [m/s]");
  return solve_with(pose, onset, &added_velocity_A, scratch, report);
}

STORESEP_DECL panel_solution aircraft_store_system::solve_with(const store_pose& pose, const onset_flow& onset,
                                                               const Eigen::Matrix3Xd* added, workspace& scratch,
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
  // The external velocity split by set (panel_method::solve's `added`, per set's columns).
  Eigen::Matrix3Xd added_a, added_s;
  if (added) {
    added_a = added->leftCols(na);
    added_s = added->rightCols(ns);
  }
  const Eigen::Matrix3Xd* add_a = added ? &added_a : nullptr;
  const Eigen::Matrix3Xd* add_s = added ? &added_s : nullptr;

  // The blocks of this pose, in the caller's workspace (~90 MB at 3,000 panels): reused from
  // pose to pose, fresh allocations would page-fault on every pose (measured 15 % of a pose's
  // time). Every entry used is overwritten by the fill, so the results do not depend on earlier calls.
  Eigen::MatrixXd &L_as = scratch.L_as, &S_as = scratch.S_as, &L_sa = scratch.L_sa, &S_sa = scratch.S_sa,
                  &L_ss_pose = scratch.L_ss, &S_ss_pose = scratch.S_ss;
  const bool rebuild = B.attitude_dependent && pose.R_AB != B.reference.R_AB;
  // The blocks of this pose are in the workspace already when its last solve was this system's
  // at this very pose (the field loop's outer iterations): the fill is deterministic, so reusing
  // them gives the bits of a fresh fill.
  const bool filled = scratch.filled_by == B.id && scratch.filled_pose.R_AB == pose.R_AB &&
                      scratch.filled_pose.cg_A == pose.cg_A && L_as.rows() == na && L_as.cols() == ns &&
                      L_sa.rows() == ns && L_sa.cols() == na;
  if (!filled) {
    scratch.filled_by = 0;  // until the fill is complete
    detail::fill_block(a, s, false, B.coupled, B.options, L_as, S_as);
    detail::fill_block(s, a, false, B.coupled, B.options, L_sa, S_sa);
    if (rebuild) {
      detail::fill_block(s, s, true, B.coupled, B.options, L_ss_pose, S_ss_pose);
      L_ss_pose -= B.L_ss;  // kept as ΔL_ss = L_ss − L_ss(ref), below
    }
    scratch.filled_by = B.id;
    scratch.filled_pose = pose;
  }
  const Eigen::MatrixXd& S_ss = rebuild ? S_ss_pose : B.S_ss;

  // Right-hand side −S s0 − r0.
  const Eigen::VectorXd s0a = detail::base_sources(a.set, a.source_scale, onset, add_a);
  const Eigen::VectorXd s0s = detail::base_sources(s.set, s.source_scale, onset, add_s);
  Eigen::VectorXd b(n);
  b.head(na) = -(B.S_aa * s0a + S_as * s0s) - detail::neumann_onset(a.set, onset, add_a);
  b.tail(ns) = -(S_sa * s0a + S_ss * s0s) - detail::neumann_onset(s.set, onset, add_s);

  const int threads = B.options.threads;
  // The store block's change from the factorised one (a rebuilt block; empty otherwise).
  // A rebuilt store block as its change from the factorised one, in place: dL_ss = L_ss − L_ss(ref).
  const Eigen::MatrixXd& dL_ss = L_ss_pose;
  // The true product y = L x (the residual checks).
  auto apply = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    Eigen::VectorXd t;
    y.resize(n);
    detail::parallel_product(B.L_aa, Eigen::VectorXd(x.head(na)), t, threads);
    y.head(na) = t;
    detail::parallel_product(L_as, Eigen::VectorXd(x.tail(ns)), t, threads);
    y.head(na) += t;
    detail::parallel_product(L_sa, Eigen::VectorXd(x.head(na)), t, threads);
    y.tail(ns) = t;
    detail::parallel_product(B.L_ss, Eigen::VectorXd(x.tail(ns)), t, threads);
    y.tail(ns) += t;
    if (rebuild) {
      detail::parallel_product(dL_ss, Eigen::VectorXd(x.tail(ns)), t, threads);
      y.tail(ns) += t;
    }
  };
  // Block-triangular (block Gauss–Seidel) preconditioner M = [L_aa 0; L_sa L_ss(reference)]:
  // z = M⁻¹ v is z_a = L_aa⁻¹ v_a, z_s = L_ss⁻¹ (v_s − L_sa z_a), and then L z follows
  // without the diagonal blocks' products: L z = [v_a + L_as z_s; v_s + (L_ss − L_ss(ref)) z_s]
  // (exact but for the LUs' round-off; the restarts and the final check use the true product).
  // Per iteration: the two cross-block products and the two LU solves.
  auto precondition = [&](const Eigen::VectorXd& v, Eigen::VectorXd& z, Eigen::VectorXd* Lz) {
    z.resize(n);
    z.head(na) = B.lu_aa.solve(v.head(na));
    Eigen::VectorXd t;
    detail::parallel_product(L_sa, Eigen::VectorXd(z.head(na)), t, threads);
    z.tail(ns) = B.lu_ss.solve(v.tail(ns) - t);
    if (!Lz) return;
    const Eigen::VectorXd zs = z.tail(ns);
    Lz->resize(n);
    detail::parallel_product(L_as, zs, t, threads);
    Lz->head(na) = v.head(na) + t;
    Lz->tail(ns) = v.tail(ns);
    if (rebuild) {
      detail::parallel_product(dL_ss, zs, t, threads);
      Lz->tail(ns) += t;
    }
  };

  // Restarted GMRES, right-preconditioned: L M⁻¹ y = b, μ = M⁻¹ y (Saad Alg. 6.9, §9.3.2).
  const double bnorm = b.norm();
  int iterations = 0;
  double rel = 0.0;
  Eigen::VectorXd mu, r(n), w(n), z(n);
  precondition(b, mu, &w);  // the block-triangular solution as the start, r = b − L M⁻¹ b
  r = b - w;
  const int m = B.iteration.restart;
  bool from_shortcut = true;  // r from the start's shortcut product: confirmed by the true one before stopping
  while (true) {
    if (!from_shortcut) {
      apply(mu, w);
      r = b - w;
    }
    const double beta = r.norm();
    rel = bnorm > 0.0 ? beta / bnorm : 0.0;
    if (rel <= B.iteration.tolerance || iterations >= B.iteration.max_iterations) {
      if (!from_shortcut) break;
      from_shortcut = false;
      continue;
    }
    from_shortcut = false;
    Eigen::MatrixXd V(n, m + 1), H = Eigen::MatrixXd::Zero(m + 1, m);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m);
    V.col(0) = r / beta;
    g[0] = beta;
    int k = 0;
    for (; k < m && iterations < B.iteration.max_iterations; ++k) {
      ++iterations;
      precondition(V.col(k), z, &w);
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
    precondition(V.leftCols(k) * y, z, nullptr);
    mu += z;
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
  out.source.head(na) = detail::coupled_sources(a.set, a.gradient, a.source_scale, B.coupled, s0a, mua);
  out.source.tail(ns) = detail::coupled_sources(s.set, s.gradient, s.source_scale, B.coupled, s0s, mus);
  const Eigen::VectorXd wa = detail::wake_doublets(a.set, mua), ws = detail::wake_doublets(s.set, mus);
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
      if (p.set.thin[j]) continue;  // below: the ring forces
      Eigen::Vector3d u_add;
      if (added) u_add = added->col(k);
      const detail::panel_pressure q = detail::closed_panel_pressure(p.set, p.gradient[j], B.frame, B.mach, j, mu_p,
                                                                     out.source[k], onset, v2, added ? &u_add : nullptr);
      out.surface_velocity.col(k) = q.velocity;
      out.pressure_coefficient[k] = q.cp;
      out.pressure_coefficient_linear[k] = q.cp_linear;
    }
  });
  // Thin sheets: the mean velocity at the centroids from every singularity of both sets, then
  // ΔCp from the Kutta–Joukowski force of the ring edges.
  auto velocity = [&](const Eigen::Vector3d& x) { return detail::stretched_velocity(a, s, out, x, f); };
  detail::thin_sheet_loads(B.aircraft, a.set, detail::trailing_edge_wakes(B.aircraft), B.frame, onset, v2,
                           B.options.threads, 0, 0, velocity, out, add_a);
  detail::thin_sheet_loads(store_A, s.set, detail::trailing_edge_wakes(store_A), B.frame, onset, v2, B.options.threads,
                           na, static_cast<Eigen::Index>(a.set.wakes.size()), velocity, out, add_s);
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
  if (B.options.cluster_factor > 0.0) {
    // The cluster far field of both sets at this pose (cluster_field.hpp; built per call).
    std::vector<panel_geometry> panels = B.a->set.stretched, wakes;
    panels.insert(panels.end(), s.set.stretched.begin(), s.set.stretched.end());
    std::vector<char> has_source;
    for (const detail::posed_set* p : {&*B.a, &s}) {
      for (char thin : p->set.thin) has_source.push_back(thin ? 0 : 1);
      for (const detail::wake_strip& w : p->set.wakes) wakes.push_back(w.geometry);
    }
    const cluster_field field(std::make_shared<const cluster_tree>(panels, has_source, wakes, B.options.cluster_factor,
                                                                   B.options.far_field_factor),
                              sol.doublet, sol.source, sol.wake_doublet);
    parallel_for(points_A.cols(), B.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t k = begin; k < end; ++k)
        out_A.col(k) = B.frame.to_physical_velocity(field.velocity(B.frame.to_stretched(points_A.col(k))));
    }, 1);
    return;
  }
  parallel_for(points_A.cols(), B.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k)
      out_A.col(k) = B.frame.to_physical_velocity(
          detail::stretched_velocity(*B.a, s, sol, B.frame.to_stretched(points_A.col(k)), B.options.far_field_factor));
  }, 1);
}

STORESEP_DECL void aircraft_store_system::perturbation_potentials(const store_pose& pose, const panel_solution& sol,
                                                                  const Eigen::Matrix3Xd& points_A,
                                                                  Eigen::VectorXd& out) const {
  const blocks& B = *sys_;
  const detail::posed_set s(placed_store(B.store, pose), B.mach, B.options.wake_length);
  require(sol.doublet.size() == B.a->size() + s.size() && sol.source.size() == sol.doublet.size() &&
              sol.wake_doublet.size() == static_cast<Eigen::Index>(B.a->set.wakes.size() + s.set.wakes.size()),
          "solution.doublet", sol.doublet.size(), "a solution of this aircraft-store system");
  out.resize(points_A.cols());
  parallel_for(points_A.cols(), B.options.threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t k = begin; k < end; ++k)
      out[k] = detail::stretched_potential(*B.a, s, sol, B.frame.to_stretched(points_A.col(k)), B.options.far_field_factor);
  }, 1);
}

STORESEP_DECL std::vector<panel_geometry> aircraft_store_system::physical_panels(const store_pose& pose) const {
  const blocks& B = *sys_;
  std::vector<panel_geometry> out = B.a->set.physical;
  const detail::posed_set s(placed_store(B.store, pose), B.mach, B.options.wake_length);
  out.insert(out.end(), s.set.physical.begin(), s.set.physical.end());
  return out;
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
