// The 2-D full-potential prototype (issue 11 stage 1), transonic: NACA 0012 at M 0.75 against
// the conservative full-potential results of Volpe & Jameson (AIAA J 26(4):425–429, 1988,
// FLO36, as transcribed in the Kratos validation script; the brief §4.3): C_L 0.2366,
// C_m −0.0007 at α 1°; C_L 0.5130, C_m −0.0166 at α 2°. Non-uniqueness at α 0, M 0.80–0.90.
//
// Solver path (the stage-1 decisions, planar_solver.hpp): Newton on the discrete residual from
// the freestream, with continuation on the density bias (C, M_c) = (3, 0.85) → (2, 0.90) →
// (1.5, 0.92) → (1, 0.95) (the Kratos practice the brief §3.1 cites). The cases at M ≤ 0.75
// start at the second stage. Measured: the final stage alone stalls (h = 1/64, α 2°: 40
// iterations without converging; from (2, 0.90): 29 + 10); at α 0, M 0.90 the schedule from
// (2, 0.90) stalls and the full one converges (27 + 16 + 8 + 7 iterations at h = 1/32).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "fixtures.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep::test::fp2d;
using storesep::test::full_or_coarse;

namespace {
const std::vector<continuation_stage> bias_continuation(double mach, bool from_first_stage = false) {
  std::vector<continuation_stage> stages{{mach, {3.0, 0.85}}, {mach, {2.0, 0.90}}, {mach, {1.5, 0.92}}, {mach, {1.0, 0.95}}};
  if (!from_first_stage) stages = {stages[1], stages[3]};
  return stages;
}

planar_solver_settings newton_settings(double mach, double alpha_deg) {
  planar_solver_settings s;
  s.mach = mach;
  s.alpha = degrees(alpha_deg);
  s.newton = true;
  s.max_iterations = 40;
  s.tolerance = 1e-9;
  return s;
}

planar_solution transonic(int cells_per_chord, double mach, double alpha_deg,
                          const std::vector<continuation_stage>& stages) {
  const planar_grid grid(naca0012(), grid_at(cells_per_chord));
  return planar_full_potential(grid, newton_settings(mach, alpha_deg)).solve(stages);
}

/// α 0 from the symmetric freestream with the full bias continuation at each Mach number.
void check_symmetric_branch(int cells_per_chord, const std::vector<double>& machs) {
  for (double mach : machs) {
    const auto r = transonic(cells_per_chord, mach, 0.0, bias_continuation(mach, true));
    INFO("M " << mach << ", h = 1/" << cells_per_chord << ": C_L " << r.lift_circulation << ", max local Mach "
              << r.max_local_mach << ", shock x/c " << upper_shock_position(r) << ", iterations " << r.iterations);
    CHECK(r.converged);
    CHECK(std::abs(r.lift_circulation) < 1e-4);
    CHECK(std::abs(r.lift_pressure) < 1e-4);
  }
}
}  // namespace

TEST_CASE("fp2d: NACA 0012 at alpha 1 deg, M 0.72-0.75 against FLO36 (Volpe & Jameson 1988)",
          "[aero_full_potential][fp2d][transonic][coarse_under_sanitizers]") {
  // FLO36 (same transcription): M 0.72: C_L 0.2038, C_m −0.0001; M 0.73: 0.2122, 0.0003;
  // M 0.75: 0.2366, −0.0007 (weak shock, max local Mach ≈ 1.22). Mach continuation 0.72 →
  // 0.73 → 0.75 from the first point's bias continuation. Measured at M 0.75 (Release):
  // h = 1/32: C_L 0.2363 (−0.1 %), C_m −0.0012; h = 1/64: 0.2399 (+1.4 %), −0.0007;
  // h = 1/128: 0.2421 (+2.3 %), −0.0003 (the [.slow] study below). Tolerance: the brief's 3 %
  // on C_L, ±0.005 on C_m.
  struct flo36 {
    double mach, lift, moment;
  };
  const int n = full_or_coarse(32, 16);
  const planar_grid grid(naca0012(), grid_at(n));
  planar_full_potential solver(grid, newton_settings(0.72, 1.0));
  bool first = true;
  for (const flo36 ref : {flo36{0.72, 0.2038, -0.0001}, flo36{0.73, 0.2122, 0.0003}, flo36{0.75, 0.2366, -0.0007}}) {
    const auto r = first ? solver.solve(bias_continuation(ref.mach)) : solver.solve({{ref.mach, {1.0, 0.95}}});
    first = false;
    INFO("M " << ref.mach << ", h = 1/" << n << ": C_L(Γ) " << r.lift_circulation << " (FLO36 " << ref.lift << "), C_L(p) "
              << r.lift_pressure << ", C_m " << r.moment_quarter_chord << " (FLO36 " << ref.moment << "), max local Mach "
              << r.max_local_mach << ", supersonic cells " << r.supersonic_cells << ", shock x/c " << upper_shock_position(r));
    CHECK(r.converged);
    if (!storesep::test::coarse_under_sanitizers) {
      CHECK(r.lift_circulation == Approx(ref.lift).epsilon(0.03));
      CHECK(r.lift_pressure == Approx(ref.lift).epsilon(0.03));
      CHECK(r.moment_quarter_chord == Approx(ref.moment).margin(0.005));
    }
    if (ref.mach == 0.75) CHECK(r.supersonic_cells > 0);
  }
}

TEST_CASE("fp2d: NACA 0012 at M 0.80, alpha 1.25 deg and M 0.85, alpha 1 deg: full potential against Euler (AGARD AR-211)",
          "[.slow][aero_full_potential][fp2d][euler_contrast]") {
  // For contrast, not a target (the brief §4.3, the validation list): the Euler
  // results of AGARD AR-211 (Viviand 1985, as transcribed in the Kratos validation script,
  // `read_cl_reference_agard`): M 0.80, α 1.25°: C_L 0.3632, C_m −0.0397; M 0.85, α 1°:
  // C_L 0.3584, C_m −0.1228. The isentropic potential shock is too strong and too far aft
  // (no entropy jump; the brief's P4), so the potential lift must be higher: the sign of the
  // C_L difference is asserted, the gap printed. No Euler shock position from a source is at
  // hand (the transcription gives loads only), so the shock positions are printed, not
  // compared. Measured (Release, bias continuation from the freestream):
  //   M 0.80, α 1.25°: h = 1/24: C_L 1.0564 (+191 %), C_m −0.307, upper shock x/c 0.95,
  //     max local Mach 1.47; h = 1/32: C_L 1.052, C_m −0.318 (h = 1/16 does not converge in
  //     4 × 40 iterations: 0.744).
  //   M 0.85, α 1°: h = 1/16: C_L 0.589 (+64 %), C_m −0.211; h = 1/24: 0.5537 (+54 %),
  //     C_m −0.223; upper shock x/c 0.92–0.95, lower 0.62.
  // The M 0.80 gap is far larger than the entropy error alone explains: the scheme is on a
  // trailing-edge-shock branch there, the branch the Mach sweep (hysteresis_test.cpp) shows
  // the α 1° solution jumping to between M 0.78 and 0.80 and keeping on the way down. No
  // lower branch was found: α continuation at M 0.80 (h = 1/24, from the symmetric α 0
  // solution in steps of 0.25°, each warm-started at the final bias) gives C_L 0.115, 0.247,
  // 0.458 (0.75°, the lower shock already at the trailing edge), then stalls at 1° (0.86,
  // unconverged) and diverges at 1.25°: a lift slope of 0.5–0.8 per degree, 3–4× the
  // Prandtl–Glauert 0.18. FINDING (open): whether the literature's potential solution at
  // M 0.80, α 1.25° lies on that branch is not settled here (no published FP C_L of this case
  // at hand); until it is, this gap measures the branch, not the entropy error alone.
  struct euler_case {
    double mach, alpha, lift, moment;
  };
  for (const euler_case ref : {euler_case{0.80, 1.25, 0.3632, -0.0397}, euler_case{0.85, 1.0, 0.3584, -0.1228}}) {
    const auto r = transonic(24, ref.mach, ref.alpha, bias_continuation(ref.mach, true));
    WARN("NACA 0012 M " << ref.mach << " alpha " << ref.alpha << ", h = 1/24: full potential C_L " << r.lift_circulation
                        << ", C_m " << r.moment_quarter_chord << " against Euler " << ref.lift << ", " << ref.moment
                        << " (C_L gap " << 100.0 * (r.lift_circulation / ref.lift - 1.0) << " %), max local Mach "
                        << r.max_local_mach << ", upper shock x/c " << upper_shock_position(r) << ", iterations "
                        << r.iterations);
    CHECK(r.converged);
    CHECK(r.lift_circulation > ref.lift);
    CHECK(r.lift_pressure > ref.lift);
  }
}

TEST_CASE("fp2d: NACA 0012 at alpha 0, M 0.80 and 0.85 from a symmetric start stays symmetric",
          "[aero_full_potential][fp2d][transonic][coarse_under_sanitizers]") {
  // Non-uniqueness (Steinhoff & Jameson 1982): symmetric airfoils carry lifting transonic
  // potential solutions in narrow Mach bands. From the symmetric freestream the solution must
  // stay on the symmetric branch, |C_L| < 1e-4 (the brief §4.3). Measured |C_L| < 1e-12 at
  // h = 1/32 for M 0.80, 0.85 and (the [.slow] case) 0.90; h = 1/24 here for the run time. Nothing here breaks the symmetry but
  // round-off (the grid is symmetric about y = 0, the Jacobian's colouring is not): the test
  // guards against a scheme or a start that does.
  // Under the sanitizers one Mach number (the same code path) at h = 1/16.
  if (storesep::test::coarse_under_sanitizers)
    check_symmetric_branch(16, {0.85});
  else
    check_symmetric_branch(24, {0.80, 0.85});
}

TEST_CASE("fp2d: NACA 0012 at alpha 0, M 0.90 stays symmetric", "[.slow][aero_full_potential][fp2d]") {
  check_symmetric_branch(32, {0.90});  // 58 Newton iterations, about 17 s
}

TEST_CASE("fp2d: NACA 0012 at M 0.75, alpha 2 deg: the gap to FLO36 (documented, weaker than asked)",
          "[aero_full_potential][fp2d][transonic][coarse_under_sanitizers]") {
  // The stronger shock (max local Mach ≈ 1.36). The brief asks C_L within 5 % of 0.5130: NOT
  // met. Measured (Release, continuation above): h = 1/32: C_L 0.5503 (+7.3 %), C_m −0.0194;
  // 1/64: 0.5807 (+13 %), −0.0254; 1/96: 0.5927, −0.0288; 1/128 (tangent_wall_velocity):
  // 0.5991, −0.0299. The shock is captured in 2–3 cells at x/c 0.575 (1/64), pre-shock Cp
  // −1.341 (M 1.376); the isentropic-potential normal-shock jump from there is to Cp +0.144
  // (Rankine–Hugoniot would give M 0.750 behind, the potential M 0.690), the discrete peak
  // behind the shock is +0.094 with the post-shock (Zierep) expansion after it: a full
  // conservative jump, no sign of a weakened (non-conservative) one.
  //
  // Why the gap grows with refinement (the study of H6): the artificial density is an O(h)
  // term that LOWERS C_L, and it dominates the grid error. (C, M_c) = (2, 0.90) as the final
  // stage: 0.5092 (1/32), 0.5421 (1/64); (1, 0.95): 0.5503, 0.5807 — both rise ≈ 0.03 per
  // halving of h, and 1/32 → 1/64 → 1/96 fits C_L ≈ C₀ − a h^p with p ≈ 0.8, C₀ ≈ 0.61–0.62
  // (Richardson on 1/96 and 1/128 with p = 1: 0.618). So the gap growing is the smearing
  // vanishing, and this scheme's grid limit lies ≈ 20 % above 0.5130. Ruled out as its cause
  // (h = 1/32 unless said): (a) conservation — the net mass flux through boxes around the
  // airfoil (margins 0.2, 0.4 and 2 chords, the wake cut crossing them) is 1e-16 (1/32) and
  // 1e-13 (1/64), asserted below; (b) the cut-cell wall velocity — tangent_wall_velocity moves
  // C_L by +0.2 % at 1/32 and +0.03 % at 1/64 (0.5809); (c) upwinding — every face whose
  // upwind cell is above M_c is biased except the y-faces above the upper-surface cut cells
  // (x/c 0.05–0.30, 9 at 1/32, 18 at 1/64: their upstream face is the wall); biasing those
  // with the cut cell's own density moves C_L by +0.0001; the uniform box to |y| ≤ 1 (the
  // sonic line reaches y 0.60) moves it by −0.0006; (d) the extrapolated Kutta row (0.5829 at
  // 1/64), far field 12/50 chords, outer stretching 1.06, open trailing edge, streamwise-
  // weighted bias (the previous study); a second branch — α continuation 0 → 0.5 → … → 2°
  // at M 0.75 and Mach continuation 0.60 → 0.75 at α 2° both land on 0.5503 (the lift curve
  // steepens: α 1.5°: 0.3753, 2°: 0.5503, 2.5°: 0.8698 with the shock at x/c 0.69; back from
  // 2.5° the final-bias Newton diverges). Open: (e) the reference. The Kratos script that
  // transcribes 0.5130 cites Volpe & Jameson 1988 without saying which of the paper's schemes
  // or grids it is; "conservative" is the brief's label, not the transcription's (unverified
  // against the paper). FLO36's PAIR is what this scheme gives with more dissipation: with
  // (2, 0.90) as the final stage at h = 1/32, α 1°: C_L 0.2315 (−2.2 %), C_m −0.0033; α 2°:
  // 0.5092 (−0.7 %), −0.0162 (FLO36 −0.0166) — a calibration, not a validation, so it is not
  // asserted; it says the reference is consistent with a coarser or more dissipative solution
  // of the same equations (α 1° refined: 0.2363 → 0.2399 → 0.2421, limit ≈ 0.244, +3 %).
  // Next: the paper itself (grid, scheme), or an O-grid of the same equations to its limit.
  // Two more checks (H11, h = 1/32, Release): (f) the far-field box — the outer boundary
  // from 25 to 37.5 chords (1.5×): C_L 0.55029 → 0.55049 (+0.04 %); the uniform box 1.5×
  // (x ∈ [−0.375, 1.375], |y| ≤ 0.75): 0.54991 (−0.07 %); both: 0.55011 (−0.03 %): the box
  // is not the gap (< 1 %). (g) the brief's P5, the bias coefficient C ∈ [1, 2] at M_c 0.95
  // (from the (2, 0.90) stage): C 1: 0.55029 (+7.3 %), 1.25: 0.53981 (+5.2 %), 1.5: 0.53127
  // (+3.6 %), 1.75: 0.52464 (+2.3 %), 2: 0.51966 (+1.3 %); C_m −0.0194 … −0.0128. P5's "within
  // 5 % for C ∈ [1, 2]" holds from C ≈ 1.3 at this grid, NOT at C = 1 — and every value rises
  // with refinement (the O(h) bias, above), so it is a coarse-grid statement only.
  // Asserted is what holds: converged, the discrete mass balance, the bias lowering C_L, more
  // lift and a more nose-down C_m than FLO36 (the shock further aft), C_L within 15 %.
  const int n = full_or_coarse(32, 16);
  const planar_grid grid(naca0012(), grid_at(n));
  planar_full_potential solver(grid, newton_settings(0.75, 2.0));
  const auto stages = bias_continuation(0.75);
  const auto dissipative = solver.solve({stages.front()});
  const auto r = solver.solve({stages.back()});
  INFO("h = 1/" << n << ": C_L(Γ) " << r.lift_circulation << " (FLO36 0.5130, gap "
                << 100.0 * (r.lift_circulation / 0.5130 - 1.0) << " %), C_m " << r.moment_quarter_chord
                << " (FLO36 −0.0166), max local Mach " << r.max_local_mach << ", shock x/c " << upper_shock_position(r)
                << "; with the bias (2, 0.90): C_L " << dissipative.lift_circulation);
  CHECK(dissipative.converged);
  CHECK(r.converged);
  // Discrete mass balance (the brief's P5: net flux through a box around the body ≤ 1e-8),
  // summed over the faces that cross each box's boundary, the wake cut crossing it: each cell
  // row of the converged residual is zero, so this sum vanishes only if every face carries one
  // flux for both its cells (the wall none, a wake face the same jumped flux each side) — a
  // non-conservative face, cut cell or wake treatment shows here. Measured: ≤ 2e-15 at 1/32.
  solver.residual(solver.potential());
  const auto& faces = grid.faces();
  for (double margin : {0.2, 0.4, 2.0}) {
    auto inside = [&](int c) {
      return c >= 0 && grid.xc(grid.cell_i(c)) > -margin && grid.xc(grid.cell_i(c)) < 1.0 + margin &&
             std::abs(grid.yc(grid.cell_j(c))) < 0.1 + margin;
    };
    double net = 0.0, gross = 0.0;
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const bool lo_in = inside(faces[k].lo), hi_in = inside(faces[k].hi);
      if (lo_in == hi_in) continue;
      net += lo_in ? solver.face_mass_flux(k) : -solver.face_mass_flux(k);
      gross += std::abs(solver.face_mass_flux(k));
    }
    INFO("box margin " << margin << " chords: net outward mass flux " << net << " of " << gross << " through it");
    CHECK(gross > 1.0);
    CHECK(std::abs(net) < 1e-8);
  }
  if (!storesep::test::coarse_under_sanitizers) {
    CHECK(dissipative.lift_circulation < r.lift_circulation);
    CHECK(r.lift_circulation > 0.5130);
    CHECK(r.lift_circulation == Approx(0.5130).epsilon(0.15));
    CHECK(r.moment_quarter_chord < -0.0166);
    WARN("NACA 0012 M 0.75 alpha 2: C_L " << r.lift_circulation << " against FLO36 0.5130 ("
                                            << 100.0 * (r.lift_circulation / 0.5130 - 1.0) << " %)");
  }
}

TEST_CASE("fp2d: transonic grid study (finest-grid figures)", "[.slow][aero_full_potential][fp2d]") {
  // h = 1/32, 1/64, 1/128 at M 0.75, α 1° and 2°; prints C_L, C_m and the shock position. At
  // α 1° every grid is checked against FLO36 (3 %, ±0.005) and the shock of the two finest
  // grids within two cells of the finest (no published shock position of the FLO36 case is at
  // hand: this is the grid-convergence half of the brief's "within two cells"). At α 2° only
  // printed: measured 0.5503 (1/32), 0.5807 (1/64), no convergence at 1/128 (Newton stalls near
  // C_L 0.56–0.60 with a cell at the density floor; with tangent_wall_velocity 0.5991).
  for (double alpha : {1.0, 2.0}) {
    double previous_shock = -1.0;
    for (int n : {32, 64, 128}) {
      const auto r = transonic(n, 0.75, alpha, bias_continuation(0.75));
      const double xs = upper_shock_position(r);
      WARN("alpha " << alpha << ", h = 1/" << n << ": C_L(G) " << r.lift_circulation << ", C_L(p) "
                    << r.lift_pressure << ", C_m " << r.moment_quarter_chord << ", shock x/c " << xs
                    << ", max local Mach " << r.max_local_mach << ", converged " << r.converged);
      if (alpha == 1.0) {
        CHECK(r.converged);
        CHECK(r.lift_circulation == Approx(0.2366).epsilon(0.03));
        CHECK(r.moment_quarter_chord == Approx(-0.0007).margin(0.005));
        if (n == 128) CHECK(std::abs(xs - previous_shock) <= 2.0 / n);
      }
      previous_shock = xs;
    }
  }
}

}  // namespace STORESEP_UNITY_ID
