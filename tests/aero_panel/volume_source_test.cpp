// The panel method with an external (volume-source) velocity at the centroids
// (panel_method::solve(onset, added_velocity_A), panel_method.hpp "External velocity"; design
// brief full_potential.md §5 stage 2, report 000 eq. 12): linearity against the freestream, the
// exact image system of a point source outside a sphere (the 3-D sphere theorem), and at M 0.5
// Prandtl–Glauert sources inside a body (no effect on the outer flow, by uniqueness) and outside
// it (a refinement study of the force).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "solver_meshes.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::test::full_or_coarse;

namespace {
constexpr double pi = std::numbers::pi;

/// Velocity of a point source of volume flux Q at s: Q (x − s)/(4π |x − s|³).
Eigen::Vector3d source_velocity(double Q, const Eigen::Vector3d& s, const Eigen::Vector3d& x) {
  const Eigen::Vector3d d = x - s;
  return Q / (4.0 * pi * std::pow(d.norm(), 3)) * d;
}

/// Velocity of a uniform line source of flux λ per unit length from 0 to b e (|e| = 1): the
/// closed-form integral of source_velocity along the segment (axial: λ/4π (1/r_b − 1/r_0);
/// radial: λ/4π (ξ/r_0 − (ξ − b)/r_b)/ρ with ξ = x·e, ρ the distance from the axis).
Eigen::Vector3d line_source_velocity(double lambda, double b, const Eigen::Vector3d& e, const Eigen::Vector3d& x) {
  const double xi = x.dot(e);
  const Eigen::Vector3d perp = x - xi * e;
  const double r0 = x.norm(), rb = (x - b * e).norm(), rho2 = perp.squaredNorm();
  const double k = lambda / (4.0 * pi);
  return k * (1.0 / rb - 1.0 / r0) * e + k * (xi / r0 - (xi - b) / rb) / rho2 * perp;
}

/// The image of a source Q at distance f > a from the centre of a sphere of radius a (the
/// origin), in the direction e (Weiss's sphere theorem in 3-D; Milne-Thomson, Theoretical
/// Hydrodynamics §16.22): a source Q a/f at the inverse point a²/f e and a uniform line sink of
/// flux Q/a per unit length from the centre to the inverse point (no net flux).
Eigen::Vector3d image_velocity(double Q, double a, double f, const Eigen::Vector3d& e, const Eigen::Vector3d& x) {
  const double b = a * a / f;
  return source_velocity(Q * a / f, b * e, x) + line_source_velocity(-Q / a, b, e, x);
}

/// The uniform flow u∞ past the sphere of radius a at the origin (Lamb §92): u∞ + the dipole.
Eigen::Vector3d sphere_velocity(const Eigen::Vector3d& u_inf, double a, const Eigen::Vector3d& x) {
  const double r = x.norm();
  const Eigen::Vector3d xh = x / r;
  return u_inf + std::pow(a / r, 3) * (0.5 * u_inf - 1.5 * xh * xh.dot(u_inf));
}

/// Max over the centroids of |q_panel − q_exact(a x̂_c)| / U, with the added velocity of the
/// source at the centroids.
struct image_case_result {
  std::size_t panels = 0;
  double error = 0.0, error_no_source = 0.0, source_scale = 0.0;
};

image_case_result sphere_with_source(int rings) {
  const double a = 0.5, U = 20.0, f = 2.0 * a;
  const Eigen::Vector3d e = Eigen::Vector3d(1.0, 1.0, 0.5).normalized();
  const double Q = 0.5 * U * 4.0 * pi * (f - a) * (f - a);  // |u_Q| = U/2 at the nearest surface point
  const surface_mesh m = test::solver_meshes::spheroid(a, a, rings, 2 * rings);
  const panel_method pm(m, 0.0);
  onset_flow on;
  on.freestream_A = {-U, 0.0, 0.0};
  const Eigen::Index n = static_cast<Eigen::Index>(m.panel_count());
  Eigen::Matrix3Xd added(3, n);
  for (Eigen::Index i = 0; i < n; ++i)
    added.col(i) = source_velocity(Q, f * e, pm.physical_panels()[static_cast<std::size_t>(i)].centroid);
  const panel_solution s = pm.solve(on, added), s0 = pm.solve(on);
  image_case_result r;
  r.panels = m.panel_count();
  r.source_scale = Q / (4.0 * pi * (f - a) * (f - a)) / U;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d x = a * pm.physical_panels()[static_cast<std::size_t>(i)].centroid.normalized();
    const Eigen::Vector3d q0 = sphere_velocity(on.freestream_A, a, x);
    const Eigen::Vector3d q = q0 + source_velocity(Q, f * e, x) + image_velocity(Q, a, f, e, x);
    r.error = std::max(r.error, (Eigen::Vector3d(s.surface_velocity.col(i)) - q).norm() / U);
    r.error_no_source = std::max(r.error_no_source, (Eigen::Vector3d(s0.surface_velocity.col(i)) - q0).norm() / U);
  }
  return r;
}

/// The physical velocity of a Göthert-stretched point source: φ = −Q/(4π |x' − s'|),
/// x' = (x/β, y, z), u = (∂φ/∂x'/β, ∂φ/∂y', ∂φ/∂z') (the panel method's physical velocity).
Eigen::Vector3d pg_source_velocity(double Q, const Eigen::Vector3d& s, const Eigen::Vector3d& x, double beta) {
  Eigen::Vector3d d = x - s;
  d.x() /= beta;
  Eigen::Vector3d u = Q / (4.0 * pi * std::pow(d.norm(), 3)) * d;
  u.x() /= beta;
  return u;
}
double pg_source_potential(double Q, const Eigen::Vector3d& s, const Eigen::Vector3d& x, double beta) {
  Eigen::Vector3d d = x - s;
  d.x() /= beta;
  return -Q / (4.0 * pi * d.norm());
}
}  // namespace

TEST_CASE("Volume source: the image system of a source outside a sphere has zero normal velocity on it",
          "[panel][volume_source]") {
  // The reference itself (the sphere theorem's image, verified here rather than trusted): the
  // source's and its image's normal velocity cancel on r = a. Closed forms: round-off only.
  const double a = 0.5, f = 1.3, Q = 2.0;
  const Eigen::Vector3d e = Eigen::Vector3d(0.3, -1.0, 0.4).normalized();
  double worst = 0.0, scale = 0.0;
  for (int i = 1; i < 20; ++i)
    for (int k = 0; k < 40; ++k) {
      const double t = pi * i / 20.0, p = 2.0 * pi * k / 40.0;
      const Eigen::Vector3d n(std::cos(t), std::sin(t) * std::cos(p), std::sin(t) * std::sin(p));
      const Eigen::Vector3d u = source_velocity(Q, f * e, a * n);
      worst = std::max(worst, std::abs((u + image_velocity(Q, a, f, e, a * n)).dot(n)));
      scale = std::max(scale, u.norm());
    }
  INFO("max |u.n| " << worst << " against max |u_source| " << scale);
  CHECK(worst <= 1e-12 * scale);
  CHECK(scale > 0.1);
}

TEST_CASE("Volume source: a uniform added velocity equals the solve with the freestream plus it (linearity)",
          "[panel][volume_source]") {
  // The added velocity enters exactly where V_rel does (sources, thin-sheet tangency, q), so a
  // uniform U' gives the strengths and velocities of the freestream u∞ + U' to round-off (the
  // one LU, the same right-hand side up to the order of two additions). Cp differs by its
  // reference (|u∞|² against |u∞ + U'|²), so it is not compared. M 0 and M 0.5 (the σ' coupling
  // of Göthert's form); a sphere and a thick wing with its Kutta wake; a zero added velocity
  // gives solve(onset) bit for bit.
  const Eigen::Vector3d u_inf(-30.0, 1.0, -2.0), extra(4.0, -3.0, 5.0);
  const std::vector<surface_mesh> meshes = {test::solver_meshes::spheroid(0.7, 0.7, 10, 20),
                                            test::solver_meshes::wing(1.0, 0.6, 1.5, 0.3, 0.12, 8, 6)};
  for (const surface_mesh& m : meshes)
    for (double mach : {0.0, 0.5}) {
      const panel_method pm(m, mach);
      const Eigen::Index n = static_cast<Eigen::Index>(m.panel_count());
      onset_flow a, b;
      a.freestream_A = u_inf;
      b.freestream_A = u_inf + extra;
      const Eigen::Matrix3Xd added = extra.replicate(1, n);
      const panel_solution sa = pm.solve(a, added), sb = pm.solve(b), sz = pm.solve(a, Eigen::Matrix3Xd::Zero(3, n)),
                           s0 = pm.solve(a);
      const double mu = (sa.doublet - sb.doublet).lpNorm<Eigen::Infinity>() / sb.doublet.lpNorm<Eigen::Infinity>();
      const double q = (sa.surface_velocity - sb.surface_velocity).lpNorm<Eigen::Infinity>() /
                       sb.surface_velocity.lpNorm<Eigen::Infinity>();
      const double w = (sa.wake_doublet - sb.wake_doublet).lpNorm<Eigen::Infinity>() /
                       std::max(1.0, sb.wake_doublet.lpNorm<Eigen::Infinity>());
      INFO(n << " panels, M " << mach << ": rel. diff. mu " << mu << ", q " << q << ", wake " << w);
      CHECK(mu <= 1e-11);
      CHECK(q <= 1e-11);
      CHECK(w <= 1e-11);
      CHECK(sz.doublet == s0.doublet);
      CHECK(sz.surface_velocity == s0.surface_velocity);
      CHECK(sz.pressure_coefficient == s0.pressure_coefficient);
    }
}

TEST_CASE("Volume source: a point source outside a sphere gives the sphere theorem's surface velocity, converging",
          "[panel][volume_source][coarse_under_sanitizers]") {
  // Exact: uniform flow past the sphere (Lamb §92) + the source + its image (first test case),
  // at a x̂_c for each centroid. The source's velocity is the added velocity; the panels must
  // produce the dipole and the image. The error is the panel method's own (flat panels, the
  // Green–Gauss ∇μ; second order on this uniform-θ paneling, sphere_test.cpp) and of the same
  // size with and without the source (|u_Q| = U/2 at the nearest point).
  // Measured (max |Δq|/U): 0.0334 at 288 panels, 0.0122 at 1,152 (ratio 2.7; uniform flow
  // alone: 0.0177, 0.0066; the largest error sits under the source, where q varies fastest).
  // The bounds: 0.045 / 0.016, and a refinement ratio >= 2.2.
  const int coarse = full_or_coarse(12, 6), fine = full_or_coarse(24, 12);
  const image_case_result c = sphere_with_source(coarse), f = sphere_with_source(fine);
  INFO(c.panels << " panels: " << c.error << " (uniform flow alone " << c.error_no_source << "); " << f.panels
                << " panels: " << f.error << " (" << f.error_no_source << "); |u_Q|max/U " << f.source_scale);
  CHECK(f.error < c.error / 2.2);
  if (!test::coarse_under_sanitizers) {
    CHECK(c.error <= 0.045);
    CHECK(f.error <= 0.016);
  }
}

TEST_CASE("Volume source, M 0.5: Prandtl-Glauert sources inside the body leave the outer flow unchanged",
          "[panel][volume_source][coarse_under_sanitizers]") {
  // Göthert-consistent added velocity: the physical velocity of PG point sources (Laplace's
  // kernel in x' = (x/β, y, z)) placed inside a sphere. The outer flow is unique for the given
  // tangency and onset, so the total (panels + sources) must equal the solve without them: the
  // panels take the sources' exterior field as −φ_sources. Checked on the surface velocity and
  // on the total potential at points outside the body (φ_panels + φ_sources against φ_panels of
  // the plain solve). The difference is the discretisation error of representing the sources'
  // field by the panels, falling with the paneling.
  // Measured (max |Δq|/U, max |Δφ|/(U a) at r = 1.5 a): 3.7e-3 / 3.1e-4 at 288 panels,
  // 1.8e-3 / 7.9e-5 at 1,152. Bounds 6e-3 / 3e-3, 6e-4 / 1.6e-4, and both falling.
  const double a = 0.5, U = 20.0, mach = 0.5, beta = std::sqrt(1.0 - mach * mach);
  const std::vector<Eigen::Vector3d> where = {{0.2, 0.1, 0.0}, {-0.15, -0.1, 0.1}};
  const std::vector<double> strength = {3.0, -2.0};  // net flux 1 m³/s: the panels carry the opposite
  auto run = [&](int rings) {
    const surface_mesh m = test::solver_meshes::spheroid(a, a, rings, 2 * rings);
    const panel_method pm(m, mach);
    onset_flow on;
    on.freestream_A = {-U, 0.0, 0.0};
    const Eigen::Index n = static_cast<Eigen::Index>(m.panel_count());
    Eigen::Matrix3Xd added = Eigen::Matrix3Xd::Zero(3, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (std::size_t k = 0; k < where.size(); ++k)
        added.col(i) += pg_source_velocity(strength[k], where[k], pm.physical_panels()[static_cast<std::size_t>(i)].centroid,
                                           beta);
    const panel_solution s = pm.solve(on, added), s0 = pm.solve(on);
    Eigen::Matrix3Xd pts(3, 40);
    for (int k = 0; k < 40; ++k) {
      const double t = pi * (k + 0.5) / 40.0, p = 2.4 * k;
      pts.col(k) = 1.5 * a * Eigen::Vector3d(std::cos(t), std::sin(t) * std::cos(p), std::sin(t) * std::sin(p));
    }
    Eigen::VectorXd phi, phi0;
    pm.perturbation_potentials(s, pts, phi);
    pm.perturbation_potentials(s0, pts, phi0);
    double dphi = 0.0;
    for (int k = 0; k < 40; ++k) {
      double total = phi[k];
      for (std::size_t j = 0; j < where.size(); ++j) total += pg_source_potential(strength[j], where[j], pts.col(k), beta);
      dphi = std::max(dphi, std::abs(total - phi0[k]) / (U * a));
    }
    const double dq = (s.surface_velocity - s0.surface_velocity).colwise().norm().maxCoeff() / U;
    return std::pair<double, double>{dq, dphi};
  };
  const auto c = run(full_or_coarse(12, 6)), f = run(full_or_coarse(24, 12));
  INFO("max |dq|/U " << c.first << " -> " << f.first << ", max |dphi|/(U a) " << c.second << " -> " << f.second);
  CHECK(f.first < c.first);
  CHECK(f.second < c.second);
  if (!test::coarse_under_sanitizers) {
    CHECK(c.first <= 6e-3);
    CHECK(f.first <= 3e-3);
    CHECK(c.second <= 6e-4);
    CHECK(f.second <= 1.6e-4);
  }
}

TEST_CASE("Volume source, M 0.5: the force of a PG source outside a sphere converges with the paneling",
          "[panel][volume_source][coarse_under_sanitizers]") {
  // No exact image at M > 0 (the stretched sphere is an ellipsoid): a refinement study. The
  // source's PG velocity is the added velocity; the pressure force (isentropic Cp with q
  // including it) on three panelings (128, 512, 2,048 panels); the differences fall at an
  // observed order >= 1. Measured C_F = F/(q π a²): (0.0383, 0.0927, 0.0464), (0.0416, 0.0993,
  // 0.0497), (0.0424, 0.1010, 0.0505); differences 8.0e-3, 2.1e-3 (order 1.95).
  const double a = 0.5, U = 20.0, mach = 0.5, beta = std::sqrt(1.0 - mach * mach);
  const Eigen::Vector3d src(0.6, 0.6, 0.3);
  const double Q = 0.5 * U * 4.0 * pi * 0.25 * 0.25;
  auto force = [&](int rings) {
    const surface_mesh m = test::solver_meshes::spheroid(a, a, rings, 2 * rings);
    const panel_method pm(m, mach);
    onset_flow on;
    on.freestream_A = {-U, 0.0, 0.0};
    const Eigen::Index n = static_cast<Eigen::Index>(m.panel_count());
    Eigen::Matrix3Xd added(3, n);
    for (Eigen::Index i = 0; i < n; ++i)
      added.col(i) = pg_source_velocity(Q, src, pm.physical_panels()[static_cast<std::size_t>(i)].centroid, beta);
    const panel_solution s = pm.solve(on, added);
    const double q = 0.5 * 1.225 * U * U;
    return Eigen::Vector3d(integrate_pressure(m, s.pressure_coefficient, q, Eigen::Vector3d::Zero(), false).force_A /
                           (q * pi * a * a));
  };
  const int r0 = full_or_coarse(8, 4);
  const Eigen::Vector3d f1 = force(r0), f2 = force(2 * r0), f3 = force(4 * r0);
  const double d1 = (f2 - f1).norm(), d2 = (f3 - f2).norm();
  INFO("C_F " << f1.transpose() << " | " << f2.transpose() << " | " << f3.transpose() << "; differences " << d1 << ", "
              << d2 << " (order " << std::log2(d1 / d2) << ")");
  CHECK(f3.norm() > 0.05);  // the source loads the sphere
  CHECK(d2 < 0.5 * d1);
}

TEST_CASE("Volume source: a wrong added-velocity size or a non-finite entry is refused", "[panel][volume_source]") {
  const surface_mesh m = test::solver_meshes::spheroid(0.5, 0.5, 4, 8);
  const panel_method pm(m, 0.0);
  onset_flow on;
  on.freestream_A = {-10.0, 0.0, 0.0};
  CHECK_THROWS_AS(pm.solve(on, Eigen::Matrix3Xd::Zero(3, 3)), invalid_input);
  Eigen::Matrix3Xd bad = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(m.panel_count()));
  bad(1, 2) = std::nan("");
  CHECK_THROWS_AS(pm.solve(on, bad), invalid_input);
}

}  // namespace STORESEP_UNITY_ID
