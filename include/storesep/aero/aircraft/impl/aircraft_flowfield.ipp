#pragma once
/// @file
/// Definitions of `aircraft_flowfield.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/aircraft_flowfield.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace storesep::aero::aircraft::detail {

STORESEP_DECL Eigen::ArrayXd padded(const Eigen::VectorXd& v, Eigen::Index padded_size) {
  Eigen::ArrayXd a = Eigen::ArrayXd::Zero(padded_size);
  a.head(v.size()) = v.array();
  return a;
}

/// The LU factorisation of a matrix it takes over, in place: Eigen's compute(const EigenBase&)
/// would copy its argument into the factorisation's own storage.
struct in_place_lu : Eigen::PartialPivLU<Eigen::MatrixXd> {
  explicit in_place_lu(Eigen::MatrixXd&& matrix) {
    m_lu = std::move(matrix);
    compute();
  }
};

}  // namespace storesep::aero::aircraft::detail

namespace storesep::aero::aircraft {

STORESEP_DECL Eigen::Vector3d aircraft_flowfield::perturbation_velocity(const Eigen::Vector3d& p_A) const {
  const detail::aircraft_singularities& s = *sys_;
  const Eigen::Vector3d p = s.frame.to_stretched(p_A);
  Eigen::Vector3d q = detail::induced_velocity(s.horseshoes.elements, g_horseshoe_, p);
  if (s.thickness.elements.count > 0) q += detail::induced_velocity(s.thickness.elements, m_thickness_, p);
  if (s.body_sources.count > 0) {
    q += detail::induced_velocity(s.body_sources, m_body_, p);
    q += detail::induced_velocity(doublets_, p);
  }
  return s.frame.to_physical_velocity(q);
}

STORESEP_DECL void aircraft_flowfield::perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const {
  out_A.resize(3, points_A.cols());
  for (Eigen::Index i = 0; i < points_A.cols(); ++i)
    out_A.col(i) = perturbation_velocity(points_A.col(i));
}

STORESEP_DECL Eigen::Vector3d aircraft_flowfield::force_coefficients_A() const {
  const detail::aircraft_singularities& s = *sys_;
  const auto& e = s.horseshoes.elements;
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < e.count; ++k) {
    const Eigen::Vector3d l((e.bx[k] - e.ax[k]) * s.frame.beta, e.by[k] - e.ay[k], e.bz[k] - e.az[k]);
    F += g_horseshoe_[k] * u_inf_.cross(l);
  }
  return F / (0.5 * V_ * V_ * s.configuration.effective_reference_area());
}

STORESEP_DECL Eigen::Vector3d aircraft_flowfield::moment_coefficients_A(const Eigen::Vector3d& about_A, double reference_length) const {
  const detail::aircraft_singularities& s = *sys_;
  const auto& e = s.horseshoes.elements;
  Eigen::Vector3d M = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < e.count; ++k) {
    const Eigen::Vector3d a(e.ax[k] * s.frame.beta, e.ay[k], e.az[k]);
    const Eigen::Vector3d b(e.bx[k] * s.frame.beta, e.by[k], e.bz[k]);
    M += g_horseshoe_[k] * (0.5 * (a + b) - about_A).cross(u_inf_.cross(b - a));
  }
  return M / (0.5 * V_ * V_ * s.configuration.effective_reference_area() * reference_length);
}

STORESEP_DECL double aircraft_flowfield::lift_coefficient() const {
  return force_coefficients_A().dot(Eigen::Vector3d(std::sin(alpha_), 0.0, -std::cos(alpha_)));
}

STORESEP_DECL std::vector<span_station> aircraft_flowfield::span_loading(int surface, bool mirrored_side) const {
  std::vector<span_station> out;
  const auto& P = sys_->panels;
  for (std::size_t j = 0; j < P.size(); ++j) {
    const lattice_panel& p = P[j];
    if (p.surface != surface || p.mirrored != mirrored_side) continue;
    if (static_cast<std::size_t>(p.column) >= out.size()) out.resize(static_cast<std::size_t>(p.column) + 1);
    span_station& st = out[static_cast<std::size_t>(p.column)];
    if (p.row == 0) {
      st.eta = p.eta;
      st.width = p.width;
    }
    st.chord += p.chord;
    st.circulation += gamma_[static_cast<Eigen::Index>(j)];
  }
  const geometry::lifting_surface& w = sys_->configuration.surfaces[static_cast<std::size_t>(surface)];
  for (span_station& st : out) {
    st.point = w.surface_point(st.eta, 0.0);
    if (mirrored_side) st.point = mirror_in_y(st.point);
    st.chord_times_cl = 2.0 * st.circulation / V_;
    st.cl = st.chord_times_cl / st.chord;
  }
  return out;
}

STORESEP_DECL double aircraft_flowfield::induced_drag_coefficient() const {
  const detail::aircraft_singularities& s = *sys_;
  const auto& e = s.horseshoes.elements;
  const std::size_t n = static_cast<std::size_t>(e.count);
  if (n == 0) return 0.0;
  // ends 2k (A, leg −g_k) and 2k+1 (B, leg +g_k), midpoints 2n + k
  std::vector<Eigen::Vector2d> pts(3 * n);
  double extent = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    pts[2 * k] = {e.ay[i], e.az[i]};
    pts[2 * k + 1] = {e.by[i], e.bz[i]};
    pts[2 * n + k] = 0.5 * (pts[2 * k] + pts[2 * k + 1]);
    extent = std::max({extent, pts[2 * k].cwiseAbs().maxCoeff(), pts[2 * k + 1].cwiseAbs().maxCoeff()});
  }
  disjoint_sets groups(3 * n);
  join_coincident(pts, 1e-7 * std::max(extent, 1e-3), groups);
  std::vector<double> node_strength(3 * n, 0.0), attached_length(3 * n, 0.0);
  std::map<std::pair<int, int>, double> half;  // (node, midpoint) → length
  for (std::size_t k = 0; k < n; ++k) {
    const int mid = groups.find(static_cast<int>(2 * n + k));
    for (int end = 0; end < 2; ++end) {
      const int node = groups.find(static_cast<int>(2 * k) + end);
      node_strength[std::size_t(node)] += end == 1 ? g_horseshoe_[Eigen::Index(k)] : -g_horseshoe_[Eigen::Index(k)];
      const double L = (pts[std::size_t(mid)] - pts[std::size_t(node)]).norm();
      if (L > 0.0 && half.emplace(std::pair{node, mid}, L).second) attached_length[std::size_t(node)] += L;
    }
  }
  struct sheet_segment {
    Eigen::Vector2d a, b;
    double length, gamma;  // uniform vorticity [m/s]
  };
  std::vector<sheet_segment> seg;
  for (const auto& [key, L] : half) {
    const double g = node_strength[std::size_t(key.first)];
    if (g == 0.0) continue;
    seg.push_back({pts[std::size_t(key.first)], pts[std::size_t(key.second)], L, g / attached_length[std::size_t(key.first)]});
  }
  double energy = 0.0;  // Σ_s Σ_t γ_s γ_t ∫∫ ln|p − q|
  for (std::size_t i = 0; i < seg.size(); ++i)
    for (std::size_t j = i; j < seg.size(); ++j) {
      const double I = i == j ? seg[i].length * seg[i].length * (std::log(seg[i].length) - 1.5)
                              : log_double_integral(seg[i].a, seg[i].b, seg[j].a, seg[j].b);
      energy += (i == j ? 1.0 : 2.0) * seg[i].gamma * seg[j].gamma * I;
    }
  const double drag_over_rho = -energy / (4.0 * std::numbers::pi);
  return drag_over_rho / (0.5 * V_ * V_ * s.configuration.effective_reference_area());
}

STORESEP_DECL double aircraft_flowfield::tangency_residual() const {
  double r = 0.0;
  for (const lattice_panel& p : sys_->panels)
    r = std::max(r, std::abs((u_inf_ + perturbation_velocity(p.control_point)).dot(p.normal)));
  return r / V_;
}

STORESEP_DECL double aircraft_flowfield::log_segment_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double L = d.norm();
  const Eigen::Vector2d t = d / L;
  const Eigen::Vector2d r = p - a;
  const double xi = r.dot(t), eta = std::abs(r.x() * t.y() - r.y() * t.x());
  // antiderivative in u = τ − ξ of ½ ln(u² + η²)
  const auto G = [eta](double u) {
    const double q = u * u + eta * eta;
    return (q > 0.0 ? 0.5 * u * std::log(q) : 0.0) - u + eta * std::atan2(u, eta);
  };
  return G(L - xi) - G(-xi);
}

STORESEP_DECL double aircraft_flowfield::log_double_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                                             const Eigen::Vector2d& d) {
  static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double L = (b - a).norm();
  constexpr int parts = 4;
  double sum = 0.0;
  for (int m = 0; m < parts; ++m)
    for (int i = 0; i < 4; ++i)
      for (double sgn : {-1.0, 1.0}) {
        const double f = (m + 0.5 * (1.0 + sgn * x[i])) / parts;
        sum += w[i] * log_segment_integral(c, d, a + f * (b - a));
      }
  return sum * L / (2.0 * parts);
}

STORESEP_DECL aircraft_flowfield::aircraft_flowfield(std::shared_ptr<const detail::aircraft_singularities> sys,
                                                     double V, double alpha, double beta)
    : sys_(std::move(sys)), V_(V), alpha_(alpha), beta_(beta) {
  const detail::aircraft_singularities& s = *sys_;
  u_inf_ = freestream_in_aircraft_axes(V, alpha, beta);
  gamma_ = s.circulation_unit * u_inf_;
  g_horseshoe_ = Eigen::ArrayXd::Zero(s.horseshoes.elements.padded());
  for (std::size_t k = 0; k < s.horseshoes.owner.size(); ++k)
    g_horseshoe_[static_cast<Eigen::Index>(k)] = s.horseshoes.sign[k] * gamma_[s.horseshoes.owner[k]];
  m_thickness_ = detail::padded(s.thickness.unit_strength * u_inf_, s.thickness.elements.padded());
  m_body_ = detail::padded(s.body_unit_strength * u_inf_, s.body_sources.padded());
  doublets_ = s.body_doublets;
  for (std::size_t k = 0; k < s.doublet_map.size(); ++k) {
    const Eigen::Vector3d mu = s.doublet_map[k] * u_inf_;
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    doublets_.mux[i] = mu.x(), doublets_.muy[i] = mu.y(), doublets_.muz[i] = mu.z();
  }
}

STORESEP_DECL aircraft_model::aircraft_model(aircraft_configuration configuration, double mach, model_options options) {
  configuration.validate();
  options.validate();
  const double beta = prandtl_glauert_factor(mach);
  auto s = std::make_shared<detail::aircraft_singularities>();
  s->configuration = std::move(configuration);
  s->options = options;
  s->mach = mach;
  s->frame = gothert_frame{beta};
  const aircraft_configuration& c = s->configuration;

  for (std::size_t i = 0; i < c.surfaces.size(); ++i) {
    std::vector<lattice_panel> p = build_lattice_panels(c.surfaces[i], static_cast<int>(i));
    s->panels.insert(s->panels.end(), p.begin(), p.end());
  }
  require(static_cast<int>(s->panels.size()) <= options.max_panels, "aircraft.surfaces",
          s->panels.size(), "at most options.max_panels = " + std::to_string(options.max_panels) +
                                " lattice panels in all", "reduce the panel counts");

  const geometry::placed_body* fuselage = nullptr;
  if (options.fuselage_images) {
    for (std::size_t i = 0; i < c.bodies.size() && fuselage == nullptr; ++i) {
      if (c.bodies[i].kind != geometry::body_kind::fuselage) continue;
      const Eigen::Vector3d d = c.bodies[i].nose_direction_A.normalized();
      require((d - Eigen::Vector3d::UnitX()).norm() < 1e-9,
              "aircraft.bodies[" + std::to_string(i) + "].nose_direction_A", d.transpose(),
              "a fuselage axis parallel to +x_A when fuselage images are on",
              "set model_options::fuselage_images = false for an inclined fuselage");
      fuselage = &c.bodies[i];
    }
  }

  // lattice: influence matrix, factorised once for this Mach number
  s->horseshoes = build_horseshoes(s->panels, c.surfaces, fuselage, s->frame, options.vortex_core_fraction);
  const Eigen::Index n = s->horseshoes.unknowns;
  if (n > 0) s->lu = detail::in_place_lu(influence_matrix(s->horseshoes, s->panels, s->frame));

  // thickness source lines
  if (options.thickness_sources) s->thickness = build_thickness_sources(s->panels, s->frame);
  else s->thickness.elements.resize(0), s->thickness.unit_strength.resize(0, 3);

  // bodies: sources (all bodies together) and incidence doublets
  s->segments = discretise_bodies(c.bodies, options.body_segments);
  const Eigen::Index nb = static_cast<Eigen::Index>(s->segments.size());
  s->body_sources.resize(nb);
  s->body_doublets.resize(nb);
  s->doublet_map.assign(static_cast<std::size_t>(nb), Eigen::Matrix3d::Zero());
  for (Eigen::Index k = 0; k < nb; ++k) {
    const body_segment& seg = s->segments[static_cast<std::size_t>(k)];
    const geometry::placed_body& B = c.bodies[static_cast<std::size_t>(seg.body)];
    const double core = 1e-4 * B.shape.length();
    const Eigen::Vector3d a = s->frame.to_stretched(seg.a), b = s->frame.to_stretched(seg.b);
    s->body_sources.set(k, a, b, core);
    s->body_doublets.set(k, a, b, core);
    if (B.incidence_doublets) {
      const Eigen::Vector3d e = (b - a).normalized();
      s->doublet_map[static_cast<std::size_t>(k)] =
          2.0 * seg.mean_area * (Eigen::Matrix3d::Identity() - e * e.transpose());
    }
  }
  s->body_unit_strength = nb > 0 ? body_source_strengths(c.bodies, s->segments, s->body_sources,
                                                         s->frame, options.body_sources)
                                 : Eigen::MatrixXd(0, 3);

  // right-hand sides for u∞ = x̂, ŷ, ẑ (columns): −u∞·n − w·(thickness + body velocity), each
  // source kernel evaluated once for the three columns
  if (n > 0) {
    std::array<Eigen::ArrayXd, 3> mt, mb;
    std::array<detail::line_doublet_elements, 3> dbl;
    for (int col = 0; col < 3; ++col) {
      const std::size_t c = static_cast<std::size_t>(col);
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(col);
      mt[c] = detail::padded(s->thickness.unit_strength.col(col), s->thickness.elements.padded());
      mb[c] = detail::padded(s->body_unit_strength.col(col), s->body_sources.padded());
      dbl[c] = s->body_doublets;
      for (std::size_t k = 0; k < s->doublet_map.size(); ++k) {
        const Eigen::Vector3d mu = s->doublet_map[k] * u;
        const Eigen::Index i = static_cast<Eigen::Index>(k);
        dbl[c].mux[i] = mu.x(), dbl[c].muy[i] = mu.y(), dbl[c].muz[i] = mu.z();
      }
    }
    Eigen::MatrixXd rhs(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      const lattice_panel& p = s->panels[static_cast<std::size_t>(i)];
      const Eigen::Vector3d cp = s->frame.to_stretched(p.control_point);
      Eigen::Matrix3d q = Eigen::Matrix3d::Zero();  // column c: the velocity for u∞ = unit c
      if (s->thickness.elements.count > 0) q += detail::induced_velocities(s->thickness.elements, mt, cp);
      if (nb > 0) {
        const Eigen::Matrix3d qb = detail::induced_velocities(s->body_sources, mb, cp);
        for (int col = 0; col < 3; ++col)
          q.col(col) += qb.col(col) + detail::induced_velocity(dbl[static_cast<std::size_t>(col)], cp);
      }
      const Eigen::Vector3d w = s->frame.normal_weight(p.normal);
      for (int col = 0; col < 3; ++col)
        rhs(i, col) = -Eigen::Vector3d::Unit(col).dot(p.normal) - q.col(col).dot(w);
    }
    s->circulation_unit = s->lu.solve(rhs);
  } else {
    s->circulation_unit.resize(0, 3);
  }
  sys_ = std::move(s);
}

STORESEP_DECL aircraft_flowfield aircraft_model::flowfield(double airspeed, double alpha, double sideslip) const {
  require(std::isfinite(airspeed) && airspeed > 0.0, "flight.airspeed", airspeed, "an airspeed > 0 m/s");
  require(std::isfinite(alpha) && std::abs(alpha) < 0.5, "flight.alpha", alpha,
          "an incidence |alpha| < 0.5 rad (linear theory)");
  require(std::isfinite(sideslip) && std::abs(sideslip) < 0.5, "flight.sideslip", sideslip,
          "a sideslip |beta| < 0.5 rad (linear theory)");
  return aircraft_flowfield(sys_, airspeed, alpha, sideslip);
}

}  // namespace storesep::aero::aircraft
