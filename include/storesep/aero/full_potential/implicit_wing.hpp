#pragma once
/// @file
/// Issue 11 stage 2 (lifting bodies): a thick, straight-tapered, swept wing as an `implicit_body`
/// for the cut cells of the field box, and its flat wake sheet (wake_sheet.hpp), in the solver's
/// frame: U∞ = 1 along +x, y spanwise (the half wing y ≥ 0 beside the symmetry plane, mirrored
/// in |y|), z up, dihedral 0.
///
/// Planform: root chord c_r, tip chord c_t, semispan b, leading-edge sweep Λ; the unrotated root
/// leading edge at `root_leading_edge` (y = 0). Section: a symmetric `geometry::airfoil_section`
/// thickness form (NACA 4-digit with the closed trailing edge, 64A, ...; its camber is not
/// used), z_t(s) c at chord fraction s, linear in y between root and tip chords.
///
/// Incidence: the freestream stays +x (the solver's frame) and each span station is rotated
/// nose-up by α about its own trailing edge, so the whole trailing edge lies in the plane
/// z = root_leading_edge.z, the wake sheet's plane (a node plane of the grid). For an unswept
/// trailing edge that is the wing rotated rigidly; for a swept one it adds a shear of the
/// sections in z of sin α Δx_te (a dihedral-like 1° on the ONERA M6 at 3°), whose effect on the
/// lift is O(α² ) — documented, not corrected. The planform area is the unrotated one
/// (the projected chord is c cos α: a 6e-4 relative difference at 2°).
///
/// Level function (implicit_body's contract, |level| ≤ the distance to the surface): at a point,
/// the section coordinates are n (normal to the chord line) and u (the chordwise distance
/// outside [0, c], 0 over the chord), T = c z_t(s) the half-thickness; then
///   ℓ = (n² + u² − T²) / (√(n² + u²) + √(T² + (ε c)²)),  ε = 0.02,
/// which is ≈ |n| − T near the surface and ≈ the distance far from it, with a bounded gradient
/// (T² and T dT/ds are finite at the nose where z_t ∝ √s). ℓ is divided by G, the largest
/// |∇ℓ| sampled on a lattice over the wing's box (48 × 24 × 24 central differences) times a
/// 1.25 margin, so |∇level| ≤ 1 there; beyond the box ℓ/G keeps the same bound (ℓ is
/// 1-Lipschitz in (n, u) far out). The tip is a flat cut: level = max(ℓ/G, |y| − b) (the
/// intersection of the extruded section with the half-space; the max of two such functions keeps
/// the contract).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "storesep/aero/full_potential/implicit_body.hpp"
#include "storesep/aero/full_potential/wake_sheet.hpp"
#include "storesep/core/error.hpp"
#include "storesep/geometry/airfoil_section.hpp"

namespace storesep::aero::full_potential {

struct wing_settings {
  double root_chord = 1.0, tip_chord = 1.0;  ///< [m]
  double semispan = 2.5;                     ///< [m]
  double leading_edge_sweep = 0.0;           ///< Λ [rad]
  geometry::airfoil_section section = geometry::airfoil_section::naca_four_digit(0.0, 0.4, 0.12);
  double incidence = 0.0;                    ///< α [rad], nose up
  Eigen::Vector3d root_leading_edge = Eigen::Vector3d::Zero();  ///< unrotated, y = 0 [m]

  void validate(const std::string& path) const {
    require(root_chord > 0.0 && std::isfinite(root_chord), path + ".root_chord", root_chord, "a positive chord [m]");
    require(tip_chord > 0.0 && tip_chord <= 2.0 * root_chord, path + ".tip_chord", tip_chord,
            "a positive chord [m], at most twice the root chord");
    require(semispan > 0.0 && std::isfinite(semispan), path + ".semispan", semispan, "a positive semispan [m]");
    require(std::abs(leading_edge_sweep) < 1.3, path + ".leading_edge_sweep", leading_edge_sweep, "|Λ| < 1.3 rad");
    require(std::abs(incidence) < 0.35, path + ".incidence", incidence, "|α| < 0.35 rad (20°)");
    require(section.thickness_ratio > 0.0 && section.thickness_ratio <= 0.3, path + ".section.thickness_ratio",
            section.thickness_ratio, "in (0, 0.3] (a thick section; the flat plate has no interior)");
    require(root_leading_edge.y() == 0.0, path + ".root_leading_edge.y", root_leading_edge.y(), "0 (the symmetry plane)");
    section.validate(path + ".section");
  }
};

class implicit_wing {
 public:
  explicit implicit_wing(const wing_settings& s) : s_(s) {
    s.validate("wing");
    const double tan_sweep = std::tan(s.leading_edge_sweep);
    const double t = s.section.thickness_ratio, ca = std::cos(s.incidence), sa = std::sin(s.incidence);
    const Eigen::Vector3d o = s.root_leading_edge;
    // The wing's box: the rotated leading and trailing edges of root and tip, padded by the
    // thickness and 1 % of the root chord.
    const double pad = (0.5 * t + 0.01) * s.root_chord;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (double y : {0.0, s.semispan}) {
      const double c = chord(y), xte = o.x() + y * tan_sweep + c;
      for (const Eigen::Vector3d& p : {Eigen::Vector3d(xte, y, o.z()), Eigen::Vector3d(xte - c * ca, y, o.z() + c * sa)}) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    lo -= Eigen::Vector3d(pad, 0.0, pad);
    hi += Eigen::Vector3d(pad, 0.0, pad);
    lo.y() = -s.semispan - 0.01 * s.root_chord;
    hi.y() = s.semispan + 0.01 * s.root_chord;
    lower_ = lo;
    upper_ = hi;
    auto data = std::make_shared<shape>(shape{s, tan_sweep, ca, sa, 1.0});
    // G: the largest sampled |∇ℓ| over the box (widened by half a root chord), with a margin.
    const Eigen::Vector3d a = lo - Eigen::Vector3d(0.5, 0.0, 0.5) * s.root_chord, b = hi + Eigen::Vector3d(0.5, 0.0, 0.5) * s.root_chord;
    const double e = 1e-7 * s.root_chord;
    double g_max = 1.0;
    for (int k = 0; k <= 24; ++k)
      for (int j = 0; j <= 24; ++j)
        for (int i = 0; i <= 48; ++i) {
          const Eigen::Vector3d p(a.x() + (b.x() - a.x()) * i / 48.0, s.semispan * j / 24.0, a.z() + (b.z() - a.z()) * k / 24.0);
          Eigen::Vector3d grad;
          for (int d = 0; d < 3; ++d) {
            Eigen::Vector3d p1 = p, p2 = p;
            p1[d] += e;
            p2[d] -= e;
            grad[d] = (data->section_level(p1) - data->section_level(p2)) / (2.0 * e);
          }
          g_max = std::max(g_max, grad.norm());
        }
    data->scale = 1.0 / (1.25 * g_max);
    shape_ = data;
  }

  const wing_settings& settings() const { return s_; }
  double chord(double y) const { return s_.root_chord + (s_.tip_chord - s_.root_chord) * std::abs(y) / s_.semispan; }
  /// The half wing's planform area b (c_r + c_t)/2 [m²] (the loads' reference).
  double half_area() const { return 0.5 * s_.semispan * (s_.root_chord + s_.tip_chord); }
  /// The level-function scale 1/G (diagnostics).
  double level_scale() const { return shape_->scale; }

  implicit_body body() const {
    auto data = shape_;
    return {"wing", [data](const Eigen::Vector3d& p) { return data->level(p); }, lower_, upper_};
  }

  /// The flat wake from the trailing edge, with the chord lines of root and tip.
  wake_sheet wake() const {
    wake_sheet w;
    w.z = s_.root_leading_edge.z();
    w.tip = s_.semispan;
    for (double y : {0.0, s_.semispan}) {
      const double c = chord(y), xte = s_.root_leading_edge.x() + y * std::tan(s_.leading_edge_sweep) + c;
      w.stations.push_back({y, xte - c * std::cos(s_.incidence), w.z + c * std::sin(s_.incidence), xte});
    }
    return w;
  }

 private:
  struct shape {
    wing_settings s;
    double tan_sweep, ca, sa, scale;

    double section_level(const Eigen::Vector3d& p) const {
      const double y = std::min(std::abs(p.y()), s.semispan);
      const double c = s.root_chord + (s.tip_chord - s.root_chord) * y / s.semispan;
      const double xte = s.root_leading_edge.x() + y * tan_sweep + c;
      const double dx = p.x() - xte, dz = p.z() - s.root_leading_edge.z();
      const double along = dx * ca - dz * sa;  // from the trailing edge towards it: −c … 0 on the chord
      const double n = dx * sa + dz * ca;
      const double frac = 1.0 + along / c;
      const double u = frac < 0.0 ? -frac * c : (frac > 1.0 ? (frac - 1.0) * c : 0.0);
      const double half = (frac >= 0.0 && frac <= 1.0) ? c * s.section.thickness.half_thickness(frac, s.section.thickness_ratio) : 0.0;
      const double r = std::sqrt(n * n + u * u), eps = 0.02 * c;
      return (r * r - half * half) / (r + std::sqrt(half * half + eps * eps));
    }
    double level(const Eigen::Vector3d& p) const {
      return std::max(scale * section_level(p), std::abs(p.y()) - s.semispan);
    }
  };

  wing_settings s_;
  Eigen::Vector3d lower_, upper_;
  std::shared_ptr<const shape> shape_;
};

}  // namespace storesep::aero::full_potential
