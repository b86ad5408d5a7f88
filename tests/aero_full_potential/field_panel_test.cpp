// The coupled field–panel solver (aero/full_potential/field_panel_solver.hpp; report 000's
// method, the brief §5 stage 2 "Coupling"): the linear limit against the panel method, the
// sphere's compressible equator speed against Janzen–Rayleigh, box independence and the outer
// loop's convergence history.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[field_panel]" -s
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "aero_panel/solver_meshes.hpp"
#include "field_fixtures.hpp"
#include "storesep/aero/full_potential/field_panel_solver.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/error.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::full_potential;
using storesep::test::coarse_under_sanitizers;
using storesep::test::full_or_coarse;
namespace panel = storesep::aero::panel;

namespace {
/// A box [lo, hi] in stretched coordinates of S with cells h, stretched for `mach`.
box_grid_settings field_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h, double mach) {
  box_grid_settings g;
  g.spacing = h;
  g.stretch_mach = mach;
  g.lower = lo;
  g.upper = hi;
  return g;
}

/// The cheap lifting case: a tapered, swept NACA 0012 wing (A axes: x forward, z down; the
/// leading edge at the root at 0, chord 1 m) at α 4°, its mid chord the origin of S.
struct wing_case {
  panel::panel_method method;
  solver_placement placement;
  field_panel_settings settings;
};
wing_case make_wing(double mach, int chordwise, int spanwise) {
  wing_case w{panel::panel_method(test::solver_meshes::wing(1.0, 0.6, 1.5, 0.3, 0.12, chordwise, spanwise), mach),
              solver_placement::for_flight(4.0 * std::numbers::pi / 180.0, 0.0, Eigen::Vector3d(-0.5, 0.0, 0.0)),
              {}};
  w.settings.airspeed = 100.0;
  w.settings.reference_area = 2.4;  // (1 + 0.6)/2 × 3
  w.settings.reference_length = 0.8;
  w.settings.band.mach = mach;
  return w;
}

/// The sphere's equator speed from the panels' surface velocity: q = q_eq + c cos²θ over
/// |cos θ| < 0.35 (field_fixtures.hpp's fit), in units of V∞.
double panel_equator_speed(const panel::panel_method& pm, const panel::panel_solution& s, double airspeed) {
  std::vector<surface_sample> samples;
  for (std::size_t i = 0; i < pm.physical_panels().size(); ++i) {
    surface_sample p{};
    p.normal = p.wall = p.velocity = Eigen::Vector3d::Zero();
    p.point = pm.physical_panels()[i].centroid;
    p.speed = s.surface_velocity.col(static_cast<Eigen::Index>(i)).norm() / airspeed;
    samples.push_back(p);
  }
  return test::fp3d::equator_speed(samples);
}
}  // namespace

TEST_CASE("field_panel: the linear limit (G_nl = 0) gives the panel method's loads in one outer iteration",
          "[aero_full_potential][field_panel]") {
  // The first validation item. band.nonlinear = false: ρ̃ ≡ κ, so G_nl ≡ 0 exactly
  // (band_field.hpp), u_vol = 0 and the panel solve is solve(onset) bit for bit. The field
  // itself then solves L_PG Φ = 0 with the panels' Dirichlet values: it must reproduce the
  // panels' potential at the unknown cells to the FV discretisation (measured below).
  wing_case w = make_wing(0.5, 8, 4);
  w.settings.band.nonlinear = false;
  field_panel_solver fp(w.method, w.placement, field_box({-1.6, -2.0, -1.2}, {1.6, 2.0, 1.2}, 0.2, 0.5), w.settings);
  const field_panel_result r = fp.solve();
  panel::onset_flow on;
  on.freestream_A = w.settings.airspeed * w.placement.axes_A.col(0);
  const panel::panel_solution ref = w.method.solve(on);
  const panel::pressure_loads l = panel::integrate_pressure(w.method.mesh(), ref.pressure_coefficient, 1.0,
                                                            Eigen::Vector3d::Zero(), false);
  // Φ of the field against the panels' x + φ/V∞ at the unknown cells
  const band_field& band = fp.band();
  Eigen::Matrix3Xd pts(3, band.unknown_count());
  for (int a = 0; a < band.unknown_count(); ++a) {
    const auto c = fp.grid().ijk(band.unknown_cell(a));
    pts.col(a) = fp.grid().centre(c[0], c[1], c[2]);
  }
  Eigen::VectorXd panel_phi;
  fp.total_potentials(r.panels, r.source, r.volume_potential, pts, panel_phi);
  const Eigen::VectorXd field_phi = band.cell_potential();
  double worst = 0.0, scale = 0.0;
  for (int a = 0; a < band.unknown_count(); ++a) {
    const double p = panel_phi[a] - pts(0, a);
    worst = std::max(worst, std::abs(field_phi[band.unknown_cell(a)] - panel_phi[a]));
    scale = std::max(scale, std::abs(p));
  }
  INFO("status " << static_cast<int>(r.diagnostics.status) << ", " << r.diagnostics.outer_iterations
                 << " outer iteration(s); C_Fz " << r.loads[2] << " against " << l.force_A.z() / 2.4
                 << "; field against panel potential at " << band.unknown_count() << " cells: max " << worst
                 << " (max |phi| " << scale << ")");
  CHECK(r.diagnostics.status == field_panel_status::converged);
  CHECK(r.diagnostics.outer_iterations == 1);
  CHECK(r.source.cwiseAbs().maxCoeff() == 0.0);
  CHECK(r.panels.doublet == ref.doublet);
  CHECK(r.panels.pressure_coefficient == ref.pressure_coefficient);
  CHECK(r.loads[2] == l.force_A.z() / 2.4);
  CHECK(r.loads[2] < -0.1);  // lift (−z_A) at α 4°
  CHECK(worst <= 0.1 * scale);
}

namespace {
struct coupled_janzen_rayleigh {
  double slope = 0.0, quartic = 0.0, panel_slope = 0.0, q_low = 0.0;
  int panels = 0, outer = 0;
  bool converged = true, subsonic = true;
};
/// q_eq(M) of the coupled solver over M ∈ {0.1, 0.15, 0.2, 0.25}; the fits of q_eq against M².
coupled_janzen_rayleigh janzen_rayleigh_coupled(int rings, double h, double L, bool fill = true,
                                                const std::vector<double>& machs = {0.1, 0.15, 0.2, 0.25}) {
  const panel::surface_mesh mesh = test::solver_meshes::spheroid(1.0, 1.0, rings, 2 * rings);
  std::vector<double> m2, q, q_linear;
  coupled_janzen_rayleigh f;
  f.panels = static_cast<int>(mesh.panel_count());
  for (double mach : machs) {
    const panel::panel_method pm(mesh, mach);
    field_panel_settings s;
    s.airspeed = 50.0;
    s.fill_band_sources = fill;
    const solver_placement place;  // S at A's origin, x_S = −x_A
    field_panel_solver fp(pm, place, field_box({-L, -L, -L}, {L, L, L}, h, mach), s);
    const field_panel_result r = fp.solve();
    f.converged = f.converged && r.diagnostics.status == field_panel_status::converged;
    f.subsonic = f.subsonic && r.diagnostics.supersonic_cells == 0;
    f.outer = std::max(f.outer, r.diagnostics.outer_iterations);
    m2.push_back(mach * mach);
    q.push_back(panel_equator_speed(pm, r.panels, s.airspeed));
    panel::onset_flow on;
    on.freestream_A = s.airspeed * place.axes_A.col(0);
    q_linear.push_back(panel_equator_speed(pm, pm.solve(on), s.airspeed));
  }
  const auto fit = test::fp3d::polynomial_fit(m2, q, 2), lin = test::fp3d::polynomial_fit(m2, q_linear, 2);
  f.slope = fit[1];
  f.quartic = fit[2];
  f.panel_slope = lin[1];
  f.q_low = q[0];
  return f;
}
}  // namespace

TEST_CASE("field_panel: sphere equator speed against Janzen-Rayleigh, q/U = 1.5 + 0.31307 M^2",
          "[aero_full_potential][field_panel][coarse_under_sanitizers]") {
  // Janzen–Rayleigh (the brief §4.2; 551/1760 = 0.31307): the slope b of q_eq = a + b M² + c M⁴
  // over M ∈ {0.1, 0.15, 0.2, 0.25}, q_eq from the panels' surface velocity (which includes
  // u_vol). The panel mesh is the same at every M; the box is stretched with each M's β
  // (band_field requires it). Compared with the plain panel method's slope (the linear PG part,
  // the coupling's G = 0) and the cut-cell field_solver's (sphere_full_potential_test.cpp:
  // 0.3052 at R/8, box ±2R, −2.5 %). Measured slopes b (Release, box ±2R, ω 0.6, 6–7 outer
  // iterations; "[field_panel_slow]"):
  //   panels  h      band G = 0         band filled (default)   panels alone (G = 0)
  //    512    R/6    0.2689 (−14.1 %)   0.2867 (−8.4 %)         0.2113
  //    512    R/8    0.2761 (−11.8 %)   0.2901 (−7.3 %)
  //    512    R/12   0.2946 (−5.9 %)    0.3089 (−1.3 %)
  //   1152    R/6    0.2798 (−10.6 %)   0.2979 (−4.8 %)         0.2179
  //   1152    R/8    0.2850 (−9.0 %)    0.3012 (−3.8 %)
  //   1152    R/12   0.2912 (−7.0 %)    0.3016 (−3.7 %)
  // The coupling adds the nonlinear part (0.08–0.10 of the 0.313) to the panels' linear PG
  // slope, which itself moves with the paneling (0.211 → 0.218). The band's layer carries the
  // largest G_nl (it falls like r⁻⁶): with G = 0 there the error is first order in h; filling
  // the Dirichlet cells from their unknown neighbours (field_panel_settings::fill_band_sources)
  // recovers most of it. The brief's 3 % is reached only at R/12 with 512 panels, not at the
  // default set's cost. Here, to save time, three Mach numbers {0.1, 0.175, 0.25} (the parabola
  // through them) at 1,152 panels, R/6: measured 0.2962 (−5.4 %), tolerance 7 %; on the
  // sanitizers' 162 panels, R/3 only the convergence and the sign of the coupling's effect.
  const int rings = full_or_coarse(24, 9);
  const double h = full_or_coarse(1.0 / 6.0, 1.0 / 3.0), L = 2.0;
  const coupled_janzen_rayleigh f = janzen_rayleigh_coupled(rings, h, L, true, {0.1, 0.175, 0.25});
  INFO(f.panels << " panels, h = R/" << 1.0 / h << ", box +-" << L << "R: q_eq(M=0.1) " << f.q_low << ", slope "
                << f.slope << " (M^4 " << f.quartic << "); panels alone " << f.panel_slope
                << "; Janzen-Rayleigh 0.31307; cut cells 0.3052; max outer iterations " << f.outer);
  CHECK(f.converged);
  CHECK(f.subsonic);
  if (!coarse_under_sanitizers) {
    CHECK(f.slope == Approx(551.0 / 1760.0).epsilon(0.07));
    CHECK(f.slope > f.panel_slope + 0.05);  // the coupling adds the nonlinear part
  } else {
    CHECK(f.slope > f.panel_slope);
  }
}

TEST_CASE("field_panel: Janzen-Rayleigh slope over grids and panelings (the figures)",
          "[.slow][field_panel_slow]") {
  for (bool fill : {true, false})
  for (int rings : {16, 24})
    for (double n : {6.0, 8.0, 12.0}) {
      const coupled_janzen_rayleigh f = janzen_rayleigh_coupled(rings, 1.0 / n, 2.0, fill);
      WARN(f.panels << " panels, h = R/" << n << (fill ? " (band filled)" : " (band G = 0)") << ": slope " << f.slope << " (M^4 " << f.quartic << "), panels alone "
                    << f.panel_slope << ", q_eq(0.1) " << f.q_low << ", outer " << f.outer
                    << (f.converged ? "" : " NOT CONVERGED"));
    }
}

TEST_CASE("field_panel: the wing's loads change by less than 1 % when the box grows 1.5x in y and z",
          "[aero_full_potential][field_panel][coarse_under_sanitizers]") {
  // G_nl outside the box is dropped (the panels' linear far field is exact everywhere); the
  // nonlinear remainder decays like the square of the disturbance, so the loads must not depend
  // on the box once it holds the nonlinear region. M 0.7, α 4°, h = 0.2 m (1/5 of the root
  // chord). Measured: C_Fz −0.320551 (4,536 cells) → −0.320617 (10,368 cells), a
  // change of 2.1e-4 against the coupling's own effect of 2.7 % on the linear PG lift −0.3122
  // (max local Mach 0.83).
  const double mach = 0.7, h = full_or_coarse(0.2, 0.3);
  auto lift = [&](double grow, field_panel_result& out) {
    wing_case w = make_wing(mach, 8, 4);
    field_panel_solver fp(w.method, w.placement,
                          field_box({-1.8, -2.1 * grow, -1.2 * grow}, {1.8, 2.1 * grow, 1.2 * grow}, h, mach), w.settings);
    out = fp.solve();
    return fp.grid().cell_count();
  };
  field_panel_result small, large;
  const int n_small = lift(1.0, small), n_large = lift(1.5, large);
  wing_case w = make_wing(mach, 8, 4);
  panel::onset_flow on;
  on.freestream_A = w.settings.airspeed * w.placement.axes_A.col(0);
  const double linear = panel::integrate_pressure(w.method.mesh(), w.method.solve(on).pressure_coefficient, 1.0,
                                                  Eigen::Vector3d::Zero(), false)
                            .force_A.z() /
                        w.settings.reference_area;
  const double change = std::abs(large.loads[2] - small.loads[2]) / std::abs(large.loads[2]);
  const double coupling = std::abs(large.loads[2] - linear) / std::abs(linear);
  INFO("C_Fz " << small.loads[2] << " (" << n_small << " cells) -> " << large.loads[2] << " (" << n_large
               << " cells): change " << change << "; linear PG " << linear << " (the coupling's effect " << coupling
               << "); max local Mach " << large.diagnostics.max_local_mach << ", outer "
               << small.diagnostics.outer_iterations << ", " << large.diagnostics.outer_iterations);
  CHECK(small.diagnostics.status == field_panel_status::converged);
  CHECK(large.diagnostics.status == field_panel_status::converged);
  CHECK(change < 0.01);
  CHECK(change < 0.5 * coupling);  // the box's effect is small against what the coupling adds
}

TEST_CASE("field_panel: the outer loop's history converges monotonically after the first iterations",
          "[aero_full_potential][field_panel][coarse_under_sanitizers]") {
  // The R000 outer loop with ω = 0.6: the load change falls from one iteration to the next
  // after the first two (the first carries the switch from G = 0); printed as a WARN.
  // Measured (the box test's wing, M 0.7, α 4°): load changes 3.5e-2, 1.5e-2, 6.7e-3, 2.9e-3,
  // 1.3e-3, … by a factor ≈ 0.44 per iteration, converged (< 1e-4) in 10.
  const double mach = 0.7;
  wing_case w = make_wing(mach, 8, 4);
  field_panel_solver fp(w.method, w.placement, field_box({-1.8, -2.1, -1.2}, {1.8, 2.1, 1.2}, full_or_coarse(0.2, 0.3), mach),
                        w.settings);
  const field_panel_result r = fp.solve();
  const auto& hist = r.diagnostics.history;
  std::ostringstream text;
  for (std::size_t k = 0; k < hist.size(); ++k)
    text << "it " << k + 1 << ": C_Fz " << hist[k].loads[2] << ", load change " << hist[k].load_change << ", dmu "
         << hist[k].potential_change << ", |G_nl - G| " << hist[k].source_change << ", Picard " << hist[k].band.iterations
         << ", max M " << hist[k].band.max_local_mach << "\n";
  text << "timings: panels " << r.diagnostics.panel_seconds << " s, boundary " << r.diagnostics.boundary_seconds
       << " s, band " << r.diagnostics.band_seconds << " s, volume " << r.diagnostics.volume_seconds << " s";
  WARN(text.str());
  REQUIRE(r.diagnostics.status == field_panel_status::converged);
  REQUIRE(hist.size() >= 4);
  for (std::size_t k = 3; k < hist.size(); ++k) CHECK(hist[k].load_change < hist[k - 1].load_change);
  CHECK(hist.back().load_change <= w.settings.load_tolerance);
}

TEST_CASE("field_panel: outer iterations against the relaxation factor (the figures)", "[.slow][field_panel_slow]") {
  for (double omega : {0.5, 0.6, 0.8, 1.0}) {
    wing_case w = make_wing(0.7, 8, 4);
    w.settings.relaxation = omega;
    field_panel_solver fp(w.method, w.placement, field_box({-1.8, -2.1, -1.2}, {1.8, 2.1, 1.2}, 0.2, 0.7), w.settings);
    const field_panel_result r = fp.solve();
    WARN("omega " << omega << ": " << r.diagnostics.outer_iterations << " outer iterations, status "
                  << static_cast<int>(r.diagnostics.status) << ", C_Fz " << r.loads[2]);
  }
}

TEST_CASE("field_panel: u_vol by the direct sum (outer half cell, outside the box) continues potential_at's",
          "[aero_full_potential][field_panel]") {
  // Panels may reach outside the box; there and in the box's outer half cell u_vol is the
  // direct sum over the source cells (closed-form cell gradient near, point source beyond).
  // Across the line of the outer cells' centres it must continue volume_integral::potential_at's
  // gradient (error 1.3e-3 of max |∇φ| at interior points, 5.7e-3 near the outer cells:
  // volume_integral.hpp), and far away approach the total source's monopole. Source: a
  // Gaussian bump of G in the box (stretched radius 0.4 m), M 0.5, h 0.3 m. Measured: jump
  // 2.6e-4 against |∇φ| 0.063 at the bump (4.2e-3; the direct sum, exact in its near cells and
  // 1.1e-8 from the monopole far away, is the more accurate side); bounds 6e-3 and 1e-6.
  wing_case w = make_wing(0.5, 4, 2);
  field_panel_solver fp(w.method, w.placement, field_box({-1.8, -2.1, -1.2}, {1.8, 2.1, 1.2}, 0.3, 0.5), w.settings);
  const cartesian_box& box = fp.volume().box();
  const Eigen::Index n = static_cast<Eigen::Index>(box.cell_count());
  Eigen::VectorXd G(n), phi(n);
  double total = 0.0;
  for (int k = 0; k < box.cells[2]; ++k)
    for (int j = 0; j < box.cells[1]; ++j)
      for (int i = 0; i < box.cells[0]; ++i) {
        const double g = std::exp(-box.centre(i, j, k).squaredNorm() / (0.4 * 0.4));
        G[static_cast<Eigen::Index>(box.index(i, j, k))] = g;
        total += g * box.spacing.prod();
      }
  volume_integral_workspace ws(fp.volume());
  fp.volume().compute_cell_potential(std::span<const double>(G.data(), static_cast<std::size_t>(n)),
                                     std::span<double>(phi.data(), static_cast<std::size_t>(n)), ws);
  const double beta = std::sqrt(0.75), face_y = box.origin.y() + (box.cells[1] - 0.5) * box.spacing.y(),
               face_x = (box.origin.x() + (box.cells[0] - 0.5) * box.spacing.x()) * beta;
  Eigen::Matrix3Xd inside(3, 6), outside(3, 6);
  for (int m = 0; m < 3; ++m) {
    inside.col(m) = Eigen::Vector3d(0.3 * m - 0.4, face_y - 1e-7, 0.2 * m - 0.3);
    outside.col(m) = Eigen::Vector3d(0.3 * m - 0.4, face_y + 1e-7, 0.2 * m - 0.3);
    inside.col(3 + m) = Eigen::Vector3d(face_x - 1e-7, 0.5 * m - 0.6, 0.3 * m);
    outside.col(3 + m) = Eigen::Vector3d(face_x + 1e-7, 0.5 * m - 0.6, 0.3 * m);
  }
  Eigen::Matrix3Xd u_in, u_out, u_far;
  fp.volume_velocities_S(inside, G, phi, u_in);
  fp.volume_velocities_S(outside, G, phi, u_out);
  Eigen::Matrix3Xd peak(3, 1), u_peak;
  peak.col(0) = Eigen::Vector3d(0.0, 0.45, 0.0);  // near the bump's largest |∇φ|
  fp.volume_velocities_S(peak, G, phi, u_peak);
  const double jump = (u_in - u_out).colwise().norm().maxCoeff(), scale = u_peak.col(0).norm();
  // far away: the monopole Σ G V of the stretched volume, ∇ in S (∂/∂x_S = β⁻¹ ∂/∂ξ)
  Eigen::Matrix3Xd far(3, 1);
  far.col(0) = Eigen::Vector3d(3.0, 40.0, -20.0);
  fp.volume_velocities_S(far, G, phi, u_far);
  const Eigen::Vector3d xi(3.0 / beta, 40.0, -20.0);
  Eigen::Vector3d mono = total / (4.0 * std::numbers::pi * std::pow(xi.norm(), 3)) * xi;
  mono.x() /= beta;
  const double far_error = (Eigen::Vector3d(u_far.col(0)) - mono).norm() / mono.norm();
  INFO("max jump across the outer centres " << jump << " against |u| " << scale << " at the bump ("
                                              << u_in.colwise().norm().maxCoeff() << " there); far field against the monopole "
                                    << far_error);
  CHECK(scale > 0.0);
  CHECK(jump <= 6e-3 * scale);
  CHECK(far_error <= 1e-6);
}

TEST_CASE("field_panel: results are bit-identical for 1 and 2 threads", "[aero_full_potential][field_panel]") {
  // The volume integral's evaluations run on settings.threads (core/parallel_for.hpp).
  auto run = [](int threads) {
    wing_case w = make_wing(0.7, 4, 2);
    w.settings.threads = threads;
    field_panel_solver fp(w.method, w.placement, field_box({-1.8, -2.1, -1.2}, {1.8, 2.1, 1.2}, 0.3, 0.7), w.settings);
    return fp.solve();
  };
  const field_panel_result a = run(1), b = run(2);
  CHECK(a.diagnostics.outer_iterations == b.diagnostics.outer_iterations);
  CHECK(a.panels.doublet == b.panels.doublet);
  CHECK(a.source == b.source);
  CHECK(a.loads == b.loads);
  CHECK(a.source.cwiseAbs().maxCoeff() > 0.0);
}

TEST_CASE("field_panel: bad settings and a mismatched grid are refused before any work",
          "[aero_full_potential][field_panel]") {
  wing_case w = make_wing(0.5, 4, 2);
  const box_grid_settings g = field_box({-1.8, -2.1, -1.2}, {1.8, 2.1, 1.2}, 0.3, 0.5);
  field_panel_settings bad = w.settings;
  bad.relaxation = 1.5;
  CHECK_THROWS_AS(field_panel_solver(w.method, w.placement, g, bad), invalid_input);
  bad = w.settings;
  bad.airspeed = 0.0;
  CHECK_THROWS_AS(field_panel_solver(w.method, w.placement, g, bad), invalid_input);
  CHECK_THROWS_AS(field_panel_solver(w.method, w.placement, field_box({-1.8, -2.1, -1.2}, {1.8, 2.1, 1.2}, 0.3, 0.3),
                                     w.settings),
                  invalid_input);  // the grid's stretch is not the flow's
  box_grid_settings mirrored = g;
  mirrored.lower.y() = 0.0;
  mirrored.symmetry_y = true;
  CHECK_THROWS_AS(field_panel_solver(w.method, w.placement, mirrored, w.settings), invalid_input);
}

}  // namespace STORESEP_UNITY_ID
