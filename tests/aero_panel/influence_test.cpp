// The flat constant-strength source and doublet panel (aero/panel/influence.hpp) against
// independent references written here: tensor Gauss–Legendre quadrature of the defining
// integrals, Biot–Savart quadrature along the edges, the exact values at a square's centroid,
// Gauss's solid-angle and flux theorems on closed surfaces, and the multipole switch.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "storesep/aero/panel/influence.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/parallel_for.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep::aero::panel;
using Eigen::Vector3d;

namespace {

constexpr double exact_only = std::numeric_limits<double>::infinity();  ///< far_field_factor: never the multipole
constexpr double inv_four_pi = 0.25 / std::numbers::pi;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
struct gauss_rule {
  std::vector<double> x, w;
  explicit gauss_rule(int n) : x(static_cast<std::size_t>(n)), w(static_cast<std::size_t>(n)) {
    for (int i = 0; i < n; ++i) {
      double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double step = p1 / dp;
        t -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x[static_cast<std::size_t>(i)] = t;
      w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
  }
};

struct reference {
  double source = 0.0, doublet = 0.0;
  Vector3d source_velocity = Vector3d::Zero(), doublet_velocity = Vector3d::Zero();
};

/// The defining integrals (influence.hpp) by brute force: the flat panel's corners mapped
/// bilinearly from the unit square (a triangle as a quadrilateral with two equal corners), cut
/// into sub × sub cells of an n × n Gauss–Legendre rule each. Independent of the closed forms.
reference quadrature(const panel_geometry& p, const Vector3d& P, int sub, int n) {
  const gauss_rule g(n);
  const Vector3d c0 = p.corners[0], c1 = p.corners[1], c2 = p.corners[2];
  const Vector3d c3 = p.corner_count == 3 ? p.corners[2] : p.corners[3];
  reference out;
  for (int i = 0; i < sub; ++i)
    for (int j = 0; j < sub; ++j)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const double u = (i + 0.5 * (g.x[static_cast<std::size_t>(a)] + 1.0)) / sub;
          const double v = (j + 0.5 * (g.x[static_cast<std::size_t>(b)] + 1.0)) / sub;
          const Vector3d Q = (1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3;
          const Vector3d Qu = (1 - v) * (c1 - c0) + v * (c2 - c3), Qv = (1 - u) * (c3 - c0) + u * (c2 - c1);
          const double dS = Qu.cross(Qv).norm() * g.w[static_cast<std::size_t>(a)] *
                            g.w[static_cast<std::size_t>(b)] * 0.25 / (sub * sub);
          const Vector3d d = P - Q;
          const double r = d.norm(), r3 = r * r * r, z = p.normal.dot(d);
          out.source -= inv_four_pi * dS / r;
          out.doublet += inv_four_pi * dS * z / r3;
          out.source_velocity += inv_four_pi * dS * d / r3;
          out.doublet_velocity += inv_four_pi * dS * (p.normal / r3 - 3.0 * z * d / (r3 * r * r));
        }
  return out;
}

/// Velocity of the vortex ring of circulation −1 along the corners (counter-clockwise about n):
/// Biot–Savart, (Γ/4π) ∮ dl × (P − Q)/|P − Q|³, by cuts × 20-point Gauss–Legendre per edge.
Vector3d ring_velocity(const panel_geometry& p, const Vector3d& P, int cuts) {
  const gauss_rule g(20);
  Vector3d v = Vector3d::Zero();
  for (int k = 0; k < p.corner_count; ++k) {
    const Vector3d A = p.corners[static_cast<std::size_t>(k)];
    const Vector3d B = p.corners[static_cast<std::size_t>((k + 1) % p.corner_count)];
    for (int c = 0; c < cuts; ++c)
      for (std::size_t a = 0; a < g.x.size(); ++a) {
        const double t = (c + 0.5 * (g.x[a] + 1.0)) / cuts;
        const Vector3d d = P - (A + t * (B - A));
        v += -inv_four_pi * (0.5 * g.w[a] / cuts) * (B - A).cross(d) / std::pow(d.norm(), 3);
      }
  }
  return v;
}

panel_geometry make_panel(std::vector<Vector3d> c) {
  return panel_geometry::from_corners(c.data(), static_cast<int>(c.size()));
}

struct named_panel {
  const char* name;
  panel_geometry panel;
};

/// The panels of the checks: a square, a skewed and tapered quadrilateral, a slender 10:1
/// quadrilateral, a non-planar quadrilateral (its corners 0.08 of its size off the mean plane) and
/// a triangle, placed and tilted off the axes.
std::vector<named_panel> test_panels() {
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(0.4, Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(-0.3, Vector3d::UnitX())).toRotationMatrix();
  const Vector3d at(0.7, -1.3, 2.1);
  auto placed = [&](std::vector<Vector3d> c) {
    for (auto& x : c) x = at + tilt * x;
    return make_panel(c);
  };
  return {
      {"square", placed({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}})},
      {"skewed tapered quad", placed({{0, 0, 0}, {1.3, 0.2, 0}, {0.9, 0.7, 0}, {0.2, 0.5, 0}})},
      {"slender 10:1 quad", placed({{0, 0, 0}, {10, 0, 0}, {10, 1, 0}, {0, 1, 0}})},
      {"non-planar quad", placed({{0, 0, 0.04}, {1.2, 0.1, -0.04}, {1.0, 0.9, 0.04}, {-0.1, 0.8, -0.04}})},
      {"triangle", placed({{0, 0, 0}, {1, 0, 0}, {0.3, 0.8, 0}})},
  };
}

/// Field points at distances s × diameter for s in 0.05 … 20: above and below the centroid,
/// oblique, off to the side in the plane, beside an edge, above the panel near an edge, beyond a
/// corner.
std::vector<Vector3d> field_points(const panel_geometry& p, std::vector<double> distances = {0.05, 0.2, 1.0, 3.0, 20.0}) {
  const Vector3d n = p.normal, l = p.tangent_l, m = p.tangent_m, c = p.centroid;
  const double d = p.diameter;
  const Vector3d edge_mid = 0.5 * (p.corners[0] + p.corners[1]);
  const Vector3d edge_out = (p.corners[1] - p.corners[0]).cross(n).normalized();  // in-plane, outward
  const Vector3d corner = p.corners[2], corner_out = (corner - c).normalized();
  std::vector<Vector3d> pts;
  for (double s : distances) {
    pts.push_back(c + s * d * n);
    pts.push_back(c - s * d * n);
    pts.push_back(c + s * d * (0.6 * l - 0.48 * m + 0.64 * n));
    pts.push_back(edge_mid + s * d * edge_out);                              // on the plane, outside
    pts.push_back(edge_mid + s * d * (0.8 * edge_out - 0.6 * n));            // below, beside an edge
    pts.push_back(edge_mid - 0.1 * d * edge_out + s * d * n);                // above, inside an edge
    pts.push_back(corner + s * d * (0.6 * corner_out + 0.8 * n));            // beyond a corner
    pts.push_back(corner + s * d * (0.8 * corner_out - 0.6 * n));
    pts.push_back(corner + s * d * n);                                       // the foot on a corner
    pts.push_back(edge_mid - s * d * n);                                     // the foot on an edge
  }
  return pts;
}

/// |a − b| ≤ tol (|b| + floor): a relative test with an absolute floor at the field's size 20
/// diameters away.
bool close(double a, double b, double tol, double floor) { return std::abs(a - b) <= tol * (std::abs(b) + floor); }
bool close(const Vector3d& a, const Vector3d& b, double tol, double floor) {
  return (a - b).norm() <= tol * (b.norm() + floor);
}

/// Closed-surface meshes built here: the cube [−h, h]³ cut k × k per face, and the octahedron
/// |x| + |y| + |z| = h (8 triangles); normals outward.
std::vector<panel_geometry> cube(double h, int k, const Vector3d& at = Vector3d::Zero()) {
  std::vector<panel_geometry> out;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      Vector3d n = Vector3d::Zero();
      n[axis] = side;
      Vector3d u = Vector3d::Zero(), v;
      u[(axis + 1) % 3] = 1.0;
      v = n.cross(u);  // (u, v, n) right-handed: counter-clockwise about n
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          auto pt = [&](int a, int b) {
            return Vector3d(at + h * n + h * (-1.0 + 2.0 * a / k) * u + h * (-1.0 + 2.0 * b / k) * v);
          };
          out.push_back(make_panel({pt(i, j), pt(i + 1, j), pt(i + 1, j + 1), pt(i, j + 1)}));
        }
    }
  return out;
}
std::vector<panel_geometry> octahedron(double h) {
  std::vector<panel_geometry> out;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) {
        const Vector3d a(sx * h, 0, 0), b(0, sy * h, 0), c(0, 0, sz * h);
        const bool ccw = a.cross(b).dot(c) * 1.0 > 0.0;  // (b − a) × (c − a) outward?
        out.push_back(ccw ? make_panel({a, b, c}) : make_panel({a, c, b}));
      }
  return out;
}

}  // namespace

TEST_CASE("panel geometry: frame, area, centroid, second moments; non-planar quads projected", "[panel][influence]") {
  // Reference: the rectangle b × h has A = bh, I_ll = b³h/12, I_mm = bh³/12 about its centroid.
  const panel_geometry r = make_panel({{0, 0, 0}, {10, 0, 0}, {10, 1, 0}, {0, 1, 0}});
  CHECK(r.corner_count == 4);
  CHECK(r.area == Approx(10.0).epsilon(1e-15));
  CHECK((r.centroid - Vector3d(5, 0.5, 0)).norm() < 1e-14);
  CHECK((r.normal - Vector3d::UnitZ()).norm() < 1e-15);
  CHECK((r.tangent_l - Vector3d::UnitX()).norm() < 1e-15);
  CHECK((r.tangent_m - Vector3d::UnitY()).norm() < 1e-15);
  CHECK(r.diameter == Approx(std::sqrt(101.0)).epsilon(1e-15));
  CHECK(r.second_moments.x() == Approx(1000.0 / 12.0).epsilon(1e-14));
  CHECK(std::abs(r.second_moments.y()) < 1e-13);
  CHECK(r.second_moments.z() == Approx(10.0 / 12.0).epsilon(1e-14));
  // Triangle (0,0), (1,0), (0.3,0.8): A = 0.4, centroid at the corners' mean (0.4333, 0.2667).
  const panel_geometry t = make_panel({{0, 0, 0}, {1, 0, 0}, {0.3, 0.8, 0}});
  CHECK(t.corner_count == 3);
  CHECK(t.area == Approx(0.4).epsilon(1e-15));
  CHECK((t.centroid - Vector3d(1.3 / 3, 0.8 / 3, 0)).norm() < 1e-15);
  // Non-planar quad: the normal along the diagonals' cross product, the corners moved along it
  // onto the plane through their mean (Hess & Smith 1967).
  const std::vector<Vector3d> c = {{0, 0, 0.04}, {1.2, 0.1, -0.04}, {1.0, 0.9, 0.04}, {-0.1, 0.8, -0.04}};
  const panel_geometry q = make_panel(c);
  const Vector3d n = (c[2] - c[0]).cross(c[3] - c[1]).normalized();
  CHECK((q.normal - n).norm() < 1e-15);
  const Vector3d mean = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  for (int k = 0; k < 4; ++k) {
    CHECK(std::abs((q.corners[static_cast<std::size_t>(k)] - mean).dot(n)) < 1e-15);
    CHECK(((q.corners[static_cast<std::size_t>(k)] - c[static_cast<std::size_t>(k)]).cross(n)).norm() < 1e-15);
  }
  CHECK(std::abs((q.centroid - mean).dot(n)) < 1e-15);
  CHECK(std::abs(q.tangent_l.dot(n)) < 1e-15);
  CHECK((q.tangent_m - n.cross(q.tangent_l)).norm() < 1e-15);
  // Bad input: named, before any work.
  const Vector3d five[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0.5, 0}};
  CHECK_THROWS_AS(panel_geometry::from_corners(five, 5), storesep::invalid_input);
  CHECK_THROWS_WITH(panel_geometry::from_corners(five, 5), Catch::Contains("panel_geometry.corner_count"));
  const Vector3d line[3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  CHECK_THROWS_AS(panel_geometry::from_corners(line, 3), storesep::invalid_input);
  const Vector3d cw[3] = {{0, 0, 0}, {0, 0, 0}, {1, 1, 0}};
  CHECK_THROWS_AS(panel_geometry::from_corners(cw, 3), storesep::invalid_input);
}

TEST_CASE("panel influence: closed forms against brute-force quadrature of the defining integrals",
          "[panel][influence][coarse_under_sanitizers]") {
  // Reference: a 10 × 10 Gauss–Legendre rule on 48 × 48 cells for the points 0.05 diameters
  // from the panel, 16 × 16 at 0.2, 6 × 6 beyond (under the sanitizers 4 × 4 cells of 8 × 8 at
  // 1 diameter only): ≥ 4.8 half-cells between a point and the nearest cell (the slender
  // panel's long cells), where the rule's error, checked below by halving the cells, is below
  // 1e-13 of the values. The closed forms lose a few digits to round-off near edges and far
  // away (Σ a_k L_k − zΩ cancels ~ distance/diameter), hence the 1e-10 tolerance; the floor is
  // the field's size 20 diameters away (φ at a point on the plane off the panel is small).
  const std::vector<double> distances =
      storesep::test::full_or_coarse(std::vector<double>{0.05, 0.2, 1.0, 3.0, 20.0}, std::vector<double>{1.0});
  const double tol = 1e-10;
  int points = 0;
  for (const auto& [name, p] : test_panels()) {
    INFO(name);
    const double R = 20.0 * p.diameter;
    const double floor_phi_s = inv_four_pi * p.area / R, floor_phi_d = inv_four_pi * p.area / (R * R);
    const double floor_v_s = floor_phi_d, floor_v_d = inv_four_pi * p.area / (R * R * R);
    for (double s : distances) {
      const int sub = storesep::test::coarse_under_sanitizers ? 4 : s < 0.1 ? 48 : s < 0.5 ? 16 : 6;
      const int order = storesep::test::full_or_coarse(10, 8);
      for (const Vector3d& P : field_points(p, {s})) {
        const reference ref = quadrature(p, P, sub, order);
        const potential_influence phi = potential_at(p, P, exact_only);
        const velocity_influence vel = velocity_at(p, P, exact_only);
        INFO("P = " << P.transpose() << ", s = " << s);
        CHECK(close(phi.source, ref.source, tol, floor_phi_s));
        CHECK(close(phi.doublet, ref.doublet, tol, floor_phi_d));
        CHECK(close(vel.source, ref.source_velocity, tol, floor_v_s));
        CHECK(close(vel.doublet, ref.doublet_velocity, tol, floor_v_d));
        ++points;
      }
    }
  }
  CHECK(points == static_cast<int>(5 * 10 * distances.size()));
  if (!storesep::test::coarse_under_sanitizers) {
    // The reference's own convergence at the hardest point (0.05 diameters beside the slender
    // panel's edge): halving the cells changes it by < 1e-13 relative.
    const panel_geometry p = test_panels()[2].panel;
    const Vector3d P = field_points(p)[4];
    const reference a = quadrature(p, P, 24, 10), b = quadrature(p, P, 48, 10);
    CHECK(std::abs(a.source - b.source) < 1e-13 * std::abs(b.source));
    CHECK((a.doublet_velocity - b.doublet_velocity).norm() < 1e-13 * b.doublet_velocity.norm());
  }
}

TEST_CASE("panel influence: full precision within 1e-8 edge lengths of an edge", "[panel][influence]") {
  // Reference: the unit square's integrals in closed form (the rectangle primitives, e.g.
  // ∫∫ dx dy / r = X ln(Y + r) + Y ln(X + r) − z atan(XY/(z r)) at the corners; the tangential
  // source velocity from ∫ dx / r = asinh; the ring by Biot–Savart with each edge's
  // perpendicular foot exact), in long double. Points above and just inside the edge y = 0.
  // The direct r_a + r_b − d would lose (edge length/distance)² × 1e-16: 1e-4 relative at 1e-6;
  // the form the kernel uses keeps 1e-12 (the tolerance; measured < 1e-14).
  using ld = long double;
  const panel_geometry sq = make_panel({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  for (const Vector3d& P : {Vector3d(0.5, 0, 1e-2), Vector3d(0.5, 0, 1e-4), Vector3d(0.5, 0, 1e-6),
                            Vector3d(0.3, 0, 1e-8), Vector3d(0.5, 1e-7, 1e-7), Vector3d(0.4, -1e-7, -2e-7)}) {
    const ld x = P.x(), y = P.y(), z = P.z();
    auto corners_sum = [&](auto f) {
      return f(1 - x, 1 - y) - f(0 - x, 1 - y) - f(1 - x, 0 - y) + f(0 - x, 0 - y);
    };
    const ld I = corners_sum([&](ld X, ld Y) {
      const ld r = std::sqrt(X * X + Y * Y + z * z);
      return X * std::log(Y + r) + Y * std::log(X + r) - z * std::atan(X * Y / (z * r));
    });
    const ld omega = corners_sum([&](ld X, ld Y) { return std::atan(X * Y / (z * std::sqrt(X * X + Y * Y + z * z))); });
    // ∂I/∂y_P = ∫ dx (1/r|_{y_Q = 0} − 1/r|_{y_Q = 1}), ∫_0^1 dx/√((x − x_P)² + ρ²) = asinh((1 − x_P)/ρ) + asinh(x_P/ρ)
    auto line = [&](ld t, ld rho) { return std::asinh((1 - t) / rho) + std::asinh(t / rho); };
    const ld dIdy = line(x, std::sqrt(y * y + z * z)) - line(x, std::sqrt((1 - y) * (1 - y) + z * z));
    const ld dIdx = line(y, std::sqrt(x * x + z * z)) - line(y, std::sqrt((1 - x) * (1 - x) + z * z));
    Eigen::Matrix<ld, 3, 1> ring = Eigen::Matrix<ld, 3, 1>::Zero();
    const Eigen::Matrix<ld, 3, 1> Pl = P.cast<ld>();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Matrix<ld, 3, 1> A = sq.corners[static_cast<std::size_t>(k)].cast<ld>();
      const Eigen::Matrix<ld, 3, 1> B = sq.corners[static_cast<std::size_t>((k + 1) % 4)].cast<ld>();
      const Eigen::Matrix<ld, 3, 1> t = (B - A).normalized();
      Eigen::Matrix<ld, 3, 1> rho = Pl - A;
      rho -= rho.dot(t) * t;
      rho[k % 2 == 0 ? 0 : 1] = 0;  // axis-aligned edge: the foot's along-edge offset is exactly 0
      const ld cos_a = t.dot(Pl - A) / (Pl - A).norm(), cos_b = t.dot(Pl - B) / (Pl - B).norm();
      ring += -(1 / (4 * std::numbers::pi_v<ld>)) * (cos_a - cos_b) / rho.squaredNorm() * t.cross(rho);
    }
    const potential_influence f = potential_at(sq, P);
    const velocity_influence v = velocity_at(sq, P);
    const ld k = 1 / (4 * std::numbers::pi_v<ld>);
    const Vector3d source_velocity(static_cast<double>(-k * dIdx), static_cast<double>(-k * dIdy),
                                   static_cast<double>(k * omega));
    INFO("P = " << P.transpose());
    CHECK(f.source == Approx(static_cast<double>(-k * I)).epsilon(1e-12));
    CHECK(f.doublet == Approx(static_cast<double>(k * omega)).epsilon(1e-12));
    CHECK((v.source - source_velocity).norm() < 1e-12 * source_velocity.norm());
    CHECK((v.doublet - ring.cast<double>()).norm() < 1e-12 * static_cast<double>(ring.norm()));
  }
}

TEST_CASE("panel influence: a wake-like strip of aspect ratio 1e4", "[panel][influence]") {
  // A wake panel behind a trailing edge: 1000 m × 0.1 m, points near its upstream edge and
  // above it. Reference: the rectangle primitives of the previous case in long double
  // (X ln(Y + r) + Y ln(X + r) − z atan(XY/(z r)) and atan(XY/(z r)) at the corners). The
  // closed forms keep 1e-12 of φ_σ (measured 1.8e-13: the Σ a_k L_k terms of 1e3 m edges cancel
  // to the 0.1 m width) and 1e-13 of φ_μ (measured 4e-15).
  using ld = long double;
  const ld Lx = 1000, Ly = 0.1;
  const panel_geometry strip = make_panel({{0, 0, 0}, {1000, 0, 0}, {1000, 0.1, 0}, {0, 0.1, 0}});
  for (const Vector3d& P : {Vector3d(-0.05, 0.05, 0.01), Vector3d(-0.2, 0.3, 0.05), Vector3d(0.05, 0.05, 1e-3),
                            Vector3d(50, 0.05, 0.2), Vector3d(-1, 0.05, -0.3), Vector3d(2.0, -0.4, 0.0)}) {
    const ld x = P.x(), y = P.y(), z = P.z();
    auto corners_sum = [&](auto f) { return f(Lx - x, Ly - y) - f(0 - x, Ly - y) - f(Lx - x, 0 - y) + f(0 - x, 0 - y); };
    auto solid = [&](ld X, ld Y) { return z == 0 ? ld(0) : std::atan(X * Y / (z * std::sqrt(X * X + Y * Y + z * z))); };
    const ld I = corners_sum([&](ld X, ld Y) {
      const ld r = std::sqrt(X * X + Y * Y + z * z);
      return X * std::log(Y + r) + Y * std::log(X + r) - z * solid(X, Y);
    });
    const ld omega = corners_sum(solid);
    const ld k = 1 / (4 * std::numbers::pi_v<ld>);
    const potential_influence f = potential_at(strip, P);
    INFO("P = " << P.transpose());
    CHECK(f.source == Approx(static_cast<double>(-k * I)).epsilon(1e-12));
    CHECK(f.doublet == Approx(static_cast<double>(k * omega)).epsilon(1e-13).margin(1e-300));
  }
}

TEST_CASE("panel influence: a quadrilateral with a collapsed edge is its triangle", "[panel][influence]") {
  // A mesher may close a pole with quadrilaterals whose two corners coincide: the zero-length
  // edge contributes nothing (no 0/0), the results are the triangle's to round-off.
  const Vector3d a(0.1, 0.2, 0.3), b(1.2, 0.1, 0.2), c(0.4, 0.9, -0.1);
  const panel_geometry tri = make_panel({a, b, c});
  for (const auto& quad : {make_panel({a, b, c, a}), make_panel({a, b, b, c}), make_panel({a, a, b, c})}) {
    CHECK(quad.area == Approx(tri.area).epsilon(1e-14));
    CHECK((quad.centroid - tri.centroid).norm() < 1e-15);
    CHECK((quad.normal - tri.normal).norm() < 1e-15);
    for (const Vector3d& P : {Vector3d(0.5, 0.4, 0.5), Vector3d(tri.centroid), Vector3d(-1.0, 2.0, 0.3), Vector3d(5, 5, 5)}) {
      const potential_influence fq = potential_at(quad, P, exact_only), ft = potential_at(tri, P, exact_only);
      const velocity_influence vq = velocity_at(quad, P, exact_only), vt = velocity_at(tri, P, exact_only);
      CHECK(fq.source == Approx(ft.source).epsilon(1e-13));
      CHECK(fq.doublet == Approx(ft.doublet).epsilon(1e-13).margin(1e-15));
      CHECK((vq.source - vt.source).norm() < 1e-13 * vt.source.norm());
      CHECK((vq.doublet - vt.doublet).norm() < 1e-13 * vt.doublet.norm());
    }
  }
}

TEST_CASE("panel influence: doublet velocity is the vortex ring's Biot-Savart velocity",
          "[panel][influence][coarse_under_sanitizers]") {
  // Reference: Biot–Savart along the edges by quadrature (ring_velocity), circulation −1
  // counter-clockwise about n (a doublet panel is a vortex ring of Γ = −μ in this sign
  // convention: on the axis its velocity points to −n like the point doublet's). 32 × 20 Gauss
  // points per edge resolve 1/r² at ≥ 0.05 diameters to round-off: tolerance 1e-11 (8 × 20 at
  // ≥ 0.2 diameters under the sanitizers).
  const int cuts = storesep::test::full_or_coarse(32, 8);
  const std::vector<double> distances = storesep::test::full_or_coarse(std::vector<double>{0.05, 0.2, 1.0, 3.0, 20.0},
                                                                       std::vector<double>{0.2, 20.0});
  for (const auto& [name, p] : test_panels()) {
    INFO(name);
    const double floor = inv_four_pi * p.area / std::pow(20.0 * p.diameter, 3);
    for (const Vector3d& P : field_points(p, distances)) {
      const Vector3d ring = ring_velocity(p, P, cuts), kernel = velocity_at(p, P, exact_only).doublet;
      INFO("P = " << P.transpose() << ", relative error " << (kernel - ring).norm() / ring.norm());
      CHECK(close(kernel, ring, 1e-11, floor));
    }
    // In the panel's own plane, inside and outside (the principal value inside: the ring's
    // velocity is continuous across the panel).
    for (const Vector3d& P : {Vector3d(p.centroid), Vector3d(0.7 * p.centroid + 0.3 * p.corners[1]),
                              Vector3d(2.0 * p.corners[2] - p.centroid)})
      CHECK(close(velocity_at(p, P, exact_only).doublet, ring_velocity(p, P, 32), 1e-11, floor));
  }
}

TEST_CASE("panel influence: exact values at a square's centroid and the limits on the panel",
          "[panel][influence]") {
  // Unit square at its centroid (own collocation point): ∫dS/r = 4 ln(1 + √2) (elementary
  // integral), so φ_σ = −ln(1 + √2)/π; the ring of four unit sides of circulation −1 gives
  // ∇φ_μ = −(2√2/π) n (Biot–Savart of a straight segment: Γ/(4π h)·2 sin 45° per side, h = ½).
  const panel_geometry sq = make_panel({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const potential_influence own = potential_at(sq, sq.centroid);
  const velocity_influence vown = velocity_at(sq, sq.centroid);
  CHECK(own.source == Approx(-std::log(1.0 + std::sqrt(2.0)) / std::numbers::pi).epsilon(1e-15));
  CHECK(own.doublet == 0.0);                      // principal value, exactly
  CHECK(vown.source.norm() < 1e-15);              // symmetric: tangential 0, normal principal value 0
  CHECK((vown.doublet - Vector3d(0, 0, -2.0 * std::sqrt(2.0) / std::numbers::pi)).norm() < 1e-15);

  for (const auto& [name, p] : test_panels()) {
    INFO(name);
    const double eps = 1e-9 * p.diameter;
    // Collocation at the own centroid: finite principal values, no NaN.
    const potential_influence c = potential_at(p, p.centroid);
    const velocity_influence vc = velocity_at(p, p.centroid);
    CHECK(std::isfinite(c.source));
    CHECK(c.doublet == 0.0);
    CHECK(vc.source.allFinite());
    CHECK(vc.doublet.allFinite());
    CHECK(std::abs(vc.source.dot(p.normal)) <= 1e-15 * vc.source.norm());  // l·n, m·n round-off
    // Just above and below: φ_μ → ±½, normal source velocity → ±½ (the solid angle's deficit
    // is O(ε/diameter) ≈ 1e-9: tolerance 1e-7); φ_σ, the source's tangential and the doublet's
    // velocity are continuous, their principal value the mean of the two limits (O(ε) again).
    for (const Vector3d& foot : {Vector3d(p.centroid), Vector3d(0.6 * p.centroid + 0.4 * p.corners[3 % p.corner_count])}) {
      const potential_influence up = potential_at(p, foot + eps * p.normal), dn = potential_at(p, foot - eps * p.normal);
      const velocity_influence vup = velocity_at(p, foot + eps * p.normal), vdn = velocity_at(p, foot - eps * p.normal);
      const potential_influence pv = potential_at(p, foot);
      const velocity_influence vpv = velocity_at(p, foot);
      CHECK(up.doublet == Approx(0.5).margin(1e-7));
      CHECK(dn.doublet == Approx(-0.5).margin(1e-7));
      CHECK(vup.source.dot(p.normal) == Approx(0.5).margin(1e-7));
      CHECK(vdn.source.dot(p.normal) == Approx(-0.5).margin(1e-7));
      CHECK(pv.doublet == 0.0);  // the foot is on the plane up to round-off: the principal value
      CHECK(pv.source == Approx(0.5 * (up.source + dn.source)).margin(1e-7));
      CHECK((vpv.doublet - 0.5 * (vup.doublet + vdn.doublet)).norm() < 1e-7 * vpv.doublet.norm());
      const Vector3d tangential = vpv.source - vpv.source.dot(p.normal) * p.normal;
      CHECK((tangential - 0.5 * (vup.source + vdn.source)).norm() < 1e-7);
      CHECK(std::abs(vpv.source.dot(p.normal)) <= 1e-15 * vpv.source.norm());
    }
    // On the plane outside the panel (up to round-off: the header's plane tolerance): φ_μ = 0
    // exactly and the source's normal velocity 0 (the solid angle is zero there).
    for (double s : {0.75, 1.5, 4.0, 8.0, 30.0}) {  // near field and multipole
      const Vector3d outside = p.centroid + s * p.diameter * (0.8 * p.tangent_l + 0.6 * p.tangent_m);
      CHECK(potential_at(p, outside, exact_only).doublet == 0.0);
      CHECK(potential_at(p, outside).doublet == 0.0);
      const Vector3d v = velocity_at(p, outside).source;
      CHECK(std::abs(v.dot(p.normal)) <= 1e-15 * v.norm());
    }
  }
  // An axis-aligned panel, whose plane points are exactly on it: exact zeros.
  for (const Vector3d& P : {Vector3d(2.0, 0.5, 0.0), Vector3d(-3.0, -4.0, 0.0), Vector3d(40.0, 0.0, 0.0)}) {
    CHECK(potential_at(sq, P).doublet == 0.0);
    CHECK(potential_at(sq, P, exact_only).doublet == 0.0);
    CHECK(velocity_at(sq, P, exact_only).source.z() == 0.0);
  }
}

TEST_CASE("panel influence: Gauss's theorems on closed surfaces (solid angle, source flux)", "[panel][influence]") {
  // Σ_j φ_μ,j(P) = Ω_total/4π = −1 inside a closed surface with outward normals, 0 outside
  // (Gauss's solid-angle theorem); exact to round-off with the closed forms (1e-12, measured
  // 9e-16), to the multipole's error with the default switch (each far panel's term ~1e-4 of
  // A/(4πR²) off, summed over the far panels: 1e-6, measured 9e-8).
  const std::vector<panel_geometry> box = cube(1.0, 4), octa = octahedron(1.0);
  const std::vector<Vector3d> inside = {Vector3d(0, 0, 0), Vector3d(0.3, -0.2, 0.1), Vector3d(0.95, 0.1, -0.2),
                                        Vector3d(0.1, 0.05, -0.12)};
  const std::vector<Vector3d> outside = {Vector3d(1.05, 0.3, 0.2), Vector3d(3, 2, -1), Vector3d(0.6, 0.7, 0.6),
                                         Vector3d(30, -20, 10)};
  for (const auto* mesh : {&box, &octa})
    for (double factor : {exact_only, default_far_field_factor}) {
      const double tol = factor == exact_only ? 1e-12 : 1e-6;
      for (const Vector3d& P : inside) {
        if (mesh == &octa && P.cwiseAbs().sum() >= 1.0) continue;
        double sum = 0.0;
        for (const auto& p : *mesh) sum += potential_at(p, P, factor).doublet;
        INFO("inside " << P.transpose() << " factor " << factor);
        CHECK(sum == Approx(-1.0).margin(tol));
      }
      for (const Vector3d& P : outside) {
        if (mesh == &box && P.cwiseAbs().maxCoeff() <= 1.0) continue;
        double sum = 0.0;
        for (const auto& p : *mesh) sum += potential_at(p, P, factor).doublet;
        INFO("outside " << P.transpose() << " factor " << factor);
        CHECK(sum == Approx(0.0).margin(tol));
      }
    }
  // Source flux: a unit-σ panel inside the cube [−2, 2]³ emits its area A through it:
  // Σ_k ∫_{S_k} ∇φ_σ·n dS = A; a doublet panel emits nothing. Surface integral by 8 × 8 panels
  // per face × 4 × 4 Gauss points (the integrand is smooth there, ≥ 1.5 away: error < 1e-9,
  // measured 6e-13).
  // The multipole field obeys the same theorem (its quadrupole term carries no flux).
  const panel_geometry src = test_panels()[1].panel;  // skewed quad at (0.7, −1.3, 2.1) + ...
  const std::vector<panel_geometry> outer = cube(2.0, 8, src.centroid);
  const gauss_rule g(4);
  for (double factor : {exact_only, default_far_field_factor}) {
    double flux_s = 0.0, flux_d = 0.0;
    for (const auto& f : outer) {
      const Vector3d c0 = f.corners[0], e1 = f.corners[1] - c0, e2 = f.corners[3] - c0;
      for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = 0; b < 4; ++b) {
          const Vector3d X = c0 + 0.5 * (g.x[a] + 1.0) * e1 + 0.5 * (g.x[b] + 1.0) * e2;
          const velocity_influence v = velocity_at(src, X, factor);
          const double w = 0.25 * g.w[a] * g.w[b] * f.area;
          flux_s += w * v.source.dot(f.normal);
          flux_d += w * v.doublet.dot(f.normal);
        }
    }
    INFO("factor " << factor);
    CHECK(flux_s == Approx(src.area).epsilon(1e-9));
    CHECK(std::abs(flux_d) < 1e-9 * src.area);
  }
}

TEST_CASE("panel influence: the multipole switch costs the error the header states", "[panel][influence]") {
  // influence.hpp, default_far_field_factor: at 5 diameters from the centroid, over 2,000
  // directions, the monopole + quadrupole against the closed forms: |Δφ_σ| ≤ 1e-4 |φ_σ|,
  // |Δφ_μ| ≤ 2e-4 A/(4πR²), |Δ∇φ_σ| ≤ 4e-4 |∇φ_σ|, |Δ∇φ_μ| ≤ 4e-4 · 2A/(4πR³) (measured maxima
  // 4.5e-5, 9.6e-5, 1.8e-4, 2.4e-4, the triangle's). The monopole alone is 20-300 × worse
  // (checked: > 5e-4), so the quadrupole term is in use.
  for (const auto& [name, p] : test_panels()) {
    INFO(name);
    const double R = default_far_field_factor * p.diameter * (1.0 + 1e-9);
    const double ref_d = inv_four_pi * p.area / (R * R), ref_vd = 2.0 * ref_d / R;
    double es = 0, ed = 0, evs = 0, evd = 0, mono = 0;
    panel_geometry monopole_only = p;
    monopole_only.second_moments.setZero();
    for (int i = 0; i < 2000; ++i) {
      const double golden = i * 0.6180339887498949;
      const double ct = 1.0 - 2.0 * (golden - std::floor(golden)), st = std::sqrt(1.0 - ct * ct), ph = i * 2.399963229728653;
      const Vector3d P = p.centroid + R * Vector3d(st * std::cos(ph), st * std::sin(ph), ct);
      const potential_influence ex = potential_at(p, P, exact_only), fa = potential_at(p, P);
      const velocity_influence vx = velocity_at(p, P, exact_only), vf = velocity_at(p, P);
      es = std::max(es, std::abs(fa.source - ex.source) / std::abs(ex.source));
      ed = std::max(ed, std::abs(fa.doublet - ex.doublet) / ref_d);
      evs = std::max(evs, (vf.source - vx.source).norm() / vx.source.norm());
      evd = std::max(evd, (vf.doublet - vx.doublet).norm() / ref_vd);
      mono = std::max(mono, std::abs(potential_at(monopole_only, P).source - ex.source) / std::abs(ex.source));
    }
    CAPTURE(es, ed, evs, evd, mono);
    CHECK(es <= 1e-4);
    CHECK(ed <= 2e-4);
    CHECK(evs <= 4e-4);
    CHECK(evd <= 4e-4);
    CHECK(mono > 5e-4);
    // Inside the switch distance the closed forms are used (bit-identical to factor ∞).
    const Vector3d near = p.centroid + 0.999 * default_far_field_factor * p.diameter * p.normal;
    CHECK(potential_at(p, near).source == potential_at(p, near, exact_only).source);
  }
}

TEST_CASE("panel influence: repeated calls and threaded fills are bit-identical",
          "[panel][influence][coarse_under_sanitizers]") {
  const std::vector<panel_geometry> box = cube(1.0, storesep::test::full_or_coarse(6, 3));
  const auto n = static_cast<std::ptrdiff_t>(box.size());
  auto fill = [&](int threads) {
    Eigen::MatrixXd A(n, n), B(n, n);
    storesep::parallel_for(n, threads, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
      for (std::ptrdiff_t i = begin; i < end; ++i)
        for (std::ptrdiff_t j = 0; j < n; ++j) {
          const Vector3d x = box[static_cast<std::size_t>(i)].centroid;
          const potential_influence f = potential_at(box[static_cast<std::size_t>(j)], x);
          A(i, j) = f.doublet;
          B(i, j) = velocity_at(box[static_cast<std::size_t>(j)], x).source.x() + f.source;
        }
    });
    return std::pair{A, B};
  };
  const auto one = fill(1), two = fill(2), again = fill(1);
  CHECK((one.first.array() == two.first.array()).all());
  CHECK((one.second.array() == two.second.array()).all());
  CHECK((one.first.array() == again.first.array()).all());
  CHECK((one.second.array() == again.second.array()).all());
  CHECK(one.first.allFinite());
  // The rows sum to −½ at each collocation point (principal value −1 + ½ of the own panel's
  // ±½ not added): Gauss's theorem again, on the fill (multipole error: 1e-5, measured 6e-7).
  CHECK((one.first.rowwise().sum().array() + 0.5).abs().maxCoeff() < 1e-5);
}

}  // namespace STORESEP_UNITY_ID
