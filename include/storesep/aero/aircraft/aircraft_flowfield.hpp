#pragma once
/// @file
/// The parent aircraft's flowfield by report 002's engineering method, composed from:
///  - the vortex lattice of the wing and pylon with full mutual interference
///    (`vortex_lattice.hpp`), optionally imaged in a circular fuselage;
///  - thickness source lines on the wing and pylon (`thickness_sources.hpp`);
///  - axial sources and doublets for the fuselage, racks and neighbouring stores
///    (`body_sources.hpp`);
///  - Prandtl–Glauert compressibility in Göthert's form (`compressibility.hpp`).
///
/// `aircraft_model` holds the geometry of all singularities for one Mach number and the LU
/// factorisation of the lattice's influence matrix. Every singularity strength is linear in the
/// freestream vector u∞_A (the lattice right-hand side −u∞·n − (thickness + body velocity)·w is),
/// so the model solves once for u∞ = x̂, ŷ, ẑ and a flight condition (V∞, α, β) costs a 3-column
/// product. `aircraft_model::flowfield(V, α, β)` returns an `aircraft_flowfield`, a cheap
/// immutable value (it shares the model's geometry) that satisfies `AircraftFlowfield`
/// (`aero/flowfield/concepts.hpp`): the perturbation velocity at any point of A.
///
/// Conventions: A axes (x forward, y starboard, z down); u∞_A = −V∞ (cα cβ, sβ, sα cβ)
/// (`aero/flowfield/aircraft_axes.hpp`). Upwash is −w (z is down). The trailing legs run
/// parallel to −x_A and the Göthert stretch is along x_A (small-incidence linear theory).
/// The store itself is not part of this flowfield (report 002: the store is then immersed in it).

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "storesep/aero/aircraft/aircraft_configuration.hpp"
#include "storesep/aero/aircraft/body_sources.hpp"
#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
#include "storesep/aero/aircraft/lattice_mesh.hpp"
#include "storesep/aero/aircraft/thickness_sources.hpp"
#include "storesep/aero/aircraft/vortex_lattice.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/flowfield/concepts.hpp"

namespace storesep::aero::aircraft {

namespace detail {

/// Everything that depends on the geometry and the Mach number only (shared, immutable).
struct aircraft_singularities {
  aircraft_configuration configuration;
  model_options options;
  double mach = 0.0;
  gothert_frame frame;
  std::vector<lattice_panel> panels;
  horseshoe_system horseshoes;
  thickness_source_system thickness;
  std::vector<body_segment> segments;
  line_source_elements body_sources;       ///< stretched
  Eigen::MatrixXd body_unit_strength;      ///< m' per unit u∞ component (segments × 3)
  line_doublet_elements body_doublets;     ///< stretched geometry; μ set per flowfield
  std::vector<Eigen::Matrix3d> doublet_map;  ///< μ_k = M_k u∞
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;   ///< of the lattice influence matrix
  Eigen::MatrixXd circulation_unit;          ///< Γ per unit u∞ component (panels × 3)
};

inline Eigen::ArrayXd padded(const Eigen::VectorXd& v, Eigen::Index padded_size) {
  Eigen::ArrayXd a = Eigen::ArrayXd::Zero(padded_size);
  a.head(v.size()) = v.array();
  return a;
}

}  // namespace detail

/// Span-load station of a lifting surface (one spanwise column of panels).
struct span_station {
  double eta = 0.0;                                   ///< span station (0 root, 1 tip)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< leading-edge midpoint of the column [m]
  double chord = 0.0;                                 ///< local chord [m]
  double width = 0.0;                                 ///< column width [m]
  double circulation = 0.0;                           ///< Γ summed over the chord [m²/s]
  double chord_times_cl = 0.0;                        ///< c·c_l = 2Γ/V∞ [m]
  double cl = 0.0;                                    ///< section lift coefficient 2Γ/(V∞ c)
};

class aircraft_flowfield {
 public:
  /// Disturbance velocity (u, v, w) at p_A [m], A axes [m/s] (total = u∞_A + this).
  Eigen::Vector3d perturbation_velocity(const Eigen::Vector3d& p_A) const {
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
  /// The same for the columns of `points_A` (3×N); `out_A` is resized to 3×N.
  void perturbation_velocities(const Eigen::Matrix3Xd& points_A, Eigen::Matrix3Xd& out_A) const {
    out_A.resize(3, points_A.cols());
    for (Eigen::Index i = 0; i < points_A.cols(); ++i)
      out_A.col(i) = perturbation_velocity(points_A.col(i));
  }
  double freestream_speed() const { return V_; }

  /// u∞_A = −V∞ (cα cβ, sβ, sα cβ) [m/s].
  const Eigen::Vector3d& freestream_A() const { return u_inf_; }
  double alpha() const { return alpha_; }
  double sideslip() const { return beta_; }
  double mach() const { return sys_->mach; }

  const std::vector<lattice_panel>& panels() const { return sys_->panels; }
  const aircraft_configuration& configuration() const { return sys_->configuration; }
  /// Γ_j of every panel [m²/s].
  const Eigen::VectorXd& circulation() const { return gamma_; }

  /// Kutta–Joukowski force of the bound vortices (own and image), ρΣ g_k (u∞ × l_k), divided
  /// by q∞ S_ref: the linear-theory force coefficients in A axes. The image bound vortices carry
  /// the wing-induced lift on the fuselage.
  Eigen::Vector3d force_coefficients_A() const {
    const detail::aircraft_singularities& s = *sys_;
    const auto& e = s.horseshoes.elements;
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    for (Eigen::Index k = 0; k < e.count; ++k) {
      const Eigen::Vector3d l((e.bx[k] - e.ax[k]) * s.frame.beta, e.by[k] - e.ay[k], e.bz[k] - e.az[k]);
      F += g_horseshoe_[k] * u_inf_.cross(l);
    }
    return F / (0.5 * V_ * V_ * s.configuration.effective_reference_area());
  }
  /// Moment coefficients about `about_A` [m] in A axes (roll about +x, pitch about +y, yaw
  /// about +z), Σ g_k (r_k − about) × (u∞ × l_k) / (q∞ S_ref L_ref), r_k the bound midpoints.
  Eigen::Vector3d moment_coefficients_A(const Eigen::Vector3d& about_A, double reference_length) const {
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
  /// Lift coefficient C_L: the force along the lift direction (sα, 0, −cα)_A.
  double lift_coefficient() const {
    return force_coefficients_A().dot(Eigen::Vector3d(std::sin(alpha_), 0.0, -std::cos(alpha_)));
  }

  /// Span loading of surface `surface` (its own side, or the mirrored side).
  std::vector<span_station> span_loading(int surface, bool mirrored_side = false) const {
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

  /// Induced drag coefficient from the Trefftz plane: the kinetic energy per unit length of the
  /// wake's cross-flow (Katz & Plotkin, "Low-Speed Aerodynamics", 2nd ed., §8.3; Munk's
  /// theorems), for the trailing legs of all horseshoes (own, mirrored and image) spread into a
  /// continuous sheet:
  ///  - the legs meeting at one point of the y–z plane (a spanwise node: neighbouring strips,
  ///    all rows, other surfaces and the other side joined there) are one node vortex g_n;
  ///  - g_n is spread uniformly over the half-strips attached to the node (node → strip
  ///    midpoint): on a sheet of strips this is Γ piecewise linear in arc length between strip
  ///    midpoints and falling linearly to 0 over the last half-strip at a free edge;
  ///  - D/ρ = −(1/4π) Σ_s Σ_t γ_s γ_t ∫_s∫_t ln|p − q|, γ_s the uniform vorticity of
  ///    half-strip s (exact inner integral, 4 × 8-point Gauss–Legendre outer; exact self terms).
  /// Since Σ g_n = 0 (every horseshoe sheds +Γ and −Γ), this is the energy of a zero-net
  /// vorticity distribution, positive for any circulations (−ln is positive definite on such
  /// measures), and, on planar wings, bounded below by Munk's elliptic minimum. (The former
  /// midpoint collocation of 2-D point-vortex normalwash gave e = 1.02–1.07 on non-uniform
  /// strips, forbidden by Munk's theorem.)
  double induced_drag_coefficient() const {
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

  /// max_i |(u∞ + q(P_i))·n_i| / V∞ over the control points, by direct evaluation of the field
  /// (an independent check of the assembled and solved system).
  double tangency_residual() const {
    double r = 0.0;
    for (const lattice_panel& p : sys_->panels)
      r = std::max(r, std::abs((u_inf_ + perturbation_velocity(p.control_point)).dot(p.normal)));
    return r / V_;
  }

 private:
  /// ∫₀^L ln|p − (a + τ ê)| dτ for the segment a→b of length L (exact).
  static double log_segment_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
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
  /// ∫_s∫_t ln|p − q| over two segments: the inner integral exact, the outer one by 8-point
  /// Gauss–Legendre on 4 sub-intervals (the integrand is continuous; its derivative has a log
  /// singularity only where the segments touch).
  static double log_double_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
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

  friend class aircraft_model;
  aircraft_flowfield(std::shared_ptr<const detail::aircraft_singularities> sys, double V, double alpha,
                     double beta)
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

  std::shared_ptr<const detail::aircraft_singularities> sys_;
  double V_, alpha_, beta_;
  Eigen::Vector3d u_inf_;
  Eigen::VectorXd gamma_;
  Eigen::ArrayXd g_horseshoe_, m_thickness_, m_body_;
  detail::line_doublet_elements doublets_;
};

static_assert(AircraftFlowfield<aircraft_flowfield>);

/// Report 002's aircraft model for one Mach number: builds the singularities, assembles and
/// LU-factorises the lattice influence matrix once, and returns flowfields per flight condition.
class aircraft_model {
 public:
  /// @param configuration the aircraft (validated here; `invalid_input` names the field)
  /// @param mach freestream Mach number, 0 <= M < 1 (see `critical_mach.hpp` for validity)
  /// @throws invalid_input for bad geometry, options or Mach number, before any work.
  aircraft_model(aircraft_configuration configuration, double mach, model_options options = {}) {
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
    if (n > 0) s->lu.compute(influence_matrix(s->horseshoes, s->panels, s->frame));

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

    // right-hand sides for u∞ = x̂, ŷ, ẑ: −u∞·n − w·(thickness + body velocity)
    if (n > 0) {
      Eigen::MatrixXd rhs(n, 3);
      for (int col = 0; col < 3; ++col) {
        const Eigen::Vector3d u = Eigen::Vector3d::Unit(col);
        const Eigen::ArrayXd mt = detail::padded(s->thickness.unit_strength.col(col), s->thickness.elements.padded());
        const Eigen::ArrayXd mb = detail::padded(s->body_unit_strength.col(col), s->body_sources.padded());
        detail::line_doublet_elements dbl = s->body_doublets;
        for (std::size_t k = 0; k < s->doublet_map.size(); ++k) {
          const Eigen::Vector3d mu = s->doublet_map[k] * u;
          const Eigen::Index i = static_cast<Eigen::Index>(k);
          dbl.mux[i] = mu.x(), dbl.muy[i] = mu.y(), dbl.muz[i] = mu.z();
        }
        for (Eigen::Index i = 0; i < n; ++i) {
          const lattice_panel& p = s->panels[static_cast<std::size_t>(i)];
          const Eigen::Vector3d cp = s->frame.to_stretched(p.control_point);
          Eigen::Vector3d q = Eigen::Vector3d::Zero();
          if (s->thickness.elements.count > 0) q += detail::induced_velocity(s->thickness.elements, mt, cp);
          if (nb > 0) q += detail::induced_velocity(s->body_sources, mb, cp) + detail::induced_velocity(dbl, cp);
          rhs(i, col) = -u.dot(p.normal) - q.dot(s->frame.normal_weight(p.normal));
        }
      }
      s->circulation_unit = s->lu.solve(rhs);
    } else {
      s->circulation_unit.resize(0, 3);
    }
    sys_ = std::move(s);
  }

  /// The flowfield at airspeed V∞ [m/s], incidence α and sideslip β [rad] (the Mach number is
  /// the model's). @throws invalid_input for a non-positive speed or non-finite angles.
  aircraft_flowfield flowfield(double airspeed, double alpha, double sideslip = 0.0) const {
    require(std::isfinite(airspeed) && airspeed > 0.0, "flight.airspeed", airspeed, "an airspeed > 0 m/s");
    require(std::isfinite(alpha) && std::abs(alpha) < 0.5, "flight.alpha", alpha,
            "an incidence |alpha| < 0.5 rad (linear theory)");
    require(std::isfinite(sideslip) && std::abs(sideslip) < 0.5, "flight.sideslip", sideslip,
            "a sideslip |beta| < 0.5 rad (linear theory)");
    return aircraft_flowfield(sys_, airspeed, alpha, sideslip);
  }

  double mach() const { return sys_->mach; }
  double prandtl_glauert_beta() const { return sys_->frame.beta; }
  Eigen::Index unknowns() const { return sys_->horseshoes.unknowns; }
  const std::vector<lattice_panel>& panels() const { return sys_->panels; }
  const aircraft_configuration& configuration() const { return sys_->configuration; }
  /// The kept LU factorisation of the lattice influence matrix (any further right-hand side).
  const Eigen::PartialPivLU<Eigen::MatrixXd>& factorisation() const { return sys_->lu; }

 private:
  std::shared_ptr<const detail::aircraft_singularities> sys_;
};

}  // namespace storesep::aero::aircraft

// The flowfield's validity warnings (`flowfield_validity_warnings`, found by argument-dependent
// lookup from slender_body_aero) wherever an aircraft_flowfield is: every translation unit
// sees the same overloads.
#include "storesep/aero/aircraft/critical_mach.hpp"
