// The solved 3-D full-potential field as an AircraftFlowfield (aero/full_potential/
// full_potential_flowfield.hpp, issue 11 stage 4):
//  - the sphere at M 0 against the exact potential-flow dipole (Lamb §92), inside the box, near
//    its faces and outside it, on two grids (the observed order), continuity across the box face;
//  - M 0.5 (subcritical): the far-field velocity is the gradient of the solver's PG dipole
//    potential (the 1/β factor), inside the box the interpolation returns the solver's own
//    cell-centred velocities at uncut cell centres; frames: the flight placement at incidence
//    α gives u∞_A of aircraft_axes.hpp and the rotated field, mirror symmetry to round-off;
//  - flowfield_grid over it reproduces it, and slender_body_aero in it gives the store below a
//    sphere "aircraft" at M 0.3 the interference loads of the panel method's flowfield of the
//    same sphere (an independent method);
//  - threads 1 and 2, and two threads sharing one flowfield: bit-identical;
//  - bad input: the error names the key and the value.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[fp_flowfield]" -s
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <thread>
#include <vector>

#include "field_fixtures.hpp"
#include "storesep/aero/aircraft/flowfield_grid.hpp"
#include "storesep/aero/flowfield/aircraft_axes.hpp"
#include "storesep/aero/flowfield/uniform_flowfield.hpp"
#include "storesep/aero/full_potential/full_potential_flowfield.hpp"
#include "storesep/aero/panel/panel_flowfield.hpp"
#include "storesep/aero/panel/paneling.hpp"
#include "storesep/aero/slender_body_aero.hpp"
#include "storesep/aero/store/generic_store.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::test::fp3d;
using storesep::test::coarse_under_sanitizers;
using storesep::test::full_or_coarse;

namespace {

const implicit_body unit_sphere = implicit_body::sphere(Eigen::Vector3d::Zero(), 1.0);

/// A solved sphere (R = 1 m) in a quarter box; the solver outlives the flowfield test by copy.
struct solved_sphere {
  std::unique_ptr<cut_cells> cells;
  std::unique_ptr<field_solver> solver;
  field_diagnostics diagnostics;
};

solved_sphere solve_sphere(int cells_per_radius, double half_width, double mach) {
  solved_sphere s;
  s.cells = std::make_unique<cut_cells>(box_grid(quarter_box(1.0 / cells_per_radius, half_width)), unit_sphere);
  field_solver_settings fs;
  fs.mach = mach;
  s.solver = std::make_unique<field_solver>(*s.cells, fs);
  s.diagnostics = s.solver->solve();
  REQUIRE(s.diagnostics.converged);
  return s;
}

/// The exact incompressible perturbation of the unit sphere in U = 1 along +x (Lamb §92):
/// φ = R³ x/(2 r³), so u = R³/(2 r³)(1 − 3x²/r²), v = −3R³ x y/(2 r⁵), w = −3R³ x z/(2 r⁵).
Eigen::Vector3d exact_dipole(const Eigen::Vector3d& p) {
  const double r2 = p.squaredNorm(), r = std::sqrt(r2), r5 = r2 * r2 * r;
  return Eigen::Vector3d(0.5 / (r2 * r), 0.0, 0.0) - (1.5 * p.x() / r5) * p;
}

/// Points on a shell of radius r: a Fibonacci lattice of directions over the whole sphere
/// (every octant: the mirrored ones go through the symmetry planes).
std::vector<Eigen::Vector3d> shell(double r, int count) {
  std::vector<Eigen::Vector3d> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / count, s = std::sqrt(1.0 - z * z), t = golden * k;
    out.emplace_back(r * z, r * s * std::cos(t), r * s * std::sin(t));
  }
  return out;
}

double max_error(const aero::full_potential::full_potential_flowfield& f, const std::vector<Eigen::Vector3d>& points) {
  double e = 0.0;
  for (const auto& p : points) e = std::max(e, (f.solver_frame_perturbation(p) - exact_dipole(p)).norm());
  return e;
}

}  // namespace

TEST_CASE("fp flowfield: incompressible sphere against the exact dipole, inside, near and outside the box, two grids",
          "[aero_full_potential][fp_flowfield][coarse_under_sanitizers]") {
  // Exact: the dipole above (|u'| ≤ 1 U at the wall, 0.5/r³ on the axis). Errors |Δu'|/U, max
  // over 200 directions per shell (every octant). Inside the box the error is the solver's (the
  // cut-cell wall: first order at the wall, its equator speed second order:
  // sphere_full_potential_test.cpp) plus the trilinear interpolation's, Σ_k h²/8 |u_kk|, with
  // |u_kk| ≈ 6 R³/r⁵ on the dipole: 0.018 at r 1.5 and h = R/4, 0.0046 at R/8; it dominates.
  // Across the box face (1e-9 m inside against 1e-9 m outside, faces x = ±2R, y = 2R, z = 2R):
  // inside, the interpolation between the last node and the far-field ghost, outside the far
  // field; their gap is that interpolation error (Σ h²/8 · 6/r⁵ ≈ 0.0045 at R/4, 2R) plus half
  // the solver's departure from the dipole at the last node. Outside: the measured moment's
  // error (0.4989 against 0.5 at R/8, sphere_full_potential_test.cpp) times 1/r³.
  // Measured (Release):
  //   R/h   r 1.1    r 1.5     r 1.9     outside   face jump
  //    4    0.112    0.0143    0.0057    6.0e-4    4.6e-3
  //    8    0.0255   0.0049    0.0016    1.5e-4    5.4e-4
  //  ratio  4.4      2.9       3.6       4.1       8.4
  // (r 1.1 is within a cell of the wall at R/4: the cut cells' one-sided, first-order values.)
  // Asserted: every ratio > 2.5 (at least 1.3 in the observed order, the second order of the
  // interpolation spoiled by the first-order wall) and the R/8 figures within 1.6× of those
  // measured.
  const auto placement = aero::full_potential::solver_placement::for_flight(0.0, 0.0, Eigen::Vector3d::Zero());
  const std::vector<double> radii = {1.1, 1.5, 1.9};
  std::vector<int> levels = {4, 8};
  if (coarse_under_sanitizers) levels = {4};
  std::vector<std::vector<double>> errors(levels.size());
  std::vector<double> outside(levels.size()), jump(levels.size());
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const solved_sphere s = solve_sphere(levels[l], 2.0, 0.0);
    const aero::full_potential::full_potential_flowfield f(*s.solver, s.diagnostics, placement, 1.0);
    for (double r : radii) errors[l].push_back(max_error(f, shell(r, 200)));
    // Outside the box (every point on a 2.5 R shell with a coordinate beyond 2 R, and 4 R).
    std::vector<Eigen::Vector3d> out;
    for (const auto& p : shell(2.5, 200))
      if (!f.in_box(p)) out.push_back(p);
    for (const auto& p : shell(4.0, 50)) out.push_back(p);
    REQUIRE(out.size() > 50);
    outside[l] = max_error(f, out);
    // Continuity: just inside against just outside each box face (1e-9 m apart), over a grid of
    // points on the faces x = ±2, y = 2, z = 2 (and their mirrors).
    double worst = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int side : {-1, 1}) {
        if (a > 0 && side < 0) continue;  // the mirror of y = 2 (z = 2) is the same face
        for (double s1 = -1.9; s1 <= 1.9; s1 += 0.2)
          for (double s2 = -1.9; s2 <= 1.9; s2 += 0.2) {
            Eigen::Vector3d in = Eigen::Vector3d::Zero();
            in[a] = side * (2.0 - 1e-9);
            in[(a + 1) % 3] = s1;
            in[(a + 2) % 3] = s2;
            Eigen::Vector3d o = in;
            o[a] = side * (2.0 + 1e-9);
            REQUIRE(f.in_box(in));
            REQUIRE(!f.in_box(o));
            worst = std::max(worst, (f.solver_frame_perturbation(in) - f.solver_frame_perturbation(o)).norm());
          }
      }
    jump[l] = worst;
    // The A axes: x_S = −x_A, z_S = −z_A at α = β = 0, V∞ scales it.
    const aero::full_potential::full_potential_flowfield fa(*s.solver, s.diagnostics, placement, 250.0);
    const Eigen::Vector3d p_A(0.4, 0.7, 1.2), p_S(-0.4, 0.7, -1.2);
    const Eigen::Vector3d w_S = f.solver_frame_perturbation(p_S);
    CHECK((fa.perturbation_velocity(p_A) - 250.0 * Eigen::Vector3d(-w_S.x(), w_S.y(), -w_S.z())).norm() < 1e-12 * 250.0);
    CHECK(fa.freestream_speed() == 250.0);
    std::cout << "fp flowfield, sphere M 0, R/" << levels[l] << ": max |du'|/U on r = 1.1, 1.5, 1.9: " << errors[l][0]
              << ", " << errors[l][1] << ", " << errors[l][2] << "; outside the box " << outside[l]
              << "; jump across the box face " << jump[l] << "\n";
  }
  if (!coarse_under_sanitizers) {
    for (std::size_t r = 0; r < radii.size(); ++r) CHECK(errors[0][r] / errors[1][r] > 2.5);
    CHECK(outside[0] / outside[1] > 2.5);
    CHECK(jump[0] / jump[1] > 2.5);
    CHECK(errors[1][0] < 0.04);
    CHECK(errors[1][1] < 0.008);
    CHECK(errors[1][2] < 0.0026);
    CHECK(outside[1] < 2.4e-4);
    CHECK(jump[1] < 9e-4);
  }
}

TEST_CASE("fp flowfield: M 0.5 sphere: the PG far field outside, the solver's cell velocities inside; frames and mirrors",
          "[aero_full_potential][fp_flowfield][coarse_under_sanitizers]") {
  // M 0.5 is subcritical (the sphere's critical Mach ≈ 0.57). R/4 (under the sanitizers too),
  // box 2R.
  const double mach = 0.5, beta = std::sqrt(1.0 - mach * mach);
  const solved_sphere s = solve_sphere(4, 2.0, mach);
  const auto& solver = *s.solver;
  const aero::full_potential::full_potential_flowfield f(
      solver, s.diagnostics, aero::full_potential::solver_placement::for_flight(0.0, 0.0, Eigen::Vector3d::Zero()), 1.0);
  CHECK(f.mach() == mach);
  const dipole_far_field& far = solver.far_field();
  CHECK(far.beta == Approx(beta).epsilon(1e-15));
  // Outside: the gradient of the solver's own far-field potential (central differences, step
  // δ = 1e-4 m: truncation ~ δ² |φ_xxx| ~ 1e-8 · 3 m/r⁵, round-off ~ 1e-16 · r/δ ~ 1e-11).
  double far_error = 0.0, far_size = 0.0;
  for (const auto& p : shell(3.6, 60)) {  // 3.6/√3 > 2: every point outside the box
    REQUIRE(!f.in_box(p));
    Eigen::Vector3d fd;
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[a] = 1e-4;
      fd[a] = ((far.potential(p + e) - (p + e).x()) - (far.potential(p - e) - (p - e).x())) / 2e-4;
    }
    far_error = std::max(far_error, (f.solver_frame_perturbation(p) - fd).norm());
    far_size = std::max(far_size, fd.norm());
  }
  INFO("far field: max |u' - grad(phi_dipole)| " << far_error << " of max |u'| " << far_size);
  CHECK(far_error < 1e-8);
  // The stretch is there: at M 0.5 the dipole's u' on the axis (x, 0, 0) is
  // (1/β) ∂/∂ξ (m_x/ξ²) = −2 m_x/(β ξ³) = −2 β² m_x/x³, not the incompressible −2 m_x/x³.
  const Eigen::Vector3d axis(3.0, 0.0, 0.0);
  CHECK(f.solver_frame_perturbation(axis).x() == Approx(-2.0 * beta * beta * far.moment.x() / 27.0).epsilon(1e-12));
  // Inside, at the centres of uncut cells whose neighbours are uncut and not beside a box face,
  // the interpolation returns the node velocity, the central difference, which is the solver's
  // cell-centred velocity (the mean of its two face differences) to round-off.
  const box_grid& g = solver.cells().grid();
  double cell_error = 0.0;
  int compared = 0;
  for (int c = 0; c < g.cell_count(); c += 7) {
    const auto [i, j, k] = g.ijk(c);
    if (i < 1 || j < 1 || k < 1 || i > g.count(0) - 2 || j > g.count(1) - 2 || k > g.count(2) - 2) continue;
    bool clear = true;
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int n = g.index(i + di, j + dj, k + dk);
          clear = clear && solver.active(n) >= 0 && solver.cells().wall_of(n) < 0 && solver.cells().volume_fraction(n) == 1.0;
        }
    if (!clear) continue;
    const Eigen::Vector3d expected = solver.velocity(solver.active(c)) - Eigen::Vector3d::UnitX();
    cell_error = std::max(cell_error, (f.solver_frame_perturbation(g.centre(i, j, k)) - expected).norm());
    ++compared;
  }
  INFO(compared << " cell centres: max |u' - solver velocity| " << cell_error);
  CHECK(compared > 20);
  CHECK(cell_error < 1e-13);
  // Mirror symmetry (the quarter box): (x, ±y, ±z) give mirrored velocities, bit for bit (off
  // the planes themselves, where the mirrored value is 0 to round-off).
  for (const auto& p : shell(1.4, 40)) {
    if (std::abs(p.y()) < 1e-9 || std::abs(p.z()) < 1e-9) continue;
    const Eigen::Vector3d a = f.solver_frame_perturbation(p);
    const Eigen::Vector3d b = f.solver_frame_perturbation(Eigen::Vector3d(p.x(), -p.y(), p.z()));
    const Eigen::Vector3d c = f.solver_frame_perturbation(Eigen::Vector3d(p.x(), p.y(), -p.z()));
    CHECK(b == Eigen::Vector3d(a.x(), -a.y(), a.z()));
    CHECK(c == Eigen::Vector3d(a.x(), a.y(), -a.z()));
  }
  // Incidence: the placement for α = 6°, β = 2° makes x_S the air's direction u∞_A/V∞ of
  // aircraft_axes.hpp; the field is the α = 0 one rotated (to round-off), and the upstream
  // stagnation region slows the air along u∞_A.
  const double alpha = 6.0 * std::numbers::pi / 180.0, sideslip = 2.0 * std::numbers::pi / 180.0, V = 200.0;
  const Eigen::Vector3d origin(1.0, -0.5, 2.0);
  const aero::full_potential::full_potential_flowfield fa(
      solver, s.diagnostics, aero::full_potential::solver_placement::for_flight(alpha, sideslip, origin), V);
  CHECK((fa.freestream_A() - aero::freestream_in_aircraft_axes(V, alpha, sideslip)).norm() < 1e-12 * V);
  const Eigen::Matrix3d R = fa.placement().axes_A;
  double rotation_error = 0.0;
  for (const auto& p : shell(1.3, 40)) {
    const Eigen::Vector3d expected = V * R * f.solver_frame_perturbation(p);
    rotation_error = std::max(rotation_error, (fa.perturbation_velocity(origin + R * p) - expected).norm());
  }
  CHECK(rotation_error < 1e-12 * V);
  const Eigen::Vector3d u_inf = fa.freestream_A();
  const Eigen::Vector3d upstream = origin - 1.5 * u_inf / V;  // 1.5 R upstream on the axis
  const Eigen::Vector3d w = fa.perturbation_velocity(upstream);
  CHECK(w.dot(u_inf) < -0.2 * V * V);  // slowed by about R³/r³ = 0.30 U
  CHECK(w.cross(u_inf).norm() < 1e-9 * V * V);
}

TEST_CASE("fp flowfield: bit-identical batched results for 1 and 2 threads and for two threads sharing one flowfield",
          "[aero_full_potential][fp_flowfield][coarse_under_sanitizers]") {
  const solved_sphere s = solve_sphere(4, 2.0, 0.3);
  aero::full_potential::full_potential_flowfield_options one, two;
  one.threads = 1;
  two.threads = 2;
  const auto placement = aero::full_potential::solver_placement::for_flight(0.03, 0.01, Eigen::Vector3d(0.2, 0.0, 0.1));
  const aero::full_potential::full_potential_flowfield f1(*s.solver, s.diagnostics, placement, 100.0, one);
  const aero::full_potential::full_potential_flowfield f2(*s.solver, s.diagnostics, placement, 100.0, two);
  Eigen::Matrix3Xd points(3, 2000);
  for (int c = 0; c < points.cols(); ++c) {  // inside and outside the box, out of the body (|p_S| ≥ 1.05 R)
    const Eigen::Vector3d p_S(-3.0 + 0.003 * c, 2.6 * std::sin(0.37 * c), 2.6 * std::cos(0.23 * c));
    points.col(c) = placement.origin_A + placement.axes_A * (p_S.norm() < 1.05 ? Eigen::Vector3d(p_S.normalized() * 1.05) : p_S);
  }
  Eigen::Matrix3Xd a, b;
  f1.perturbation_velocities(points, a);
  f2.perturbation_velocities(points, b);
  CHECK(a == b);
  for (int c = 0; c < points.cols(); c += 97) CHECK(a.col(c) == f1.perturbation_velocity(points.col(c)));
  // Two threads querying one copy at once (copies share the data).
  const aero::full_potential::full_potential_flowfield shared = f1;
  Eigen::Matrix3Xd first(3, points.cols()), second(3, points.cols());
  std::thread t1([&] {
    for (Eigen::Index c = 0; c < points.cols(); ++c) first.col(c) = shared.perturbation_velocity(points.col(c));
  });
  std::thread t2([&] {
    for (Eigen::Index c = points.cols() - 1; c >= 0; --c) second.col(c) = shared.perturbation_velocity(points.col(c));
  });
  t1.join();
  t2.join();
  CHECK(first == a);
  CHECK(second == a);
}

TEST_CASE("fp flowfield: bad input is an error naming the key and the value",
          "[aero_full_potential][fp_flowfield][coarse_under_sanitizers]") {
  const cut_cells cells(box_grid(quarter_box(0.25, 2.0)), unit_sphere);
  field_solver_settings fs;
  fs.mach = 0.3;
  fs.max_iterations = 1;
  field_solver solver(cells, fs);
  const field_diagnostics early = solver.solve();
  REQUIRE(!early.converged);
  const auto placement = aero::full_potential::solver_placement::for_flight(0.0, 0.0, Eigen::Vector3d::Zero());
  using aero::full_potential::full_potential_flowfield;
  CHECK_THROWS_WITH(full_potential_flowfield(solver, early, placement, 100.0),
                    Catch::Contains("flowfield.solver.converged") && Catch::Contains("a converged"));
  field_solver_settings more = fs;
  more.max_iterations = 200;
  field_solver good(cells, more);
  const field_diagnostics done = good.solve();
  REQUIRE(done.converged);
  field_diagnostics stale = done;  // another solve's diagnostics
  stale.dipole *= 1.01;
  CHECK_THROWS_WITH(full_potential_flowfield(good, stale, placement, 100.0), Catch::Contains("flowfield.solver.dipole"));
  CHECK_THROWS_WITH(full_potential_flowfield(good, done, placement, 0.0),
                    Catch::Contains("flight.airspeed") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(full_potential_flowfield(good, done, placement, std::nan("")), Catch::Contains("flight.airspeed"));
  aero::full_potential::solver_placement skew = placement;
  skew.axes_A(0, 1) = 0.1;
  CHECK_THROWS_WITH(full_potential_flowfield(good, done, skew, 100.0), Catch::Contains("flowfield.placement.axes_A"));
  aero::full_potential::solver_placement mirror = placement;
  mirror.axes_A.col(1) *= -1.0;
  CHECK_THROWS_WITH(full_potential_flowfield(good, done, mirror, 100.0), Catch::Contains("determinant +1"));
  CHECK_THROWS_WITH(aero::full_potential::solver_placement::for_flight(std::nan(""), 0.0, Eigen::Vector3d::Zero()),
                    Catch::Contains("flight.angle_of_attack"));
  aero::full_potential::full_potential_flowfield_options bad;
  bad.interior_depth = -1.0;
  CHECK_THROWS_WITH(full_potential_flowfield(good, done, placement, 100.0, bad),
                    Catch::Contains("flowfield.options.interior_depth"));
  const full_potential_flowfield f(good, done, placement, 100.0);
  CHECK_THROWS_WITH(f.perturbation_velocity(Eigen::Vector3d(0.0, std::nan(""), 0.0)),
                    Catch::Contains("flowfield.point") && Catch::Contains("finite"));
  // Inside the body: within a cell of the wall the extended value, deeper an error naming the point.
  CHECK(f.perturbation_velocity(Eigen::Vector3d(0.0, 0.0, 0.95)).allFinite());
  CHECK_THROWS_WITH(f.perturbation_velocity(Eigen::Vector3d(0.125, 0.25, 0.375)),
                    Catch::Contains("flowfield.point") && Catch::Contains("0.375 m (A axes") && Catch::Contains("sphere"));
  aero::full_potential::full_potential_flowfield_options anywhere;
  anywhere.interior_depth = std::numeric_limits<double>::infinity();
  const full_potential_flowfield g(good, done, placement, 100.0, anywhere);
  CHECK(g.perturbation_velocity(Eigen::Vector3d(0.125, 0.25, 0.375)).allFinite());
  // Validity: used at another Mach number; the local Mach of a subcritical field is below 1.3.
  CHECK(flowfield_validity_warnings(f, 0.3).empty());
  const auto w = flowfield_validity_warnings(f, 0.8);
  REQUIRE(w.size() == 1);
  CHECK(w[0].find("solved at M 0.3") != std::string::npos);
}

TEST_CASE("fp flowfield: a grid over it, and slender_body_aero in it, give a store below a sphere the panel method's interference loads",
          "[aero_full_potential][fp_flowfield][coarse_under_sanitizers]") {
  // The "aircraft": a sphere of R = 1 m at A's origin, α = 0. The store (the generic finned
  // store, 3.02 m, d 0.508 m) with its CG 1.6 m below the centre (0.35 m between the store's
  // top and the sphere). Two independent fields of the same sphere:
  //  - full potential, R/8 (R/4 under the sanitizers), quarter box 2.5 R;
  //  - the panel method (linear potential with Göthert's rule, 24 × 48 panels; 12 × 24 under
  //    the sanitizers).
  // The interference loads ΔC = C(in the field) − C(uniform flow) of slender_body_aero.
  // Expected difference: the discretisations' (both fields near-incompressible at M 0.02) plus
  // the full potential's nonlinearity, which the linear method lacks: O(M²). Measured (Release):
  //   M      ΔCN FP / panel − 1   ΔCm FP / panel − 1
  //   0.02   +0.52 %              +0.27 %     (R/4: +0.58 %, +0.25 %: the grid error is small)
  //   0.15   +1.71 %              +1.59 %
  //   0.30   +5.65 %              +6.02 %
  // The excess over M 0.02 grows as M² (0.3 vs 0.15: 4.3× and 4.4×; M² ratio 4.05): the FP's
  // O(M²) nonlinearity, ≈ 0.6 M² of the loads here. (Check of the linear part: the Göthert
  // sphere, a prolate spheroid of a/b = 1/β, has the far-field u' (0.5 + 0.4 M²)/r³ to O(M²),
  // the panel field's 1.071× at M 0.3 below the sphere; the FP gives 1.111×.)
  // Asserted: at M 0.02 within 1.5 %; at M 0.3 within 7.8 % (1.5 % + 0.7 M²; under the
  // sanitizers 4 % + 0.7 M²: the coarse panels' own error is 2.6 %); the excess
  // ratio between M 0.3 and 0.15 in [3, 5.5] (M² scaling); the lateral loads zero (FP: to
  // round-off, the mirrored field; the panel: 1.0e-3 to 1.2e-3 measured, below 3e-3).
  // The grid: store_path_box with 0.1 m nodes over the FP field, against the FP field.
  const double R = 1.0;
  const int cells_per_radius = full_or_coarse(8, 4);
  std::vector<double> machs = {0.02, 0.15, 0.3};
  if (coarse_under_sanitizers) machs = {0.02, 0.3};
  std::vector<double> cn_ratio, cm_ratio;
  for (double mach : machs) {
    flight_condition<double> fc;
    fc.airspeed = mach * fc.speed_of_sound;
    const double V = fc.airspeed;
    const solved_sphere s = solve_sphere(cells_per_radius, 2.5, mach);
    using aero::full_potential::full_potential_flowfield;
    const full_potential_flowfield fp(
        *s.solver, s.diagnostics, aero::full_potential::solver_placement::for_flight(0.0, 0.0, Eigen::Vector3d::Zero()), V);
    const int rings = full_or_coarse(24, 12);
    const auto profile = aero::panel::spheroid_profile(R, R, rings);  // stations from the nose (R, 0, 0), aft
    const auto mesh = aero::panel::mesh_revolution("sphere", aero::panel::component_role::fuselage, profile.station,
                                                   profile.radius, 2 * rings, Eigen::Vector3d(R, 0.0, 0.0),
                                                   Eigen::Vector3d(-1.0, 0.0, 0.0));
    const aero::panel::panel_flowfield panel(std::make_shared<const aero::panel::panel_method>(mesh, mach), V, 0.0);

    const Eigen::Vector3d cg(0.0, 0.0, 1.6);
    const auto store = aero::generic_store_geometry();
    const aero::carriage_placement carriage{cg};
    const mass_properties<double> mp(900.0, Eigen::Matrix3d::Identity() * 100.0,
                                     Eigen::Vector3d(-aero::generic_store_cg_station, 0, 0));
    const rigid_body_state<double> state;
    const store_airflow<double> air = compute_airflow(state, fc);
    const load_query<double> q{0.0, state, air, fc, mp};
    const auto loads = [&](const auto& flowfield) {
      using F = std::decay_t<decltype(flowfield)>;
      return aero::slender_body_aero<double, F>(store, 0.3, carriage, flowfield).coefficients(q);
    };
    const aero_coefficients<double> alone = loads(aero::uniform_flowfield(V));
    const aero_coefficients<double> with_fp = loads(fp) - alone, with_panel = loads(panel) - alone;
    cn_ratio.push_back(with_fp.CN / with_panel.CN - 1.0);
    cm_ratio.push_back(with_fp.Cm / with_panel.Cm - 1.0);
    std::cout << "fp flowfield, store below a sphere at M " << mach << " (R/" << cells_per_radius
              << "): interference dCN, dCm: FP " << with_fp.CN << ", " << with_fp.Cm << "; panel " << with_panel.CN << ", "
              << with_panel.Cm << "; FP/panel - 1: " << 100 * cn_ratio.back() << " %, " << 100 * cm_ratio.back() << " %\n";
    CHECK(with_panel.CN > 0.5);  // the sphere's speed-up over the store's top: a strong suction
    CHECK(with_panel.Cm < -0.5);
    const double discretisation = full_or_coarse(0.015, 0.04);  // coarse panels: +2.6 %, +2.3 % at M 0.02
    CHECK(std::abs(cn_ratio.back()) < discretisation + 0.7 * mach * mach);
    CHECK(std::abs(cm_ratio.back()) < discretisation + 0.7 * mach * mach);
    CHECK(std::abs(with_fp.CY) + std::abs(with_fp.Cn) + std::abs(with_fp.Cl) < 1e-12);
    CHECK(std::abs(with_panel.CY) + std::abs(with_panel.Cn) + std::abs(with_panel.Cl) < 3e-3);
    if (mach != 0.3) continue;
    // The grid over the FP field, at points between its nodes and through slender_body_aero.
    const aero::aircraft::grid_box box = aero::aircraft::store_path_box(cg, 3.02, 0.6, 0.2, 0.3, 0.1);
    using grid_t = aero::aircraft::flowfield_grid<full_potential_flowfield>;
    const grid_t grid(fp, box, 0.1);
    double grid_gap = 0.0, largest = 0.0;
    for (int i = 0; i < 40; ++i) {
      const Eigen::Vector3d p = cg + Eigen::Vector3d(-1.2 + 0.061 * i, 0.013 * (i % 7) - 0.04, 0.0123 * (i % 11) - 0.07);
      REQUIRE(box.contains(p));
      grid_gap = std::max(grid_gap, (grid.perturbation_velocity(p) - fp.perturbation_velocity(p)).norm());
      largest = std::max(largest, fp.perturbation_velocity(p).norm());
    }
    const aero_coefficients<double> with_grid = loads(grid) - alone;
    std::cout << "  FP grid (0.1 m nodes): dCN, dCm " << with_grid.CN << ", " << with_grid.Cm << "; max |grid - direct| "
              << grid_gap << " m/s of " << largest << " m/s; its estimate " << grid.interpolation_error_estimate() << " m/s\n";
    // Trilinear over the FP's trilinear: h²/8 |u''| with |u''| ~ 12 V m/r⁵ (0.5 m³ · 24/r⁵
    // at r ≈ 1.4 m) and h = 0.1 m: ~0.3 % of V; asserted 1 % of the peak |u'| + 0.1 % of V.
    CHECK(grid_gap < 0.01 * largest + 1e-3 * V);
    CHECK(with_grid.CN == Approx(with_fp.CN).epsilon(0.005));
    CHECK(with_grid.Cm == Approx(with_fp.Cm).epsilon(0.005));
  }
  if (!coarse_under_sanitizers) {
    const double cn_scaling = (cn_ratio[2] - cn_ratio[0]) / (cn_ratio[1] - cn_ratio[0]);
    const double cm_scaling = (cm_ratio[2] - cm_ratio[0]) / (cm_ratio[1] - cm_ratio[0]);
    INFO("FP excess over M 0.02, M 0.3 vs 0.15: CN " << cn_scaling << "x, Cm " << cm_scaling << "x (M^2: 4.05x)");
    CHECK(cn_scaling > 3.0);
    CHECK(cn_scaling < 5.5);
    CHECK(cm_scaling > 3.0);
    CHECK(cm_scaling < 5.5);
  }
}
}  // namespace STORESEP_UNITY_ID
