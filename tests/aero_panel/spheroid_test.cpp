// Prolate spheroids a/b = 4 and 10 in axial and cross flow against the exact potential flow
// (Lamb, Hydrodynamics §373): with e = √(1 − b²/a²),
//   α₀ = 2(1 − e²)/e³ (½ ln((1 + e)/(1 − e)) − e),  β₀ = 1/e² − (1 − e²)/(2e³) ln((1 + e)/(1 − e)),
// the surface speed is at most 2/(2 − α₀) U (axial) and 2/(2 − β₀) U (cross flow), and at incidence
// α the body carries the Munk moment M = (k₂ − k₁) ρ Vol U² sin α cos α with k₁ = α₀/(2 − α₀),
// k₂ = β₀/(2 − β₀) and no normal force (Munk 1924). The exact check of the store pitching moment
// that slender-body theory approximates (design brief §4.1).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "solver_meshes.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::test::full_or_coarse;

namespace {
struct lamb_coefficients {
  double alpha0, beta0;
};
lamb_coefficients lamb(double a, double b) {
  const double e = std::sqrt(1.0 - b * b / (a * a)), L = std::log((1.0 + e) / (1.0 - e));
  return {2.0 * (1.0 - e * e) / (e * e * e) * (0.5 * L - e), 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e * e * e) * L};
}
}  // namespace

TEST_CASE("Lamb's coefficients give the brief's Munk factors k2 - k1 (0.778203 at a/b 4, 0.939529 at 10)",
          "[panel][solver]") {
  for (auto [ratio, k21] : {std::pair{4.0, 0.778203}, std::pair{10.0, 0.939529}}) {
    const lamb_coefficients c = lamb(ratio, 1.0);
    CHECK(c.beta0 / (2.0 - c.beta0) - c.alpha0 / (2.0 - c.alpha0) == Approx(k21).margin(1e-6));
  }
}

TEST_CASE("Prolate spheroids a/b 4 and 10: maximum surface speed in axial and cross flow, Munk moment, no normal force (Lamb §373, Munk)",
          "[panel][solver][coarse_under_sanitizers]") {
  // Tolerances (brief §4.1): q_max ±0.3 % axial, ±0.5 % cross flow, Munk moment ±1 %, |C_N| ≤ 1e-3
  // (on q Vol^(2/3)). Measured at these panelings: axial −0.03 % / −0.02 %, cross flow +0.19 % /
  // −0.09 %, moment −0.10 % / +0.13 % (a/b 4, 10). Cosine-in-θ stations cluster the panels at the
  // poles, where the curvature is largest; the nose ring takes the least-squares gradient.
  struct spheroid_case {
    double ratio;
    int axial, circumferential;
  };
  const double b = 0.25, U = 100.0, rho = 1.225, alpha = 8.0 * std::numbers::pi / 180.0;
  for (const spheroid_case& c : {spheroid_case{4.0, full_or_coarse(40, 16), full_or_coarse(32, 12)},
                                spheroid_case{10.0, full_or_coarse(60, 24), full_or_coarse(24, 12)}}) {
    const double a = c.ratio * b;
    const surface_mesh m = test::solver_meshes::spheroid(a, b, c.axial, c.circumferential);
    const panel_method pm(m, 0.0);
    const lamb_coefficients k = lamb(a, b);
    onset_flow axial, cross, inclined;
    axial.freestream_A = {-U, 0.0, 0.0};
    cross.freestream_A = {0.0, 0.0, -U};
    inclined.freestream_A = -U * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
    const double q_axial = pm.solve(axial).surface_velocity.colwise().norm().maxCoeff() / U;
    const double q_cross = pm.solve(cross).surface_velocity.colwise().norm().maxCoeff() / U;
    const panel_solution s = pm.solve(inclined);
    const double q = 0.5 * rho * U * U, volume = 4.0 / 3.0 * std::numbers::pi * a * b * b;
    const pressure_loads L = integrate_pressure(m, s.pressure_coefficient, q, Eigen::Vector3d::Zero(), false);
    const double k21 = k.beta0 / (2.0 - k.beta0) - k.alpha0 / (2.0 - k.alpha0);
    // Munk: the moment turns the nose away from the flow (nose up at α > 0: +M_y in A axes, z down)
    const double munk = k21 * rho * volume * U * U * std::sin(alpha) * std::cos(alpha);
    const double axial_error = q_axial * (2.0 - k.alpha0) / 2.0 - 1.0;
    const double cross_error = q_cross * (2.0 - k.beta0) / 2.0 - 1.0;
    const double moment_error = L.moment_A.y() / munk - 1.0;
    const double normal_force = L.force_A.norm() / (q * std::pow(volume, 2.0 / 3.0));
    WARN("spheroid a/b " << c.ratio << ", " << m.panel_count() << " panels: q_max axial " << q_axial << " (exact "
                         << 2.0 / (2.0 - k.alpha0) << ", " << 100 * axial_error << " %), cross " << q_cross << " (exact "
                         << 2.0 / (2.0 - k.beta0) << ", " << 100 * cross_error << " %), Munk moment " << L.moment_A.y()
                         << " N m (exact " << munk << ", " << 100 * moment_error << " %), |F|/(q Vol^2/3) "
                         << normal_force);
    const double widen = test::coarse_under_sanitizers ? 10.0 : 1.0;
    CHECK(std::abs(axial_error) <= 3e-3 * widen);
    CHECK(std::abs(cross_error) <= 5e-3 * widen);
    CHECK(std::abs(moment_error) <= 1e-2 * widen);
    CHECK(normal_force <= 1e-3);
    CHECK(std::abs(L.moment_A.x()) + std::abs(L.moment_A.z()) <= 1e-9 * std::abs(munk));
  }
}

}  // namespace STORESEP_UNITY_ID
