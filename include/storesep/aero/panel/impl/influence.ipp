#pragma once
/// @file
/// Definitions of `influence.hpp` (the compiled-once form: src/aero_panel_influence.cpp; see
/// core/config.hpp).

#include "storesep/aero/panel/influence.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "storesep/core/error.hpp"

namespace storesep::aero::panel {

STORESEP_DECL panel_geometry panel_geometry::from_corners(const Eigen::Vector3d* corners, int count) {
  require(corners != nullptr, "panel_geometry.corners", "null", "3 or 4 corner points");
  require(count == 3 || count == 4, "panel_geometry.corner_count", count, "3 (triangle) or 4 (quadrilateral)");
  for (int k = 0; k < count; ++k)
    require(corners[k].allFinite(), "panel_geometry.corners[" + std::to_string(k) + "]",
            corners[k].transpose(), "finite coordinates [m]");
  panel_geometry p;
  p.corner_count = count;
  // Normal: cross product of the diagonals (Hess & Smith 1967), of two edges for a triangle.
  const Eigen::Vector3d cross = count == 4 ? Eigen::Vector3d((corners[2] - corners[0]).cross(corners[3] - corners[1]))
                                           : Eigen::Vector3d((corners[1] - corners[0]).cross(corners[2] - corners[0]));
  const double cross_norm = cross.norm();
  require(cross_norm > 0.0, "panel_geometry.corners", cross_norm,
          "a panel of non-zero area (the cross product of its diagonals or edges vanishes)");
  p.normal = cross / cross_norm;
  // The mean plane through the corners' mean; the corners projected onto it.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k = 0; k < count; ++k) mean += corners[k];
  mean /= count;
  for (int k = 0; k < count; ++k) p.corners[k] = corners[k] - (corners[k] - mean).dot(p.normal) * p.normal;
  // l along the first edge of non-zero length (a collapsed quadrilateral's first edge may be 0;
  // the non-zero normal guarantees one).
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d edge = p.corners[(k + 1) % count] - p.corners[k];
    const double length = edge.norm();
    if (length > 0.0) {
      p.tangent_l = edge / length;
      break;
    }
  }
  p.tangent_m = p.normal.cross(p.tangent_l);
  // Area and area centroid of the projected polygon (shoelace formulas) in (l, m) about the mean.
  std::array<double, 4> u{}, v{};
  for (int k = 0; k < count; ++k) {
    u[k] = (p.corners[k] - mean).dot(p.tangent_l);
    v[k] = (p.corners[k] - mean).dot(p.tangent_m);
  }
  double twice_area = 0.0, cu = 0.0, cv = 0.0;
  for (int a = 0; a < count; ++a) {
    const int b = (a + 1) % count;
    const double c = u[a] * v[b] - u[b] * v[a];
    twice_area += c;
    cu += (u[a] + u[b]) * c;
    cv += (v[a] + v[b]) * c;
  }
  require(twice_area > 0.0, "panel_geometry.corners", 0.5 * twice_area,
          "a positive area counter-clockwise about the normal (a simple polygon)");
  p.area = 0.5 * twice_area;
  cu /= 3.0 * twice_area;
  cv /= 3.0 * twice_area;
  p.centroid = mean + cu * p.tangent_l + cv * p.tangent_m;
  // Second moments about the centroid (polygon formulas of the shoelace family).
  double ill = 0.0, ilm = 0.0, imm = 0.0, radius2 = 0.0;
  for (int k = 0; k < count; ++k) {
    u[k] -= cu;
    v[k] -= cv;
    radius2 = std::max(radius2, (p.corners[k] - p.centroid).squaredNorm());
  }
  for (int a = 0; a < count; ++a) {
    const int b = (a + 1) % count;
    const double c = u[a] * v[b] - u[b] * v[a];
    ill += c * (u[a] * u[a] + u[a] * u[b] + u[b] * u[b]);
    imm += c * (v[a] * v[a] + v[a] * v[b] + v[b] * v[b]);
    ilm += c * (u[a] * v[b] + 2.0 * u[a] * v[a] + 2.0 * u[b] * v[b] + u[b] * v[a]);
  }
  p.second_moments = Eigen::Vector3d(ill / 12.0, ilm / 24.0, imm / 12.0);
  p.diameter = 2.0 * std::sqrt(radius2);
  return p;
}

namespace detail::influence_kernel {

inline constexpr double inv_four_pi = 0.25 * std::numbers::inv_pi;

/// The quantities of the point P in the panel's frame that the near-field closed forms share:
/// per corner k, ξ_k, η_k (in-plane components of Q_k − P) and r_k = |Q_k − P|.
struct panel_local_point {
  double z = 0.0;                ///< (P − c)·n
  double plane_tolerance = 0.0;  ///< |z| at most this is on the plane (round-off of the coordinates)
  std::array<double, 4> xi{}, eta{}, r{};
};

/// Points within this distance of the panel's plane are on it: 1e-12 of the panel's diameter
/// plus its centroid's largest coordinate, the round-off of a point computed in another frame (a
/// collocation point of the Göthert-stretched mesh) that must still get the principal value.
inline double on_plane_tolerance(const panel_geometry& p) {
  return 1e-12 * (p.diameter + p.centroid.cwiseAbs().maxCoeff());
}

/// (P − c)·n, or exactly 0 within the plane tolerance (the far field's on-plane φ_μ = 0).
inline double off_plane(const panel_geometry& p, const Eigen::Vector3d& R) {
  const double z = R.dot(p.normal);
  return std::abs(z) <= on_plane_tolerance(p) ? 0.0 : z;
}

inline panel_local_point local_point(const panel_geometry& p, const Eigen::Vector3d& point) {
  panel_local_point q;
  q.z = (point - p.centroid).dot(p.normal);
  q.plane_tolerance = on_plane_tolerance(p);
  const double z2 = q.z * q.z;
  for (int k = 0; k < p.corner_count; ++k) {
    const Eigen::Vector3d d = p.corners[k] - point;
    q.xi[k] = d.dot(p.tangent_l);
    q.eta[k] = d.dot(p.tangent_m);
    q.r[k] = std::sqrt(q.xi[k] * q.xi[k] + q.eta[k] * q.eta[k] + z2);
  }
  return q;
}

/// The signed solid angle Ω = ∫ z/r³ dS from the fan of triangles (F, Q_k, Q_k+1) about the foot
/// F of P on the plane: tan(ω_k/2) = sign(z) C_k / ((r_k + |z|)(r_k+1 + |z|) + D_k) (van
/// Oosterom & Strackee, IEEE Trans. Biomed. Eng. 30, 1983, with one vertex at F), whose
/// denominators are positive (the angle at F is below π). Σ arctan is the argument of the product
/// of the complex numbers (den_k + i C_k): one atan2 per panel. Σ lies in [0, π] (|Ω| ≤ 2π), so an
/// atan2 result below −π/2 is the +π side read across the branch cut. Ω = 0 on the plane
/// (|z| ≤ plane_tolerance): the principal value inside, the exact value outside.
struct edge_sums {
  double re = 1.0, im = 0.0;
  void add(double den, double c) {
    const double r = re * den - im * c;
    im = re * c + im * den;
    re = r;
  }
  double solid_angle(double z, double plane_tolerance) const {
    if (std::abs(z) <= plane_tolerance) return 0.0;
    double half = std::atan2(im, re);
    if (half < -0.5 * std::numbers::pi) half += 2.0 * std::numbers::pi;
    return z > 0.0 ? 2.0 * half : -2.0 * half;
  }
};

/// What the closed forms need of the edge from corner a to corner b, q_k = Q_k − P = (ξ_k, η_k, −z).
struct edge_terms {
  double dx = 0.0, dy = 0.0, d = 0.0;  ///< the edge's in-plane components and length
  double C = 0.0;    ///< ξ_a η_b − η_a ξ_b: the normal component of q_a × q_b
  double h = 0.0;    ///< r_a r_b + q_a·q_b = ((r_a + r_b)² − d²)/2
  double den = 0.0;  ///< the solid-angle fan's denominator (r_a + |z|)(r_b + |z|) + ξ_a ξ_b + η_a η_b
  double L = 0.0;    ///< ln((r_a + r_b + d)/(r_a + r_b − d)) = ∫_edge ds/r (Katz & Plotkin eq. 10.89)
};

/// The edge's terms; false for a collapsed edge (d = 0: a quadrilateral given with two equal
/// corners), which adds nothing. h vanishes on the edge and carries the cancellation of
/// r_a + r_b − d near it: for q_a·q_b < 0 (P's foot between the ends) it is formed as
/// |q_a × q_b|²/(r_a r_b − q_a·q_b) = (z² d² + C²)/(r_a r_b − q_a·q_b), without cancellation,
/// so the edge logarithm, the vortex segment and the fan keep their digits up to ~1e-8 edge
/// lengths from the edge (the direct difference loses them as (d/distance)²).
inline bool edge(const panel_local_point& q, int a, int b, double az, double z2, edge_terms& e) {
  e.dx = q.xi[b] - q.xi[a];
  e.dy = q.eta[b] - q.eta[a];
  const double d2 = e.dx * e.dx + e.dy * e.dy;
  if (d2 == 0.0) return false;
  e.d = std::sqrt(d2);
  e.C = q.xi[a] * q.eta[b] - q.eta[a] * q.xi[b];
  const double dot = q.xi[a] * q.xi[b] + q.eta[a] * q.eta[b] + z2;  // q_a·q_b
  const double rr = q.r[a] * q.r[b];
  e.h = dot >= 0.0 ? rr + dot : (z2 * d2 + e.C * e.C) / (rr - dot);
  const double s = q.r[a] + q.r[b];
  e.den = e.h + az * s;
  const double sd = s + e.d;
  e.L = std::log(sd * sd / (2.0 * e.h));  // (s + d)/(s − d), s − d = 2h/(s + d)
  return true;
}

}  // namespace detail::influence_kernel

// Flops per near-field call (quadrilateral; add/sub/mul counted one each): per corner 17 + 1
// sqrt (Q_k − P, two dot products, r_k); per edge 31 + 1 sqrt (edge length) + 2 divisions + 1
// log (+ 5 flops and 1 division where P's foot lies between the edge's ends); set-up and the
// far-field test 25; one atan2. About 220 flops, 8 sqrt, 8-12 div, 4 log, 1 atan2.
// Far field: 30 flops (monopole) + 25 (quadrupole), 1 sqrt, 1 division.
STORESEP_DECL potential_influence potential_at(const panel_geometry& p, const Eigen::Vector3d& point,
                                               double far_field_factor) {
  namespace kernel = detail::influence_kernel;
  const Eigen::Vector3d R = point - p.centroid;
  const double R2 = R.squaredNorm();
  const double reach = far_field_factor * p.diameter;
  potential_influence out;
  if (R2 > reach * reach) {
    // Multipole about the centroid: monopole + quadrupole (the dipole vanishes about c).
    const double X = R.dot(p.tangent_l), Y = R.dot(p.tangent_m), Z = kernel::off_plane(p, R);
    const double inv_R = 1.0 / std::sqrt(R2), inv_R2 = inv_R * inv_R;
    const double inv_R3 = inv_R * inv_R2, inv_R5 = inv_R3 * inv_R2;
    const Eigen::Vector3d& I = p.second_moments;
    const double q = X * X * I.x() + 2.0 * X * Y * I.y() + Y * Y * I.z();
    const double T = I.x() + I.z();
    out.source = -kernel::inv_four_pi * (p.area * inv_R + 0.5 * (3.0 * q - R2 * T) * inv_R5);
    out.doublet = kernel::inv_four_pi * Z * inv_R3 * (p.area + 0.5 * (15.0 * q - 3.0 * R2 * T) * inv_R2 * inv_R2);
    return out;
  }
  const kernel::panel_local_point q = kernel::local_point(p, point);
  const int nc = p.corner_count;
  const double az = std::abs(q.z), z2 = q.z * q.z;
  double sum_aL = 0.0;
  kernel::edge_sums angle;
  kernel::edge_terms e;
  for (int a = 0; a < nc; ++a) {
    const int b = a + 1 == nc ? 0 : a + 1;
    if (!kernel::edge(q, a, b, az, z2, e)) continue;
    // Distance from the foot of P to the edge's line, positive on the panel's side (ν = (dy, −dx)/d).
    const double a_k = (e.dy * q.xi[a] - e.dx * q.eta[a]) / e.d;
    sum_aL += a_k * e.L;
    angle.add(e.den, e.C);
  }
  const double omega = angle.solid_angle(q.z, q.plane_tolerance);
  // ∫ dS/r = Σ a_k L_k − z Ω (Hess & Smith; Katz & Plotkin eq. 10.89 with Ω for the arctangents).
  out.source = -kernel::inv_four_pi * (sum_aL - q.z * omega);
  out.doublet = kernel::inv_four_pi * omega;
  return out;
}

// Flops per near-field call (quadrilateral): per corner 17 + 1 sqrt + 1 division (the shared
// 1/r_k); per edge 37 + 1 sqrt + 3 divisions + 1 log (+ 5 flops and 1 division where P's foot
// lies between the edge's ends); set-up 25; the rotation of both vectors to the global frame
// 36. About 280 flops, 8 sqrt, 16-20 div, 4 log, 1 atan2. Far field ≈ 110 flops, 1 sqrt, 1 div.
STORESEP_DECL velocity_influence velocity_at(const panel_geometry& p, const Eigen::Vector3d& point,
                                             double far_field_factor) {
  namespace kernel = detail::influence_kernel;
  const Eigen::Vector3d R = point - p.centroid;
  const double R2 = R.squaredNorm();
  const double reach = far_field_factor * p.diameter;
  velocity_influence out;
  if (R2 > reach * reach) {
    const double X = R.dot(p.tangent_l), Y = R.dot(p.tangent_m), Z = kernel::off_plane(p, R);
    const double inv_R = 1.0 / std::sqrt(R2), inv_R2 = inv_R * inv_R;
    const double inv_R3 = inv_R * inv_R2, inv_R5 = inv_R3 * inv_R2, inv_R7 = inv_R5 * inv_R2;
    const Eigen::Vector3d& I = p.second_moments;
    const double IRl = I.x() * X + I.y() * Y, IRm = I.y() * X + I.z() * Y;
    const double q = X * IRl + Y * IRm;
    const double T = I.x() + I.z();
    const Eigen::Vector3d IR = IRl * p.tangent_l + IRm * p.tangent_m;
    // ∇(A/R + (3q − R²T)/(2R⁵)) and ∇(A/R³ + (15q − 3R²T)/(2R⁷)); ∇q = 2 I R.
    const double s_quad = 3.0 * q - R2 * T, d_quad = 15.0 * q - 3.0 * R2 * T;
    const Eigen::Vector3d grad_s = (-p.area * inv_R3 - T * inv_R5 - 2.5 * s_quad * inv_R7) * R + 3.0 * inv_R5 * IR;
    const double g = p.area * inv_R3 + 0.5 * d_quad * inv_R7;
    const Eigen::Vector3d grad_g =
        (-3.0 * p.area * inv_R5 - 3.0 * T * inv_R7 - 3.5 * d_quad * inv_R7 * inv_R2) * R + 15.0 * inv_R7 * IR;
    out.source = -kernel::inv_four_pi * grad_s;
    out.doublet = kernel::inv_four_pi * (g * p.normal + Z * grad_g);
    return out;
  }
  const kernel::panel_local_point q = kernel::local_point(p, point);
  const int nc = p.corner_count;
  const double z = q.z, az = std::abs(z), z2 = z * z;
  std::array<double, 4> inv_r{};
  for (int k = 0; k < nc; ++k) inv_r[k] = 1.0 / q.r[k];
  double su = 0.0, sv = 0.0, du = 0.0, dv = 0.0, dw = 0.0;
  kernel::edge_sums angle;
  kernel::edge_terms e;
  for (int a = 0; a < nc; ++a) {
    const int b = a + 1 == nc ? 0 : a + 1;
    if (!kernel::edge(q, a, b, az, z2, e)) continue;
    // Source: ∂/∂x ∫dS/r = −Σ ν_x L_k (Green's theorem in the plane), ν = (dy, −dx)/d.
    const double L_over_d = e.L / e.d;
    su += e.dy * L_over_d;
    sv -= e.dx * L_over_d;
    angle.add(e.den, e.C);
    // Doublet: the vortex ring, Biot–Savart of the edge a → b in the form
    // (q_a × q_b)(r_a + r_b)/(r_a r_b h), q_a × q_b = (z dy, −z dx, C), (r_a + r_b)/(r_a r_b) = 1/r_a + 1/r_b.
    const double f = (inv_r[a] + inv_r[b]) / e.h;
    du += z * e.dy * f;
    dv -= z * e.dx * f;
    dw += e.C * f;
  }
  const double omega = angle.solid_angle(z, q.plane_tolerance);
  out.source = kernel::inv_four_pi * (su * p.tangent_l + sv * p.tangent_m + omega * p.normal);
  out.doublet = -kernel::inv_four_pi * (du * p.tangent_l + dv * p.tangent_m + dw * p.normal);
  return out;
}

}  // namespace storesep::aero::panel
