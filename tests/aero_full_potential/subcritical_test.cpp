// The 2-D full-potential prototype (issue 11 stage 1), subcritical compressible: NACA 0012 at
// M∞ 0.3–0.6 against the Prandtl–Glauert and Kármán–Tsien scalings of the same grid's
// incompressible solution, and at M 0.63, α 2° against Lock's full-potential lift (the brief
// §4.2).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "fixtures.hpp"
#include "support/coarse_settings.hpp"

namespace STORESEP_UNITY_ID {

using namespace storesep::test::fp2d;
using storesep::test::full_or_coarse;

TEST_CASE("fp2d: NACA 0012 subcritical lift lies between the Prandtl-Glauert and Karman-Tsien scalings",
          "[aero_full_potential][fp2d][coarse_under_sanitizers]") {
  // PG (linear theory) scales C_L by 1/β and misses the nonlinear thickness–lift interaction,
  // which raises the lift of a 12 % section: the full potential must lie above it. Kármán–Tsien
  // applied to the incompressible surface Cp of the same grid (Cp = Cp₀/(β + M²Cp₀/(2(1+β))),
  // integrated with the same wall vectors) is the tangent-gas approximation, known to over-
  // correct slightly: the full potential must lie at or below it, and within 2 %. Measured at
  // h = 1/32 (ratio C_L(M)/C_L(0) from the circulation): M 0.3: 1.0549 (PG 1.0483, KT 1.0624);
  // 0.5: 1.1865 (1.1547, 1.2063); 0.6: 1.3228 (1.2500, 1.3433); the same to 3 digits at 1/64.
  const planar_grid grid(naca0012(), grid_at(32));
  planar_solver_settings s;
  s.alpha = degrees(2.0);
  const auto incompressible = planar_full_potential(grid, s).solve();
  // Under the sanitizers M 0.6 alone (the same code path, the same grid and checks).
  const std::vector<double> machs = full_or_coarse(std::vector<double>{0.3, 0.5, 0.6}, std::vector<double>{0.6});
  for (double mach : machs) {
    s.mach = mach;
    s.relaxation = 1.3;  // over-relaxed Picard: 17 iterations at M 0.6 instead of 28
    s.tolerance = 1e-8;
    const auto r = planar_full_potential(grid, s).solve();
    const double beta = std::sqrt(1.0 - mach * mach);
    double fx = 0.0, fy = 0.0;
    for (const auto* side : {&incompressible.upper, &incompressible.lower})
      for (const auto& p : *side) {
        const double cp = p.cp / (beta + mach * mach / (1.0 + beta) * p.cp / 2.0);
        fx += cp * p.wx;
        fy += cp * p.wy;
      }
    const double kt = (fy * std::cos(s.alpha) - fx * std::sin(s.alpha)) / incompressible.lift_pressure;
    const double ratio = r.lift_circulation / incompressible.lift_circulation;
    INFO("M " << mach << ": C_L " << r.lift_circulation << ", ratio " << ratio << ", PG " << 1.0 / beta << ", KT " << kt);
    CHECK(r.converged);
    CHECK(r.supersonic_cells == 0);
    CHECK(ratio > 1.0 / beta);
    CHECK(ratio <= kt);
    CHECK(ratio > 0.98 * kt);
  }
}

TEST_CASE("fp2d: NACA 0012 at M 0.63, alpha 2 deg against Lock's full-potential C_L 0.335",
          "[aero_full_potential][fp2d][coarse_under_sanitizers]") {
  // Lock, AGARD R-575 (1970), as transcribed in the Kratos validation script (the brief §4.2):
  // C_L = 0.335, ±2 %. Measured: 0.33261 (h = 1/32), 0.33341 (1/64), i.e. −0.7 %, −0.5 %.
  // The pressure lift is first order at the wall (incompressible_test.cpp): within 3 %.
  const planar_grid grid(naca0012(), grid_at(full_or_coarse(64, 32)));
  planar_solver_settings s;
  s.mach = 0.63;
  s.alpha = degrees(2.0);
  s.relaxation = 1.3;
  s.tolerance = 1e-8;
  const auto r = planar_full_potential(grid, s).solve();
  INFO("C_L(Γ) " << r.lift_circulation << ", C_L(p) " << r.lift_pressure << ", C_m " << r.moment_quarter_chord
                 << ", max local Mach " << r.max_local_mach);
  CHECK(r.converged);
  CHECK(r.lift_circulation == Approx(0.335).epsilon(0.02));
  CHECK(r.lift_pressure == Approx(0.335).epsilon(0.03));
  CHECK(r.max_local_mach < 1.05);  // at most a sonic touch at the suction peak
}

}  // namespace STORESEP_UNITY_ID
