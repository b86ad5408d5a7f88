// The panel method's perturbation potential at field points (panel_method::perturbation_potentials,
// report 000 eq. 4 without the field term), the boundary value the full-potential field box
// takes from the integral representation: checked against the sphere's exact potential (Lamb
// §92), the internal Dirichlet condition (report 000 eq. 6: φ = 0 inside, μ on the surface),
// the velocity kernels (an independent evaluation: ∫ u·dl along a path equals the potential
// difference, compressible), the jump μ_w across a thin wing's wake, and thread counts.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "solver_meshes.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/core/units.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::test::full_or_coarse;

namespace {
constexpr double R = 0.7, U = 30.0;

onset_flow axial_onset() {
  onset_flow on;
  on.freestream_A = {-U, 0.0, 0.0};
  return on;
}

Eigen::VectorXd potentials(const panel_method& pm, const panel_solution& s, const Eigen::Matrix3Xd& points) {
  Eigen::VectorXd phi;
  pm.perturbation_potentials(s, points, phi);
  return phi;
}
}  // namespace

TEST_CASE("Panel perturbation potential: the sphere's exact potential outside, zero inside, mu on the surface",
          "[panel][potential][coarse_under_sanitizers]") {
  // Exact (u∞ = −U x̂, θ from +x): φ = −U R³ cos θ / (2 r²). The flat panels lie inside the
  // sphere by up to the facet sag δ = R (Δθ)²/8 (1.6e-3 R at 28 rings): the paneled body is a
  // slightly smaller one, whose dipole differs by O(δ/R), decaying as (R/r)². Tolerance
  // 2 (δ/R)(R/r)² U R, floored at 2e-4 U R (the surface potential's error, sphere_test.cpp).
  // Measured at 28 rings: 1.57e-3 U R at r = 1.1 R.
  const int rings = full_or_coarse(28, 12);
  const panel_method pm(test::solver_meshes::spheroid(R, R, rings, 2 * rings), 0.0);
  const panel_solution s = pm.solve(axial_onset());
  const double sag = std::pow(std::numbers::pi / rings, 2) / 8.0;  // δ/R
  double outside = 0.0, inside = 0.0;
  for (double r : {1.1 * R, 1.5 * R, 3.0 * R, 10.0 * R})
    for (double theta : {0.1, 0.7, 1.3, 2.0, 2.9}) {
      Eigen::Matrix3Xd p(3, 1);
      p.col(0) = r * Eigen::Vector3d(std::cos(theta), std::sin(theta) * std::cos(0.4), std::sin(theta) * std::sin(0.4));
      const double exact = -U * R * R * R * std::cos(theta) / (2.0 * r * r);
      const double tolerance = std::max(2e-4, 2.0 * sag * R * R / (r * r));
      outside = std::max(outside, std::abs(potentials(pm, s, p)[0] - exact) / (U * R) / tolerance);
      p.col(0) *= 0.5 * R / r;  // inside: φ = 0 (internal Dirichlet)
      inside = std::max(inside, std::abs(potentials(pm, s, p)[0]) / (U * R));
    }
  // On the surface: the inner limit at a centroid is the collocation equation (0 to the LU's
  // round-off), the outer limit μ_i (the doublet sheet jumps by μ). At ±1e-7 R the limits
  // differ from the values at the point by ε ∂φ/∂n ≈ 1e-7 U R.
  double inner = 0.0, outer = 0.0;
  const auto& panels = pm.physical_panels();
  Eigen::Matrix3Xd in(3, static_cast<Eigen::Index>(panels.size())), out(3, in.cols());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    in.col(static_cast<Eigen::Index>(i)) = panels[i].centroid - 1e-7 * R * panels[i].normal;
    out.col(static_cast<Eigen::Index>(i)) = panels[i].centroid + 1e-7 * R * panels[i].normal;
  }
  const Eigen::VectorXd phi_in = potentials(pm, s, in), phi_out = potentials(pm, s, out);
  inner = phi_in.cwiseAbs().maxCoeff() / (U * R);
  outer = (phi_out - s.doublet).cwiseAbs().maxCoeff() / (U * R);
  INFO("outside (error / tolerance) " << outside << ", inside " << inside << ", inner limit " << inner << ", outer limit - mu " << outer);
  CHECK(outside <= 1.0);
  CHECK(inside <= full_or_coarse(2e-4, 2e-3));  // 1.2e-5 measured at 28 rings: the internal Dirichlet condition holds in the body
  CHECK(inner <= 1e-6);
  CHECK(outer <= 1e-6);
}

TEST_CASE("Panel perturbation potential at M 0.6: differences equal the path integral of the velocity kernels",
          "[panel][potential][compressible][coarse_under_sanitizers]") {
  // An independent evaluation: the velocity kernels (velocity_at, through the Göthert map of
  // velocities u = u'/β) integrated along a curved path by 16-point Gauss–Legendre per segment
  // must give the potential kernels' difference φ(B) − φ(A): the map is φ(x) = φ'(x/β, y, z).
  // Both evaluate the same strengths; the quadrature is exact to ~1e-10 on these smooth paths and
  // the kernels' multipole switch (influence.hpp: 1e-4 of the velocity there) bounds the rest.
  const double mach = 0.6;
  const panel_method pm(test::solver_meshes::spheroid(2.0 * R, 0.5 * R, full_or_coarse(24, 12), full_or_coarse(24, 12)),
                        mach);
  onset_flow on;
  const double alpha = 5.0 * units::degree;
  on.freestream_A = -U * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
  const panel_solution s = pm.solve(on);
  // a helix around the body from upstream to downstream, 1.5 R to 3 R from the axis
  auto path = [](double t) {
    const double r = R * (1.5 + 1.5 * t);
    return Eigen::Vector3d(4.0 * R * (1.0 - 2.0 * t), r * std::cos(3.0 * t), r * std::sin(3.0 * t));
  };
  auto tangent = [](double t) {
    const double r = R * (1.5 + 1.5 * t), dr = 1.5 * R;
    return Eigen::Vector3d(-8.0 * R, dr * std::cos(3.0 * t) - 3.0 * r * std::sin(3.0 * t),
                           dr * std::sin(3.0 * t) + 3.0 * r * std::cos(3.0 * t));
  };
  // 16-point Gauss–Legendre nodes and weights on [−1, 1] (Golub–Welsch on the Jacobi matrix)
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(16, 16);
  for (int k = 1; k < 16; ++k) J(k, k - 1) = J(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gl(J);
  const int segments = 8;
  Eigen::Matrix3Xd nodes(3, segments * 16);
  Eigen::VectorXd weight(segments * 16);
  std::vector<Eigen::Vector3d> dl(static_cast<std::size_t>(segments * 16));
  for (int g = 0; g < segments; ++g)
    for (int k = 0; k < 16; ++k) {
      const double t = (g + 0.5 * (1.0 + gl.eigenvalues()[k])) / segments;
      nodes.col(16 * g + k) = path(t);
      weight[16 * g + k] = 2.0 * gl.eigenvectors()(0, k) * gl.eigenvectors()(0, k) * 0.5 / segments;
      dl[static_cast<std::size_t>(16 * g + k)] = tangent(t);
    }
  Eigen::Matrix3Xd u;
  pm.direct_perturbation_velocities(s, nodes, u);
  double integral = 0.0, scale = 0.0;
  for (Eigen::Index k = 0; k < nodes.cols(); ++k) {
    integral += weight[k] * u.col(k).dot(dl[static_cast<std::size_t>(k)]);
    scale += weight[k] * u.col(k).norm() * dl[static_cast<std::size_t>(k)].norm();
  }
  Eigen::Matrix3Xd ends(3, 2);
  ends.col(0) = path(0.0);
  ends.col(1) = path(1.0);
  const Eigen::VectorXd phi = potentials(pm, s, ends);
  INFO("phi(B) - phi(A) " << phi[1] - phi[0] << ", path integral " << integral << ", |u| |dl| " << scale);
  CHECK(std::abs(phi[1] - phi[0] - integral) <= 2e-4 * scale);
  CHECK(std::abs(phi[1] - phi[0]) >= 0.05 * scale);  // the test sees a real difference
}

TEST_CASE("Panel perturbation potential: a thin wing's potential jumps by mu_w across its wake, as across the sheet",
          "[panel][potential][thin_wing][coarse_under_sanitizers]") {
  // The doublet potential jumps by +μ from a panel's back side to its front: across the wing's
  // sheet by the trailing-edge panel's μ, across the wake by μ_w; the Kutta condition makes
  // them equal at the trailing edge (Morino), so the jump is continuous through it (round-off).
  // Lifting, so the jump is not zero: compared with the strip's μ_w. Threads 1 and 2 agree bit for bit.
  const double c = 1.0, s_half = 2.0;
  const int chordwise = full_or_coarse(8, 4), spanwise = full_or_coarse(12, 6);
  panel_method_options o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  const auto mesh = test::solver_meshes::wing(c, c, s_half, 0.0, 0.0, chordwise, spanwise);
  const panel_method pm(mesh, 0.0, o1), pm2(mesh, 0.0, o2);
  const double alpha = 4.0 * units::degree;
  onset_flow on;
  on.freestream_A = -U * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
  const panel_solution s = pm.solve(on);
  const auto& te = mesh.components[0].trailing_edge;
  double worst = 0.0, largest = 0.0;
  Eigen::Matrix3Xd all(3, 0);
  for (std::size_t k = 0; k < te.size(); ++k) {
    const double y = 0.5 * (mesh.vertices[static_cast<std::size_t>(te[k].vertex_a)].y() +
                            mesh.vertices[static_cast<std::size_t>(te[k].vertex_b)].y());
    Eigen::Matrix3Xd p(3, 4);
    const double e = 1e-7;
    p.col(0) = Eigen::Vector3d(-c - 0.5 * c, y, -e);  // the wake (along −x), upper side (z down)
    p.col(1) = Eigen::Vector3d(-c - 0.5 * c, y, e);
    p.col(2) = Eigen::Vector3d(-c + 1e-3 * c, y, -e);  // the sheet just ahead of the trailing edge
    p.col(3) = Eigen::Vector3d(-c + 1e-3 * c, y, e);
    const Eigen::VectorXd phi = potentials(pm, s, p);
    const double wake_jump = phi[0] - phi[1], sheet_jump = phi[2] - phi[3];
    const double mu_w = s.wake_doublet[static_cast<Eigen::Index>(k)];
    worst = std::max({worst, std::abs(std::abs(wake_jump) - std::abs(mu_w)), std::abs(wake_jump - sheet_jump)});
    largest = std::max(largest, std::abs(mu_w));
    all.conservativeResize(3, all.cols() + 4);
    all.rightCols(4) = p;
  }
  INFO("max |mu_w| " << largest << ", worst jump mismatch " << worst);
  CHECK(largest > 0.01 * U * c);
  CHECK(worst <= 1e-6 * largest);
  const panel_solution s2 = pm2.solve(on);
  Eigen::VectorXd a, b;
  pm.perturbation_potentials(s, all, a);
  pm2.perturbation_potentials(s2, all, b);
  CHECK((a - b).cwiseAbs().maxCoeff() == 0.0);
}

}  // namespace STORESEP_UNITY_ID
