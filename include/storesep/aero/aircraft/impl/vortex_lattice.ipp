#pragma once
/// @file
/// Definitions of `vortex_lattice.hpp` (the compiled-once form: src/aircraft_*.cpp; see core/config.hpp).

#include "storesep/aero/aircraft/vortex_lattice.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>

namespace storesep::aero::aircraft {

STORESEP_DECL double bound_core_radius(const lattice_panel& p, const gothert_frame& frame,
                                       double core_fraction) {
  const Eigen::Vector3d chord = p.chord * p.chord_direction;
  const double stretched_chord = frame.to_stretched(chord).norm();
  return core_fraction * std::min(stretched_chord, p.width);
}

STORESEP_DECL void join_coincident(const std::vector<Eigen::Vector2d>& points, double tolerance, disjoint_sets& sets) {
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

STORESEP_DECL std::vector<Eigen::Vector2d> leg_core_radii(const std::vector<lattice_panel>& panels, double core_fraction) {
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

STORESEP_DECL Eigen::Vector3d fuselage_image_point(const Eigen::Vector3d& point, const Eigen::Vector3d& centre,
                                                   double a) {
  Eigen::Vector3d d = point - centre;
  d.x() = 0.0;
  const double d2 = std::max(d.squaredNorm(), a * a);  // points inside the body are not imaged inward
  Eigen::Vector3d img = centre + (a * a / d2) * d;
  img.x() = point.x();
  return img;
}

STORESEP_DECL horseshoe_system build_horseshoes(const std::vector<lattice_panel>& panels,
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

STORESEP_DECL Eigen::MatrixXd influence_matrix(const horseshoe_system& h,
                                               const std::vector<lattice_panel>& panels,
                                               const gothert_frame& frame) {
  const Eigen::Index n = h.unknowns;
  Eigen::MatrixXd A(n, n);  // written once, in place: no zero fill, no transposed copy
  // A tile of control points at a time: their rows of normal wash over all elements (columns
  // of `rows`, contiguous per control point), then written into A's columns in runs of `tile`
  // (256 bytes: whole cache lines; `rows` stays in the L2 cache up to 4,000 elements).
  // The tiles are independent (each writes its own rows of A) and shared among all cores
  // (core/parallel_for.hpp: every entry is computed by the same arithmetic whatever the thread
  // count, so A is bit-identical for any count); each thread first-touches the pages it writes.
  constexpr Eigen::Index tile = 32;
  const Eigen::Index tiles = (n + tile - 1) / tile;
  parallel_for(tiles, 0, [&](std::ptrdiff_t first, std::ptrdiff_t last) {
    Eigen::MatrixXd rows(h.elements.padded(), tile);
    for (Eigen::Index i0 = first * tile; i0 < std::min<Eigen::Index>(last * tile, n); i0 += tile) {
      const Eigen::Index m = std::min(tile, n - i0);
      for (Eigen::Index t = 0; t < m; ++t) {
        const lattice_panel& p = panels[static_cast<std::size_t>(i0 + t)];
        detail::normal_wash_row(h.elements, frame.to_stretched(p.control_point),
                                frame.normal_weight(p.normal), rows.col(t).data());
      }
      for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index t = 0; t < m; ++t) A(i0 + t, j) = rows(j, t);
      for (Eigen::Index k = n; k < n + h.images; ++k) {
        const Eigen::Index j = h.owner[static_cast<std::size_t>(k)];
        const double sign = h.sign[static_cast<std::size_t>(k)];
        for (Eigen::Index t = 0; t < m; ++t) A(i0 + t, j) += sign * rows(k, t);
      }
    }
  }, 2);
  return A;
}

}  // namespace storesep::aero::aircraft
