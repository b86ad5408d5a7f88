#pragma once
/// @file
/// Definitions of `detail/solution.hpp` (the compiled-once form: src/aero_panel_solution.cpp).

#include "storesep/aero/panel/detail/solution.hpp"
#include "storesep/aero/panel/junctions.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::aero::panel::detail {

STORESEP_DECL double isentropic_pressure(double mach, double bracket) {
  if (mach == 0.0) return bracket;
  const double g = 1.4, m2 = mach * mach;
  const double base = std::max(1.0 + 0.5 * (g - 1.0) * m2 * bracket, 0.0);  // 0: the vacuum limit
  return 2.0 / (g * m2) * (std::pow(base, g / (g - 1.0)) - 1.0);
}

STORESEP_DECL std::vector<double> source_scales(const influence_set& set) {
  std::vector<double> scale(set.size());
  for (std::size_t j = 0; j < set.size(); ++j) scale[j] = 1.0 / set.stretched[j].normal.dot(set.weight[j]);
  return scale;
}

STORESEP_DECL Eigen::VectorXd base_sources(const influence_set& set, const std::vector<double>& source_scale,
                                           const onset_flow& onset, const Eigen::Matrix3Xd* added) {
  const Eigen::Index n = static_cast<Eigen::Index>(set.size());
  Eigen::VectorXd s0 = Eigen::VectorXd::Zero(n);
  for (std::size_t j = 0; j < set.size(); ++j) {
    if (set.thin[j]) continue;
    Eigen::Vector3d v = onset.relative_velocity(set.physical[j].centroid, set.on_store[j] != 0);
    if (added) v += added->col(static_cast<Eigen::Index>(j));
    s0[static_cast<Eigen::Index>(j)] = -v.dot(set.physical[j].normal) * source_scale[j];
  }
  return s0;
}

STORESEP_DECL Eigen::VectorXd neumann_onset(const influence_set& set, const onset_flow& onset,
                                            const Eigen::Matrix3Xd* added) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(set.size()));
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!set.thin[i]) continue;
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    if (added)
      r[k] = (onset.relative_velocity(set.physical[i].centroid, set.on_store[i] != 0) + added->col(k))
                 .dot(set.physical[i].normal);
    else
      r[k] = onset.relative_velocity(set.physical[i].centroid, set.on_store[i] != 0).dot(set.physical[i].normal);
  }
  return r;
}

STORESEP_DECL Eigen::VectorXd coupled_sources(const influence_set& set, const std::vector<gradient_stencil>& gradient,
                                              const std::vector<double>& source_scale, bool coupled,
                                              const Eigen::VectorXd& s0, const Eigen::VectorXd& mu) {
  Eigen::VectorXd s = s0;
  if (!coupled) return s;
  for (std::size_t j = 0; j < set.size(); ++j)
    if (!set.thin[j])
      s[static_cast<Eigen::Index>(j)] -= source_scale[j] * set.weight[j].dot(gradient[j].apply(mu, static_cast<int>(j)));
  return s;
}

STORESEP_DECL Eigen::VectorXd wake_doublets(const influence_set& set, const Eigen::VectorXd& mu) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(set.wakes.size()));
  for (std::size_t k = 0; k < set.wakes.size(); ++k) {
    const wake_strip& s = set.wakes[k];
    w[static_cast<Eigen::Index>(k)] = mu[s.upper] - (s.lower >= 0 ? mu[s.lower] : 0.0);
  }
  return w;
}

STORESEP_DECL std::vector<std::array<int, 4>> trailing_edge_wakes(const surface_mesh& mesh) {
  std::vector<std::array<int, 4>> t(mesh.panel_count(), {-1, -1, -1, -1});
  int w = 0;
  for (const component& c : mesh.components)
    for (const trailing_edge_segment& te : c.trailing_edge) {
      const auto& q = mesh.panels[static_cast<std::size_t>(te.upper)];
      const int corners = q[3] < 0 ? 3 : 4;
      for (int k = 0; k < corners; ++k) {
        const int a = q[static_cast<std::size_t>(k)], b = q[static_cast<std::size_t>((k + 1) % corners)];
        if ((a == te.vertex_a && b == te.vertex_b) || (a == te.vertex_b && b == te.vertex_a))
          t[static_cast<std::size_t>(te.upper)][static_cast<std::size_t>(k)] = w;
      }
      ++w;
    }
  // A thin sheet's root edge on its host's mesh line (the fin–body junction, junctions.hpp).
  for (const junction_segment& j : junction_edges(mesh))
    t[static_cast<std::size_t>(j.panel)][static_cast<std::size_t>(j.edge)] = junction_edge;
  return t;
}

STORESEP_DECL panel_pressure closed_panel_pressure(const influence_set& set, const gradient_stencil& gradient,
                                                   const aircraft::gothert_frame& frame, double mach, std::size_t j,
                                                   const Eigen::VectorXd& mu, double source, const onset_flow& onset,
                                                   double v2, const Eigen::Vector3d* added) {
  const Eigen::Vector3d v_rel = onset.relative_velocity(set.physical[j].centroid, set.on_store[j] != 0);
  const Eigen::Vector3d grad = gradient.apply(mu, static_cast<int>(j));
  Eigen::Vector3d u = frame.to_physical_velocity(grad + source * set.stretched[j].normal);
  if (added) u += *added;
  panel_pressure p{};
  p.velocity = v_rel + u;
  p.cp = isentropic_pressure(mach, (v_rel.squaredNorm() - p.velocity.squaredNorm()) / v2);
  p.cp_linear = -2.0 * v_rel.dot(u) / v2;
  return p;
}

}  // namespace storesep::aero::panel::detail
