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
/// right-hand side. Cores: each horseshoe's rational core radius is `core_fraction` × the
/// smaller of its panel's stretched chord and span (`detail/singularity_kernels.hpp`).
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

/// Core radius of panel p's horseshoe in the stretched frame [m].
inline double horseshoe_core_radius(const lattice_panel& p, const gothert_frame& frame,
                                    double core_fraction) {
  const Eigen::Vector3d chord = p.chord * p.chord_direction;
  const double stretched_chord = frame.to_stretched(chord).norm();
  return core_fraction * std::min(stretched_chord, p.width);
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
    double core;
  };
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
                        fuselage_image_point(p.bound_b, centre, a),
                        horseshoe_core_radius(p, frame, core_fraction)});
    }
  }
  h.images = static_cast<Eigen::Index>(images.size());
  h.elements.resize(h.unknowns + h.images);
  h.owner.resize(static_cast<std::size_t>(h.unknowns + h.images));
  h.sign.resize(h.owner.size());
  for (std::size_t j = 0; j < panels.size(); ++j) {
    const lattice_panel& p = panels[j];
    h.elements.set(static_cast<Eigen::Index>(j), frame.to_stretched(p.bound_a),
                   frame.to_stretched(p.bound_b), horseshoe_core_radius(p, frame, core_fraction));
    h.owner[j] = static_cast<int>(j);
    h.sign[j] = 1.0;
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::size_t k = panels.size() + i;
    h.elements.set(static_cast<Eigen::Index>(k), frame.to_stretched(images[i].a),
                   frame.to_stretched(images[i].b), images[i].core);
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
