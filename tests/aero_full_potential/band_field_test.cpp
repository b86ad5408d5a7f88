// Issue 11 stage 2, "Coupling": the band field (aero/full_potential/band_field.hpp), the full
// potential's finite volumes with the body as a band of Dirichlet cells. Each check against an
// independent reference: the exact potential of a sphere (M 0, second order in h); G_nl ≡ 0 in the
// linear limits; the volume integral returning the potential whose discrete L_PG it is given
// (the coupling's consistency); G_nl against the plain formula ρ[∇²φ − M²/a² ∇Φ·H∇Φ] of an exact
// field; the classification (a thin plate, a closed sphere); the Picard solve at M 0.5 and its
// mass balance; input errors. The Newton mode ("[band_newton]"): Newton against Picard (the same
// equations), a supersonic pocket, the coupled loop with Newton, the shock diagnostics.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[band_newton]" -s
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <array>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <vector>

#include "aero_panel/solver_meshes.hpp"
#include "field_fixtures.hpp"
#include "storesep/aero/full_potential/band_field.hpp"
#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/full_potential/shock_diagnostics.hpp"
#include "storesep/aero/full_potential/volume_integral.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep::aero::full_potential;
using storesep::test::coarse_under_sanitizers;
using storesep::test::full_or_coarse;
using triangles = std::vector<band_field::triangle>;

/// The unit sphere as an icosahedron subdivided `level` times (20 · 4^level flat triangles).
triangles icosphere(int level, double radius = 1.0) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Eigen::Vector3d, 12> v{{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  triangles out;
  for (const auto& face : f) out.push_back({v[face[0]].normalized(), v[face[1]].normalized(), v[face[2]].normalized()});
  for (int l = 0; l < level; ++l) {
    triangles next;
    for (const auto& tr : out) {
      const Eigen::Vector3d a = (tr[0] + tr[1]).normalized(), b = (tr[1] + tr[2]).normalized(), c = (tr[2] + tr[0]).normalized();
      next.push_back({tr[0], a, c});
      next.push_back({tr[1], b, a});
      next.push_back({tr[2], c, b});
      next.push_back({a, b, c});
    }
    out = next;
  }
  for (auto& tr : out)
    for (auto& p : tr) p *= radius;
  return out;
}

/// Φ = x (1 + R³/(2 r³)): the unit sphere in incompressible uniform flow (Lamb §92).
double sphere_potential(const Eigen::Vector3d& p) { return p.x() * (1.0 + 0.5 / std::pow(p.norm(), 3)); }

box_grid cube(double half_width, double spacing, double stretch_mach = 0.0) {
  box_grid_settings gs;
  gs.spacing = spacing;
  gs.stretch_mach = stretch_mach;
  gs.lower = Eigen::Vector3d::Constant(-half_width);
  gs.upper = Eigen::Vector3d::Constant(half_width);
  return box_grid(gs);
}

Eigen::VectorXd values_at(const band_field& f, double (*potential)(const Eigen::Vector3d&)) {
  Eigen::VectorXd v(f.dirichlet_points().cols());
  for (Eigen::Index q = 0; q < v.size(); ++q) v[q] = potential(f.dirichlet_points().col(q));
  return v;
}

Eigen::Vector3d centre_of(const box_grid& g, int cell) {
  const auto [i, j, k] = g.ijk(cell);
  return g.centre(i, j, k);
}

/// A reproducible value in [0.5, 1.5) (no library RNG).
double scrambled(std::size_t n) {
  const double x = std::sin(12.9898 * static_cast<double>(n) + 78.233) * 43758.5453;
  return 0.5 + (x - std::floor(x));
}

TEST_CASE("band field: the unit sphere at M 0 with the exact Dirichlet band converges at second order",
          "[band_field][coarse_under_sanitizers]") {
  // The 7-point Laplacian's truncation is (h²/12) Σ ∂⁴Φ and the half-cell box faces' flux error
  // O(h), so the unknowns' error against the exact potential is O(h²). Pre-asymptotic here: the
  // unknowns reach closer to the sphere as h falls (r ≥ 1 + 1.01 h), where ∂⁴Φ ∝ r⁻⁷, so the
  // ratio per halving approaches 4 from below. Measured, max over all unknowns / over r ≥ 1.5
  // (unknown on every grid): R/3 → R/6 → R/12 ratios 2.2, 2.8 / 2.9, 3.4 (R/4 → R/8 → R/16:
  // 2.5, 3.2 / 2.9, 3.7). Asked: monotone, the finest ratio of the fixed region above 3
  // (order ≥ 1.6), every error below 0.5 h² (the O(h²) bound; measured 0.02-0.05 h²).
  const std::vector<int> per_radius = full_or_coarse(std::vector<int>{3, 6, 12}, std::vector<int>{3, 6});
  std::vector<double> errors, outer_errors;
  for (int n : per_radius) {
    const box_grid grid = cube(2.0, 1.0 / n);
    band_field f(grid, icosphere(3), band_field_settings{});
    f.set_dirichlet_potentials(values_at(f, sphere_potential));
    const band_field_diagnostics d = f.solve();
    REQUIRE(d.converged);
    const Eigen::VectorXd phi = f.cell_potential();
    double error = 0.0, outer = 0.0;
    for (int a = 0; a < f.unknown_count(); ++a) {
      const int c = f.unknown_cell(a);
      const double e = std::abs(phi[c] - sphere_potential(centre_of(grid, c)));
      error = std::max(error, e);
      if (centre_of(grid, c).norm() >= 1.5) outer = std::max(outer, e);
    }
    INFO("h = R/" << n << ": max |Φ − Φ_exact| = " << error << " (r ≥ 1.5: " << outer << ") over " << f.unknown_count()
                  << " unknowns, " << d.iterations << " Picard, " << d.linear_iterations << " CG iterations");
    CHECK(error < 0.5 / (n * n));
    errors.push_back(error);
    outer_errors.push_back(outer);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    INFO("error ratios " << errors[i - 1] / errors[i] << " (r ≥ 1.5: " << outer_errors[i - 1] / outer_errors[i] << ")");
    CHECK(errors[i - 1] / errors[i] > 2.0);
    CHECK(outer_errors[i - 1] / outer_errors[i] > 2.5);
  }
  if (!coarse_under_sanitizers) CHECK(outer_errors[1] / outer_errors[2] > 3.0);
}

/// Φ = x + ξ/(2ρ³), ρ = |(ξ, y, z)|, ξ = x/β at M 0.5: harmonic in stretched coordinates, so an
/// exact solution of L_PG(Φ) = 0 (the Göthert-stretched unit sphere's dipole).
double stretched_dipole(const Eigen::Vector3d& p) {
  const Eigen::Vector3d xi(p.x() / 0.86602540378443865, p.y(), p.z());
  return p.x() + 0.5 * xi.x() / std::pow(xi.norm(), 3);
}

TEST_CASE("band field: the linear limit at M 0.5 solves L_PG (the stretched sphere's dipole)",
          "[band_field][coarse_under_sanitizers]") {
  // nonlinear = false: the operator is the 7-point Laplacian in ξ = x/β, so the same problem
  // as the M 0 sphere in stretched coordinates: the error is that case's O(h²) (measured at
  // R/6: 9.91e-4 at M 0, here 9.94e-4; the band, marked by physical distance, differs a
  // little). Asked below 0.1 h² (M 0: 0.02-0.05 h²); a wrong x coefficient errs by O(M² φ) ≈ 0.1.
  band_field_settings s;
  s.mach = 0.5;
  s.nonlinear = false;
  const int n = full_or_coarse(6, 3);
  const box_grid grid = cube(2.0, 1.0 / n, 0.5);
  triangles body = icosphere(3);
  for (auto& tr : body)
    for (auto& p : tr) p.x() *= grid.stretch();  // the unit sphere of ξ, physical
  band_field f(grid, body, s);
  f.set_dirichlet_potentials(values_at(f, stretched_dipole));
  const band_field_diagnostics d = f.solve();
  REQUIRE(d.converged);
  const Eigen::VectorXd phi = f.cell_potential();
  double error = 0.0;
  for (int a = 0; a < f.unknown_count(); ++a) {
    const int c = f.unknown_cell(a);
    error = std::max(error, std::abs(phi[c] - stretched_dipole(centre_of(grid, c))));
  }
  INFO("h = R/" << n << ": max |Φ − Φ_exact| = " << error << ", " << d.iterations << " Picard iterations");
  CHECK(error < 0.1 / (n * n));
  CHECK(error > 0.0);
}

TEST_CASE("band field: G_nl vanishes to round-off in the linear limits", "[band_field]") {
  // nonlinear = false: ρ̃ ≡ κ face by face, so L_PG − L_FP is exactly 0 for any field; at M 0
  // with the density on, ρ = 1 exactly (the bracket is 1 + 0) and κ = β² = 1: 0 again.
  // The same field at M 0.5 with the density on gives a G_nl that is not 0 (the check can fail).
  const triangles sphere = icosphere(2);
  auto any_field = [&](band_field& f) {
    Eigen::VectorXd v(f.dirichlet_points().cols());
    for (Eigen::Index q = 0; q < v.size(); ++q) v[q] = f.dirichlet_points()(0, q) + 0.3 * scrambled(static_cast<std::size_t>(q));
    f.set_dirichlet_potentials(v);
    Eigen::VectorXd cells(f.grid().cell_count());
    for (Eigen::Index c = 0; c < cells.size(); ++c)
      cells[c] = centre_of(f.grid(), static_cast<int>(c)).x() + 0.3 * scrambled(static_cast<std::size_t>(c) + 7);
    f.set_unknown_potentials(cells);
  };
  Eigen::VectorXd g;
  {
    band_field_settings s;
    s.mach = 0.5;
    s.nonlinear = false;
    band_field f(cube(2.0, 0.25, 0.5), sphere, s);
    any_field(f);
    f.nonlinear_sources(g);
    CHECK(g.cwiseAbs().maxCoeff() == 0.0);
    f.solve();
    f.nonlinear_sources(g);
    CHECK(g.cwiseAbs().maxCoeff() == 0.0);
  }
  {
    band_field f(cube(2.0, 0.25), sphere, band_field_settings{});
    any_field(f);
    f.nonlinear_sources(g);
    CHECK(g.cwiseAbs().maxCoeff() == 0.0);
  }
  {
    band_field_settings s;
    s.mach = 0.5;
    band_field f(cube(2.0, 0.25, 0.5), sphere, s);
    any_field(f);
    f.nonlinear_sources(g);
    CHECK(g.cwiseAbs().maxCoeff() > 1e-3);
  }
}

/// A Gaussian bump of width s in the stretched coordinates ξ = (x/β, y, z) at M 0.5.
constexpr double bump_width = 0.3;
constexpr double bump_beta = 0.86602540378443865;  // √(1 − 0.5²)
double stretched_bump(const Eigen::Vector3d& p) {
  const Eigen::Vector3d xi(p.x() / bump_beta, p.y(), p.z());
  return std::exp(-xi.squaredNorm() / (2.0 * bump_width * bump_width));
}
double stretched_bump_total(const Eigen::Vector3d& p) { return p.x() + stretched_bump(p); }

TEST_CASE("band field: the volume integral of the discrete L_PG of a bump returns the bump", "[band_field]") {
  // What the coupling rests on: L_PG on the band field's stencil is the 7-point Laplacian in
  // stretched coordinates, volume_integral.hpp inverts the continuous one for a cell-constant
  // source; each errs by O(h²) ((h²/12) ∂⁴ and the cell-constant (h²/24) ∇²G), so
  // ∭ K L_PG(φ) dV_ξ = φ + O(h²), relative to max φ = 1
  // (the bump's tail at the box faces ±5s, e^-12.5, is far below). The leading term is the 7-point
  // stencil's (h²/12) ∇²φ = (1/4)(h/s)² max φ at the centre: measured 0.23 and 0.26 (h/s)²
  // (4.0e-2, 1.1e-2 at h = s/2.4, s/4.8); asked below 0.35 (h/s)² and a ratio above 3.
  const std::vector<double> spacings = full_or_coarse(std::vector<double>{0.125, 0.0625}, std::vector<double>{0.25, 0.125});
  std::vector<double> errors;
  for (double h : spacings) {
    band_field_settings s;
    s.mach = 0.5;
    const box_grid grid = cube(1.5, h, 0.5);
    band_field f(grid, {}, s);
    f.set_dirichlet_potentials(values_at(f, stretched_bump_total));
    Eigen::VectorXd cells(grid.cell_count());
    for (int c = 0; c < grid.cell_count(); ++c) cells[c] = stretched_bump_total(centre_of(grid, c));
    f.set_unknown_potentials(cells);
    Eigen::VectorXd source;
    f.linear_operator(source);
    cartesian_box box;
    box.cells = {grid.count(0), grid.count(1), grid.count(2)};
    box.spacing = Eigen::Vector3d::Constant(h);
    box.origin = grid.settings().lower;  // the stretched corner
    const volume_integral vi(box);
    volume_integral_workspace ws(vi);
    std::vector<double> phi(box.cell_count());
    vi.compute_cell_potential(std::span<const double>(source.data(), static_cast<std::size_t>(source.size())), phi, ws);
    double error = 0.0;
    for (int c = 0; c < grid.cell_count(); ++c)
      error = std::max(error, std::abs(phi[static_cast<std::size_t>(c)] - stretched_bump(centre_of(grid, c))));
    INFO("h = " << h << ": max |φ_VI − φ| / max φ = " << error);
    CHECK(error < 0.35 * h * h / (bump_width * bump_width));
    errors.push_back(error);
  }
  CHECK(errors[0] / errors[1] > (coarse_under_sanitizers ? 2.0 : 3.0));
}

/// A physical Gaussian perturbation φ = A e^{−r²/(2s²)} and its gradient and Hessian.
constexpr double perturbation_amplitude = 0.05;
struct exact_field {
  double phi;
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
};
exact_field gaussian(const Eigen::Vector3d& p) {
  const double s2 = bump_width * bump_width;
  const double phi = perturbation_amplitude * std::exp(-p.squaredNorm() / (2.0 * s2));
  return {phi, -phi * p / s2, phi * (p * p.transpose() / (s2 * s2) - Eigen::Matrix3d::Identity() / s2)};
}
double gaussian_total(const Eigen::Vector3d& p) { return p.x() + gaussian(p).phi; }

TEST_CASE("band field: G_nl at M 0.5 against the plain formula of the nonlinear remainder", "[band_field]") {
  // Independent reference, written out from the exact field: ∇·(ρ∇Φ) = ρ∇²Φ + ∇ρ·∇Φ with
  // dρ/dq² = −(M²/2) ρ/a² and ∇q² = 2H∇Φ, so ∇·(ρ∇Φ) = ρ[∇²φ − (M²/a²) ∇Φ·H∇Φ], a² = 1 +
  // (γ−1)/2 M² (1 − q²), ρ = (a²)^{1/(γ−1)} (report 000 eq. 2); G = β²φ_xx + φ_yy + φ_zz − that.
  // The discrete faces (normal difference, mean centred tangential velocities) are second-order
  // consistent, the field subcritical (no bias), so the error falls as h²: relative to max|G|,
  // measured 9.8e-2 and 2.7e-2 at h = s/2.4, s/4.8 (ratio 3.6); asked O(h): below
  // 0.5 h/s, and a ratio above 2.
  const double mach = 0.5, gamma = 1.4, beta2 = 1.0 - mach * mach;
  const std::vector<double> spacings = full_or_coarse(std::vector<double>{0.125, 0.0625}, std::vector<double>{0.25, 0.125});
  std::vector<double> errors;
  for (double h : spacings) {
    band_field_settings s;
    s.mach = mach;
    const box_grid grid = cube(1.25, h, mach);  // G_nl is local: the box faces take the exact Φ
    band_field f(grid, {}, s);
    f.set_dirichlet_potentials(values_at(f, gaussian_total));
    Eigen::VectorXd cells(grid.cell_count());
    for (int c = 0; c < grid.cell_count(); ++c) cells[c] = gaussian_total(centre_of(grid, c));
    f.set_unknown_potentials(cells);
    Eigen::VectorXd g;
    f.nonlinear_sources(g);
    double error = 0.0, scale = 0.0;
    for (int c = 0; c < grid.cell_count(); ++c) {
      const exact_field e = gaussian(centre_of(grid, c));
      const Eigen::Vector3d v = Eigen::Vector3d::UnitX() + e.gradient;
      const double a2 = 1.0 + 0.5 * (gamma - 1.0) * mach * mach * (1.0 - v.squaredNorm());
      const double rho = std::pow(a2, 1.0 / (gamma - 1.0));
      const double lpg = beta2 * e.hessian(0, 0) + e.hessian(1, 1) + e.hessian(2, 2);
      const double lfp = rho * (e.hessian.trace() - mach * mach / a2 * v.dot(e.hessian * v));
      error = std::max(error, std::abs(g[c] - (lpg - lfp)));
      scale = std::max(scale, std::abs(lpg - lfp));
    }
    INFO("h = " << h << ": max |G_nl − G_exact| / max |G_exact| = " << error / scale << " (max |G| = " << scale << ")");
    CHECK(error / scale < 0.5 * h / bump_width);
    errors.push_back(error / scale);
  }
  CHECK(errors[0] / errors[1] > (coarse_under_sanitizers ? 1.5 : 2.0));
}

TEST_CASE("band field: a thin plate splits no face, a closed sphere's inside is excluded", "[band_field]") {
  const double h = 0.25, bw = band_field_settings{}.band_width;
  {
    // Zero thickness at z = 0.03 (between centre planes), reaching out of the box downstream
    // like a wake strip: no face of an unknown cell crosses it, unknowns on both sides.
    const box_grid grid = cube(2.0, h);
    const Eigen::Vector3d a(-1, -1, 0.03), b(5, -1, 0.03), c(5, 1, 0.03), d(-1, 1, 0.03);
    const Eigen::Vector3d far(1e15, 0, 0);  // a triangle far outside the box marks nothing
    band_field f(grid, {{a, b, c}, {a, c, d}, {far, far + Eigen::Vector3d::UnitY(), far + Eigen::Vector3d::UnitZ()}},
                 band_field_settings{});
    int crossings = 0, faces = 0, above = 0, below = 0, enclosed = 0;
    auto crosses = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
      if ((p.z() - 0.03) * (q.z() - 0.03) >= 0.0) return false;
      const double t = (0.03 - p.z()) / (q.z() - p.z());
      const Eigen::Vector3d x = p + t * (q - p);
      return x.x() >= -1.0 && x.x() <= 5.0 && std::abs(x.y()) <= 1.0;
    };
    for (int cell = 0; cell < grid.cell_count(); ++cell) {
      const auto [i, j, k] = grid.ijk(cell);
      const Eigen::Vector3d p = grid.centre(i, j, k);
      if (f.kind(cell) == band_cell_kind::interior) {
        // Only band cells can be interior here: nothing is enclosed.
        const bool near = std::abs(p.z() - 0.03) <= bw * h + 1e-12 && p.x() >= -1.0 - bw * h && std::abs(p.y()) <= 1.0 + bw * h;
        if (!near) ++enclosed;
      }
      if (f.kind(cell) != band_cell_kind::unknown) continue;
      (p.z() > 0.03 ? above : below) += std::abs(p.y()) < 1.0 && p.x() > 0.0 ? 1 : 0;
      for (const auto& n : std::array<std::array<int, 3>, 6>{
               {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}}}) {
        if (!grid.inside(n[0], n[1], n[2])) continue;
        ++faces;
        if (crosses(p, grid.centre(n[0], n[1], n[2]))) ++crossings;
        if (f.kind(grid.index(n[0], n[1], n[2])) == band_cell_kind::interior) ++crossings;  // must be unknown or Dirichlet
      }
    }
    INFO(faces << " faces of unknown cells; " << above << " unknowns above and " << below << " below the plate");
    CHECK(crossings == 0);
    CHECK(enclosed == 0);
    CHECK(above > 0);
    CHECK(below > 0);
    // The plate's band: the two cell layers at z = −0.125 and 0.125 (within 1.01 h of z = 0.03).
    CHECK(f.band_count() > 0);
  }
  {
    // A closed sphere: its inside (r < 1 − bw h) is interior, its outside (r > 1 + bw h) unknown.
    const box_grid grid = cube(2.0, h);
    band_field f(grid, icosphere(2), band_field_settings{});
    int wrong = 0, inside = 0;
    for (int cell = 0; cell < grid.cell_count(); ++cell) {
      const double r = centre_of(grid, cell).norm();
      if (r < 1.0 - bw * h) {
        ++inside;
        if (f.kind(cell) != band_cell_kind::interior) ++wrong;
      }
      if (r > 1.0 + bw * h && f.kind(cell) != band_cell_kind::unknown) ++wrong;
      if (r < 1.0 && f.kind(cell) == band_cell_kind::unknown) ++wrong;
    }
    CHECK(inside > 0);
    CHECK(wrong == 0);
    CHECK(f.interior_count() > inside);
  }
}

TEST_CASE("band field: Picard converges at M 0.5 and the mass balance closes", "[band_field][coarse_under_sanitizers]") {
  // A Dirichlet band from the incompressible sphere field at M 0.5 (any smooth data will do: the
  // solve must converge to the residual drop). Conservation: the outflow through a closed box of
  // faces around the band is the Dirichlet cells' net outflow plus the unknowns' residuals inside
  // (an identity to round-off), and with the residual at 1e-8 the two fluxes agree to 1e-6 of
  // the inflow.
  band_field_settings s;
  s.mach = 0.5;
  const double h = full_or_coarse(1.0 / 6.0, 0.25);
  const box_grid grid = cube(2.5, h, 0.5);
  band_field f(grid, icosphere(3), s);
  f.set_dirichlet_potentials(values_at(f, sphere_potential));
  const band_field_diagnostics d = f.solve();
  INFO(d.iterations << " Picard, " << d.linear_iterations << " CG iterations, drop " << d.residual_drop
                    << ", max local Mach " << d.max_local_mach);
  CHECK(d.converged);
  CHECK_FALSE(d.diverged);
  CHECK(d.residual_drop <= s.residual_drop);
  CHECK(d.iterations < 40);
  CHECK(d.max_local_mach > 0.5);
  CHECK(d.max_local_mach < 1.0);
  const std::array<int, 3> lo{3, 3, 3}, hi{grid.count(0) - 3, grid.count(1) - 3, grid.count(2) - 3};
  const band_mass_balance m = f.mass_flux(lo, hi);
  double inside = 0.0;
  for (int a = 0; a < f.unknown_count(); ++a) {
    const auto ijk = grid.ijk(f.unknown_cell(a));
    bool in = true;
    for (std::size_t e = 0; e < 3; ++e) in = in && ijk[e] >= lo[e] && ijk[e] < hi[e];
    if (in) inside += f.residual()[a];
  }
  const double dirichlet = f.dirichlet_outflow();
  INFO("outflow " << m.net << ", Dirichlet cells' " << dirichlet << ", inflow " << m.inflow);
  CHECK(m.inflow > 0.1);
  CHECK(std::abs(m.net - dirichlet - inside) <= 1e-12 * m.inflow);
  CHECK(std::abs(m.net - dirichlet) <= 1e-6 * m.inflow);
  // A warm start with the same values: already converged.
  f.set_dirichlet_potentials(values_at(f, sphere_potential));
  const band_field_diagnostics again = f.solve();
  CHECK(again.converged);
  CHECK(again.iterations == 0);
}

TEST_CASE("band field: bad input is refused naming the key", "[band_field]") {
  const triangles sphere = icosphere(1);
  band_field_settings m5;
  m5.mach = 0.5;
  CHECK_THROWS_WITH(band_field(cube(2.0, 0.25), sphere, m5), Catch::Contains("grid.stretch_mach"));
  triangles bad = sphere;
  bad[3][1].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(band_field(cube(2.0, 0.25), bad, band_field_settings{}), Catch::Contains("band_field.surfaces[3]"));
  band_field f(cube(2.0, 0.25), sphere, band_field_settings{});
  CHECK_THROWS_WITH(f.set_dirichlet_potentials(Eigen::VectorXd::Zero(f.dirichlet_points().cols() - 1)),
                    Catch::Contains("band_field.dirichlet_potentials"));
  CHECK_THROWS_WITH(f.solve(), Catch::Contains("set_dirichlet_potentials"));
  Eigen::VectorXd v = values_at(f, sphere_potential);
  v[2] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(f.set_dirichlet_potentials(v), Catch::Contains("band_field.dirichlet_potentials[2]"));
  band_field_settings thin;
  thin.band_width = 0.5;
  CHECK_THROWS_WITH(band_field(cube(2.0, 0.25), sphere, thin), Catch::Contains("band_field.band_width"));
  box_grid_settings half;
  half.spacing = 0.25;
  half.lower = Eigen::Vector3d(-2, 0, -2);
  half.upper = Eigen::Vector3d(2, 2, 2);
  half.symmetry_y = true;
  CHECK_THROWS_WITH(band_field(box_grid(half), sphere, band_field_settings{}), Catch::Contains("grid.symmetry_y"));
  CHECK_THROWS_WITH(band_field(cube(1.0, 2.0 / 300.0), sphere, band_field_settings{}), Catch::Contains("at most 2e7 cells"));
  band_field_settings budget;
  budget.classification_budget = 100;
  CHECK_THROWS_WITH(band_field(cube(2.0, 0.25), sphere, budget), Catch::Contains("band_field.classification_budget"));
  band_field_settings wide;
  wide.band_width = 8.0;
  const Eigen::Vector3d a(-1, -1, 0.01), b(1, -1, 0.01), c(0, 1, 0.01);
  CHECK_THROWS_WITH(band_field(cube(0.5, 0.25), {{a, b, c}}, wide), Catch::Contains("band_field.surfaces"));
  CHECK_THROWS_AS(band_field(cube(0.5, 0.25), {{a, b, c}}, wide), storesep::invalid_input);
}

// ---- The Newton mode (band_field_settings::newton) and the shock diagnostics ----------------

band_field_settings newton_on(band_field_settings s) {
  s.newton.enabled = true;
  return s;
}

/// max |Φ_a − Φ_b| over the unknown cells of two fields on one grid and band.
double field_difference(const band_field& a, const band_field& b) {
  const Eigen::VectorXd pa = a.cell_potential(), pb = b.cell_potential();
  double d = 0.0;
  for (int u = 0; u < a.unknown_count(); ++u) d = std::max(d, std::abs(pa[a.unknown_cell(u)] - pb[a.unknown_cell(u)]));
  return d;
}

TEST_CASE("band field: the residual's loops on several threads give the serial field bit for bit",
          "[band_field][band_threads][coarse_under_sanitizers]") {
  // Each face and cell is written by one thread and the residual is a gather over each cell's
  // six faces (no shared sums), so the Picard and Newton solves, G_nl and the diagnostics are
  // identical for 1, 2 and 3 threads. The upwind bias is made active (M_c 0.6 < the sphere's
  // local Mach ≈ 0.75) so that its loop is exercised too.
  band_field_settings s;
  s.mach = 0.5;
  s.bias = {1.0, 0.6};
  const box_grid grid = cube(2.5, full_or_coarse(0.2, 0.3), 0.5);
  const triangles sphere = icosphere(3);
  for (bool newton : {false, true}) {
    Eigen::VectorXd phi[3], g[3];
    band_field_diagnostics d[3];
    for (int t = 1; t <= 3; ++t) {
      band_field_settings st = newton ? newton_on(s) : s;
      st.threads = t;
      band_field f(grid, sphere, st);
      f.set_dirichlet_potentials(values_at(f, sphere_potential));
      d[t - 1] = f.solve();
      phi[t - 1] = f.cell_potential();
      f.nonlinear_sources(g[t - 1]);
    }
    INFO((newton ? "Newton" : "Picard") << ": " << d[0].iterations << " iterations, " << d[0].linear_iterations
                                        << " CG, drop " << d[0].residual_drop << ", max local Mach " << d[0].max_local_mach);
    CHECK(d[0].converged);
    CHECK(d[0].max_local_mach > 0.6);
    for (int t = 1; t < 3; ++t) {
      // NaN at the interior cells on every side: compare where finite, and the NaN pattern
      CHECK((phi[t].array().isNaN() == phi[0].array().isNaN()).all());
      CHECK((phi[t].array().isNaN() || phi[t].array() == phi[0].array()).all());
      CHECK(g[t] == g[0]);
      CHECK(d[t].iterations == d[0].iterations);
      CHECK(d[t].linear_iterations == d[0].linear_iterations);
      CHECK(d[t].residual_drop == d[0].residual_drop);
      CHECK(d[t].newton_steps == d[0].newton_steps);
    }
  }
}

TEST_CASE("band field newton: the M 0.5 sphere's field equals Picard's", "[band_field][band_newton][coarse_under_sanitizers]") {
  // The residual Newton drives to zero is the one Picard does (evaluate()'s mass residuals), so
  // both stop at |R| ≤ 1e-8 |R₀| on the same discrete solution: the fields differ by the
  // residuals' share of the disturbance (≲ 1e-8 of its O(0.1) size). Measured (R/6, 27,000
  // cells): Picard 13 iterations (drop 5.6e-9); Newton 3 Picard + 3 Newton steps (11 FGMRES,
  // 15 residual evaluations, drop 8.7e-14); max |Φ_N − Φ_P| 6.8e-10; asked 1e-8.
  band_field_settings s;
  s.mach = 0.5;
  const double h = full_or_coarse(1.0 / 6.0, 0.25);
  const box_grid grid = cube(2.5, h, 0.5);
  const triangles sphere = icosphere(3);
  band_field picard(grid, sphere, s), newton(grid, sphere, newton_on(s));
  picard.set_dirichlet_potentials(values_at(picard, sphere_potential));
  newton.set_dirichlet_potentials(values_at(newton, sphere_potential));
  const band_field_diagnostics p = picard.solve(), n = newton.solve();
  const double difference = field_difference(picard, newton);
  INFO("Picard " << p.iterations << " iterations (" << p.linear_iterations << " CG), drop " << p.residual_drop
                 << "; Newton " << n.iterations << " Picard + " << n.newton_steps << " Newton steps, " << n.krylov_iterations
                 << " FGMRES, " << n.residual_evaluations << " R, " << n.linear_iterations << " CG, drop " << n.residual_drop
                 << ", " << n.newton_status << "; max |Φ_N − Φ_P| " << difference);
  CHECK(p.converged);
  CHECK(n.converged);
  CHECK_FALSE(n.diverged);
  CHECK(n.newton_status == "converged");
  CHECK(n.iterations == 3);
  CHECK(n.newton_steps >= 1);
  CHECK(n.iterations + n.newton_steps < p.iterations);
  CHECK(p.newton_status.empty());
  CHECK(p.newton_steps == 0);
  CHECK(difference <= 1e-8);
  CHECK(n.max_local_mach == Approx(p.max_local_mach).epsilon(1e-8));
  // Newton alone (no Picard steps first) from the freestream Φ = x against the fixed band values
  // (they jump from it by O(R³/r²) at the band): as field_solver's Newton found with fixed box
  // values (field_solver.hpp "Newton"), it stalls (measured: the default 30-step budget spent,
  // 81 FGMRES, the field still 0.28 from Picard's); the line search keeps |R| below its start.
  // Hence picard_iterations = 3. Here 10 steps (time).
  band_field_settings alone = newton_on(s);
  alone.newton.picard_iterations = 0;
  alone.newton.krylov.max_iterations = 10;
  band_field direct(grid, sphere, alone);
  direct.set_dirichlet_potentials(values_at(direct, sphere_potential));
  const band_field_diagnostics d = direct.solve();
  INFO("Newton alone: " << d.newton_steps << " steps, " << d.krylov_iterations << " FGMRES, " << d.newton_status
                        << ", max |Φ − Φ_P| " << field_difference(picard, direct));
  CHECK(d.iterations == 0);
  CHECK_FALSE(d.diverged);
  CHECK(d.residual_drop < 1.0);
  if (d.converged) CHECK(field_difference(picard, direct) <= 1e-8);
  // a warm start at the converged field: no step at all
  newton.set_dirichlet_potentials(values_at(newton, sphere_potential));
  const band_field_diagnostics again = newton.solve();
  CHECK(again.converged);
  CHECK(again.iterations == 0);
  CHECK(again.newton_steps == 0);
}

TEST_CASE("shock diagnostics on a lattice: the transition, its window, the downstream Mach, the warning",
          "[band_field][band_newton]") {
  // A prescribed Mach lattice with the answer known by construction (shock_diagnostics.hpp's
  // definition): on the line j = k = 10 the run 1.05, 1.1, 1.2, 1.25, 1.15 (i = 5..9) then 0.85,
  // 0.8: one transition at i = 9 → 10, M_s = 1.25 (i = 8, inside the 3-cell window), M₂ = 0.8;
  // on the line j = 4 a run 1.4 (i = 3), 1.02 (i = 4..7), 0.9: its M_s is 1.02 (the 1.4 lies 4
  // cells before the transition, outside the window), so the largest stays 1.25; on the line
  // j = 14 a supersonic cell before a solid one (−1): no transition.
  const box_grid g = cube(1.0, 0.1);
  std::vector<double> mach(static_cast<std::size_t>(g.cell_count()), 0.8);
  auto at = [&](int i, int j, int k) -> double& { return mach[static_cast<std::size_t>(g.index(i, j, k))]; };
  const double run[] = {1.05, 1.1, 1.2, 1.25, 1.15, 0.85};
  for (int i = 0; i < 6; ++i) at(5 + i, 10, 10) = run[i];
  at(3, 4, 10) = 1.4;
  for (int i = 4; i <= 7; ++i) at(i, 4, 10) = 1.02;
  at(8, 4, 10) = 0.9;
  at(12, 14, 3) = 1.1;
  at(13, 14, 3) = -1.0;
  shock_report r;
  locate_shocks(g, mach, 3, r);
  CHECK(r.transitions == 2);
  CHECK(r.shock_mach == 1.25);
  CHECK(r.downstream_mach == 0.8);
  CHECK((r.shock_point - Eigen::Vector3d(0.0, 0.05, 0.05)).norm() < 1e-12);  // between i = 9 and 10
  shock_report wide;
  locate_shocks(g, mach, 5, wide);  // the window now reaches the 1.4
  CHECK(wide.shock_mach == 1.4);
  CHECK_THROWS_WITH(locate_shocks(g, std::vector<double>(3, 0.0), 3, r), Catch::Contains("shock_diagnostics.cell_mach"));
  CHECK_FALSE(validity_warning(r).has_value());  // 1.25 against the default 1.3
  r.validity_shock_mach = 1.2;
  const auto warning = validity_warning(r);
  REQUIRE(warning.has_value());
  CHECK_THAT(*warning, Catch::Contains("shock Mach 1.25 (at x 0.00 m, y 0.05 m, z 0.05 m") && Catch::Contains("exceeds 1.20"));
}

namespace coupled {
namespace panel = storesep::aero::panel;

/// The panel method's sphere (`rings` × 2 `rings` panels) coupled with the band field on the
/// box ±2R of cells h (field_panel_test.cpp's Janzen–Rayleigh case), Picard or Newton in the band.
struct sphere_run {
  field_panel_result result;
  shock_report shock;
  double equator_speed = 0.0;  ///< q_eq/V∞ from the panels' surface velocity
  double seconds = 0.0;
};
sphere_run sphere(double mach, int rings, double h, bool newton) {
  const panel::surface_mesh mesh = storesep::test::solver_meshes::spheroid(1.0, 1.0, rings, 2 * rings);
  const panel::panel_method pm(mesh, mach);
  field_panel_settings s;
  s.airspeed = 50.0;
  // The sphere's loads are zero by symmetry: their changes are round-off (1e-12–1e-7 of the
  // 1e-3 floor), so the load-change divergence guard compares noise; off here.
  s.divergence_factor = 1e300;
  s.band.newton.enabled = newton;
  box_grid_settings g;
  g.spacing = h;
  g.stretch_mach = mach;
  g.lower = Eigen::Vector3d::Constant(-2.0);
  g.upper = Eigen::Vector3d::Constant(2.0);
  const auto start = std::chrono::steady_clock::now();
  field_panel_solver fp(pm, solver_placement{}, g, s);
  sphere_run out;
  out.result = fp.solve();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.shock = shock_diagnostics(fp.band());
  std::vector<surface_sample> samples;
  for (std::size_t i = 0; i < pm.physical_panels().size(); ++i) {
    surface_sample p{};
    p.normal = p.wall = p.velocity = Eigen::Vector3d::Zero();
    p.point = pm.physical_panels()[i].centroid;
    p.speed = out.result.panels.surface_velocity.col(static_cast<Eigen::Index>(i)).norm() / s.airspeed;
    samples.push_back(p);
  }
  out.equator_speed = storesep::test::fp3d::equator_speed(samples);
  return out;
}

/// The Janzen–Rayleigh slope b of q_eq = a + b M² + c M⁴ through three Mach numbers.
double slope(int rings, double h, bool newton, int& outer, bool& converged) {
  std::vector<double> m2, q;
  for (double mach : {0.1, 0.175, 0.25}) {
    const sphere_run r = sphere(mach, rings, h, newton);
    outer = std::max(outer, r.result.diagnostics.outer_iterations);
    converged = converged && r.result.diagnostics.status == field_panel_status::converged;
    m2.push_back(mach * mach);
    q.push_back(r.equator_speed);
  }
  return storesep::test::fp3d::polynomial_fit(m2, q, 2)[1];
}
}  // namespace coupled

TEST_CASE("band field newton: the coupled sphere's Janzen-Rayleigh slope is Picard's",
          "[band_field][band_newton][coarse_under_sanitizers]") {
  // Newton solves the band's equations that Picard solves, to the same 1e-8 residual drop, so
  // the coupled loop sees the same G_nl (to ~1e-8 of it) and stops in the same outer iteration:
  // the slope must agree far inside its discretisation error (field_panel_test.cpp: −5.4 % at
  // 1,152 panels, R/6). Here 512 panels, R/4 (cheap): measured 0.260487 both ways (6 outer
  // iterations each), a difference of 7.3e-10 (2.8e-9 relative); asked 1e-6 relative. The
  // figure at the reference grid behind "[band_newton_slow]".
  const int rings = full_or_coarse(16, 9);
  const double h = full_or_coarse(0.25, 1.0 / 3.0);
  int outer_p = 0, outer_n = 0;
  bool conv_p = true, conv_n = true;
  const double bp = coupled::slope(rings, h, false, outer_p, conv_p), bn = coupled::slope(rings, h, true, outer_n, conv_n);
  INFO(2 * rings * rings << " panels, h = R/" << 1.0 / h << ": slope Picard " << bp << " (" << outer_p << " outer), Newton "
                         << bn << " (" << outer_n << " outer); Janzen-Rayleigh 0.31307; difference " << bn - bp);
  CHECK(conv_p);
  CHECK(conv_n);
  CHECK(outer_n == outer_p);
  CHECK(std::abs(bn - bp) <= 1e-6 * bp);
}

TEST_CASE("band field newton: the coupled sphere's Janzen-Rayleigh slope at 1,152 panels, R/6 (the figure)",
          "[.slow][band_newton_slow]") {
  int outer_p = 0, outer_n = 0;
  bool conv_p = true, conv_n = true;
  const double bp = coupled::slope(24, 1.0 / 6.0, false, outer_p, conv_p), bn = coupled::slope(24, 1.0 / 6.0, true, outer_n, conv_n);
  INFO("slope Picard " << bp << " (" << outer_p << " outer), Newton " << bn << " (" << outer_n
                       << " outer); Janzen-Rayleigh 0.31307; difference " << bn - bp);
  CHECK(conv_p);
  CHECK(conv_n);
  CHECK(std::abs(bn - bp) <= 1e-5 * bp);
  CHECK(bn == Approx(551.0 / 1760.0).epsilon(0.07));
}

namespace coupled {
/// report 000's wing case of field_panel_test.cpp (a tapered, swept NACA 0012, 8 × 4 panels per
/// side, α 4°) at M∞ `mach` on the box 3.6 × 4.2 × 2.4 m of cells h, Picard or Newton in the band.
struct wing_run {
  field_panel_result result;
  shock_report shock, strict;  ///< strict: judged against M_s 1.05
  std::vector<double> cell_mach;
  double seconds = 0.0;
};
wing_run wing(double mach, double h, bool newton) {
  const panel::panel_method pm(storesep::test::solver_meshes::wing(1.0, 0.6, 1.5, 0.3, 0.12, 8, 4), mach);
  const solver_placement place = solver_placement::for_flight(4.0 * std::numbers::pi / 180.0, 0.0, Eigen::Vector3d(-0.5, 0.0, 0.0));
  field_panel_settings s;
  s.airspeed = 100.0;
  s.reference_area = 2.4;
  s.reference_length = 0.8;
  s.band.newton.enabled = newton;
  box_grid_settings g;
  g.spacing = h;
  g.stretch_mach = mach;
  g.lower = Eigen::Vector3d(-1.8, -2.1, -1.2);
  g.upper = Eigen::Vector3d(1.8, 2.1, 1.2);
  const auto start = std::chrono::steady_clock::now();
  field_panel_solver fp(pm, place, g, s);
  wing_run out;
  out.result = fp.solve();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.shock = shock_diagnostics(fp.band());
  shock_diagnostic_settings strict;
  strict.validity_shock_mach = 1.05;
  out.strict = shock_diagnostics(fp.band(), strict);
  out.cell_mach = band_cell_mach(fp.band());
  return out;
}

std::string history(const field_panel_diagnostics& d) {
  std::ostringstream os;
  for (const auto& it : d.history)
    if (it.band.iterations + it.band.newton_steps > 0)
      os << " [" << it.load_change << ": " << it.band.iterations << " + " << it.band.newton_steps << "]";
  return os.str();
}
}  // namespace coupled

TEST_CASE("band field newton: the coupled wing at M 0.85 with its supersonic pockets and shocks",
          "[band_field][band_newton][coarse_under_sanitizers]") {
  // The wing of field_panel_test.cpp at M 0.85 (α 4°, h = 0.2 m, 1/5 of the root chord): a
  // supersonic pocket on each upper side, closed by a shock. Measured (Release): 21 outer
  // iterations both ways, C_Fz and every outer load change equal to the printed digits; the
  // band's first solve (from the freestream) 67 Picard iterations against 3 + 6 Newton steps,
  // later ones 23–63 Picard against 3 + 2 or 3 + 3; max local Mach 1.162, 126 supersonic cells, shock Mach
  // 1.162 (downstream 0.80), below the 1.3 of P4 (no warning). The pockets mirror each other
  // (y → −y); the shock Mach of each is its maximum local Mach (the largest lies in the 3-cell
  // window before the transition on its x line).
  const double h = full_or_coarse(0.2, 0.3);
  const coupled::wing_run r = coupled::wing(0.85, h, true);
  const auto& d = r.result.diagnostics;
  const auto hottest = std::max_element(r.cell_mach.begin(), r.cell_mach.end()) - r.cell_mach.begin();
  box_grid_settings gs;
  gs.spacing = h;
  gs.stretch_mach = 0.85;
  gs.lower = Eigen::Vector3d(-1.8, -2.1, -1.2);
  gs.upper = Eigen::Vector3d(1.8, 2.1, 1.2);
  const box_grid grid(gs);
  const Eigen::Vector3d hot = centre_of(grid, static_cast<int>(hottest));
  INFO("M 0.85, h = " << h << " m: status " << static_cast<int>(d.status) << ", " << d.outer_iterations << " outer iterations in "
                      << r.seconds << " s (band " << d.band_seconds << " s); C_Fz " << r.result.loads[2] << "; max local Mach "
                      << d.max_local_mach << " at " << hot.transpose() << ", " << d.supersonic_cells
                      << " supersonic cells; shock Mach " << r.shock.shock_mach << " at " << r.shock.shock_point.transpose()
                      << " (downstream " << r.shock.downstream_mach << ", " << r.shock.transitions << " transitions); warning "
                      << r.shock.warning.value_or("none") << "; band (Picard + Newton):" << coupled::history(d));
  CHECK(d.status == field_panel_status::converged);
  for (const auto& it : d.history)
    if (it.band.iterations + it.band.newton_steps > 0) {
      CHECK(it.band.converged);
      CHECK(it.band.newton_status == "converged");
    }
  CHECK(r.shock.max_local_mach == d.max_local_mach);
  CHECK(r.shock.supersonic_cells == d.supersonic_cells);
  if (coarse_under_sanitizers) return;  // h = 0.3 m: the pocket need not be resolved
  CHECK(d.supersonic_cells > 0);
  CHECK(r.shock.shock_mach > 1.0);
  CHECK(r.shock.downstream_mach < 1.0);
  CHECK(r.shock.shock_mach == r.shock.max_local_mach);
  // the hottest cell sits on a shock's x line (one of the mirror pockets), within the window before it
  CHECK(std::abs(std::abs(hot.y()) - std::abs(r.shock.shock_point.y())) < 1e-9);
  CHECK(std::abs(hot.z() - r.shock.shock_point.z()) < 1e-9);
  CHECK(r.shock.shock_point.x() - hot.x() > 0.0);
  CHECK(r.shock.shock_point.x() - hot.x() < 3.0 * grid.spacing().x());
  CHECK_FALSE(r.shock.warning.has_value());
  // the validity warning (P4) on the band's report, at a threshold below this shock
  REQUIRE(r.strict.warning.has_value());
  std::ostringstream named;
  named << std::fixed << std::setprecision(2) << "shock Mach " << r.shock.shock_mach << " ";
  CHECK_THAT(*r.strict.warning, Catch::Contains(named.str()) && Catch::Contains("exceeds 1.05") &&
                                    Catch::Contains("outside its validity"));
}

TEST_CASE("band field newton: the coupled wing, Picard against Newton (the figures)", "[.slow][band_newton_slow]") {
  // h = 0.1 m at M 0.85 is left out: over 10 CPU-minutes for the pair.
  const std::vector<std::pair<double, double>> cases{{0.2, 0.8}, {0.2, 0.85}, {0.1, 0.8}};
  for (const auto& [h, mach] : cases) {
      const coupled::wing_run p = coupled::wing(mach, h, false), n = coupled::wing(mach, h, true);
      WARN("wing M " << mach << ", h " << h << ": Picard " << p.result.diagnostics.outer_iterations << " outer, "
                     << p.seconds << " s (band " << p.result.diagnostics.band_seconds << " s), C_Fz " << p.result.loads[2]
                     << "; Newton " << n.result.diagnostics.outer_iterations << " outer, " << n.seconds << " s (band "
                     << n.result.diagnostics.band_seconds << " s), C_Fz " << n.result.loads[2] << "; max Mach "
                     << n.result.diagnostics.max_local_mach << ", " << n.result.diagnostics.supersonic_cells
                     << " supersonic, shock Mach " << n.shock.shock_mach << " (downstream " << n.shock.downstream_mach
                     << ")\n  Picard:" << coupled::history(p.result.diagnostics) << "\n  Newton:" << coupled::history(n.result.diagnostics));
      CHECK(p.result.diagnostics.status == field_panel_status::converged);
      CHECK(n.result.diagnostics.status == field_panel_status::converged);
      CHECK(n.result.loads[2] == Approx(p.result.loads[2]).epsilon(1e-6));
    }
}

}  // namespace STORESEP_UNITY_ID
