// Issue 11 stage 2, "Coupling": the band field (aero/full_potential/band_field.hpp), the full
// potential's finite volumes with the body as a band of Dirichlet cells. Each check against an
// independent reference: the exact potential of a sphere (M 0, second order in h); G_nl ≡ 0 in the
// linear limits; the volume integral returning the potential whose discrete L_PG it is given
// (the coupling's consistency); G_nl against the plain formula ρ[∇²φ − M²/a² ∇Φ·H∇Φ] of an exact
// field; the classification (a thin plate, a closed sphere); the Picard solve at M 0.5 and its
// mass balance; input errors.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "storesep/aero/full_potential/band_field.hpp"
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

}  // namespace STORESEP_UNITY_ID
