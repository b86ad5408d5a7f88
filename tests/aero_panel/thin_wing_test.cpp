// Wings by the Morino panel method against the library's vortex lattice on the same planform
// (aero/aircraft/aircraft_flowfield.hpp; tests/aero_aircraft/vortex_lattice_test.cpp checks the
// lattice against Kinner, Helmbold/DATCOM and the elliptic wing): a thin doublet sheet, and
// thick NACA 00xx wings as t/c → 0 (0.12, 0.06, 0.03), rectangular, tapered and swept; the span
// load's shape; zero lift of a symmetric wing at α = 0; the optional pressure-Kutta iteration.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "solver_meshes.hpp"
#include "storesep/aero/aircraft/aircraft_flowfield.hpp"
#include "storesep/aero/panel/panel_method.hpp"
#include "storesep/aero/panel/pressure_loads.hpp"
#include "storesep/core/units.hpp"
#include "support/coarse_settings.hpp"

// Every test file is one namespace (tests/CMakeLists.txt: unity builds).
namespace STORESEP_UNITY_ID {

using namespace storesep;
using namespace storesep::aero::panel;
using storesep::test::full_or_coarse;

namespace {
struct planform {
  const char* name;
  double root, tip, semispan, sweep;
  double area() const { return (root + tip) * semispan; }
};
const planform planforms[] = {
    {"rectangular AR 6", 1.0, 1.0, 3.0, 0.0},
    {"tapered 0.5, AR 6", 1.0, 0.5, 2.25, 0.0},
    {"swept 30 deg LE, taper 0.5, AR 5", 1.0, 0.5, 1.875, 30.0 * units::degree},
};

onset_flow at_incidence(double V, double alpha) {
  onset_flow on;
  on.freestream_A = -V * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));  // aircraft_axes.hpp
  return on;
}

double lift_coefficient(const panel_method& pm, double alpha, double area, panel_solution* keep = nullptr) {
  const double V = 50.0, q = 0.5 * 1.225 * V * V;
  const panel_solution s = pm.solve(at_incidence(V, alpha));
  const pressure_loads L = integrate_pressure(pm.mesh(), s.pressure_coefficient, q, Eigen::Vector3d::Zero(), false);
  if (keep) *keep = s;
  return L.force_A.dot(Eigen::Vector3d(std::sin(alpha), 0.0, -std::cos(alpha))) / (q * area);
}

/// dC_L/dα by central differences over ±0.5° (linear theory: the O(δ²) error is ~1e-5).
double panel_lift_slope(const panel_method& pm, double area) {
  const double d = 0.5 * units::degree;
  return (lift_coefficient(pm, d, area) - lift_coefficient(pm, -d, area)) / (2.0 * d);
}

aero::aircraft::aircraft_model lattice(const planform& p, double mach, int chordwise = 8, int spanwise = 24) {
  geometry::lifting_surface w = geometry::lifting_surface::trapezoidal_wing(
      "wing", Eigen::Vector3d::Zero(), p.root, p.tip, p.semispan, p.sweep, 0.0, geometry::airfoil_section::flat_plate(), true);
  w.chordwise_panels = chordwise;
  w.spanwise_panels = spanwise;
  aero::aircraft::aircraft_configuration c;
  c.surfaces.push_back(w);
  return aero::aircraft::aircraft_model(c, mach);
}

double lattice_lift_slope(const aero::aircraft::aircraft_model& m) {
  const double d = 0.5 * units::degree;
  return (m.flowfield(100.0, d).lift_coefficient() - m.flowfield(100.0, -d).lift_coefficient()) / (2.0 * d);
}
}  // namespace

TEST_CASE("A thin doublet-sheet wing has the vortex lattice's lift slope and span load (rectangular, tapered, swept)",
          "[panel][solver][thin_wing][coarse_under_sanitizers]") {
  // A constant-doublet sheet with flow tangency at the centroids is a vortex-ring lattice whose
  // rings lie on the panel edges; its Kutta–Joukowski edge loads equal the lattice's. Measured
  // within 1.0 % of the 8 × 24 lattice at 8 × 12 (per half) sheet panels. The lattice's own
  // discretisation error (8 × 24 against 16 × 48) is printed; it is about 1 %. Tolerance 2 %.
  const int chordwise = full_or_coarse(8, 4), spanwise = full_or_coarse(12, 6);
  for (const planform& p : planforms) {
    const panel_method pm(test::solver_meshes::wing(p.root, p.tip, p.semispan, p.sweep, 0.0, chordwise, spanwise), 0.0);
    const double panel = panel_lift_slope(pm, p.area());
    const auto vlm_model = lattice(p, 0.0);
    const double vlm = lattice_lift_slope(vlm_model);
    const double vlm_fine = lattice_lift_slope(lattice(p, 0.0, full_or_coarse(16, 8), full_or_coarse(48, 24)));
    WARN(p.name << ": C_La sheet " << panel << ", lattice " << vlm << " (16 x 48: " << vlm_fine << ", its own change "
                << 100 * (vlm / vlm_fine - 1) << " %), sheet - lattice " << 100 * (panel / vlm - 1) << " %");
    CHECK(panel == Approx(vlm).epsilon(test::coarse_under_sanitizers ? 0.05 : 0.02));
    // symmetric wing at α = 0: no lift to round-off
    CHECK(std::abs(lift_coefficient(pm, 0.0, p.area())) <= 1e-12);
    // span load shape: Γ(η) over its span average (trapezoids in η, Γ → 0 at the tip) for the
    // sheet's strips (Γ = μ_w) and the lattice's columns, compared inboard of η = 0.85 (the
    // tip's Γ ∝ √(1 − η) is resolved differently by the two cosine spacings): within 3 %
    const double alpha = 2.0 * units::degree;
    panel_solution s;
    lift_coefficient(pm, alpha, p.area(), &s);
    const auto& mesh = pm.mesh();
    std::vector<std::pair<double, double>> sheet, vlm_load;  // (η, Γ), starboard
    for (std::size_t k = 0; k < mesh.components[0].trailing_edge.size(); ++k) {
      const auto& te = mesh.components[0].trailing_edge[k];
      const double eta = 0.5 * (mesh.vertices[static_cast<std::size_t>(te.vertex_a)].y() +
                                mesh.vertices[static_cast<std::size_t>(te.vertex_b)].y()) / p.semispan;
      if (eta > 0.0) sheet.emplace_back(eta, s.wake_doublet[static_cast<Eigen::Index>(k)]);
    }
    for (const auto& st : vlm_model.flowfield(50.0, alpha).span_loading(0)) vlm_load.emplace_back(st.eta, st.circulation);
    auto normalised = [](std::vector<std::pair<double, double>> g) {
      std::sort(g.begin(), g.end());
      double integral = g.front().first * g.front().second + 0.5 * (1.0 - g.back().first) * g.back().second;
      for (std::size_t k = 1; k < g.size(); ++k) integral += 0.5 * (g[k].first - g[k - 1].first) * (g[k].second + g[k - 1].second);
      for (auto& e : g) e.second /= integral;
      return g;
    };
    sheet = normalised(sheet);
    vlm_load = normalised(vlm_load);
    for (const auto& [eta, gamma] : sheet) {
      if (eta > 0.85) continue;
      std::size_t j = 1;
      while (j + 1 < vlm_load.size() && vlm_load[j].first < eta) ++j;
      const double t = std::clamp((eta - vlm_load[j - 1].first) / (vlm_load[j].first - vlm_load[j - 1].first), 0.0, 1.0);
      const double reference = (1 - t) * vlm_load[j - 1].second + t * vlm_load[j].second;
      INFO(p.name << ", eta " << eta << ": Gamma/mean sheet " << gamma << ", lattice " << reference);
      CHECK(gamma == Approx(reference).epsilon(test::coarse_under_sanitizers ? 0.08 : 0.03));
    }
  }
}

TEST_CASE("Thick wings tend to the vortex lattice's lift slope as t/c -> 0 (0.12, 0.06, 0.03)",
          "[panel][solver][thin_wing][coarse_under_sanitizers]") {
  // NACA 00xx with a closed trailing edge, 12 cosine panels per side, 10 per half span; Morino
  // Kutta. Thickness raises the lift slope (2-D potential flow: about 2π(1 + 0.77 t/c)), so C_Lα
  // is extrapolated linearly from t/c 0.06 and 0.03 to 0 and compared with the 8 × 24 lattice
  // (whose own discretisation error is 0.6 %, see the thin-sheet test), two ways:
  //  - the wake's circulation (Trefftz plane, C_L = 2 ∫Γ dy/(V S)): within 3 % (brief §4.1);
  //    measured 1 to 1.6 % above the lattice;
  //  - the integrated surface pressure: within 4 %, measured 2.3 to 3.3 % above. Flat panels
  //    with a Green–Gauss gradient integrate the leading-edge suction peak with a first-order
  //    error (1.9 % over the wake's lift at 10 panels per side, 1.3 % at 16; scripts in the
  //    solver's report): the pressure lift is the weaker of the two figures.
  const int chordwise = full_or_coarse(12, 5), spanwise = full_or_coarse(10, 5);
  for (const planform& p : planforms) {
    std::vector<double> pressure, trefftz;
    for (double tc : {0.12, 0.06, 0.03}) {
      const panel_method pm(test::solver_meshes::wing(p.root, p.tip, p.semispan, p.sweep, tc, chordwise, spanwise), 0.0);
      pressure.push_back(panel_lift_slope(pm, p.area()));
      const double d = 0.5 * units::degree, V = 50.0;
      auto wake_lift = [&](double alpha) {
        const panel_solution s = pm.solve(at_incidence(V, alpha));
        double gamma_dy = 0.0;
        const auto& mesh = pm.mesh();
        for (std::size_t k = 0; k < mesh.components[0].trailing_edge.size(); ++k) {
          const auto& te = mesh.components[0].trailing_edge[k];
          gamma_dy += s.wake_doublet[static_cast<Eigen::Index>(k)] *
                      (mesh.vertices[static_cast<std::size_t>(te.vertex_a)] - mesh.vertices[static_cast<std::size_t>(te.vertex_b)]).y();
        }
        return 2.0 * gamma_dy / (V * p.area());
      };
      trefftz.push_back((wake_lift(d) - wake_lift(-d)) / (2.0 * d));
      CHECK(std::abs(lift_coefficient(pm, 0.0, p.area())) <= 1e-10);  // symmetric section at α = 0
    }
    const double pressure_limit = 2.0 * pressure[2] - pressure[1], trefftz_limit = 2.0 * trefftz[2] - trefftz[1];
    const double vlm = lattice_lift_slope(lattice(p, 0.0));
    WARN(p.name << ": C_La (pressure) at t/c 0.12 / 0.06 / 0.03 = " << pressure[0] << " / " << pressure[1] << " / "
                << pressure[2] << ", to t/c 0: " << pressure_limit << " (" << 100 * (pressure_limit / vlm - 1)
                << " % from the lattice " << vlm << "); wake circulation: " << trefftz[0] << " / " << trefftz[1] << " / "
                << trefftz[2] << ", to t/c 0: " << trefftz_limit << " (" << 100 * (trefftz_limit / vlm - 1) << " %)");
    const double widen = test::coarse_under_sanitizers ? 2.0 : 1.0;
    CHECK(trefftz_limit == Approx(vlm).epsilon(0.03 * widen));
    CHECK(pressure_limit == Approx(vlm).epsilon(0.04 * widen));
    CHECK(pressure[0] >= pressure[2]);  // thicker lifts more
  }
}

TEST_CASE("The pressure-Kutta iteration closes the trailing-edge pressure jump and changes C_L by under 2 %",
          "[panel][solver][thin_wing]") {
  // Design brief P1: Morino's linear Kutta condition leaves a ΔCp at a thick trailing edge; the
  // Newton iteration on the wake doublets drives it to round-off; subcritically C_L moves < 2 %.
  // (t/c 0.06 with 12 panels per side: measured 0.5 % to 1.3 % at 8 to 16 panels; at t/c 0.12 the
  // closed trailing edge's wedge moves C_L by 4 to 6 %, beyond P1's bound: the solver's report.)
  const planform& p = planforms[2];
  const surface_mesh m = test::solver_meshes::wing(p.root, p.tip, p.semispan, p.sweep, 0.06, 12, 6);
  panel_method_options pk;
  pk.pressure_kutta = true;
  const panel_method morino(m, 0.0), pressure(m, 0.0, pk);
  const double alpha = 4.0 * units::degree;
  panel_solution sm, sp;
  const double cl_m = lift_coefficient(morino, alpha, p.area(), &sm), cl_p = lift_coefficient(pressure, alpha, p.area(), &sp);
  double jump = 0.0;
  for (const auto& te : m.components[0].trailing_edge)
    jump = std::max(jump, std::abs(sm.pressure_coefficient[te.upper] - sm.pressure_coefficient[te.lower]));
  WARN("swept wing t/c 0.06, alpha 4 deg: Morino max |dCp_TE| " << jump << ", C_L " << cl_m << "; pressure Kutta "
       << sp.pressure_kutta_iterations << " iterations, residual " << sp.pressure_kutta_residual << ", C_L " << cl_p);
  CHECK(sm.pressure_kutta_iterations == 0);
  CHECK(sp.pressure_kutta_iterations >= 1);
  CHECK(sp.pressure_kutta_residual <= 1e-8);
  CHECK(std::abs(cl_p / cl_m - 1.0) < 0.02);
}

}  // namespace STORESEP_UNITY_ID
