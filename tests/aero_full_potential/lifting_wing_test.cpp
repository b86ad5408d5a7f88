// Lifting wings in the 3-D full-potential field (issue 11 stage 2, part 3): the flat wake sheet
// across the cell faces, Morino's Kutta condition per span column, the wake's far field, and the
// loads from the circulation and from the surface pressure (field_solver.hpp "Wake and Kutta",
// implicit_wing.hpp). References: the library's vortex lattice of the same planform
// (tests/aero_panel/wing_references.hpp, itself checked against Helmbold/DATCOM and Kinner in
// tests/aero_aircraft/vortex_lattice_test.cpp), its Prandtl–Glauert rule, mirror symmetry.
// Reproduce the figures: build/tests/storesep_aero_full_potential_tests "[fplift]" -s
// (the finer levels and the ONERA M6: "[fplift_slow]"; the Newton mode: "[fpnewton]" and, the
// ONERA M6 at M 0.8395, "[fpnewton_slow]").
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "aero_panel/wing_references.hpp"
#include "storesep/aero/full_potential/continuation.hpp"
#include "storesep/aero/full_potential/field_solver.hpp"
#include "storesep/aero/full_potential/implicit_wing.hpp"
#include "storesep/aero/full_potential/shock_diagnostics.hpp"
#include "storesep/core/error.hpp"
#include "storesep/core/units.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep::aero::full_potential;
using storesep::test::coarse_under_sanitizers;
using storesep::test::full_or_coarse;
namespace refs = storesep::test::wing_references;
constexpr double degree = storesep::units::degree;

struct wing_case {
  double root = 1.0, tip = 1.0, semispan = 2.5, sweep = 0.0, thickness = 0.12;
  double alpha = 2.0 * degree, mach = 0.3, stretch_mach = 0.3;
  int cells_per_chord = 8;
  double widen = 1.0;  ///< the box's y and z reach beyond the wing, × 1.5 root chords
  bool extrapolated = false;
  bool newton = false;  ///< field_solver's Newton mode instead of Picard
};

struct wing_result {
  double cl_circulation = 0.0, cl_pressure = 0.0, kutta = 0.0;
  int iterations = 0, linear_iterations = 0, unknowns = 0, columns = 0;
  int krylov_iterations = 0, residual_evaluations = 0;
  double seconds = 0.0;
  bool converged = false;
  std::vector<double> y, gamma;
};

wing_settings planform(const wing_case& c) {
  wing_settings w;
  w.root_chord = c.root;
  w.tip_chord = c.tip;
  w.semispan = c.semispan;
  w.leading_edge_sweep = c.sweep;
  w.incidence = c.alpha;
  w.section = storesep::geometry::airfoil_section::naca_four_digit(0.0, 0.4, c.thickness);
  return w;
}

/// The half box (stretched coordinates): 1.5 root chords ahead, 2 aft of the tip's trailing
/// edge, 1.5 × widen root chords beyond the tip and above and below; z = 0 (the wake plane) a
/// node plane.
box_grid_settings half_box(const wing_case& c) {
  box_grid_settings g;
  g.spacing = c.root / c.cells_per_chord;
  g.stretch_mach = c.stretch_mach;
  const double beta = std::sqrt(1.0 - c.stretch_mach * c.stretch_mach);
  const double reach = 1.5 * c.widen * c.root;
  const double nz = std::ceil(reach / g.spacing) * g.spacing;
  // The root's trailing edge (x = c_r) on a node plane: the Kutta cells a whole cell ahead of
  // it (their offset from the trailing edge is the first-order error, ±3 % in C_L at c/8).
  const double ahead = std::ceil(2.5 * c.root / beta / g.spacing) * g.spacing;
  g.lower = Eigen::Vector3d(c.root / beta - ahead, 0.0, -nz);
  g.upper = Eigen::Vector3d((c.semispan * std::tan(c.sweep) + c.tip + 2.0 * c.root) / beta, c.semispan + reach, nz);
  g.symmetry_y = true;
  return g;
}

wing_result solve_wing(const wing_case& c) {
  const implicit_wing wing(planform(c));
  const cut_cells cells(box_grid(half_box(c)), wing.body());
  field_solver_settings s;
  s.mach = c.mach;
  s.wake = wing.wake();
  s.kutta_extrapolated = c.extrapolated;
  s.newton.enabled = c.newton;
  field_solver solver(cells, s);
  const auto t0 = std::chrono::steady_clock::now();
  const auto d = solver.solve();
  wing_result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.krylov_iterations = d.krylov_iterations;
  r.residual_evaluations = d.residual_evaluations;
  r.cl_circulation = 2.0 * solver.circulation_integral() / wing.half_area();
  r.cl_pressure = solver.pressure_force().z() / wing.half_area();
  r.kutta = d.kutta_residual;
  r.iterations = d.iterations;
  r.linear_iterations = d.linear_iterations;
  r.unknowns = solver.unknowns();
  r.columns = static_cast<int>(solver.circulation().size());
  r.converged = d.converged;
  r.y = solver.circulation_stations();
  r.gamma = solver.circulation();
  return r;
}

/// Solves shared between the test cases (each wing solved once per run).
const wing_result& solved(const std::string& key, const wing_case& c) {
  static std::map<std::string, wing_result> cache;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, solve_wing(c)).first;
  return it->second;
}

double lattice_lift(const wing_case& c, double mach) {
  const auto m = refs::lattice_wing(c.root, c.tip, c.semispan, c.sweep, mach, 12, 40);
  return refs::lattice_lift_slope(m) * c.alpha;
}

// Under the sanitizers c/4 (measured: AR 5 C_L 0.1063, 26 % below the lattice; the swept wing
// 0.0715, 50 %): the code paths are the same, the asserted figures those of c/8 and c/12 only.
const int coarse_level = full_or_coarse(6, 4);  // the mirror and box-size checks
const int lattice_level = full_or_coarse(8, 4);  // the lift against the lattice

TEST_CASE("fplift: a symmetric wing at alpha 0 carries no circulation; alpha -> -alpha flips it",
          "[aero_full_potential][fplift][coarse_under_sanitizers]") {
  // Mirror symmetry in z (the wing rotates about its trailing edge in z = 0, a node plane, and
  // the box is symmetric about it): at α 0 every Γ_j vanishes to round-off of the Picard solve,
  // and at −α the span load is the negated one to round-off (the cut cells and the CG are not
  // bit-mirrored: the cell numbering runs one way in z).
  wing_case c;
  c.cells_per_chord = coarse_level;
  wing_case zero = c, minus = c;
  zero.alpha = 0.0;
  minus.alpha = -c.alpha;
  const auto& up = solved("rect" + std::to_string(c.cells_per_chord), c);
  const auto& z = solve_wing(zero);
  const auto& down = solve_wing(minus);
  REQUIRE(up.converged);
  REQUIRE(z.converged);
  REQUIRE(down.converged);
  double scale = 0.0, zero_max = 0.0, flip = 0.0;
  for (std::size_t j = 0; j < up.gamma.size(); ++j) {
    scale = std::max(scale, std::abs(up.gamma[j]));
    zero_max = std::max(zero_max, std::abs(z.gamma[j]));
    flip = std::max(flip, std::abs(up.gamma[j] + down.gamma[j]));
  }
  INFO("max |Gamma| " << scale << ", at alpha 0 " << zero_max << ", |Gamma(a) + Gamma(-a)| " << flip);
  CHECK(zero_max <= 1e-9 * scale);
  CHECK(flip <= 1e-8 * scale);
  CHECK(std::abs(z.cl_pressure) <= 1e-8);
}

TEST_CASE("fplift: rectangular wing AR 5, NACA 0012, M 0.3, alpha 2 deg: lift against the vortex lattice",
          "[aero_full_potential][fplift][coarse_under_sanitizers]") {
  // Reference: the lattice of the same planform (12 × 40 panels) at M 0.3, C_L(2°) = 0.1433;
  // the 12 % thickness adds lift in potential flow (2-D: C_lα ∝ 1 + 0.77 t/c, +9 %), so the
  // thick wing's converged C_L lies near 0.15–0.16. On the Cartesian cut cells the lift is
  // first order in h (the Kutta cells sit a cell ahead of the trailing edge; the wall is first
  // order). Measured (this box, the root trailing edge on a node plane):
  //   h      C_L Γ    C_L p    gap to lattice   span shape   Picard   CG
  //   c/6    0.1166   0.1102   18.7 %           0.0147       12       517
  //   c/8    0.1231   0.1167   14.1 %           0.0044       12       769
  //   c/12   0.1324   0.1213    7.7 %           0.0032       13            ([fplift_slow])
  //   c/16   0.1410   0.1221    1.6 %                        13            ([fplift_slow])
  // Monotone, about +0.009 per level and not yet slowing down, so the limit is not pinned by
  // these levels; the thick wing should end above the thin lattice. The pressure lift lags the
  // circulation lift by 5–13 % (the cut-cell wall's first-order pressure, worst at c/16).
  // Asserted (c/6 and c/8 here, to keep the default set cheap): the gap positive and
  // below 25 % at c/6 (20 % at c/8), shrinking with h; the
  // pressure lift within 10 % of the circulation lift (the cut-cell wall's first-order
  // pressure); the span load's shape (2Γ(y)/C_L) within 0.05 of the lattice's c c_l/C_L over
  // 0.1 ≤ y/b ≤ 0.9.
  wing_case c;
  const double reference = lattice_lift(c, c.mach);
  std::vector<int> levels = {6, 8};
  if (coarse_under_sanitizers) levels = {coarse_level};
  double previous_gap = 1.0;
  for (int n : levels) {
    c.cells_per_chord = n;
    const auto& r = solved("rect" + std::to_string(n), c);
    const double gap = 1.0 - r.cl_circulation / reference;
    INFO("c/" << n << ": C_L " << r.cl_circulation << " (pressure " << r.cl_pressure << "), lattice " << reference
              << ", gap " << gap << ", " << r.iterations << " Picard, " << r.linear_iterations << " CG, "
              << r.unknowns << " cells, " << r.columns << " columns");
    WARN("c/" << n << ": C_L " << r.cl_circulation << " (pressure " << r.cl_pressure << "), lattice " << reference
              << ", gap " << gap << ", " << r.iterations << " Picard, " << r.linear_iterations << " CG");
    CHECK(r.converged);
    CHECK(r.kutta < 1e-10);
    CHECK(gap > 0.0);
    CHECK(gap < (n <= 4 ? 0.30 : n <= 6 ? 0.25 : 0.20));
    CHECK(gap < previous_gap);
    CHECK(std::abs(r.cl_pressure / r.cl_circulation - 1.0) < 0.10);
    previous_gap = gap;
    // The span load's shape against the lattice's.
    const auto m = refs::lattice_wing(c.root, c.tip, c.semispan, c.sweep, c.mach, 12, 40);
    const auto field = m.flowfield(100.0, c.alpha);
    const auto stations = field.span_loading(0);
    const double cl_lattice = field.lift_coefficient();
    double worst = 0.0;
    for (std::size_t j = 0; j < r.y.size(); ++j) {
      const double eta = r.y[j] / c.semispan;
      if (eta < 0.1 || eta > 0.9) continue;
      std::size_t k = 1;
      while (k + 1 < stations.size() && stations[k].eta < eta) ++k;
      const auto &a = stations[k - 1], &b = stations[k];
      const double t = (eta - a.eta) / (b.eta - a.eta);
      const double lattice = (a.chord_times_cl + t * (b.chord_times_cl - a.chord_times_cl)) / cl_lattice;
      worst = std::max(worst, std::abs(2.0 * r.gamma[j] / r.cl_circulation - lattice));
    }
    WARN("c/" << n << ": span-load shape, worst |2 Gamma/C_L - c c_l/C_L| " << worst);
    CHECK(worst < (n <= 4 ? 0.10 : 0.05));
  }
}

TEST_CASE("fplift: tapered swept wing (taper 0.5, 30 deg, AR 5.3) at M 0.3: lift against the vortex lattice",
          "[aero_full_potential][fplift][coarse_under_sanitizers]") {
  // The same reference as the rectangular wing (lattice C_L(2°) 0.1429). The swept trailing
  // edge sits at a different offset from the cells in every column, and the tip chord has only
  // 4 cells: measured at c_r/8, C_L 0.1090 (pressure 0.1128), 23.8 % below the lattice, 12
  // Picard iterations; c_r/12 ([fplift_slow]): 0.1231 (0.1201), 13.8 %. Asserted at c_r/8:
  // below 25 %, and the pressure lift within 15 %.
  wing_case c;
  c.tip = 0.5;
  c.semispan = 2.0;
  c.sweep = 30.0 * degree;
  c.cells_per_chord = lattice_level;
  const double reference = lattice_lift(c, c.mach);
  const auto& r = solved("swept" + std::to_string(c.cells_per_chord), c);
  const double gap = 1.0 - r.cl_circulation / reference;
  WARN("swept c_r/" << c.cells_per_chord << ": C_L " << r.cl_circulation << " (pressure " << r.cl_pressure << "), lattice "
                    << reference << ", gap " << gap << ", " << r.iterations << " Picard");
  CHECK(r.converged);
  CHECK(gap > 0.0);
  CHECK(gap < (coarse_under_sanitizers ? 0.55 : 0.25));
  CHECK(std::abs(r.cl_pressure / r.cl_circulation - 1.0) < (coarse_under_sanitizers ? 0.30 : 0.15));
}

TEST_CASE("fplift: lift ratio M 0.5 / M 0.3 on one grid against the lattice's Prandtl-Glauert ratio",
          "[aero_full_potential][fplift][coarse_under_sanitizers]") {
  // One grid (stretch M_g 0.4) for both Machs, so the grid error cancels in the ratio (the
  // sphere's Janzen–Rayleigh fit does the same). The 3-D Prandtl–Glauert rule for the finite
  // wing is the lattice at both Machs: 0.15191 / 0.14333 = 1.0599 for this planform. The full
  // potential also has the nonlinear thickness–lift interaction of a 12 % section, which raises
  // the lift above Prandtl–Glauert: on the 2-D NACA 0012 (subcritical_test.cpp, h = c/32) the
  // ratio M 0.5/M 0.3 is 1.1248 against PG's 1.1015, +2.1 %. Measured here: c/6 1.1065
  // (0.12520 / 0.11315), +4.4 % above the lattice; c/8 1.0961 (0.13111 / 0.11962), +3.4 %
  // (falling toward the 2-D excess); 19 Picard iterations at M 0.5 (max local Mach 0.67).
  // Asserted at c/6: above the lattice's ratio, by less than 5 %.
  wing_case c;
  c.cells_per_chord = coarse_level;
  c.stretch_mach = 0.4;
  wing_case fast = c;
  fast.mach = 0.5;
  const auto slow_r = solve_wing(c), fast_r = solve_wing(fast);
  const double ratio = fast_r.cl_circulation / slow_r.cl_circulation;
  const double reference = lattice_lift(c, 0.5) / lattice_lift(c, 0.3);
  WARN("C_L(M 0.5)/C_L(M 0.3) " << ratio << " (" << fast_r.cl_circulation << " / " << slow_r.cl_circulation
                                << "), lattice " << reference << ", Picard " << fast_r.iterations);
  CHECK(slow_r.converged);
  CHECK(fast_r.converged);
  CHECK(ratio > (coarse_under_sanitizers ? 1.0 : reference));
  if (!coarse_under_sanitizers) CHECK(ratio < 1.05 * reference);
}

TEST_CASE("fplift: the extrapolated Kutta condition converges and stays near Morino's",
          "[aero_full_potential][fplift][coarse_under_sanitizers]") {
  // `kutta_extrapolated` takes Φ_u − Φ_l linearly from the last two chord columns to x_te (here
  // half a cell aft of the last column's centres: the trailing edge is on a node plane). The two
  // forms differ by h/2 × the chordwise gradient of the jump, small where the Kutta condition
  // holds (the jump is nearly constant near the edge). Measured at c/6: C_L 0.116652 against
  // Morino's 0.116557 (+0.08 %), 12 Picard iterations; asserted converged, within 1 % (10 % at
  // the sanitizers' c/4: 0.112928 against 0.106173, +6.4 %).
  wing_case c;
  c.cells_per_chord = coarse_level;
  const auto& morino = solved("rect" + std::to_string(c.cells_per_chord), c);
  wing_case e = c;
  e.extrapolated = true;
  const auto r = solve_wing(e);
  WARN("c/" << c.cells_per_chord << ": C_L extrapolated Kutta " << r.cl_circulation << ", Morino " << morino.cl_circulation
            << ", " << r.iterations << " Picard");
  CHECK(r.converged);
  CHECK(r.kutta < 1e-10);
  CHECK(std::abs(r.cl_circulation / morino.cl_circulation - 1.0) < (coarse_under_sanitizers ? 0.10 : 0.01));
}

TEST_CASE("fplift: box size: C_L changes by less than 0.5 % when the box grows 1.5x in y and z",
          "[aero_full_potential][fplift][coarse_under_sanitizers]") {
  // The brief's P2 target for the wake–cell-face jump with the horseshoe far field
  // (far_field.hpp wake_far_field): circulation independent of the box within 0.5 %.
  // Measured: c/6 0.116557 → 0.116607 (+0.043 %); c/8 0.123100 → 0.123089 (−0.009 %).
  wing_case c;
  c.cells_per_chord = coarse_level;
  const auto& base = solved("rect" + std::to_string(c.cells_per_chord), c);
  wing_case wide = c;
  wide.widen = 1.5;
  const auto big = solve_wing(wide);
  const double change = big.cl_circulation / base.cl_circulation - 1.0;
  WARN("box 1.5x in y, z: C_L " << base.cl_circulation << " -> " << big.cl_circulation << " (" << change << ")");
  CHECK(big.converged);
  CHECK(std::abs(change) < (coarse_under_sanitizers ? 0.01 : 0.005));
}

/// AGARD AR-138's ONERA M6 at α 3.06°: semispan 1.1963 m, root chord 0.8059 m, taper 0.562,
/// leading-edge sweep 30°; the ONERA D section approximated by a NACA 4-digit 9.8 % (closed
/// trailing edge).
wing_case onera_m6() {
  wing_case c;
  c.root = 0.8059;
  c.tip = 0.562 * 0.8059;
  c.semispan = 1.1963;
  c.sweep = 30.0 * degree;
  c.thickness = 0.098;
  c.alpha = 3.06 * degree;
  return c;
}

TEST_CASE("fplift: ONERA M6 planform (coarse) at M 0.5, alpha 3.06 deg converges and lifts",
          "[aero_full_potential][fplift][coarse_under_sanitizers]") {
  // AGARD AR-138's ONERA M6 planform: semispan 1.1963 m, root chord 0.8059 m, taper 0.562,
  // leading-edge sweep 30°; the ONERA D section approximated by a NACA 4-digit 9.8 % (closed
  // trailing edge). At the published M 0.8395 the Picard iteration of field_solver diverges (see
  // the [fplift_slow] case and field_solver.hpp): here M 0.5, where it converges, against the
  // lattice's 0.2013 of the same planform: measured at c_r/8 C_L 0.1523 (pressure 0.1422),
  // 18 Picard iterations; asserted converged, and C_L between 0.6 and 1 of the lattice (the
  // tip chord has 4.5 cells: the first-order gap of the swept wing above).
  wing_case c = onera_m6();
  c.mach = c.stretch_mach = 0.5;
  c.cells_per_chord = lattice_level;
  const auto r = solve_wing(c);
  const double reference = lattice_lift(c, c.mach);
  WARN("ONERA M6 planform, M 0.5: C_L " << r.cl_circulation << " (pressure " << r.cl_pressure << "), lattice " << reference
                                        << ", " << r.iterations << " Picard");
  CHECK(r.converged);
  CHECK(r.cl_circulation > (coarse_under_sanitizers ? 0.3 : 0.6) * reference);
  CHECK(r.cl_circulation < reference);
}

TEST_CASE("fplift: ONERA M6 Mach continuation toward M 0.8395 (reports where Picard stops converging)",
          "[.slow][fplift_slow]") {
  // Mach continuation 0.5 → 0.7 → 0.76 at c_r/8, bias (2, 0.90) above M 0.75, residual drop
  // 1e-6. Measured here: M 0.5 C_L 0.1523 (15 Picard), 0.7 0.1802 (30, 7 supersonic cells, max
  // Mach 1.03), 0.76 0.1962 (62, 31 cells, 1.11). Beyond (a scratch driver, the same solver, 80
  // iterations a stage): 0.80 stalls at a 3e-5 drop (87 cells, max Mach 1.20), 0.82 at 4e-3,
  // and 0.8395 diverges: the lagged density of Picard drops the
  // hyperbolic part of the operator (the 2-D prototype's finding, field_solver.hpp). The Newton
  // mode reaches M 0.8395 from here: the [fpnewton_slow] cases below.
  wing_case c = onera_m6();
  c.stretch_mach = 0.8395;
  const implicit_wing wing(planform(c));
  const cut_cells cells(box_grid(half_box(c)), wing.body());
  field_solver_settings s;
  s.mach = 0.5;
  s.wake = wing.wake();
  s.residual_drop = 1e-6;
  s.max_iterations = 80;
  field_solver solver(cells, s);
  for (double mach : {0.5, 0.7, 0.76}) {
    solver.set_conditions(mach, mach > 0.75 ? density_bias{2.0, 0.90} : density_bias{1.0, 0.95});
    const auto d = solver.solve();
    WARN("M " << mach << ": C_L " << 2.0 * solver.circulation_integral() / wing.half_area() << ", " << d.iterations
              << " Picard, max Mach " << d.max_local_mach << ", supersonic cells " << d.supersonic_cells);
    CHECK(d.converged);
  }
}

TEST_CASE("fpnewton: AR 5 wing at M 0.5 (coarse): Newton and Picard give the same loads, Newton in fewer outer iterations",
          "[aero_full_potential][fpnewton][coarse_under_sanitizers]") {
  // c/6 (c/4 under the sanitizers), α 2°, stretch M 0.5, from the freestream. The state of the
  // Newton mode is (Φ, Γ_j), its residual the mass rows and the Kutta rows Picard converges, so
  // both land on one discrete solution, apart by their stopping residuals (the 1e-8 drop).
  // Measured (Release, c/6): C_L 0.118511 both (pressure 0.141201), max |ΔΓ|/max Γ 4.8e-11;
  // Picard 19 iterations, 697 CG, 0.41 s; Newton 4 steps, 24 FGMRES, 29 R evaluations, 623 CG,
  // 0.50 s (c/4: 3 steps against 18). Asserted: both converged, C_L (circulation and pressure)
  // within 1e-6 relative, every Γ_j within 1e-6 of max Γ; Newton in fewer outer iterations.
  wing_case c;
  c.cells_per_chord = coarse_level;
  c.mach = c.stretch_mach = 0.5;
  wing_case n = c;
  n.newton = true;
  const auto p = solve_wing(c), q = solve_wing(n);
  double scale = 0.0, worst = 0.0;
  for (std::size_t j = 0; j < p.gamma.size(); ++j) {
    scale = std::max(scale, std::abs(p.gamma[j]));
    worst = std::max(worst, std::abs(p.gamma[j] - q.gamma[j]));
  }
  WARN("AR 5 c/" << c.cells_per_chord << " M 0.5: Picard C_L " << p.cl_circulation << " (pressure " << p.cl_pressure << "), "
                 << p.iterations << " iterations, " << p.linear_iterations << " CG, " << p.seconds << " s; Newton C_L "
                 << q.cl_circulation << " (pressure " << q.cl_pressure << "), " << q.iterations << " steps, "
                 << q.krylov_iterations << " FGMRES, " << q.residual_evaluations << " R, " << q.linear_iterations << " CG, "
                 << q.seconds << " s; max |dGamma|/max Gamma " << worst / scale);
  REQUIRE(p.converged);
  REQUIRE(q.converged);
  CHECK(q.cl_circulation == Approx(p.cl_circulation).epsilon(1e-6));
  CHECK(q.cl_pressure == Approx(p.cl_pressure).epsilon(1e-6));
  CHECK(worst <= 1e-6 * scale);
  CHECK(q.kutta < 1e-10);
  CHECK(q.iterations < p.iterations);
}

/// The ONERA M6 at M 0.8395 (residual drop 1e-6, box stretched for M 0.8395): Picard at each of
/// `picard_machs` in turn, then the Newton mode continued from the last of them to 0.8395 with
/// continue_to (continuation.hpp, unchanged: it counts Newton steps as its iterations) at the
/// bias (2, 0.90) above M 0.75 (the [fplift_slow] case's).
struct m6_result {
  double cl = 0.0, cl_pressure = 0.0, picard_seconds = 0.0, newton_seconds = 0.0;
  double cl_start = 0.0;  ///< C_L at the first Picard Mach
  continuation_result continuation;
  shock_report shock;
  int unknowns = 0;
};
m6_result onera_m6_newton(int cells_per_chord, const std::vector<double>& picard_machs) {
  wing_case c = onera_m6();
  c.stretch_mach = 0.8395;
  c.cells_per_chord = cells_per_chord;
  const implicit_wing wing(planform(c));
  const cut_cells cells(box_grid(half_box(c)), wing.body());
  field_solver_settings s;
  s.mach = picard_machs.front();
  s.wake = wing.wake();
  s.residual_drop = 1e-6;
  s.max_iterations = 80;
  field_solver solver(cells, s);
  const density_bias transonic{2.0, 0.90};
  m6_result out;
  auto t0 = std::chrono::steady_clock::now();
  for (double mach : picard_machs) {
    solver.set_conditions(mach, mach > 0.75 ? transonic : density_bias{1.0, 0.95});
    const auto d = solver.solve();
    WARN("c_r/" << cells_per_chord << " M " << mach << " (Picard): C_L " << 2.0 * solver.circulation_integral() / wing.half_area()
                << ", " << d.iterations << " iterations, max Mach " << d.max_local_mach << ", supersonic cells "
                << d.supersonic_cells);
    REQUIRE(d.converged);
    if (mach == picard_machs.front()) out.cl_start = 2.0 * solver.circulation_integral() / wing.half_area();
  }
  out.picard_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  field_newton_settings on;
  on.enabled = true;
  solver.set_newton(on);
  continuation_settings cs;
  cs.start_mach = picard_machs.back();
  cs.initial_step = 0.04;
  cs.min_step = 0.005;
  cs.max_step = 0.08;
  cs.fast_iterations = 8;
  cs.max_iterations = 200;
  t0 = std::chrono::steady_clock::now();
  out.continuation = continue_to(solver, 0.8395, transonic, cs);
  out.newton_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& st : out.continuation.steps)
    WARN("c_r/" << cells_per_chord << " Newton M " << st.mach << ": " << st.iterations << " steps, "
                << (st.converged ? "converged" : "failed") << ", drop " << st.residual_drop);
  out.shock = shock_diagnostics(solver);
  out.cl = 2.0 * solver.circulation_integral() / wing.half_area();
  out.cl_pressure = solver.pressure_force().z() / wing.half_area();
  out.unknowns = solver.unknowns();
  const auto& d = out.continuation.diagnostics;
  WARN("ONERA M6 c_r/" << cells_per_chord << ", " << out.continuation.describe() << ": C_L " << out.cl << " (pressure "
                       << out.cl_pressure << "), last solve " << d.iterations << " Newton steps, " << d.krylov_iterations
                       << " FGMRES, " << d.residual_evaluations << " R, drop " << d.residual_drop << ", Kutta "
                       << d.kutta_residual << "; max local Mach " << out.shock.max_local_mach << ", shock Mach "
                       << out.shock.shock_mach << " at x " << out.shock.shock_point.x() << " y " << out.shock.shock_point.y()
                       << ", supersonic cells " << out.shock.supersonic_cells << "; " << out.unknowns << " cells; Picard "
                       << out.picard_seconds << " s, Newton " << out.newton_seconds << " s");
  return out;
}

TEST_CASE("fpnewton: ONERA M6 at M 0.8395, alpha 3.06 deg by Newton-Krylov from Picard's M 0.76",
          "[.slow][fpnewton_slow]") {
  // AGARD AR-138's case at c_r/8: Picard 0.5 → 0.7 → 0.76 (where it still converges), then
  // Newton 0.76 → 0.82 → 0.8395 (4 + 4 Newton steps, 34 FGMRES in the last). Measured (Release,
  // 42048 cells): C_L 0.2494 (pressure 0.2407), max local Mach 1.24, shock Mach 1.24 at
  // y/b 0.80, 191 supersonic cells, drop 1.9e-7; Picard's part 6.8 s, Newton's 3.4 s, the case
  // 13 s. The published inviscid C_L is 0.27–0.32; this grid's C_L lies 8 % below its low end,
  // because c_r/8 loses lift: at M 0.5 on the same grid C_L is 0.1523 against the lattice's
  // 0.2013 (24.3 % low; the swept wing's first-order gap, [fplift]). That deficit taken out
  // (C_L / (C_L(0.5)/lattice(0.5))) gives 0.329, 3 % above the range's top (the isentropic
  // shock is too strong, shock_diagnostics.hpp: more lift than Euler's); at c_r/12 (below)
  // 0.2530 raw, 0.307 with its 17.6 % deficit taken out, inside. Asserted here: converged; C_L
  // between the range's low end less the measured deficit (0.27 × 0.757 = 0.204) and its top
  // 0.32 (the coarse grid only loses lift); the shock Mach in (1, 1.35).
  const auto r = onera_m6_newton(8, {0.5, 0.7, 0.76});
  REQUIRE(r.continuation.converged());
  wing_case c = onera_m6();
  const double retained = r.cl_start / lattice_lift(c, 0.5);
  WARN("c_r/8: C_L(M 0.5)/lattice " << retained << ", C_L(0.8395) with that deficit taken out " << r.cl / retained);
  CHECK(r.cl > 0.27 * retained);
  CHECK(r.cl < 0.32);
  CHECK(r.shock.shock_mach > 1.0);
  CHECK(r.shock.shock_mach < 1.35);
}

TEST_CASE("fplift: rectangular and swept wings on the finer grids", "[.slow][fplift_slow]") {
  wing_case c;
  const double reference = lattice_lift(c, c.mach);
  for (int n : {8, 12, 16}) {
    c.cells_per_chord = n;
    const auto r = solve_wing(c);
    WARN("rect c/" << n << ": C_L " << r.cl_circulation << " (pressure " << r.cl_pressure << "), gap "
                   << 1.0 - r.cl_circulation / reference << ", " << r.iterations << " Picard, " << r.unknowns << " cells");
    CHECK(r.converged);
  }
  wing_case s;
  s.tip = 0.5;
  s.semispan = 2.0;
  s.sweep = 30.0 * degree;
  const double swept_reference = lattice_lift(s, s.mach);
  for (int n : {8, 12}) {
    s.cells_per_chord = n;
    const auto r = solve_wing(s);
    WARN("swept c_r/" << n << ": C_L " << r.cl_circulation << " (pressure " << r.cl_pressure << "), gap "
                      << 1.0 - r.cl_circulation / swept_reference << ", " << r.iterations << " Picard");
    CHECK(r.converged);
  }
}

TEST_CASE("fpnewton: ONERA M6 at M 0.8395 on c_r/12, Newton from Picard's M 0.5", "[.slow][fpnewton_slow]") {
  // The grid trend of the case above, and Newton's reach: Picard only at M 0.5, then Newton
  // 0.5 → 0.56 → 0.64 → 0.72 → 0.80 → 0.8395 (3, 3, 4, 5, 6 steps). Measured (142548 cells): C_L
  // 0.2530 (pressure 0.2264; c_r/8: 0.2494), max local Mach 1.31, shock Mach 1.29, 638
  // supersonic cells; Picard 10 s, Newton 63 s, the case 73 s. The M 0.5 deficit (0.1659 against
  // the lattice's 0.2013, 17.6 %) taken out: 0.307. Asserted: converged, C_L with the deficit
  // taken out inside the published 0.27–0.32.
  const auto r = onera_m6_newton(12, {0.5});
  REQUIRE(r.continuation.converged());
  wing_case c = onera_m6();
  const double retained = r.cl_start / lattice_lift(c, 0.5);
  WARN("c_r/12: C_L(M 0.5)/lattice " << retained << ", C_L(0.8395) with that deficit taken out " << r.cl / retained);
  CHECK(r.cl / retained > 0.27);
  CHECK(r.cl / retained < 0.32);
}

TEST_CASE("fplift: a wake needs a half box with the sheet on a node plane, refused before any work",
          "[aero_full_potential][fplift]") {
  wing_case c;
  c.cells_per_chord = 4;
  const implicit_wing wing(planform(c));
  box_grid_settings g = half_box(c);
  g.lower.z() += 0.5 * g.spacing;  // z = 0 now half-way between two node planes
  const cut_cells off(box_grid(g), wing.body());
  field_solver_settings s;
  s.wake = wing.wake();
  CHECK_THROWS_AS(field_solver(off, s), storesep::invalid_input);
  CHECK_THROWS_WITH(field_solver(off, s), Catch::Contains("field_solver.wake.z"));
  wing_settings bad = planform(c);
  bad.section.thickness_ratio = 0.0;
  CHECK_THROWS_WITH(implicit_wing(bad), Catch::Contains("wing.section.thickness_ratio"));
  s.wake->stations[1].x_trailing = s.wake->stations[1].x_leading - 1.0;
  CHECK_THROWS_WITH(s.validate("field_solver"), Catch::Contains("field_solver.wake.stations[1].x_trailing"));
}

}  // namespace STORESEP_UNITY_ID
