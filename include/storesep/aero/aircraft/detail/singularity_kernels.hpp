#pragma once
/// @file
/// Induced-velocity kernels of the aircraft flowfield's singularities, stored as structures of
/// arrays and evaluated a block of `simd_block` elements at a time with fixed-size Eigen arrays
/// (explicit SIMD for +, ×, ÷ and √; a plain loop would not vectorise √ under -fmath-errno).
/// Arrays are padded to a multiple of the block with harmless elements of zero strength.
/// The kernels and their loops are [[gnu::flatten]]: GCC would leave some of the blocks' Eigen
/// assignments out of line (a call per 8-wide operation, a fifth of the kernels' time).
///
/// All coordinates are in the Göthert-stretched frame (x' = x/β, `compressibility.hpp`).
///
/// Horseshoe vortex (bound segment A→B, trailing legs from A and B to x' = −∞ parallel to −x),
/// unit circulation, Biot–Savart law (Katz & Plotkin, "Low-Speed Aerodynamics", 2nd ed.,
/// ch. 10, straight vortex segment), with r₁ = P − A, r₂ = P − B, r₀ = B − A:
///   q_AB = (r₁×r₂) r₀·(r₁/|r₁| − r₂/|r₂|) / (4π |r₁×r₂|²),
///   q_leg(Q) = (0, r_z, −r_y) (1 − r_x/|r|) / (4π (r_y² + r_z²))   (vorticity along −x, r = P − Q),
///   q = q_AB + q_leg(B) − q_leg(A).
/// Core model (finite velocity on and near every filament): each filament's 1/h² factor, h the
/// distance from the filament's line, is replaced by the rational core h²/(h⁴ + r_c⁴), i.e.
/// 1/|r₁×r₂|² → |r₁×r₂|²/(|r₁×r₂|⁴ + (r_c²|r₀|²)²) and 1/(r_y²+r_z²) → (r_y²+r_z²)/((r_y²+r_z²)² +
/// r_c⁴). The swirl profile becomes v(h) = Γ h³/(2π(h⁴ + r_c⁴)) for a long filament: zero on the
/// filament, a peak Γ 3^{3/4}/(8π r_c) at h = 3^{1/4} r_c, and the singular law outside the core
/// with the relative error (r_c/h)⁴ — the far-field behaviour of the Vatistas n = 2 core
/// (Vatistas, Kozel & Mih, Exp. Fluids 11, 1991), without its square root.
/// Each element has THREE cores: one per trailing leg (A and B) and one for the bound segment,
/// so that the caller can give coincident legs of neighbouring horseshoes identical cores: their
/// circulations then cancel exactly, as for singular filaments (`vortex_lattice.hpp`).
/// Evaluated as q_AB = (r₁×r₂) |r₁×r₂|² (|r₂| r₀·r₁ − |r₁| r₀·r₂) / (4π |r₁||r₂| d_AB) and
/// q_leg = (0, r_z, −r_y) (|r| − r_x) h² / (4π |r| d_leg) with h² = r_y² + r_z² and d the cores'
/// denominators: two square roots and ONE division per pair (the reciprocal of the product of
/// the five denominators, shared); the line kernels below likewise share one reciprocal per pair.

/// Line source of length L from A along unit e, strength density m per unit length (volume
/// flux per length); with ξ₁ = r₁·e, ξ₂ = ξ₁ − L, ρ² = |r₁|² − ξ₁² + δ² (δ a core radius) and
/// R_k = √(ξ_k² + ρ²) (the integral of point sources along the segment):
///   q = m/(4π) [ (1/R₂ − 1/R₁) e + (ξ₁/R₁ − ξ₂/R₂)/ρ² (r₁ − ξ₁ e) ].
///
/// Line doublet of length L along e, doublet density μ (a vector ⊥ e) per unit length,
/// potential φ = (1/4π)∫ μ·R/|R|³ dξ′ (so that far from its ends φ = μ·ρ/(2πρ²), the 2-D
/// doublet); with s running from ξ₂ to ξ₁ and ρ_v = r₁ − ξ₁ e:
///   q = (1/4π) [ μ J₃ − 3 (μ·ρ_v)(ρ_v J₅ + e K₅) ],
///   J₃ = (ξ₁/R₁ − ξ₂/R₂)/ρ²,   J₅ = [s(2s² + 3ρ²)/(3ρ⁴R³)]_{ξ₂}^{ξ₁},   K₅ = (1/R₂³ − 1/R₁³)/3.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>

namespace storesep::aero::aircraft::detail {

inline constexpr Eigen::Index simd_block = 8;
using block_array = Eigen::Array<double, simd_block, 1>;
using block_map = Eigen::Map<const block_array>;

inline Eigen::Index padded_size(Eigen::Index n) {
  return (n + simd_block - 1) / simd_block * simd_block;
}

inline constexpr double inv_4pi = 0.25 / std::numbers::pi;
inline constexpr double third = 1.0 / 3.0;
/// Added to squared distances before a square root so that 0/0 cannot occur at an end point [m²].
inline constexpr double tiny_length2 = 1e-24;

/// Horseshoe vortices (unit circulation kernels; strengths are held by the caller).
struct horseshoe_elements {
  Eigen::ArrayXd ax, ay, az, bx, by, bz, leg_a_core4, leg_b_core4, bound_core4;
  Eigen::Index count = 0;

  void resize(Eigen::Index n) {
    count = n;
    const Eigen::Index m = padded_size(n);
    for (Eigen::ArrayXd* a : {&ax, &ay, &az, &bx, &by, &bz}) a->setZero(m);
    leg_a_core4.setOnes(m);
    leg_b_core4.setOnes(m);
    bound_core4.setOnes(m);
  }
  Eigen::Index padded() const { return ax.size(); }
  /// Element k: bound vortex from a to b (stretched frame); core radii [m] of the trailing leg
  /// from a, of the trailing leg from b and of the bound segment.
  void set(Eigen::Index k, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double leg_a_core,
           double leg_b_core, double bound_core) {
    ax[k] = a.x(), ay[k] = a.y(), az[k] = a.z();
    bx[k] = b.x(), by[k] = b.y(), bz[k] = b.z();
    leg_a_core4[k] = std::pow(leg_a_core, 4);
    leg_b_core4[k] = std::pow(leg_b_core, 4);
    const double rc2 = bound_core * bound_core;
    const double l2 = (b - a).squaredNorm();
    bound_core4[k] = (rc2 * l2) * (rc2 * l2);
  }

  /// Velocities of unit-circulation elements k..k+block−1 at point p.
  [[gnu::flatten]] void block(Eigen::Index k, double px, double py, double pz, block_array& qx, block_array& qy,
             block_array& qz) const {
    const block_array r1x = px - block_map(ax.data() + k), r1y = py - block_map(ay.data() + k),
                      r1z = pz - block_map(az.data() + k);
    const block_array r2x = px - block_map(bx.data() + k), r2y = py - block_map(by.data() + k),
                      r2z = pz - block_map(bz.data() + k);
    const block_array h1 = r1y.square() + r1z.square(), h2 = r2y.square() + r2z.square();
    const block_array s1 = (h1 + r1x.square() + tiny_length2).sqrt();  // |r1|
    const block_array s2 = (h2 + r2x.square() + tiny_length2).sqrt();  // |r2|
    // bound segment: r0 = r1 - r2 = B - A
    const block_array cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z,
                      cz = r1x * r2y - r1y * r2x;
    const block_array c2 = cx.square() + cy.square() + cz.square();
    const block_array r0x = r1x - r2x, r0y = r1y - r2y, r0z = r1z - r2z;
    // |r1||r2| r0·(r1/|r1| − r2/|r2|)
    const block_array along = (r0x * r1x + r0y * r1y + r0z * r1z) * s2 - (r0x * r2x + r0y * r2y + r0z * r2z) * s1;
    // the cores' denominators: bound segment, leg from A, leg from B
    const block_array db = c2.square() + block_map(bound_core4.data() + k);
    const block_array da = h1.square() + block_map(leg_a_core4.data() + k);
    const block_array dB = h2.square() + block_map(leg_b_core4.data() + k);
    // one reciprocal for the five denominators |r1|, |r2|, db, da, dB: their product grows as
    // |r|^18 and is bounded below by |r| ≥ 1e-12 m and the cores' r_c^4 and (r_c|r0|)^4, so it
    // stays far inside the double range (1e-308..1e308) for lattices in metres
    const block_array legs = da * dB;
    const block_array t = inv_4pi / ((s1 * s2) * (legs * db));
    const block_array t_db = t * db;
    const block_array kb = along * c2 * (t * legs);          // inv_4pi r0·(r1/|r1| − r2/|r2|) c2/db
    // trailing legs (vorticity along -x from B, along +x into A): inv_4pi (1 − r_x/|r|) h/d
    const block_array ka = (s1 - r1x) * h1 * (t_db * s2 * dB);
    const block_array kB = (s2 - r2x) * h2 * (t_db * s1 * da);
    qx = kb * cx;
    qy = kb * cy + kB * r2z - ka * r1z;
    qz = kb * cz - kB * r2y + ka * r1y;
  }
};

/// The geometry shared by line sources and line doublets: straight segments from a along unit
/// e of length L, with a core radius δ; padded to whole blocks with harmless unit segments.
struct line_segments {
  Eigen::ArrayXd ax, ay, az, ex, ey, ez, length, core2;
  Eigen::Index count = 0;

  void resize(Eigen::Index n) {
    count = n;
    const Eigen::Index m = padded_size(n);
    for (Eigen::ArrayXd* a : {&ax, &ay, &az, &ey, &ez}) a->setZero(m);
    ex.setOnes(m);
    length.setOnes(m);
    core2.setOnes(m);
  }
  Eigen::Index padded() const { return ax.size(); }
  /// Element k from a to b (stretched frame), core radius δ [m].
  void set(Eigen::Index k, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double core_radius) {
    const Eigen::Vector3d d = b - a;
    const double L = d.norm();
    ax[k] = a.x(), ay[k] = a.y(), az[k] = a.z();
    ex[k] = d.x() / L, ey[k] = d.y() / L, ez[k] = d.z() / L;
    length[k] = L;
    core2[k] = core_radius * core_radius;
  }
};

/// Straight line sources of constant strength density (unit-strength kernels).
struct line_source_elements : line_segments {

  [[gnu::flatten]] void block(Eigen::Index k, double px, double py, double pz, block_array& qx, block_array& qy,
             block_array& qz) const {
    const block_array r1x = px - block_map(ax.data() + k), r1y = py - block_map(ay.data() + k),
                      r1z = pz - block_map(az.data() + k);
    const block_array exk = block_map(ex.data() + k), eyk = block_map(ey.data() + k),
                      ezk = block_map(ez.data() + k);
    const block_array xi1 = r1x * exk + r1y * eyk + r1z * ezk;
    const block_array xi2 = xi1 - block_map(length.data() + k);
    const block_array rvx = r1x - xi1 * exk, rvy = r1y - xi1 * eyk, rvz = r1z - xi1 * ezk;
    const block_array rho2 = rvx.square() + rvy.square() + rvz.square() + block_map(core2.data() + k);
    const block_array R1 = (xi1.square() + rho2).sqrt(), R2 = (xi2.square() + rho2).sqrt();
    const block_array t = 1.0 / (R1 * R2 * rho2);  // one reciprocal for 1/R1, 1/R2, 1/rho2
    const block_array inv1 = t * R2 * rho2, inv2 = t * R1 * rho2, inv_rho2 = t * R1 * R2;
    const block_array axial = inv_4pi * (inv2 - inv1);
    const block_array radial = inv_4pi * (xi1 * inv1 - xi2 * inv2) * inv_rho2;
    qx = axial * exk + radial * rvx;
    qy = axial * eyk + radial * rvy;
    qz = axial * ezk + radial * rvz;
  }
};

/// Straight line doublets with a doublet-density vector μ ⊥ e per element (held here, since a
/// doublet's strength has two components).
struct line_doublet_elements : line_segments {
  Eigen::ArrayXd mux, muy, muz;

  void resize(Eigen::Index n) {
    line_segments::resize(n);
    for (Eigen::ArrayXd* a : {&mux, &muy, &muz}) a->setZero(padded());
  }

  /// Velocities of elements k..k+block−1 with their own strengths μ at point p.
  [[gnu::flatten]] void block(Eigen::Index k, double px, double py, double pz, block_array& qx, block_array& qy,
             block_array& qz) const {
    const block_array r1x = px - block_map(ax.data() + k), r1y = py - block_map(ay.data() + k),
                      r1z = pz - block_map(az.data() + k);
    const block_array exk = block_map(ex.data() + k), eyk = block_map(ey.data() + k),
                      ezk = block_map(ez.data() + k);
    const block_array xi1 = r1x * exk + r1y * eyk + r1z * ezk;
    const block_array xi2 = xi1 - block_map(length.data() + k);
    const block_array rvx = r1x - xi1 * exk, rvy = r1y - xi1 * eyk, rvz = r1z - xi1 * ezk;
    const block_array rho2 = rvx.square() + rvy.square() + rvz.square() + block_map(core2.data() + k);
    const block_array R1 = (xi1.square() + rho2).sqrt(), R2 = (xi2.square() + rho2).sqrt();
    const block_array t = 1.0 / (R1 * R2 * rho2);  // one reciprocal for 1/R1, 1/R2, 1/rho2
    const block_array inv1 = t * R2 * rho2, inv2 = t * R1 * rho2, inv_rho2 = t * R1 * R2;
    const block_array inv1_3 = inv1 * inv1 * inv1, inv2_3 = inv2 * inv2 * inv2;
    const block_array j3 = (xi1 * inv1 - xi2 * inv2) * inv_rho2;
    const block_array j5 = (xi1 * (2.0 * xi1.square() + 3.0 * rho2) * inv1_3 -
                            xi2 * (2.0 * xi2.square() + 3.0 * rho2) * inv2_3) *
                           (inv_rho2 * inv_rho2 * third);
    const block_array k5 = (inv2_3 - inv1_3) * third;
    const block_array mx = block_map(mux.data() + k), my = block_map(muy.data() + k),
                      mz = block_map(muz.data() + k);
    const block_array mdot = 3.0 * (mx * rvx + my * rvy + mz * rvz);
    qx = inv_4pi * (mx * j3 - mdot * (rvx * j5 + exk * k5));
    qy = inv_4pi * (my * j3 - mdot * (rvy * j5 + eyk * k5));
    qz = inv_4pi * (mz * j3 - mdot * (rvz * j5 + ezk * k5));
  }
};

/// Σ_k g_k q_k(p) for elements with unit kernels and strengths g (padded to the block).
template <class Elements>
[[gnu::flatten]] Eigen::Vector3d induced_velocity(const Elements& e, const Eigen::ArrayXd& strength,
                                 const Eigen::Vector3d& p) {
  block_array su = block_array::Zero(), sv = block_array::Zero(), sw = block_array::Zero();
  block_array qx, qy, qz;
  for (Eigen::Index k = 0; k < e.padded(); k += simd_block) {
    e.block(k, p.x(), p.y(), p.z(), qx, qy, qz);
    const block_array g = block_map(strength.data() + k);
    su += g * qx;
    sv += g * qy;
    sw += g * qz;
  }
  return {su.sum(), sv.sum(), sw.sum()};
}

/// The three sums Σ_k g_{c,k} q_k(p), c = 0, 1, 2 (columns of the result), in one pass over the
/// kernels: column c holds the sums of induced_velocity(e, g[c], p), in the same order.
template <class Elements>
[[gnu::flatten]] Eigen::Matrix3d induced_velocities(const Elements& e, const std::array<Eigen::ArrayXd, 3>& g,
                                   const Eigen::Vector3d& p) {
  std::array<block_array, 9> s;  // s[3c + axis]
  for (block_array& a : s) a.setZero();
  block_array qx, qy, qz;
  for (Eigen::Index k = 0; k < e.padded(); k += simd_block) {
    e.block(k, p.x(), p.y(), p.z(), qx, qy, qz);
    for (std::size_t c = 0; c < 3; ++c) {
      const block_array gc = block_map(g[c].data() + k);
      s[3 * c] += gc * qx;
      s[3 * c + 1] += gc * qy;
      s[3 * c + 2] += gc * qz;
    }
  }
  Eigen::Matrix3d out;
  for (Eigen::Index c = 0; c < 3; ++c)
    for (Eigen::Index axis = 0; axis < 3; ++axis) out(axis, c) = s[std::size_t(3 * c + axis)].sum();
  return out;
}

/// Σ_k q_k(p) for line doublets (strengths inside the elements).
[[gnu::flatten]] inline Eigen::Vector3d induced_velocity(const line_doublet_elements& e, const Eigen::Vector3d& p) {
  block_array su = block_array::Zero(), sv = block_array::Zero(), sw = block_array::Zero();
  block_array qx, qy, qz;
  for (Eigen::Index k = 0; k < e.padded(); k += simd_block) {
    e.block(k, p.x(), p.y(), p.z(), qx, qy, qz);
    su += qx;
    sv += qy;
    sw += qz;
  }
  return {su.sum(), sv.sum(), sw.sum()};
}

/// out[k] = w · q_k(p) for every (unit-strength) element: one row of an influence matrix, with
/// w the (compressibility-scaled) normal of the control point. `out` holds `e.padded()` values.
template <class Elements>
[[gnu::flatten]] void normal_wash_row(const Elements& e, const Eigen::Vector3d& p, const Eigen::Vector3d& w,
                     double* out) {
  block_array qx, qy, qz;
  for (Eigen::Index k = 0; k < e.padded(); k += simd_block) {
    e.block(k, p.x(), p.y(), p.z(), qx, qy, qz);
    Eigen::Map<block_array>(out + k) = w.x() * qx + w.y() * qy + w.z() * qz;
  }
}

}  // namespace storesep::aero::aircraft::detail
