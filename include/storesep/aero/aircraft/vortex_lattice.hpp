#pragma once
/// @file
/// The vortex lattice of the wing and pylon (report 002, "Wing-Pylon": "the elementary vortex
/// strengths ... are obtained from the solution to a set of simultaneous equations that result
/// from applying the flow tangency conditions at control points").
///
/// Horseshoe vortices, one per panel (`lattice_mesh.hpp`), unknown circulations Γ_j. All
/// surfaces (wing and pylon, both sides) are in one system, so the wing–pylon interference is
/// complete. The influence matrix
///   A_ij = w_i · q_j(P_i),   w_i = (n_x/β, n_y, n_z)_i      (`compressibility.hpp`)
/// is assembled in the Göthert-stretched frame and depends on the geometry and the Mach number
/// only: it is LU-factorised once per Mach number; every flight condition (V∞, α, β) is a new
/// right-hand side.
///
/// Cores (rational, `detail/singularity_kernels.hpp`; relative error (r_c/h)⁴ at distance h):
///  - trailing legs: one core per spanwise NODE LINE, r_c = core_fraction × the smallest y–z
///    width of all strips that share the line (both neighbours, every row, every surface and
///    side whose legs coincide with it: the pylon root on the wing, the two roots of a mirrored
///    wing). Coincident legs of neighbouring horseshoes then have identical kernels, so their
///    circulations Γ_k − Γ_{k+1} cancel exactly as for singular filaments. (With a core per
///    PANEL, a narrow strip's control point sat inside the wide neighbour's core; the
///    uncancelled difference of the two cores is a velocity ∝ Γ, not ∝ ΔΓ: −7 % lift slope on a
///    cosine-spaced 16×40 clipped delta, growing with refinement.) A control point is at least
///    half its strip's width h from any leg, the leg core at most f × that width: the leg's
///    velocity there is off by (r_c/h)⁴ ≤ (2f)⁴ = 1.6e-3 at f = 0.1 (1.6e-7 at f = 0.01);
///  - bound segment: core_fraction × the smaller of its panel's stretched chord and span (no
///    bound segment coincides with another; the nearest control point is half a chord away).
/// Images of wing horseshoes keep their originals' cores (coincident image legs again share one).
///
/// Wing–fuselage interference by images (report 002, "Wing-Fuselage Interference"): for a
/// circular fuselage whose axis is parallel to x_A, each wing horseshoe (kind `wing`, both
/// sides) gets an image horseshoe of circulation −Γ_j whose ends are the ends' inverse points
/// in the fuselage cross-section at the bound vortex's station, y–z offset d → (a²/|d|²) d
/// (Milne-Thomson circle theorem for the trailing legs). Implemented: one fuselage, wing
/// horseshoes. Not implemented: images of pylon vortices or of thickness sources, and
/// noncircular fuselages (report 002's equivalence-rule method).

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <vector>

#include "storesep/aero/aircraft/compressibility.hpp"
#include "storesep/aero/aircraft/detail/singularity_kernels.hpp"
#include "storesep/aero/aircraft/lattice_mesh.hpp"
#include "storesep/geometry/lifting_surface.hpp"
#include "storesep/geometry/placed_body.hpp"

namespace storesep::aero::aircraft {

/// Horseshoe elements (stretched) and their map to the unknown circulations.
struct horseshoe_system {
  detail::horseshoe_elements elements;
  std::vector<int> owner;     ///< unknown j of element k
  std::vector<double> sign;   ///< +1 for a panel's own horseshoe, −1 for an image
  Eigen::Index unknowns = 0;  ///< = number of panels
  Eigen::Index images = 0;    ///< number of image elements (after the panels' own)
};

/// Core radius of panel p's bound vortex in the stretched frame [m].
inline double bound_core_radius(const lattice_panel& p, const gothert_frame& frame,
                                double core_fraction) {
  const Eigen::Vector3d chord = p.chord * p.chord_direction;
  const double stretched_chord = frame.to_stretched(chord).norm();
  return core_fraction * std::min(stretched_chord, p.width);
}

/// Disjoint sets (union–find) over indices 0..n−1; the representative is the smallest index.
struct disjoint_sets {
  std::vector<int> parent;
  explicit disjoint_sets(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
  }
  int find(int i) {
    while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
  }
};

/// Joins the points of the y–z plane that lie within `tolerance` [m] of each other (sort by y).
inline void join_coincident(const std::vector<Eigen::Vector2d>& points, double tolerance, disjoint_sets& sets) {
  std::vector<int> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return points[std::size_t(a)].x() < points[std::size_t(b)].x(); });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const Eigen::Vector2d& p = points[std::size_t(order[i])];
      const Eigen::Vector2d& q = points[std::size_t(order[j])];
      if (q.x() - p.x() > tolerance) break;
      if ((q - p).norm() <= tolerance) sets.join(order[i], order[j]);
    }
}

/// Trailing-leg core radii [m] of the A and B ends of every panel (see the file comment): one
/// value per node line, f × the smallest y–z strip width among the strips meeting on the line.
inline std::vector<Eigen::Vector2d> leg_core_radii(const std::vector<lattice_panel>& panels, double core_fraction) {
  const std::size_t n = panels.size();
  // ends 2j (A) and 2j+1 (B): the same node line if same (surface, side, node index) ...
  std::vector<Eigen::Vector2d> yz(2 * n);
  std::vector<double> width(n);
  std::vector<std::array<int, 3>> key(2 * n);
  double extent = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const lattice_panel& p = panels[j];
    yz[2 * j] = {p.bound_a.y(), p.bound_a.z()};
    yz[2 * j + 1] = {p.bound_b.y(), p.bound_b.z()};
    width[j] = (yz[2 * j + 1] - yz[2 * j]).norm();
    extent = std::max({extent, yz[2 * j].cwiseAbs().maxCoeff(), yz[2 * j + 1].cwiseAbs().maxCoeff()});
    const int side = p.mirrored ? 1 : 0;  // mirrored panels run tip → root (A ↔ B)
    key[2 * j] = {p.surface, side, p.column + side};
    key[2 * j + 1] = {p.surface, side, p.column + 1 - side};
  }
  // ... or if they coincide in the y–z plane (other surfaces, the other side)
  disjoint_sets lines(2 * n);
  join_coincident(yz, 1e-7 * std::max(extent, 1e-3), lines);
  std::map<std::array<int, 3>, int> first_end;
  for (std::size_t i = 0; i < 2 * n; ++i) {
    auto [it, fresh] = first_end.emplace(key[i], static_cast<int>(i));
    if (!fresh) lines.join(it->second, static_cast<int>(i));
  }
  std::vector<double> smallest(2 * n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < 2 * n; ++i) {
    double& w = smallest[std::size_t(lines.find(static_cast<int>(i)))];
    w = std::min(w, width[i / 2]);
  }
  const auto core = [&](std::size_t i) { return core_fraction * smallest[std::size_t(lines.find(static_cast<int>(i)))]; };
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t j = 0; j < n; ++j) out[j] = Eigen::Vector2d(core(2 * j), core(2 * j + 1));
  return out;
}

/// Inverse point of `point` in the circle of radius `a` around the axis through `centre`
/// (axis ∥ x): the y–z offset d becomes (a²/|d|²) d; x is kept.
inline Eigen::Vector3d fuselage_image_point(const Eigen::Vector3d& point, const Eigen::Vector3d& centre,
                                            double a) {
  Eigen::Vector3d d = point - centre;
  d.x() = 0.0;
  const double d2 = std::max(d.squaredNorm(), a * a);  // points inside the body are not imaged inward
  Eigen::Vector3d img = centre + (a * a / d2) * d;
  img.x() = point.x();
  return img;
}

/// Builds the horseshoes of `panels` and, when `fuselage` is given (axis ∥ x_A), the images of
/// the wing horseshoes whose bound-vortex station lies on the fuselage.
inline horseshoe_system build_horseshoes(const std::vector<lattice_panel>& panels,
                                         const std::vector<geometry::lifting_surface>& surfaces,
                                         const geometry::placed_body* fuselage,
                                         const gothert_frame& frame, double core_fraction) {
  horseshoe_system h;
  h.unknowns = static_cast<Eigen::Index>(panels.size());
  struct image_spec {
    int owner;
    Eigen::Vector3d a, b;
  };
  const std::vector<Eigen::Vector2d> leg_core = leg_core_radii(panels, core_fraction);
  std::vector<image_spec> images;
  if (fuselage != nullptr) {
    for (std::size_t j = 0; j < panels.size(); ++j) {
      const lattice_panel& p = panels[j];
      if (surfaces[static_cast<std::size_t>(p.surface)].kind != geometry::surface_kind::wing) continue;
      const double x_mid = 0.5 * (p.bound_a.x() + p.bound_b.x());
      const double station = fuselage->nose_A.x() - x_mid;
      const double a = fuselage->shape.radius(station);
      if (a <= 0.0) continue;
      const Eigen::Vector3d centre = fuselage->nose_A;
      images.push_back({static_cast<int>(j), fuselage_image_point(p.bound_a, centre, a),
                        fuselage_image_point(p.bound_b, centre, a)});
    }
  }
  h.images = static_cast<Eigen::Index>(images.size());
  h.elements.resize(h.unknowns + h.images);
  h.owner.resize(static_cast<std::size_t>(h.unknowns + h.images));
  h.sign.resize(h.owner.size());
  for (std::size_t j = 0; j < panels.size(); ++j) {
    const lattice_panel& p = panels[j];
    h.elements.set(static_cast<Eigen::Index>(j), frame.to_stretched(p.bound_a), frame.to_stretched(p.bound_b),
                   leg_core[j].x(), leg_core[j].y(), bound_core_radius(p, frame, core_fraction));
    h.owner[j] = static_cast<int>(j);
    h.sign[j] = 1.0;
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::size_t k = panels.size() + i;
    const std::size_t j = static_cast<std::size_t>(images[i].owner);
    h.elements.set(static_cast<Eigen::Index>(k), frame.to_stretched(images[i].a), frame.to_stretched(images[i].b),
                   leg_core[j].x(), leg_core[j].y(), bound_core_radius(panels[j], frame, core_fraction));
    h.owner[k] = images[i].owner;
    h.sign[k] = -1.0;
  }
  return h;
}

/// A_ij = w_i · Σ_{k: owner k = j} sign_k q_k(P_i), the normal velocity at control point i per
/// unit Γ_j (physical, i.e. with the Göthert weights).
inline Eigen::MatrixXd influence_matrix(const horseshoe_system& h,
                                        const std::vector<lattice_panel>& panels,
                                        const gothert_frame& frame) {
  const Eigen::Index n = h.unknowns;
  Eigen::MatrixXd At(n, n);  // column i = row i of A (column-major fill)
  Eigen::VectorXd row(h.elements.padded());
  for (Eigen::Index i = 0; i < n; ++i) {
    const lattice_panel& p = panels[static_cast<std::size_t>(i)];
    detail::normal_wash_row(h.elements, frame.to_stretched(p.control_point),
                            frame.normal_weight(p.normal), row.data());
    At.col(i) = row.head(n);
    for (Eigen::Index k = n; k < n + h.images; ++k)
      At(h.owner[static_cast<std::size_t>(k)], i) += h.sign[static_cast<std::size_t>(k)] * row[k];
  }
  return At.transpose();
}

}  // namespace storesep::aero::aircraft
