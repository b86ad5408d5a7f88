#pragma once
// Meshes written for the panel-method solver's validations (panel_method.hpp), independent of
// aero/panel/paneling.hpp: a body of revolution with pole fans and a straight-tapered thick
// (NACA 00xx, closed trailing edge) or thin wing, both sides joined at y = 0. The corners
// follow surface_mesh.hpp's convention (counter-clockwise seen from the fluid; each wing strip
// sheds one trailing-edge segment; neighbours −1 across the trailing edge).

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "storesep/aero/panel/surface_mesh.hpp"

namespace storesep::test::solver_meshes {

using namespace storesep::aero::panel;

/// neighbours[i][k] from the shared edges (every edge shared by at most two panels).
inline void connect(surface_mesh& m) {
  std::map<std::pair<int, int>, std::pair<int, int>> first;
  m.neighbours.assign(m.panels.size(), {-1, -1, -1, -1});
  for (int i = 0; i < static_cast<int>(m.panels.size()); ++i) {
    const int n = m.panels[i][3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const int a = m.panels[i][k], b = m.panels[i][(k + 1) % n];
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = first.find(key);
      if (it == first.end()) {
        first[key] = {i, k};
      } else {
        m.neighbours[i][k] = it->second.first;
        m.neighbours[it->second.first][it->second.second] = i;
      }
    }
  }
}

/// Body of revolution about the x axis through `centre`: stations x (increasing), radii r
/// (0 at a pole: a triangle fan), `circumferential` panels around (angles 2πk/n from +y).
inline surface_mesh revolution(const std::vector<double>& x, const std::vector<double>& r, int circumferential,
                               const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(), bool on_store = false) {
  surface_mesh m;
  std::vector<std::vector<int>> ring(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) {
    if (r[s] == 0.0) {
      ring[s].assign(static_cast<std::size_t>(circumferential), static_cast<int>(m.vertices.size()));
      m.vertices.push_back(centre + Eigen::Vector3d(x[s], 0.0, 0.0));
      continue;
    }
    for (int k = 0; k < circumferential; ++k) {
      const double p = 2.0 * std::numbers::pi * k / circumferential;
      ring[s].push_back(static_cast<int>(m.vertices.size()));
      m.vertices.push_back(centre + Eigen::Vector3d(x[s], r[s] * std::cos(p), r[s] * std::sin(p)));
    }
  }
  for (std::size_t s = 0; s + 1 < x.size(); ++s)
    for (int k = 0; k < circumferential; ++k) {
      const std::size_t k0 = static_cast<std::size_t>(k), k1 = static_cast<std::size_t>((k + 1) % circumferential);
      const int a = ring[s][k0], b = ring[s][k1], c = ring[s + 1][k1], d = ring[s + 1][k0];
      if (r[s] == 0.0) m.panels.push_back({a, c, d, -1});
      else if (r[s + 1] == 0.0) m.panels.push_back({a, b, c, -1});
      else m.panels.push_back({a, b, c, d});
    }
  component body;
  body.name = "body";
  body.role = on_store ? component_role::store_body : component_role::fuselage;
  body.on_store = on_store;
  body.panel_count = static_cast<int>(m.panels.size());
  body.vertex_count = static_cast<int>(m.vertices.size());
  m.components.push_back(body);
  connect(m);
  return m;
}

/// Prolate spheroid of semi-axes a (along x) and b: stations −a cos θ, θ uniform (clustered at the poles).
inline surface_mesh spheroid(double a, double b, int axial, int circumferential,
                             const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(), bool on_store = false) {
  std::vector<double> x, r;
  for (int k = 0; k <= axial; ++k) {
    const double t = std::numbers::pi * k / axial;
    x.push_back(-a * std::cos(t));
    r.push_back(k == 0 || k == axial ? 0.0 : b * std::sin(t));
  }
  return revolution(x, r, circumferential, centre, on_store);
}

/// A straight-tapered wing, leading edge at x = −tan Λ |y| (root leading edge at the origin),
/// chords from c_root to c_tip over the semispan s, NACA 00xx of thickness ratio `tc` with a
/// closed trailing edge (tc = 0: a thin doublet sheet), `chordwise` cosine panels per side,
/// `spanwise` cosine panels per half span; flat tip caps on a thick wing.
inline surface_mesh wing(double c_root, double c_tip, double s, double sweep, double tc, int chordwise, int spanwise) {
  surface_mesh m;
  const bool thin = tc == 0.0;
  auto half_thickness = [&](double f) {
    return 5.0 * tc * (0.2969 * std::sqrt(f) - 0.1260 * f - 0.3516 * f * f + 0.2843 * f * f * f - 0.1036 * f * f * f * f);
  };
  std::vector<double> ys, fs;
  for (int j = 0; j <= 2 * spanwise; ++j) ys.push_back(-s * std::cos(std::numbers::pi * j / (2 * spanwise)));
  for (int i = 0; i <= chordwise; ++i) fs.push_back(0.5 * (1.0 - std::cos(std::numbers::pi * i / chordwise)));
  std::vector<std::vector<int>> U(ys.size()), L(ys.size());
  for (std::size_t j = 0; j < ys.size(); ++j) {
    const double y = ys[j], c = c_root + (c_tip - c_root) * std::abs(y) / s, x_le = -std::tan(sweep) * std::abs(y);
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const double z = half_thickness(fs[i]) * c;  // upper surface at −z (z is down)
      U[j].push_back(static_cast<int>(m.vertices.size()));
      m.vertices.push_back({x_le - fs[i] * c, y, -z});
      if (thin || i == 0 || i + 1 == fs.size()) {
        L[j].push_back(U[j].back());
      } else {
        L[j].push_back(static_cast<int>(m.vertices.size()));
        m.vertices.push_back({x_le - fs[i] * c, y, z});
      }
    }
  }
  // a panel with its normal turned towards `out` (the fluid side)
  auto add = [&](std::array<int, 4> q, const Eigen::Vector3d& out) {
    const bool tri = q[3] < 0;
    const Eigen::Vector3d &v0 = m.vertices[q[0]], &v1 = m.vertices[q[1]], &v2 = m.vertices[q[2]];
    const Eigen::Vector3d n = tri ? Eigen::Vector3d((v1 - v0).cross(v2 - v0))
                                  : Eigen::Vector3d((v2 - v0).cross(m.vertices[q[3]] - v1));
    if (n.dot(out) < 0.0) std::swap(q[1], q[tri ? 2 : 3]);
    m.panels.push_back(q);
    return static_cast<int>(m.panels.size()) - 1;
  };
  const int strips = 2 * spanwise, nc = chordwise;
  std::vector<int> te_upper(static_cast<std::size_t>(strips)), te_lower(static_cast<std::size_t>(strips), -1);
  for (int j = 0; j < strips; ++j)
    for (int i = 0; i < nc; ++i) {
      const int p = add({U[j][i], U[j + 1][i], U[j + 1][i + 1], U[j][i + 1]}, -Eigen::Vector3d::UnitZ());
      if (i == nc - 1) te_upper[j] = p;
    }
  if (!thin) {
    for (int j = 0; j < strips; ++j)
      for (int i = 0; i < nc; ++i) {
        const int p = add({L[j][i], L[j + 1][i], L[j + 1][i + 1], L[j][i + 1]}, Eigen::Vector3d::UnitZ());
        if (i == nc - 1) te_lower[j] = p;
      }
    for (int side = 0; side < 2; ++side) {
      const int j = side == 0 ? 0 : strips;
      const Eigen::Vector3d out(0.0, side == 0 ? -1.0 : 1.0, 0.0);
      for (int i = 0; i < nc; ++i) {
        if (i == 0) add({U[j][0], U[j][1], L[j][1], -1}, out);
        else if (i == nc - 1) add({U[j][i], U[j][nc], L[j][i], -1}, out);
        else add({U[j][i], U[j][i + 1], L[j][i + 1], L[j][i]}, out);
      }
    }
  }
  component w;
  w.name = "wing";
  w.role = component_role::wing;
  w.type = thin ? surface_type::thin : surface_type::closed;
  w.panel_count = static_cast<int>(m.panels.size());
  w.vertex_count = static_cast<int>(m.vertices.size());
  // (a, b) = (outboard-to-inboard order reversed): the wake (a, b, b − L x̂, a − L x̂) then faces −z
  for (int j = 0; j < strips; ++j) w.trailing_edge.push_back({te_upper[j], te_lower[j], U[j + 1][nc], U[j][nc]});
  m.components.push_back(w);
  connect(m);
  for (const auto& te : w.trailing_edge)
    if (te.lower >= 0)
      for (int k = 0; k < 4; ++k) {
        if (m.neighbours[te.upper][k] == te.lower) m.neighbours[te.upper][k] = -1;
        if (m.neighbours[te.lower][k] == te.upper) m.neighbours[te.lower][k] = -1;
      }
  return m;
}

/// Every vertex mapped by x → R x + t (a rigid placement: the orientation is kept).
inline surface_mesh transformed(surface_mesh m, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  for (auto& v : m.vertices) v = R * v + t;
  return m;
}

/// Appends `b` to `a` (indices shifted).
inline void append_mesh(surface_mesh& a, const surface_mesh& b) {
  const int nv = static_cast<int>(a.vertices.size()), np = static_cast<int>(a.panels.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto q : b.panels) {
    for (int k = 0; k < 4; ++k)
      if (q[k] >= 0) q[k] += nv;
    a.panels.push_back(q);
  }
  for (auto q : b.neighbours) {
    for (int k = 0; k < 4; ++k)
      if (q[k] >= 0) q[k] += np;
    a.neighbours.push_back(q);
  }
  for (component c : b.components) {
    c.first_panel += np;
    c.first_vertex += nv;
    for (auto& te : c.trailing_edge) {
      te.upper += np;
      if (te.lower >= 0) te.lower += np;
      te.vertex_a += nv;
      te.vertex_b += nv;
    }
    a.components.push_back(c);
  }
}

}  // namespace storesep::test::solver_meshes
